#pragma once
// mission.json: the summary of a flown mission (docs/missions.md lists every key).
//
//   {"completed": bool, "outcome": "completed|aborted|collision|ground_collision|timeout",
//    "in_planned_order": bool,
//    "legs": [{"kind", "surface", "routine", "start_s", "end_s", "coverage_pct"}],
//    "surfaces": [{"id", "cells", "covered", "coverage_pct"}],
//    "coverage_min_pct", "coverage_mean_pct", "min_clearance_m", "standoff_rms_m",
//    "edge_rms_m", "column_edge_rms_m", "tracking_samples",
//    "switches": [{"t_s", "from", "to", "cue"}],
//    "sim_time_s", "time_limit_s", "wall_time_s", "real_time_factor", "seed", "wind_mean_mps"}
//
// Numbers that were never measured (a leg not reached, no tracking samples, no structure
// within 1 km) are null.

#include <nlohmann/json.hpp>

#include "mission/result.hpp"

namespace bi::report {

nlohmann::json missionJson(const mission::MissionResult& result);

}  // namespace bi::report
