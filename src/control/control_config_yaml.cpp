#include "control/control_config_yaml.hpp"

#include "geometry/types.hpp"

namespace bi::control {
namespace {

using yaml::MapReader;
using yaml::Range;

void readGains(const MapReader& section, PidGains& g) {
  section.allowKeys({"kp", "ki", "kd", "output_limit", "integral_limit", "derivative_tau_s"});
  g.kp = section.number("kp", g.kp, Range::nonNegative(100.0));
  g.ki = section.number("ki", g.ki, Range::nonNegative(100.0));
  g.kd = section.number("kd", g.kd, Range::nonNegative(100.0));
  g.output_limit = section.number("output_limit", g.output_limit, Range::positive(10.0));
  g.integral_limit = section.number("integral_limit", g.integral_limit, Range::nonNegative(10.0));
  g.derivative_tau_s =
      section.number("derivative_tau_s", g.derivative_tau_s, Range::nonNegative(10.0));
}

}  // namespace

void readControlConfig(const MapReader& section, ControlConfig& c) {
  section.allowKeys({"standoff", "edge", "heading", "standoff_m", "girder_below_top_m",
                     "column_centre_offset_m", "soffit_edge_offset_m", "deck_edge_offset_m",
                     "nominal_speed_mps", "nominal_gate_m", "max_speed_mps",
                     "max_yaw_rate_deg_s", "min_rate_hz", "max_rate_hz"});
  if (const auto gains = section.optionalMap("standoff")) readGains(*gains, c.standoff);
  if (const auto gains = section.optionalMap("edge")) readGains(*gains, c.edge);
  if (const auto gains = section.optionalMap("heading")) readGains(*gains, c.heading);
  c.standoff_m = section.number("standoff_m", c.standoff_m, Range::between(1.0, 20.0));
  c.girder_below_top_m =
      section.number("girder_below_top_m", c.girder_below_top_m, Range::between(0.0, 20.0));
  c.column_centre_offset_m = section.number("column_centre_offset_m", c.column_centre_offset_m,
                                            Range::magnitude(20.0));
  c.soffit_edge_offset_m =
      section.number("soffit_edge_offset_m", c.soffit_edge_offset_m, Range::magnitude(20.0));
  c.deck_edge_offset_m =
      section.number("deck_edge_offset_m", c.deck_edge_offset_m, Range::magnitude(20.0));
  c.nominal_speed_mps =
      section.number("nominal_speed_mps", c.nominal_speed_mps, Range::positive(3.0));
  c.nominal_gate_m = section.number("nominal_gate_m", c.nominal_gate_m, Range::positive(20.0));
  c.max_speed_mps = section.number("max_speed_mps", c.max_speed_mps, Range::positive(5.0));
  if (section.has("max_yaw_rate_deg_s")) {
    c.max_yaw_rate_rad_s = geometry::degToRad(
        section.number("max_yaw_rate_deg_s", Range::positive(geometry::radToDeg(2.0))));
  }
  c.min_rate_hz = section.number("min_rate_hz", c.min_rate_hz, Range::positive(100.0));
  c.max_rate_hz = section.number("max_rate_hz", c.max_rate_hz, Range::positive(100.0));
  if (const auto problem = validate(c)) section.failHere(*problem);
}

}  // namespace bi::control
