#pragma once
// A multirotor flown by PX4 in offboard velocity mode, as mavros' setpoint_velocity/cmd_vel
// drives it: body-frame velocity and yaw-rate setpoints, PX4's velocity PID in acceleration
// units with its anti-windup, the tilt limit, velocity limits, attitude and thrust lags, rotor
// drag against the air, and the offboard timeout (old setpoints → hold). The velocity loop runs
// on the autopilot's own, imperfect velocity estimate, as PX4 does without GPS.

#include <cstdint>

#include "core/messages.hpp"
#include "geometry/types.hpp"
#include "sim/config.hpp"
#include "sim/sample_noise.hpp"

namespace bi::sim {

constexpr double kGravity = 9.80665;  // m/s²

// Ground truth: for logging and the report only, never for the autonomy.
struct VehicleTruth {
  double time_s = 0.0;
  geometry::Vec3 position = geometry::Vec3::Zero();      // world, m
  geometry::Vec3 velocity = geometry::Vec3::Zero();      // world, m/s
  geometry::Vec3 acceleration = geometry::Vec3::Zero();  // world, m/s²
  double roll = 0.0;  // rad, Z-Y-X Euler angles
  double pitch = 0.0;
  double yaw = 0.0;
  double yaw_rate = 0.0;  // rad/s
  geometry::Vec3 wind = geometry::Vec3::Zero();  // world, m/s, at the vehicle
  bool holding = true;  // no fresh setpoint: PX4 holds its estimated position
};

class Vehicle {
 public:
  // Validates the config (throws InputError). `seed` drives the estimator and IMU noise.
  Vehicle(const VehicleConfig& config, std::uint64_t seed);

  // Hovering at rest at `position` with heading `yaw`, at time t.
  void reset(const geometry::Vec3& position, double yaw, double t);

  // A setpoint received now (at truth().time_s). Setpoints with non-finite fields are ignored,
  // as PX4 ignores them.
  void setCommand(const msg::VelocityCommand& command);

  // Advances by dt (a fixed step of at most a few ms) in the given wind (world, m/s).
  void step(double dt, const geometry::Vec3& wind);

  const VehicleTruth& truth() const { return truth_; }
  const VehicleConfig& config() const { return config_; }
  geometry::Isometry3 pose() const;  // body in world, from truth

  const msg::Imu& imu() const { return imu_; }
  // The attitude propagated from the gyro alone (msg::AttitudeSample), now.
  const msg::AttitudeSample& gyroAttitude() const { return gyro_attitude_; }
  msg::VelocityEstimate velocityEstimate() const;
  // Injected faults (sim/faults.hpp), in force from the next step until changed: a bias added
  // to the velocity estimate (world frame; PX4's loop flies on it too) and one added to the
  // yaw gyro (the IMU's yaw rate and the integrated heading).
  void setInjectedBiases(const geometry::Vec3& velocity_world, double gyro_z_rad_s);
  // The estimate in the world frame and the autopilot's dead-reckoned position.
  const geometry::Vec3& estimatedVelocity() const { return velocity_estimate_; }
  const geometry::Vec3& estimatedPosition() const { return position_estimate_; }

 private:
  geometry::Vec3 velocitySetpoint();  // world frame, limited; updates the hold state
  void updateEstimates(double dt);

  VehicleConfig config_;
  // Nine normal draws per physics step: the LiDARs' cheap generator rather than
  // std::normal_distribution over mt19937_64 (a tenth of a step's cost).
  SampleNoise noise_;
  // The gyro's own stream, so that its draws leave every other noise sequence as it was.
  SampleNoise gyro_noise_;
  double gyro_bias_ = 0.0;       // rad/s
  double yaw_integrated_ = 0.0;  // rad, since reset
  // The roll and pitch gyros: their own stream too, for the same reason.
  SampleNoise tilt_gyro_noise_;
  Eigen::Vector2d tilt_gyro_bias_ = Eigen::Vector2d::Zero();  // rad/s, about body x and y
  Eigen::Vector2d tilt_seen_ = Eigen::Vector2d::Zero();  // true roll, pitch at the last update
  msg::AttitudeSample gyro_attitude_;
  VehicleTruth truth_;

  msg::VelocityCommand command_;
  double command_received_s_ = -1e300;
  bool has_command_ = false;
  geometry::Vec3 hold_target_ = geometry::Vec3::Zero();  // in the estimate's frame

  geometry::Vec3 velocity_integral_ = geometry::Vec3::Zero();  // m/s²
  geometry::Vec3 velocity_derivative_ = geometry::Vec3::Zero();  // m/s², low-passed for D
  double specific_thrust_ = kGravity;                          // m/s², lagged
  double yaw_rate_setpoint_ = 0.0;

  geometry::Vec3 velocity_bias_ = geometry::Vec3::Zero();
  geometry::Vec3 injected_velocity_ = geometry::Vec3::Zero();
  double injected_gyro_ = 0.0;
  geometry::Vec3 velocity_estimate_ = geometry::Vec3::Zero();
  geometry::Vec3 position_estimate_ = geometry::Vec3::Zero();
  msg::Imu imu_;
};

}  // namespace bi::sim
