#include "control/control_config.hpp"

#include <cmath>

namespace bi::control {
namespace {

std::optional<std::string> checkGains(const PidGains& gains, const char* name) {
  if (const auto problem = validate(gains)) return std::string(name) + ": " + *problem;
  return std::nullopt;
}

bool positiveFinite(double value) { return std::isfinite(value) && value > 0.0; }

}  // namespace

ControlConfig defaultControlConfig() { return ControlConfig{}; }

std::optional<std::string> validate(const ControlConfig& config) {
  if (auto problem = checkGains(config.standoff, "standoff gains")) return problem;
  if (auto problem = checkGains(config.edge, "edge gains")) return problem;
  if (auto problem = checkGains(config.heading, "heading gains")) return problem;
  if (!std::isfinite(config.standoff_m) || config.standoff_m < 1.0 || config.standoff_m > 20.0) {
    return "standoff_m must be within [1, 20] m";
  }
  if (!std::isfinite(config.girder_below_top_m) || config.girder_below_top_m < 0.0 ||
      config.girder_below_top_m > 20.0) {
    return "girder_below_top_m must be within [0, 20] m";
  }
  const double offsets[] = {config.column_centre_offset_m, config.soffit_edge_offset_m,
                            config.deck_edge_offset_m};
  for (const double offset : offsets) {
    if (!std::isfinite(offset) || std::abs(offset) > 20.0) {
      return "column_centre_offset_m, soffit_edge_offset_m and deck_edge_offset_m must be within "
             "[-20, 20] m";
    }
  }
  if (!positiveFinite(config.nominal_speed_mps) || config.nominal_speed_mps > 3.0) {
    return "nominal_speed_mps must be within (0, 3] m/s";
  }
  if (!positiveFinite(config.nominal_gate_m)) return "nominal_gate_m must be positive";
  if (!positiveFinite(config.max_speed_mps) || config.max_speed_mps > 5.0) {
    return "max_speed_mps must be within (0, 5] m/s";
  }
  if (config.max_speed_mps < config.nominal_speed_mps) {
    return "max_speed_mps must not be below nominal_speed_mps";
  }
  if (!positiveFinite(config.max_yaw_rate_rad_s) || config.max_yaw_rate_rad_s > 2.0) {
    return "max_yaw_rate_rad_s must be within (0, 2] rad/s";
  }
  if (!positiveFinite(config.min_rate_hz) || !positiveFinite(config.max_rate_hz) ||
      config.min_rate_hz > config.max_rate_hz || config.max_rate_hz > 100.0) {
    return "min_rate_hz and max_rate_hz must satisfy 0 < min ≤ max ≤ 100 Hz";
  }
  return std::nullopt;
}

}  // namespace bi::control
