#pragma once
// The safety layer's settings (docs/control.md, "Safety layer", lists each with unit, default
// and range) and the vehicle figures it derives its braking and speed envelope from. All SI.
// The vehicle figures default to the paper's DJI S900 as the simulator documents it
// (docs/simulator.md); a mission copies its own `vehicle:` section in (mission/autonomy_setup),
// so the autonomy never reads the simulator's types.

#include <optional>
#include <string>

#include "core/yaml_reader.hpp"
#include "geometry/types.hpp"

namespace bi::autonomy {

// What the autopilot and airframe allow (PX4's parameter names where PX4 has one).
struct VehicleLimits {
  double max_speed_horizontal_mps = 12.0;            // MPC_XY_VEL_MAX
  double max_speed_up_mps = 3.0;                     // MPC_Z_VEL_MAX_UP
  double max_speed_down_mps = 1.0;                   // MPC_Z_VEL_MAX_DN
  double max_yaw_rate_rad_s = geometry::degToRad(60.0);
  double tilt_max_rad = geometry::degToRad(45.0);    // MPC_TILTMAX_AIR
  double max_thrust_to_weight = 2.0;                 // MPC_THR_MAX relative to hover
  // The velocity loop's proportional gain (MPC_XY_VEL_P_ACC, (m/s²)/(m/s)): a velocity step
  // decays with time constant 1 / gain, after the attitude's own lag.
  double horizontal_velocity_gain = 1.8;
  double attitude_time_constant_s = 0.15;
};

struct SafetyConfig {
  // Rule 1: nothing either LiDAR sees or the map holds comes nearer than this.
  double min_clearance_m = 2.0;
  // Braking is planned at this share of the vehicle's tilt-limited horizontal acceleration;
  // the rest is left for wind and turbulence.
  double brake_fraction = 0.5;
  // The period a command is held for (the supervisor's step, the LiDAR rate): part of the
  // latency before a limit takes effect. A mission sets it from mission.control_rate_hz.
  double control_period_s = 0.5;
  // Returns nearer than this are the drone itself (arms, gear, propeller guards).
  double airframe_m = 0.3;
  // A return is an obstacle only with this many returns of either scan (itself included)
  // within support_radius_m of it: one speck is noise.
  int min_returns = 3;
  double support_radius_m = 0.5;
  // Returns within this of the tangent plane of a nearer obstacle (or beyond it) belong to the
  // same surface or lie behind it: limiting the motion towards the nearer one keeps them away.
  double plane_tolerance_m = 0.05;
  // Taking off and landing, returns more than this below the drone's IMU-levelled plane are
  // the ground it is meant to approach (as the supervisor's clearance check takes them).
  double ground_band_m = 0.1;

  // Rule 2: the autonomy's own speed envelope; the vehicle's limits apply where lower.
  double max_speed_mps = 1.5;       // horizontal, |(x, y)|
  double max_climb_mps = 1.5;
  double max_sink_mps = 1.0;
  double max_yaw_rate_rad_s = 0.5;

  // Rule 3: no fresh scan from either LiDAR for this long → zero velocity. A scan older than
  // this is not used for rule 1 either.
  double scan_timeout_s = 1.0;

  // An episode of one rule ends when the rule has not changed a command for this long; the
  // next change starts (and counts) a new one.
  double release_s = 1.0;

  VehicleLimits vehicle;
};

// Empty when usable, else what is wrong (one sentence naming the field).
std::optional<std::string> validate(const SafetyConfig& config);

// The mission file's `safety:` section (docs/control.md, "Safety layer"): only the fields
// given change; numbers are range-checked at their line and column, the whole at the section.
// Throws bi::InputError.
void readSafetyConfig(const yaml::MapReader& section, SafetyConfig& config);

}  // namespace bi::autonomy
