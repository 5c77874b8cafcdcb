#include "autonomy/safety_layer_config.hpp"

#include <cmath>
#include <string_view>
#include <vector>

namespace bi::autonomy {
namespace {

using yaml::Range;

// Each setting's key, where it lives and its range, written once: the check and the reader
// both use this table (and docs/control.md's table repeats it for readers).
struct Setting {
  std::string_view key;  // the mission file's key; `_deg` ones are read in degrees
  double* value;
  Range range;  // in the key's unit
  bool degrees = false;
};

std::vector<Setting> settings(SafetyConfig& c) {
  return {
      {"min_clearance_m", &c.min_clearance_m, Range::positive(20.0)},
      {"brake_fraction", &c.brake_fraction, Range::positive(1.0)},
      {"control_period_s", &c.control_period_s, Range::positive(10.0)},
      {"airframe_m", &c.airframe_m, Range::nonNegative(5.0)},
      {"support_radius_m", &c.support_radius_m, Range::positive(5.0)},
      {"plane_tolerance_m", &c.plane_tolerance_m, Range::nonNegative(1.0)},
      {"ground_band_m", &c.ground_band_m, Range::nonNegative(5.0)},
      {"max_speed_mps", &c.max_speed_mps, Range::positive(20.0)},
      {"max_climb_mps", &c.max_climb_mps, Range::positive(20.0)},
      {"max_sink_mps", &c.max_sink_mps, Range::positive(20.0)},
      {"max_yaw_rate_deg_s", &c.max_yaw_rate_rad_s, Range::positive(360.0), true},
      {"scan_timeout_s", &c.scan_timeout_s, Range::positive(10.0)},
      {"release_s", &c.release_s, Range::nonNegative(60.0)},
  };
}

constexpr int kMaxReturns = 1000;

std::optional<std::string> validateVehicle(const VehicleLimits& v) {
  struct Figure {
    const char* name;
    double value;
  };
  const Figure figures[] = {{"max_speed_horizontal_mps", v.max_speed_horizontal_mps},
                            {"max_speed_up_mps", v.max_speed_up_mps},
                            {"max_speed_down_mps", v.max_speed_down_mps},
                            {"max_yaw_rate", v.max_yaw_rate_rad_s},
                            {"tilt_max", v.tilt_max_rad},
                            {"horizontal_velocity_gain", v.horizontal_velocity_gain}};
  for (const Figure& f : figures) {
    if (!(std::isfinite(f.value) && f.value > 0.0)) {
      std::string message = "vehicle.";
      message.append(f.name).append(" must be finite and > 0");
      return message;
    }
  }
  if (!(v.tilt_max_rad < 0.5 * geometry::kPi)) return "vehicle.tilt_max must be under 90 degrees";
  if (!(std::isfinite(v.max_thrust_to_weight) && v.max_thrust_to_weight > 1.0)) {
    return "vehicle.max_thrust_to_weight must be finite and > 1 (it must lift itself)";
  }
  if (!(std::isfinite(v.attitude_time_constant_s) && v.attitude_time_constant_s >= 0.0)) {
    return "vehicle.attitude_time_constant_s must be finite and >= 0";
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> validate(const SafetyConfig& config) {
  SafetyConfig c = config;  // the table points into a config it may write; this one is a copy
  for (const Setting& s : settings(c)) {
    const double value = s.degrees ? geometry::radToDeg(*s.value) : *s.value;
    if (!s.range.contains(value)) {
      const char* unit = s.degrees ? "deg/s" : "";
      std::string message = "safety.";
      message.append(s.key).append(" must be ").append(s.range.describe(unit));
      return message;
    }
  }
  if (c.min_returns < 1 || c.min_returns > kMaxReturns) {
    return "safety.min_returns must be within [1, 1000]";
  }
  return validateVehicle(c.vehicle);
}

void readSafetyConfig(const yaml::MapReader& section, SafetyConfig& c) {
  const std::vector<Setting> fields = settings(c);
  std::vector<std::string_view> keys;
  for (const Setting& s : fields) keys.push_back(s.key);
  keys.push_back("min_returns");
  section.allowKeys(keys);
  for (const Setting& s : fields) {
    if (!section.has(s.key)) continue;
    const double value = section.number(s.key, s.range);
    *s.value = s.degrees ? geometry::degToRad(value) : value;
  }
  if (section.has("min_returns")) {
    c.min_returns = static_cast<int>(section.integer("min_returns", 1, kMaxReturns));
  }
  if (const auto problem = validate(c)) section.failHere(*problem);
}

}  // namespace bi::autonomy
