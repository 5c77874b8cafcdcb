#include "control/pid.hpp"

#include <algorithm>
#include <cmath>

namespace bi::control {

std::optional<const char*> validate(const PidGains& gains) {
  const double values[] = {gains.kp, gains.ki, gains.kd, gains.output_limit, gains.integral_limit,
                           gains.derivative_tau_s};
  for (double value : values) {
    if (!std::isfinite(value)) return "PID gains and limits must be finite";
    if (value < 0.0) return "PID gains and limits must not be negative";
  }
  if (gains.output_limit <= 0.0) return "PID output_limit must be positive";
  return std::nullopt;
}

void Pid::reset() {
  integral_ = 0.0;
  has_previous_ = false;
  filtered_derivative_ = 0.0;
  last_output_ = 0.0;
}

double Pid::update(double setpoint, double measurement, double dt_s) {
  if (!std::isfinite(setpoint) || !std::isfinite(measurement) || !std::isfinite(dt_s) ||
      dt_s <= 0.0) {
    has_previous_ = false;
    last_output_ = 0.0;
    return 0.0;
  }
  const double error = setpoint - measurement;

  double derivative = 0.0;
  if (has_previous_) {
    // Derivative on measurement: d(error)/dt = -d(measurement)/dt for a constant setpoint.
    const double raw = -(measurement - previous_measurement_) / dt_s;
    const double alpha =
        gains_.derivative_tau_s > 0.0 ? dt_s / (gains_.derivative_tau_s + dt_s) : 1.0;
    filtered_derivative_ += alpha * (raw - filtered_derivative_);
    derivative = filtered_derivative_;
  }
  previous_measurement_ = measurement;
  has_previous_ = true;

  const double proportional = gains_.kp * error;
  const double damping = gains_.kd * derivative;
  const double unsaturated = proportional + gains_.ki * integral_ + damping;

  // Anti-windup: integrate only while the output is not saturated in the error's direction,
  // and bound the integral's contribution on its own.
  const bool saturated_high = unsaturated >= gains_.output_limit && error > 0.0;
  const bool saturated_low = unsaturated <= -gains_.output_limit && error < 0.0;
  if (gains_.ki > 0.0 && !saturated_high && !saturated_low) {
    integral_ += error * dt_s;
    const double bound = gains_.integral_limit / gains_.ki;
    integral_ = std::clamp(integral_, -bound, bound);
  }

  last_output_ = std::clamp(proportional + gains_.ki * integral_ + damping,
                            -gains_.output_limit, gains_.output_limit);
  return last_output_;
}

}  // namespace bi::control
