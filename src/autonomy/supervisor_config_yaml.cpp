#include "autonomy/supervisor_config_yaml.hpp"

#include <string_view>
#include <vector>

namespace bi::autonomy {
namespace {

using yaml::MapReader;
using yaml::NumberField;
using yaml::Range;

struct CountField {
  std::string_view key;
  int* value;
};

}  // namespace

void readSupervisorConfig(const MapReader& section, SupervisorConfig& c) {
  const std::vector<NumberField> numbers = {
      {"scan_timeout_s", &c.scan_timeout_s, Range::positive(10.0)},
      {"max_dt_s", &c.max_dt_s, Range::positive(10.0)},
      {"lost_timeout_s", &c.lost_timeout_s, Range::positive(600.0)},
      {"acquire_timeout_s", &c.acquire_timeout_s, Range::positive(600.0)},
      {"min_clearance_m", &c.min_clearance_m, Range::positive(20.0)},
      {"clearance_margin_m", &c.clearance_margin_m, Range::nonNegative(10.0)},
      {"soft_clearance_m", &c.soft_clearance_m, Range::positive(30.0)},
      {"reaction_time_s", &c.reaction_time_s, Range::nonNegative(10.0)},
      {"closing_speed_floor_mps", &c.closing_speed_floor_mps, Range::positive(10.0)},
      {"back_away_speed_mps", &c.back_away_speed_mps, Range::positive(3.0)},
      {"back_away_coherence", &c.back_away_coherence, Range::nonNegative(1.0)},
      {"acquire_standoff_tolerance_m", &c.acquire_standoff_tolerance_m, Range::positive(5.0)},
      {"acquire_edge_tolerance_m", &c.acquire_edge_tolerance_m, Range::positive(5.0)},
      {"min_progress_fraction", &c.min_progress_fraction, Range::nonNegative(1.0)},
      {"overrun_fraction", &c.overrun_fraction, Range::positive(10.0)},
      {"column_pass_m", &c.column_pass_m, Range::nonNegative(20.0)},
      {"column_foot_height_m", &c.column_foot_height_m, Range::positive(50.0)},
      {"descend_speed_mps", &c.descend_speed_mps, Range::positive(3.0)},
      {"descend_timeout_s", &c.descend_timeout_s, Range::positive(600.0)},
      {"descend_past_m", &c.descend_past_m, Range::nonNegative(20.0)},
      {"column_search_m", &c.column_search_m, Range::nonNegative(20.0)},
      {"obstacle_ahead_m", &c.obstacle_ahead_m, Range::positive(50.0)},
      {"hop_speed_mps", &c.hop_speed_mps, Range::positive(3.0)},
      {"hop_track_gain", &c.hop_track_gain, Range::nonNegative(5.0)},
      {"land_speed_mps", &c.land_speed_mps, Range::positive(3.0)},
      {"ground_ignore_height_m", &c.ground_ignore_height_m, Range::positive(10.0)},
      {"land_height_m", &c.land_height_m, Range::positive(10.0)},
      {"land_slow_height_m", &c.land_slow_height_m, Range::positive(20.0)},
      {"land_timeout_s", &c.land_timeout_s, Range::positive(3600.0)},
      {"yaw_anchor_gain", &c.yaw_anchor_gain, Range::nonNegative(1.0)},
      {"slab_search_m", &c.slab_search_m, Range::nonNegative(100.0)},
      {"face_search_m", &c.face_search_m, Range::nonNegative(100.0)},
      {"face_search_floor_m", &c.face_search_floor_m, Range::nonNegative(100.0)},
      {"web_aim_dwell_s", &c.web_aim.dwell_s, Range::positive(600.0)},
      {"odometry_min_length_m", &c.odometry.min_length_m, Range::nonNegative(100.0)},
      {"odometry_gate_m", &c.odometry.gate_m, Range::positive(5.0)},
      {"odometry_line_sigma_m", &c.odometry.line_sigma_m, Range::positive(1.0)},
      {"odometry_edge_sigma_m", &c.odometry.edge_sigma_m, Range::positive(1.0)},
      {"odometry_edge_max_range_m", &c.odometry.edge_max_range_m, Range::positive(100.0)},
      {"odometry_drift_m2_per_s", &c.odometry.drift_variance_m2_per_s, Range::nonNegative(10.0)},
      {"odometry_forget_s", &c.odometry.forget_s, Range::positive(600.0)},
      {"localization_initial_position_sigma_m", &c.localization.initial_position_sigma_m,
       Range::positive(50.0)},
      {"localization_initial_height_sigma_m", &c.localization.initial_height_sigma_m,
       Range::positive(50.0)},
      {"localization_point_sigma_m", &c.localization.point_sigma_m, Range::positive(5.0)},
      {"localization_velocity_noise_mps", &c.localization.velocity_noise_mps, Range::positive(5.0)},
      {"localization_velocity_bias_sigma_mps", &c.localization.velocity_bias_sigma_mps,
       Range::positive(5.0)},
      {"localization_velocity_bias_time_constant_s",
       &c.localization.velocity_bias_time_constant_s, Range::positive(3600.0)},
      {"localization_healthy_sigma_m", &c.localization.healthy_sigma_m, Range::positive(10.0)},
  };
  // Angles are read in degrees, the unit their keys name.
  struct DegreeField {
    std::string_view key;
    double* radians;
    Range range;
  };
  const std::vector<DegreeField> degrees = {
      {"camera_vertical_fov_deg", &c.web_aim.vertical_fov_rad, Range::between(1.0, 179.0)},
      {"web_aim_margin_deg", &c.web_aim.margin_rad, Range::between(0.0, 45.0)},
      {"web_aim_max_tilt_deg", &c.web_aim.max_tilt_rad, Range::between(1.0, 90.0)},
      {"odometry_gate_angle_deg", &c.odometry.gate_angle_rad, Range::between(0.1, 28.0)},
      {"odometry_max_yaw_rate_deg_s", &c.odometry.max_yaw_rate_rad_s, Range::between(0.1, 360.0)},
      {"localization_initial_yaw_sigma_deg", &c.localization.initial_yaw_sigma_rad,
       Range::between(0.1, 90.0)},
  };
  const std::vector<CountField> counts = {
      {"min_close_returns", &c.min_close_returns}, {"settle_steps", &c.settle_steps},
      {"reacquire_steps", &c.reacquire_steps},     {"cue_confirm_steps", &c.cue_confirm_steps},
      {"hop_min_returns", &c.hop_min_returns},
      {"odometry_min_support", &c.odometry.min_support},
  };
  std::vector<std::string_view> keys;
  for (const auto& f : numbers) keys.push_back(f.key);
  for (const auto& f : counts) keys.push_back(f.key);
  for (const auto& f : degrees) keys.push_back(f.key);
  keys.push_back("dead_reckoning");
  keys.push_back("land_at_end");
  keys.push_back("hop_odometry");
  keys.push_back("localization");
  keys.push_back("fly_on_localization");
  section.allowKeys(keys);
  yaml::readNumbers(section, numbers);
  for (const auto& f : degrees) {
    if (!section.has(f.key)) continue;
    double value = 0.0;
    yaml::readNumbers(section, {{f.key, &value, f.range}});
    *f.radians = geometry::degToRad(value);
  }
  for (const auto& f : counts) {
    if (section.has(f.key)) *f.value = static_cast<int>(section.integer(f.key, 1, 1000));
  }
  if (section.has("dead_reckoning")) {
    c.dead_reckoning =
        section.choice("dead_reckoning", {"velocity_estimate", "own_commands"}) == "own_commands"
            ? DeadReckoning::kOwnCommands
            : DeadReckoning::kVelocityEstimate;
  }
  c.land_at_end = section.boolean("land_at_end", c.land_at_end);
  c.odometry.enabled = section.boolean("hop_odometry", c.odometry.enabled);
  c.localization.enabled = section.boolean("localization", c.localization.enabled);
  c.fly_on_localization = section.boolean("fly_on_localization", c.fly_on_localization);
  if (const auto problem = validate(c)) section.failHere(*problem);
}

}  // namespace bi::autonomy
