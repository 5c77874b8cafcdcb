#include "sim/vehicle.hpp"

#include <algorithm>
#include <cmath>

namespace bi::sim {
namespace {

using geometry::Vec3;

double lagFactor(double dt, double time_constant) {
  return time_constant > 0.0 ? 1.0 - std::exp(-dt / time_constant) : 1.0;
}

Vec3 yawRotate(const Vec3& v, double yaw) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()};
}

// Limits the horizontal norm and the vertical component of a velocity setpoint.
Vec3 limitVelocity(Vec3 v, const VehicleConfig& c) {
  const double horizontal = v.head<2>().norm();
  if (horizontal > c.max_speed_horizontal_mps) {
    v.head<2>() *= c.max_speed_horizontal_mps / horizontal;
  }
  v.z() = std::clamp(v.z(), -c.max_speed_down_mps, c.max_speed_up_mps);
  return v;
}

}  // namespace

Vehicle::Vehicle(const VehicleConfig& config, std::uint64_t seed)
    : config_(config), noise_(seed), gyro_noise_(seed ^ 0x9e3779b97f4a7c15ULL),
      tilt_gyro_noise_(seed ^ 0xc2b2ae3d27d4eb4fULL) {
  validate(config_);
  reset(Vec3::Zero(), 0.0, 0.0);
}

void Vehicle::reset(const Vec3& position, double yaw, double t) {
  truth_ = VehicleTruth{};
  truth_.time_s = t;
  truth_.position = position;
  truth_.yaw = geometry::wrapAngle(yaw);
  has_command_ = false;
  command_received_s_ = -1e300;
  velocity_integral_.setZero();
  velocity_derivative_.setZero();
  specific_thrust_ = kGravity;
  yaw_rate_setpoint_ = 0.0;
  velocity_bias_.setZero();
  velocity_estimate_.setZero();
  position_estimate_ = position;
  hold_target_ = position;
  // A MEMS gyro powers on with a bias drawn from its stationary spread.
  gyro_bias_ = geometry::degToRad(config_.gyro_bias_sigma_deg_h / 3600.0) * gyro_noise_.gaussian();
  yaw_integrated_ = 0.0;
  const double bias_sigma = geometry::degToRad(config_.gyro_bias_sigma_deg_h / 3600.0);
  tilt_gyro_bias_ = bias_sigma * Eigen::Vector2d(tilt_gyro_noise_.gaussian(), tilt_gyro_noise_.gaussian());
  gyro_attitude_ = msg::AttitudeSample{t, truth_.roll, truth_.pitch, 0.0};
  tilt_seen_ = Eigen::Vector2d(truth_.roll, truth_.pitch);
  imu_ = msg::Imu{};
  imu_.stamp_s = t;
  imu_.yaw_integrated = 0.0;
}

void Vehicle::setCommand(const msg::VelocityCommand& command) {
  if (!command.linear_body.allFinite() || !std::isfinite(command.yaw_rate)) return;
  command_ = command;
  command_received_s_ = truth_.time_s;
  has_command_ = true;
}

geometry::Isometry3 Vehicle::pose() const {
  return geometry::poseFromYawPitchRoll(truth_.position, truth_.yaw, truth_.pitch, truth_.roll);
}

msg::VelocityEstimate Vehicle::velocityEstimate() const {
  msg::VelocityEstimate out;
  out.stamp_s = truth_.time_s;
  // The body frame of velocity setpoints: yaw-rotated, level (MAV_FRAME_BODY_NED style).
  out.velocity_body = yawRotate(velocity_estimate_, -truth_.yaw);
  out.valid = true;
  return out;
}

void Vehicle::setInjectedBiases(const Vec3& velocity_world, double gyro_z_rad_s) {
  injected_velocity_ = velocity_world.allFinite() ? velocity_world : Vec3::Zero();
  injected_gyro_ = std::isfinite(gyro_z_rad_s) ? gyro_z_rad_s : 0.0;
}

Vec3 Vehicle::velocitySetpoint() {
  const bool fresh =
      has_command_ && truth_.time_s - command_received_s_ <= config_.setpoint_timeout_s;
  if (fresh) {
    truth_.holding = false;
    yaw_rate_setpoint_ = command_.yaw_rate;
    return limitVelocity(yawRotate(command_.linear_body, truth_.yaw), config_);
  }
  if (!truth_.holding) {
    // Entering hold: PX4 holds where it believes it is, which drifts with its estimate.
    truth_.holding = true;
    hold_target_ = position_estimate_;
  }
  yaw_rate_setpoint_ = 0.0;
  return limitVelocity(config_.hold_position_p * (hold_target_ - position_estimate_), config_);
}

void Vehicle::step(double dt, const Vec3& wind) {
  if (!(dt > 0.0) || !std::isfinite(dt)) return;
  const Vec3 safe_wind = wind.allFinite() ? wind : Vec3::Zero();
  const VehicleConfig& c = config_;
  const Vec3 setpoint = velocitySetpoint();

  // PX4 PositionControl::_velocityControl, in acceleration units, on the estimate.
  Vec3 error = setpoint - velocity_estimate_;
  const Vec3 gain_p(c.horizontal_p, c.horizontal_p, c.vertical_p);
  const Vec3 gain_i(c.horizontal_i, c.horizontal_i, c.vertical_i);
  const Vec3 gain_d(c.horizontal_d, c.horizontal_d, c.vertical_d);
  const Vec3 acceleration_sp = error.cwiseProduct(gain_p) + velocity_integral_ -
                               velocity_derivative_.cwiseProduct(gain_d);

  // _accelerationControl: the thrust direction from (a_x, a_y, g), tilt-limited; the vertical
  // thrust from a_z, limited to the motors' range; the horizontal part from the direction, then
  // limited by what thrust is left.
  const double thrust_max = c.max_thrust_to_weight * kGravity;
  const double thrust_min = 0.1 * kGravity;
  Vec3 direction(acceleration_sp.x(), acceleration_sp.y(), kGravity);
  const double tilt_max = geometry::degToRad(c.tilt_max_deg);
  const double horizontal_ratio = direction.head<2>().norm() / direction.z();
  if (horizontal_ratio > std::tan(tilt_max)) direction.head<2>() *= std::tan(tilt_max) / horizontal_ratio;
  const double vertical_unsat = kGravity + acceleration_sp.z();
  const double vertical = std::clamp(vertical_unsat, thrust_min, thrust_max);
  Vec3 thrust(direction.x() / direction.z() * vertical, direction.y() / direction.z() * vertical,
              vertical);
  const double horizontal_room = std::sqrt(std::max(thrust_max * thrust_max - vertical * vertical, 0.0));
  const double horizontal_norm = thrust.head<2>().norm();
  if (horizontal_norm > horizontal_room && horizontal_norm > 0.0) {
    thrust.head<2>() *= horizontal_room / horizontal_norm;
  }

  // Anti-windup as PX4: horizontal by feeding back the unproduced acceleration, vertical by
  // stopping the integrator while the thrust is saturated in the error's direction.
  if (c.horizontal_p > 0.0) {
    const Eigen::Vector2d wanted = acceleration_sp.head<2>();
    const Eigen::Vector2d produced = thrust.head<2>();
    const Eigen::Vector2d limited =
        wanted.squaredNorm() > produced.squaredNorm() ? produced : wanted;
    error.head<2>() -= (2.0 / c.horizontal_p) * (wanted - limited);
  }
  if ((vertical_unsat >= thrust_max && error.z() >= 0.0) ||
      (vertical_unsat <= thrust_min && error.z() <= 0.0)) {
    error.z() = 0.0;
  }
  velocity_integral_ += error.cwiseProduct(gain_i) * dt;
  velocity_integral_.z() = std::clamp(velocity_integral_.z(), -kGravity, kGravity);

  // Attitude and thrust follow with first-order lags.
  const Vec3 level = yawRotate(thrust, -truth_.yaw);
  const double pitch_sp = std::atan2(level.x(), level.z());
  const double roll_sp = std::atan2(-level.y(), std::hypot(level.x(), level.z()));
  const double attitude_alpha = lagFactor(dt, c.attitude_time_constant_s);
  truth_.roll += (roll_sp - truth_.roll) * attitude_alpha;
  truth_.pitch += (pitch_sp - truth_.pitch) * attitude_alpha;
  specific_thrust_ += (thrust.norm() - specific_thrust_) * lagFactor(dt, c.thrust_time_constant_s);
  const double yaw_rate_limit = geometry::degToRad(c.max_yaw_rate_deg_s);
  const double yaw_rate_sp = std::clamp(yaw_rate_setpoint_, -yaw_rate_limit, yaw_rate_limit);
  truth_.yaw_rate += (yaw_rate_sp - truth_.yaw_rate) * lagFactor(dt, c.yaw_time_constant_s);

  // Forces: thrust along body z, gravity, rotor and body drag against the air.
  const Vec3 body_z = pose().linear().col(2);
  const Vec3 air = truth_.velocity - safe_wind;
  Vec3 drag(-c.rotor_drag_per_s * air.x(), -c.rotor_drag_per_s * air.y(),
            -c.vertical_drag_per_s * air.z());
  drag -= c.quadratic_drag_per_m * air.norm() * air;
  truth_.acceleration = specific_thrust_ * body_z - Vec3(0.0, 0.0, kGravity) + drag;
  // PX4 differentiates its velocity estimate and low-passes it (MPC_VELD_LP). That estimate is
  // propagated from the IMU, so its short-term derivative is the acceleration; its errors are
  // slow. Differentiating this model's white estimate noise instead would be an artefact of
  // the physics rate, so the filter takes the acceleration.
  const double derivative_alpha =
      c.velocity_d_lowpass_hz > 0.0 ? lagFactor(dt, 1.0 / (2.0 * geometry::kPi * c.velocity_d_lowpass_hz))
                                    : 1.0;
  velocity_derivative_ += (truth_.acceleration - velocity_derivative_) * derivative_alpha;

  // Semi-implicit Euler.
  truth_.velocity += truth_.acceleration * dt;
  truth_.position += truth_.velocity * dt;
  truth_.yaw = geometry::wrapAngle(truth_.yaw + truth_.yaw_rate * dt);
  truth_.time_s += dt;
  truth_.wind = safe_wind;
  updateEstimates(dt);
}

void Vehicle::updateEstimates(double dt) {
  const VehicleConfig& c = config_;
  const double a = std::exp(-dt / c.velocity_bias_time_constant_s);
  const double drive = c.velocity_bias_sigma_mps * std::sqrt(1.0 - a * a);
  for (int axis = 0; axis < 3; ++axis) velocity_bias_[axis] = a * velocity_bias_[axis] + drive * noise_.gaussian();
  Vec3 noise;
  for (int axis = 0; axis < 3; ++axis) noise[axis] = c.velocity_noise_sigma_mps * noise_.gaussian();
  velocity_estimate_ = truth_.velocity + velocity_bias_ + noise;
  // Only when injected, so that a flight without faults keeps its bits.
  if (!injected_velocity_.isZero(0.0)) velocity_estimate_ += injected_velocity_;
  position_estimate_ += velocity_estimate_ * dt;

  const double attitude_sigma = geometry::degToRad(c.imu_attitude_noise_deg);
  const double rate_sigma = geometry::degToRad(c.imu_yaw_rate_noise_deg_s);
  imu_.stamp_s = truth_.time_s;
  imu_.roll = truth_.roll + attitude_sigma * noise_.gaussian();
  imu_.pitch = truth_.pitch + attitude_sigma * noise_.gaussian();
  imu_.yaw_rate = truth_.yaw_rate + rate_sigma * noise_.gaussian();
  if (injected_gyro_ != 0.0) imu_.yaw_rate += injected_gyro_;

  // The autopilot integrates every gyro sample: white noise of density N (deg/s/√Hz) walks the
  // heading by N·√t, and the bias drifts it.
  const double bias_sigma = geometry::degToRad(c.gyro_bias_sigma_deg_h / 3600.0);
  const double b = std::exp(-dt / c.gyro_bias_time_constant_s);
  gyro_bias_ = b * gyro_bias_ + bias_sigma * std::sqrt(1.0 - b * b) * gyro_noise_.gaussian();
  const double white = geometry::degToRad(c.gyro_noise_density_deg_s_rthz) / std::sqrt(dt);
  double gyro_rate = truth_.yaw_rate + gyro_bias_ + white * gyro_noise_.gaussian();
  if (injected_gyro_ != 0.0) gyro_rate += injected_gyro_;
  yaw_integrated_ = geometry::wrapAngle(yaw_integrated_ + gyro_rate * dt);
  imu_.yaw_integrated = yaw_integrated_;

  // The roll and pitch gyros integrate the same way (Euler-angle rates stand in for body rates:
  // the tilts stay small).
  const Eigen::Vector2d tilt(truth_.roll, truth_.pitch);
  for (int axis = 0; axis < 2; ++axis) {
    tilt_gyro_bias_[axis] = b * tilt_gyro_bias_[axis] +
                            bias_sigma * std::sqrt(1.0 - b * b) * tilt_gyro_noise_.gaussian();
  }
  const Eigen::Vector2d turned =
      tilt - tilt_seen_ +
      (tilt_gyro_bias_ + white * Eigen::Vector2d(tilt_gyro_noise_.gaussian(), tilt_gyro_noise_.gaussian())) * dt;
  tilt_seen_ = tilt;
  gyro_attitude_.stamp_s = truth_.time_s;
  gyro_attitude_.roll += turned.x();
  gyro_attitude_.pitch += turned.y();
  gyro_attitude_.yaw = yaw_integrated_;
}

}  // namespace bi::sim
