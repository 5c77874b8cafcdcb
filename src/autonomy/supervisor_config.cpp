#include "autonomy/supervisor_config.hpp"

#include <cmath>

namespace bi::autonomy {
namespace {

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

SupervisorConfig defaultSupervisorConfig() { return SupervisorConfig{}; }

std::optional<std::string> validate(const SupervisorConfig& c) {
  if (auto problem = control::validate(c.control)) return "control: " + *problem;
  if (auto problem = localization::validate(c.localization)) return "localization: " + *problem;
  struct Field {
    const char* name;
    double value;
    double max;
  };
  const Field fields[] = {
      {"scan_timeout_s", c.scan_timeout_s, 10.0},
      {"lost_timeout_s", c.lost_timeout_s, 600.0},
      {"acquire_timeout_s", c.acquire_timeout_s, 600.0},
      {"min_clearance_m", c.min_clearance_m, 20.0},
      {"soft_clearance_m", c.soft_clearance_m, 30.0},
      {"closing_speed_floor_mps", c.closing_speed_floor_mps, 10.0},
      {"back_away_speed_mps", c.back_away_speed_mps, 3.0},
      {"acquire_standoff_tolerance_m", c.acquire_standoff_tolerance_m, 5.0},
      {"acquire_edge_tolerance_m", c.acquire_edge_tolerance_m, 5.0},
      {"overrun_fraction", c.overrun_fraction, 10.0},
      {"column_foot_height_m", c.column_foot_height_m, 50.0},
      {"descend_speed_mps", c.descend_speed_mps, 3.0},
      {"descend_timeout_s", c.descend_timeout_s, 600.0},
      {"obstacle_ahead_m", c.obstacle_ahead_m, 50.0},
      {"hop_speed_mps", c.hop_speed_mps, 3.0},
      {"max_dt_s", c.max_dt_s, 10.0},
      {"land_speed_mps", c.land_speed_mps, 3.0},
      {"ground_ignore_height_m", c.ground_ignore_height_m, 10.0},
      {"land_height_m", c.land_height_m, 10.0},
      {"land_slow_height_m", c.land_slow_height_m, 20.0},
      {"land_timeout_s", c.land_timeout_s, 3600.0},
  };
  for (const Field& f : fields) {
    if (!positive(f.value) || f.value > f.max) {
      return std::string(f.name) + " must be within (0, " + std::to_string(f.max) + "]";
    }
  }
  const Field fractions[] = {{"clearance_margin_m", c.clearance_margin_m, 10.0},
                             {"reaction_time_s", c.reaction_time_s, 10.0},
                             {"back_away_coherence", c.back_away_coherence, 1.0},
                             {"min_progress_fraction", c.min_progress_fraction, 1.0},
                             {"column_pass_m", c.column_pass_m, 20.0},
                             {"descend_past_m", c.descend_past_m, 20.0},
                             {"yaw_anchor_gain", c.yaw_anchor_gain, 1.0},
                             {"slab_search_m", c.slab_search_m, 100.0},
                             {"face_search_m", c.face_search_m, 100.0},
                             {"face_search_floor_m", c.face_search_floor_m, 100.0},
                             {"hop_track_gain", c.hop_track_gain, 5.0},
                             {"column_search_m", c.column_search_m, 20.0}};
  for (const Field& f : fractions) {
    if (!std::isfinite(f.value) || f.value < 0.0 || f.value > f.max) {
      return std::string(f.name) + " must be within [0, " + std::to_string(f.max) + "]";
    }
  }
  if (c.overrun_fraction < c.min_progress_fraction) {
    return "overrun_fraction must not be below min_progress_fraction";
  }
  const int counts[] = {c.min_close_returns, c.settle_steps, c.reacquire_steps,
                        c.cue_confirm_steps, c.hop_min_returns};
  for (const int n : counts) {
    if (n < 1 || n > 1000) {
      return "min_close_returns, settle_steps, reacquire_steps, cue_confirm_steps and "
             "hop_min_returns must be within [1, 1000]";
    }
  }
  if (c.land_slow_height_m < c.land_height_m) {
    return "land_slow_height_m must not be below land_height_m";
  }
  if (!std::isfinite(c.initial_yaw_rad)) return "initial_yaw_rad must be finite";
  const WebAimConfig& aim = c.web_aim;
  if (!(aim.vertical_fov_rad > 0.0 && aim.vertical_fov_rad < geometry::kPi)) {
    return "camera_vertical_fov_deg must be within (0, 180)";
  }
  if (!(aim.margin_rad >= 0.0 && 2.0 * aim.margin_rad < aim.vertical_fov_rad)) {
    return "web_aim_margin_deg must be at least 0 and under half of camera_vertical_fov_deg";
  }
  if (!(aim.dwell_s > 0.0 && aim.dwell_s <= 600.0)) return "web_aim_dwell_s must be within (0, 600]";
  if (!(aim.max_tilt_rad > 0.0 && aim.max_tilt_rad <= 0.5 * geometry::kPi)) {
    return "web_aim_max_tilt_deg must be within (0, 90]";
  }
  if (c.max_dt_s < c.scan_timeout_s * 0.5) return "max_dt_s must be at least scan_timeout_s / 2";
  return validate(c.odometry);
}

}  // namespace bi::autonomy
