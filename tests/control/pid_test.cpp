// Given/When/Then tests of one PID axis, in the manner of PX4's PositionControlTest.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "control/pid.hpp"

namespace {

using bi::control::Pid;
using bi::control::PidGains;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(Pid, ProportionalOnlyGivesGainTimesError) {
  Pid pid({.kp = 0.5, .ki = 0.0, .kd = 0.0, .output_limit = 10.0});
  EXPECT_DOUBLE_EQ(pid.update(4.5, 5.5, 0.1), -0.5);  // too far: move towards
  EXPECT_DOUBLE_EQ(pid.update(4.5, 3.5, 0.1), 0.5);
}

TEST(Pid, OutputIsLimited) {
  Pid pid({.kp = 10.0, .ki = 0.0, .kd = 0.0, .output_limit = 0.8});
  EXPECT_DOUBLE_EQ(pid.update(0.0, -100.0, 0.1), 0.8);
  EXPECT_DOUBLE_EQ(pid.update(0.0, 100.0, 0.1), -0.8);
}

TEST(Pid, NonFiniteMeasurementGivesZeroAndNoDerivativeSpike) {
  Pid pid({.kp = 0.0, .ki = 0.0, .kd = 1.0, .output_limit = 10.0});
  pid.update(0.0, 1.0, 0.1);
  EXPECT_DOUBLE_EQ(pid.update(0.0, kNaN, 0.1), 0.0);
  // Next good sample far from the last: with history reset there is no derivative term yet.
  EXPECT_DOUBLE_EQ(pid.update(0.0, 5.0, 0.1), 0.0);
  EXPECT_DOUBLE_EQ(pid.update(0.0, std::numeric_limits<double>::infinity(), 0.1), 0.0);
}

TEST(Pid, NonPositiveOrNaNTimeStepGivesZero) {
  Pid pid({.kp = 1.0});
  EXPECT_DOUBLE_EQ(pid.update(1.0, 0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(pid.update(1.0, 0.0, -0.1), 0.0);
  EXPECT_DOUBLE_EQ(pid.update(1.0, 0.0, kNaN), 0.0);
}

TEST(Pid, DerivativeActsOnMeasurementNotSetpoint) {
  Pid pid({.kp = 0.0, .ki = 0.0, .kd = 1.0, .output_limit = 10.0});
  pid.update(0.0, 2.0, 0.1);
  // Setpoint jumps, measurement steady: no derivative kick.
  EXPECT_DOUBLE_EQ(pid.update(5.0, 2.0, 0.1), 0.0);
  // Measurement rises at 1 m/s: derivative opposes it.
  EXPECT_NEAR(pid.update(5.0, 2.1, 0.1), -1.0, 1e-12);
}

TEST(Pid, IntegralRemovesSteadyDisturbance) {
  // Given a plant x' = u + d with a constant disturbance d,
  // when the PID runs for long enough, then x settles on the setpoint.
  Pid pid({.kp = 0.8, .ki = 0.3, .kd = 0.0, .output_limit = 2.0, .integral_limit = 1.0});
  double x = 0.0;
  const double disturbance = -0.3;
  for (int i = 0; i < 2000; ++i) {
    x += 0.05 * (pid.update(1.0, x, 0.05) + disturbance);
  }
  EXPECT_NEAR(x, 1.0, 1e-3);
  EXPECT_NEAR(0.3 * pid.integral(), 0.3, 1e-3);
}

TEST(Pid, AntiWindupBoundsTheIntegralDuringSaturation) {
  // Given a long saturation (a far target), when the target is reached,
  // then the integral is bounded and the overshoot stays small.
  PidGains gains{.kp = 0.5, .ki = 0.2, .kd = 0.0, .output_limit = 0.5, .integral_limit = 0.2};
  Pid pid(gains);
  double x = 0.0;
  double peak = 0.0;
  for (int i = 0; i < 4000; ++i) {
    x += 0.05 * pid.update(20.0, x, 0.05);
    peak = std::max(peak, x);
    EXPECT_LE(std::abs(gains.ki * pid.integral()), gains.integral_limit + 1e-12);
  }
  EXPECT_NEAR(x, 20.0, 1e-2);
  EXPECT_LT(peak, 20.5);
}

TEST(Pid, ResetClearsState) {
  Pid pid({.kp = 0.0, .ki = 1.0, .kd = 0.0, .output_limit = 10.0, .integral_limit = 10.0});
  pid.update(1.0, 0.0, 1.0);
  EXPECT_GT(pid.integral(), 0.0);
  pid.reset();
  EXPECT_DOUBLE_EQ(pid.integral(), 0.0);
}

TEST(PidGains, ValidationNamesTheProblem) {
  EXPECT_FALSE(bi::control::validate(PidGains{}).has_value());
  EXPECT_TRUE(bi::control::validate(PidGains{.kp = kNaN}).has_value());
  EXPECT_TRUE(bi::control::validate(PidGains{.ki = -1.0}).has_value());
  EXPECT_TRUE(bi::control::validate(PidGains{.output_limit = 0.0}).has_value());
}

}  // namespace
