#include "sim/vehicle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "test_world.hpp"

namespace bi::sim {
namespace {

using geometry::Vec3;
using test::perfectEstimate;

constexpr double kDt = 1.0 / 500.0;

msg::VelocityCommand command(const Vec3& linear_body, double yaw_rate = 0.0) {
  msg::VelocityCommand c;
  c.linear_body = linear_body;
  c.yaw_rate = yaw_rate;
  return c;
}

// Flies `seconds`, re-sending the setpoint at 20 Hz like a mission loop, in calm air.
template <class Each>
void fly(Vehicle& vehicle, const msg::VelocityCommand& setpoint, double seconds, Each each,
         const Vec3& wind = Vec3::Zero()) {
  const int steps = static_cast<int>(std::lround(seconds / kDt));
  for (int k = 0; k < steps; ++k) {
    if (k % 25 == 0) vehicle.setCommand(setpoint);
    vehicle.step(kDt, wind);
    each(vehicle.truth());
  }
}

// Time for the response to reach 63.2 % of a step from 0 to `target`.
double riseTime(Vehicle& vehicle, const Vec3& body_step, int axis) {
  const double start = vehicle.truth().time_s;
  const double target = body_step[axis];
  double reached = -1.0;
  fly(vehicle, command(body_step), 6.0, [&](const VehicleTruth& t) {
    if (reached < 0 && t.velocity[axis] >= (1.0 - std::exp(-1.0)) * target) {
      reached = t.time_s - start;
    }
  });
  return reached;
}

// The bare loop: no attitude or motor lag, no drag, no integrator. PX4's velocity PID in
// acceleration units on a point mass, a = P·e − D·a, is first order with τ = (1 + D)/P exactly.
VehicleConfig bareLoop(VehicleConfig config) {
  config = perfectEstimate(config);
  config.attitude_time_constant_s = 0.0;
  config.thrust_time_constant_s = 0.0;
  config.rotor_drag_per_s = 0.0;
  config.vertical_drag_per_s = 0.0;
  config.quadratic_drag_per_m = 0.0;
  config.horizontal_i = 0.0;
  config.vertical_i = 0.0;
  return config;
}

TEST(Vehicle, TheBareVelocityLoopHasPx4sTimeConstants) {
  // 1/P = 0.556 s with P alone; (1 + D)/P = 0.667 s with PX4's D on the (filtered) measured
  // acceleration; vertically 1/P = 0.25 s (D = 0). Each within 3 ms (the first crossing is
  // counted in whole 2 ms steps).
  const auto tau = [](VehicleConfig config, const Vec3& step, int axis) {
    Vehicle vehicle(config, 1);
    vehicle.reset({0, 0, 20}, 0.0, 0.0);
    return riseTime(vehicle, step, axis);
  };
  VehicleConfig p_only = bareLoop(VehicleConfig{});
  p_only.horizontal_d = 0.0;
  EXPECT_NEAR(tau(p_only, Vec3(1, 0, 0), 0), 1.0 / 1.8, 0.003);
  const VehicleConfig pd = bareLoop(VehicleConfig{});
  EXPECT_NEAR(tau(pd, Vec3(1, 0, 0), 0), 1.2 / 1.8, 0.003);
  EXPECT_NEAR(tau(pd, Vec3(0, 0, 1), 2), 1.0 / 4.0, 0.003);
}

TEST(Vehicle, GivenDefaultGainsWhenStepInForwardVelocityThenTheRiseTimeIsTheModelledPx4s) {
  // The bare loop's 0.667 s, plus the attitude lag (S900 0.15 s, PX4's MC_ROLL_P 6.5 gives
  // 1/6.5), slowed a little more by rotor drag (it takes P/(P + k) of the error until the
  // integrator catches up): 0.72 s measured for the S900, 0.69 s for the iris. Not the 1/P =
  // 0.56 s of the P term alone (docs/simulator.md, "Vehicle").
  for (const auto& [preset, expected] : {std::pair<const char*, double>{"s900", 0.72},
                                         std::pair<const char*, double>{"iris", 0.69}}) {
    Vehicle vehicle(perfectEstimate(vehiclePreset(preset)), 1);
    vehicle.reset({0, 0, 20}, 0.0, 0.0);
    const double tau = riseTime(vehicle, Vec3(1.0, 0, 0), 0);
    EXPECT_NEAR(tau, expected, 0.015) << preset;
    EXPECT_NEAR(vehicle.truth().velocity.x(), 1.0, 0.02) << preset;  // the integrator removes drag's error
    EXPECT_NEAR(vehicle.truth().velocity.y(), 0.0, 1e-9) << preset;
  }
}

TEST(Vehicle, GivenDefaultGainsWhenStepInVerticalVelocityThenTimeConstantIsAboutAQuarterSecond) {
  Vehicle vehicle(perfectEstimate(VehicleConfig{}), 1);
  vehicle.reset({0, 0, 20}, 0.0, 0.0);
  const double tau = riseTime(vehicle, Vec3(0, 0, 1.0), 2);
  // 1/P = 0.25 s: measured 0.250 s, the motors' 0.05 s lag and the integrator cancelling.
  EXPECT_NEAR(tau, 0.25, 0.01);
  EXPECT_NEAR(vehicle.truth().velocity.z(), 1.0, 0.02);
}

TEST(Vehicle, BodyFrameSetpointsFollowTheHeading) {
  Vehicle vehicle(perfectEstimate(VehicleConfig{}), 1);
  vehicle.reset({0, 0, 20}, geometry::kPi / 2, 0.0);  // facing +y
  fly(vehicle, command(Vec3(1.0, 0.5, 0)), 8.0, [](const VehicleTruth&) {});
  // Body forward = world +y, body left = world −x.
  EXPECT_NEAR(vehicle.truth().velocity.y(), 1.0, 0.02);
  EXPECT_NEAR(vehicle.truth().velocity.x(), -0.5, 0.02);
  EXPECT_NEAR(vehicle.velocityEstimate().velocity_body.x(), 1.0, 0.02);
  EXPECT_NEAR(vehicle.velocityEstimate().velocity_body.y(), 0.5, 0.02);
}

TEST(Vehicle, WhenALargeStepIsCommandedThenTiltAndAccelerationAreLimited) {
  const VehicleConfig config = perfectEstimate(VehicleConfig{});
  Vehicle vehicle(config, 1);
  vehicle.reset({0, 0, 20}, 0.0, 0.0);
  double max_tilt = 0.0;
  double max_thrust_acceleration = 0.0;
  fly(vehicle, command(Vec3(12.0, 0, 0)), 3.0, [&](const VehicleTruth& t) {
    max_tilt = std::max(max_tilt, std::acos(std::cos(t.roll) * std::cos(t.pitch)));
    // What the thrust produces horizontally: the acceleration plus the drag it overcomes.
    const double v = t.velocity.x();
    const double drag = config.rotor_drag_per_s * v + config.quadratic_drag_per_m * v * std::abs(v);
    max_thrust_acceleration = std::max(max_thrust_acceleration, t.acceleration.x() + drag);
  });
  EXPECT_LE(max_tilt, geometry::degToRad(45.0) + 1e-6);
  EXPECT_GT(max_tilt, geometry::degToRad(44.0));  // the limit is reached, not avoided
  // At 45° with the vertical thrust holding altitude: g·tan 45° (a little more while the
  // thrust leads the lagging attitude).
  EXPECT_NEAR(max_thrust_acceleration, kGravity, 0.1 * kGravity);
  EXPECT_NEAR(vehicle.truth().position.z(), 20.0, 0.5);  // altitude is held first
}

TEST(Vehicle, WhenSetpointsStopForMoreThanASecondThenItHolds) {
  Vehicle vehicle(perfectEstimate(VehicleConfig{}), 1);
  vehicle.reset({0, 0, 20}, 0.0, 0.0);
  fly(vehicle, command(Vec3(2.0, 0, 0)), 15.0, [](const VehicleTruth&) {});
  EXPECT_NEAR(vehicle.truth().velocity.x(), 2.0, 0.05);
  EXPECT_FALSE(vehicle.truth().holding);
  // No more setpoints: the last one (sent 25 steps before the end) holds for 1 s.
  for (int k = 0; k < 400; ++k) vehicle.step(kDt, Vec3::Zero());
  EXPECT_FALSE(vehicle.truth().holding);
  EXPECT_NEAR(vehicle.truth().velocity.x(), 2.0, 0.05);
  double x_at_hold = 0.0;
  double t_at_hold = 0.0;
  for (int k = 0; k < 200 && !vehicle.truth().holding; ++k) {
    x_at_hold = vehicle.truth().position.x();
    t_at_hold = vehicle.truth().time_s;
    vehicle.step(kDt, Vec3::Zero());
  }
  EXPECT_TRUE(vehicle.truth().holding);
  EXPECT_NEAR(t_at_hold - (15.0 - 25 * kDt), 1.0, 2 * kDt);  // 1 s after the last setpoint
  double farthest = 0.0;
  for (int k = 0; k < 15000; ++k) {
    vehicle.step(kDt, Vec3::Zero());
    farthest = std::max(farthest, vehicle.truth().position.x() - x_at_hold);
  }
  EXPECT_LT(farthest, 2.0);  // it braked within 2 m from 2 m/s
  EXPECT_NEAR(vehicle.truth().velocity.norm(), 0.0, 0.02);
  // It returns to where it started holding (its estimate is perfect here).
  EXPECT_NEAR(vehicle.truth().position.x(), x_at_hold, 0.2);
}

TEST(Vehicle, GivenSteadyWindWhenHoveringThenItLeansIntoTheWindByTheDragAngle) {
  VehicleConfig config = perfectEstimate(VehicleConfig{});
  Vehicle vehicle(config, 1);
  vehicle.reset({0, 0, 20}, 0.0, 0.0);
  const Vec3 wind(6.0, 0, 0);  // air moving towards +x
  fly(vehicle, command(Vec3::Zero()), 30.0, [](const VehicleTruth&) {}, wind);
  EXPECT_NEAR(vehicle.truth().velocity.norm(), 0.0, 0.01);
  const double drag = config.rotor_drag_per_s * 6.0 + config.quadratic_drag_per_m * 36.0;
  const double expected_pitch = -std::atan(drag / kGravity);  // nose up: thrust towards −x
  EXPECT_NEAR(vehicle.truth().pitch, expected_pitch, 0.01 * std::abs(expected_pitch) + 1e-3);
  EXPECT_NEAR(vehicle.truth().roll, 0.0, 1e-6);
}

TEST(Vehicle, RotorDragActsAgainstTheAirNotTheGround) {
  // Flying with the wind at the wind's speed there is no drag: no steady tilt.
  Vehicle vehicle(perfectEstimate(VehicleConfig{}), 1);
  vehicle.reset({0, 0, 20}, 0.0, 0.0);
  fly(vehicle, command(Vec3(3.0, 0, 0)), 20.0, [](const VehicleTruth&) {}, Vec3(3.0, 0, 0));
  EXPECT_NEAR(vehicle.truth().velocity.x(), 3.0, 0.02);
  EXPECT_NEAR(vehicle.truth().pitch, 0.0, 1e-3);
}

TEST(Vehicle, YawRateSetpointsAreFollowedAndLimited) {
  Vehicle vehicle(perfectEstimate(VehicleConfig{}), 1);
  vehicle.reset({0, 0, 20}, 0.0, 0.0);
  fly(vehicle, command(Vec3::Zero(), 0.3), 3.0, [](const VehicleTruth&) {});
  EXPECT_NEAR(vehicle.truth().yaw_rate, 0.3, 0.001);
  fly(vehicle, command(Vec3::Zero(), 10.0), 3.0, [](const VehicleTruth&) {});
  EXPECT_NEAR(vehicle.truth().yaw_rate, geometry::degToRad(60.0), 0.001);
}

TEST(Vehicle, VelocityLimitsApply) {
  Vehicle vehicle(perfectEstimate(VehicleConfig{}), 1);
  vehicle.reset({0, 0, 20}, 0.0, 0.0);
  fly(vehicle, command(Vec3(0, 0, -5.0)), 5.0, [](const VehicleTruth&) {});
  EXPECT_NEAR(vehicle.truth().velocity.z(), -1.0, 0.02);  // MPC_Z_VEL_MAX_DN
  // Far above the limit for long enough for the integrator to take up the drag.
  fly(vehicle, command(Vec3(30.0, 0, 0)), 40.0, [](const VehicleTruth&) {});
  EXPECT_NEAR(vehicle.truth().velocity.head<2>().norm(), 12.0, 0.15);
}

TEST(Vehicle, TheEstimateDriftsAndTheVehicleFollowsTheEstimateNotTheTruth) {
  VehicleConfig config;
  config.velocity_bias_sigma_mps = 0.2;
  config.velocity_bias_time_constant_s = 30.0;
  Vehicle vehicle(config, 11);
  vehicle.reset({0, 0, 20}, 0.0, 0.0);
  double worst_gap = 0.0;
  fly(vehicle, command(Vec3::Zero()), 60.0, [&](const VehicleTruth&) {
    worst_gap = std::max(worst_gap, (vehicle.estimatedPosition() - vehicle.truth().position).norm());
  });
  // Commanded to stand still, the estimate says it does while the truth has wandered.
  EXPECT_GT((vehicle.truth().position - Vec3(0, 0, 20)).norm(), 0.5);
  EXPECT_GT(worst_gap, 0.5);
}

TEST(Vehicle, NonFiniteSetpointsAreIgnoredAndPresetsDiffer) {
  Vehicle vehicle(perfectEstimate(VehicleConfig{}), 1);
  vehicle.reset({0, 0, 20}, 0.0, 0.0);
  msg::VelocityCommand bad = command(Vec3(std::nan(""), 0, 0));
  vehicle.setCommand(bad);
  for (int k = 0; k < 500; ++k) vehicle.step(kDt, Vec3::Zero());
  EXPECT_TRUE(vehicle.truth().holding);
  EXPECT_TRUE(vehicle.truth().position.allFinite());
  EXPECT_EQ(vehiclePreset("iris").mass_kg, 1.5);
  EXPECT_EQ(vehiclePreset("s900").mass_kg, 3.5);
  EXPECT_THROW(vehiclePreset("f450"), InputError);
  for (const double cutoff : {-1.0, 51.0, std::nan("")}) {
    VehicleConfig config;
    config.velocity_d_lowpass_hz = cutoff;
    try {
      Vehicle rejected(config, 1);
      ADD_FAILURE() << "accepted velocity_d_lowpass_hz = " << cutoff;
    } catch (const InputError& error) {
      EXPECT_EQ(error.field(), "vehicle.velocity_d_lowpass_hz");
    }
  }
}

}  // namespace
}  // namespace bi::sim

namespace bi::sim {
namespace {

TEST(Vehicle, ImuNoiseHasTheConfiguredSigma) {
  Vehicle vehicle(VehicleConfig{}, 3);
  vehicle.reset({0, 0, 20}, 0.0, 0.0);
  double roll_sq = 0.0, pitch_sq = 0.0, rate_sq = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    vehicle.step(kDt, Vec3::Zero());
    const auto& t = vehicle.truth();
    const auto& imu = vehicle.imu();
    EXPECT_EQ(imu.stamp_s, t.time_s);
    roll_sq += (imu.roll - t.roll) * (imu.roll - t.roll);
    pitch_sq += (imu.pitch - t.pitch) * (imu.pitch - t.pitch);
    rate_sq += (imu.yaw_rate - t.yaw_rate) * (imu.yaw_rate - t.yaw_rate);
  }
  EXPECT_NEAR(std::sqrt(roll_sq / n), geometry::degToRad(0.3), geometry::degToRad(0.02));
  EXPECT_NEAR(std::sqrt(pitch_sq / n), geometry::degToRad(0.3), geometry::degToRad(0.02));
  EXPECT_NEAR(std::sqrt(rate_sq / n), geometry::degToRad(0.5), geometry::degToRad(0.03));
}

}  // namespace
}  // namespace bi::sim

namespace bi::sim {
namespace {

// The autopilot's integrated heading follows the truth's turns, and drifts only as the gyro's
// noise density and bias say: the autonomy's hops are flown on it.
TEST(VehicleGyro, WithoutNoiseTheIntegratedHeadingIsTheTruthsTurn) {
  VehicleConfig config = test::perfectEstimate(VehicleConfig{});
  config.gyro_noise_density_deg_s_rthz = 0.0;
  config.gyro_bias_sigma_deg_h = 0.0;
  Vehicle vehicle(config, 3);
  vehicle.reset({0, 0, 20}, 0.4, 0.0);
  fly(vehicle, command(Vec3::Zero(), 0.2), 4.0, [](const VehicleTruth&) {});
  fly(vehicle, command(Vec3::Zero(), 0.0), 2.0, [](const VehicleTruth&) {});
  const double turned = geometry::wrapAngle(vehicle.truth().yaw - 0.4);
  EXPECT_GT(turned, 0.7);
  EXPECT_NEAR(vehicle.imu().yaw_integrated, turned, 1e-9);
}

TEST(VehicleGyro, ItsDriftOverFiveMinutesIsTheBiasNotTheSampleNoise) {
  // Defaults: 10 °/h bias (1 σ), 0.01 °/s/√Hz. Over 300 s hovering the heading drifts by the
  // bias times the time, within a few σ (≈ 0.8° at 1 σ): far less than the 0.5 °/s noise of
  // one yaw-rate sample per 2 Hz frame would walk it (≈ 6° at 1 σ).
  std::vector<double> drifts_deg;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    Vehicle vehicle(VehicleConfig{}, seed);
    vehicle.reset({0, 0, 20}, 0.0, 0.0);
    fly(vehicle, command(Vec3::Zero(), 0.0), 300.0, [](const VehicleTruth&) {});
    const double truth_turn = geometry::wrapAngle(vehicle.truth().yaw);
    drifts_deg.push_back(geometry::radToDeg(vehicle.imu().yaw_integrated - truth_turn));
  }
  double sum_sq = 0.0;
  bool any_nonzero = false;
  for (const double d : drifts_deg) {
    EXPECT_LT(std::abs(d), 4.0);
    sum_sq += d * d;
    any_nonzero = any_nonzero || std::abs(d) > 0.01;
  }
  EXPECT_TRUE(any_nonzero);  // it does drift: the autonomy must re-anchor its yaw
  EXPECT_LT(std::sqrt(sum_sq / static_cast<double>(drifts_deg.size())), 2.0);
  // Same seed, same drift.
  Vehicle a(VehicleConfig{}, 5), b(VehicleConfig{}, 5);
  a.reset({0, 0, 20}, 0.0, 0.0);
  b.reset({0, 0, 20}, 0.0, 0.0);
  fly(a, command(Vec3::Zero(), 0.1), 20.0, [](const VehicleTruth&) {});
  fly(b, command(Vec3::Zero(), 0.1), 20.0, [](const VehicleTruth&) {});
  EXPECT_EQ(a.imu().yaw_integrated, b.imu().yaw_integrated);
}

}  // namespace
}  // namespace bi::sim
