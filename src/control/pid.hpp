#pragma once
// One PID axis for surface following, in the manner of PX4's controllers: no exceptions, every
// input checked finite (a NaN measurement means "no measurement"), derivative on the
// measurement (so a setpoint step does not kick), explicit anti-windup, and a limited output.

#include <optional>

namespace bi::control {

struct PidGains {
  double kp = 0.5;               // (m/s) per m of error
  double ki = 0.05;              // (m/s) per (m·s) of accumulated error
  double kd = 0.1;               // (m/s) per (m/s) of measurement rate
  double output_limit = 1.0;     // m/s, |output| ≤ this
  double integral_limit = 0.5;   // m/s, |ki · integral| ≤ this (anti-windup bound)
  double derivative_tau_s = 0.0; // s, first-order low-pass on the derivative (0 = none)
};

// Checks gains a user gave: all finite, non-negative, limits positive. Returns what is wrong.
std::optional<const char*> validate(const PidGains& gains);

class Pid {
 public:
  explicit Pid(const PidGains& gains = {}) : gains_(gains) {}

  // One control step. `setpoint` and `measurement` in the same unit (m); `dt_s` since the
  // previous call. Returns the correction (m/s), or 0 when the measurement is not finite or dt
  // is not positive — the caller decides how to hold. A non-finite measurement also resets the
  // derivative history so the next good sample does not produce a spike.
  double update(double setpoint, double measurement, double dt_s);

  void reset();
  const PidGains& gains() const { return gains_; }
  double integral() const { return integral_; }
  double lastOutput() const { return last_output_; }

 private:
  PidGains gains_;
  double integral_ = 0.0;  // accumulated error, m·s
  double previous_measurement_ = 0.0;
  bool has_previous_ = false;
  double filtered_derivative_ = 0.0;
  double last_output_ = 0.0;
};

}  // namespace bi::control
