#pragma once
// Every gain, target and limit of the surface-following law in one place (docs/control.md has
// the same table with units, defaults and allowed ranges). Defaults are the paper's settings:
// 4.5 m standoff, 2.5 m below the girder top, 0.5 m/s along the surface, control at the LiDAR
// rate (2 Hz in the paper's flights, up to 10 Hz).

#include <optional>
#include <string>

#include "control/pid.hpp"

namespace bi::control {

struct ControlConfig {
  // Loop 1: distance to the followed surface (m of error → m/s along the standoff axis).
  PidGains standoff{0.6, 0.05, 0.3, 1.0, 0.3, 0.0};
  // Loop 2: position relative to the edge feature (m of error → m/s along the edge axis).
  PidGains edge{0.6, 0.05, 0.3, 1.0, 0.3, 0.0};
  // Loop 3: heading alignment (rad of error → rad/s of yaw rate).
  PidGains heading{0.8, 0.0, 0.1, 0.5, 0.2, 0.0};

  double standoff_m = 4.5;               // target distance to the surface
  double girder_below_top_m = 2.5;       // GR/GL: altitude below the girder's top edge
  double column_centre_offset_m = 0.0;   // CU/CD: lateral offset from the column centre (+ = left)
  double soffit_edge_offset_m = 2.0;     // BR/BL: forward of the soffit's near (−x) end
  double deck_edge_offset_m = 2.0;       // TR/TL: forward of the deck's near (−x) end
  double nominal_speed_mps = 0.5;        // along the surface
  // Nominal motion only while the standoff error is below this: a drone far off its line first
  // corrects, then moves on (the paper's flights start at the standoff).
  double nominal_gate_m = 1.0;
  double max_speed_mps = 1.5;            // |command| per axis after summing loops and nominal
  double max_yaw_rate_rad_s = 0.5;
  double min_rate_hz = 2.0;              // the control rate the gains are tuned for: 2–10 Hz
  double max_rate_hz = 10.0;
};

ControlConfig defaultControlConfig();

// Empty when usable, else what is wrong (one sentence naming the field).
std::optional<std::string> validate(const ControlConfig& config);

}  // namespace bi::control
