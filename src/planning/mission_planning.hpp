#pragma once
// The `planning:` section of a mission file (docs/planning.md lists its fields). Other sections
// belong to other modules and are not looked at here.
//
//   planning:
//     nominal_speed_mps: 0.5      # (0, 20]
//     lidar_range_m: 40           # (0, 1000]
//     min_sample_step_m: 0.25     # (0, 100]
//     solver: auto                # auto | exact | lns
//     time_limit_s: 0             # [0, 3600]; 0 = the solver's adaptive budget
//     seed: 1
//     transits: true              # false: the paper's pruning alone
//     launch: {x_m: 225, y_m: -7.5, z_m: 0}
//     landing: {x_m: 225, y_m: -9, z_m: 0}

#include <string>

#include "planning/planner_options.hpp"

namespace bi::planning {

// Overrides the fields `options` the file sets; throws bi::InputError at the offending line
// and column. A mission file without a `planning:` section changes nothing.
void applyMissionPlanning(const std::string& mission_path, PlannerOptions& options);
void applyMissionPlanningText(const std::string& yaml_text, const std::string& path_for_messages,
                              PlannerOptions& options);

}  // namespace bi::planning
