#pragma once
// The whole job `bridgeinspect simulate` does, as one call: load the bridge and the mission
// settings, plan, build the world (bridge solids plus clutter) and fly the plan with the
// autonomy's Supervisor in closed loop.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bridge/load.hpp"
#include "mission/loop.hpp"
#include "mission/settings.hpp"
#include "planning/plan.hpp"
#include "planning/planner_options.hpp"

namespace bi::mission {

struct FlyOptions {
  std::string mission_path;             // empty: the defaults
  std::optional<std::uint64_t> seed;    // overrides sim.seed
  std::optional<double> wind_mps;       // overrides wind.mean_speed_mps
  std::optional<double> as_built_error_m;  // overrides as_built.error_m
  std::vector<sim::FaultConfig> faults;    // injected besides the mission file's faults
  ProgressCallback progress;            // progress lines (none when empty)
  // Called once the plan is known, before flying (e.g. to print the plan's size).
  std::function<void(const planning::Plan&, double time_limit_s)> on_plan;
};

struct FlownBridge {
  bridge::LoadedBridge bridge;
  MissionSettings settings;
  // The world as built when it differs from the description (sim/as_built.hpp); none: the
  // world is the description.
  std::optional<sim::AsBuiltBridge> as_built;
  std::optional<planning::Plan> plan;  // none: the planner found no tour (nothing flown)
  std::string plan_failure;
  MissionRun run;
};

// What the planner is told for this bridge and mission: the file's launch point, the mission's
// planning section, and the farthest standoff the mission's camera still resolves the surface
// from (sweeps are never moved out past it).
planning::PlannerOptions plannerOptions(const bridge::LoadedBridge& bridge,
                                        const MissionSettings& settings);

// Throws bi::InputError for bad input (bridge or mission file, a photo-form bridge, a wind
// outside [0, 40] m/s).
FlownBridge flyBridge(const std::string& bridge_path, const FlyOptions& options);

}  // namespace bi::mission
