#pragma once
// The autonomy's configuration for one mission: the Supervisor's and the control law's
// defaults, perception's expectations sized from the bridge (perception_setup.hpp), the ground
// cue at the column feet from the bridge's foot clearance, the safety layer's vehicle limits
// from the `vehicle:` section and its period from `mission.control_rate_hz`, then the mission
// file's `control:`, `supervisor:`, `safety:` and `perception:` sections on top
// (docs/missions.md and docs/control.md list their fields).

#include "autonomy/supervisor_config.hpp"
#include "bridge/model.hpp"
#include "core/yaml_reader.hpp"
#include "mission/perception_setup.hpp"
#include "mission/settings.hpp"
#include "perception/config.hpp"

namespace bi::mission {

struct AutonomySetup {
  autonomy::SupervisorConfig supervisor = autonomy::defaultSupervisorConfig();
  perception::PerceptionConfig perception = perception::defaultPerceptionConfig();
};

// `model`: the bridge flown (none: perception's and the supervisor's defaults). Throws
// bi::InputError at the offending line of the mission file.
AutonomySetup autonomySetup(const MissionSettings& settings, const bridge::Model* model);

// The mission file's `perception:` section: the tolerance first, then the bridge's sizes, then
// any explicit field. Throws bi::InputError.
perception::PerceptionConfig readPerceptionSection(const yaml::MapReader* section,
                                                   const bridge::Model* model);

// Checks the four sections of a parsed mission file without a bridge (a typo fails before
// anything is planned). Throws bi::InputError.
void checkAutonomySections(const yaml::MapReader& root);

}  // namespace bi::mission
