#pragma once
// The mission file's `supervisor:` section into a SupervisorConfig (docs/missions.md,
// "supervisor"): only the fields given change (the control law's gains are the `control:`
// section); numbers are range-checked at their line and column, the whole at the section.

#include "autonomy/supervisor_config.hpp"
#include "core/yaml_reader.hpp"

namespace bi::autonomy {

// Throws bi::InputError ("FILE:LINE:COL: supervisor.lost_timeout_s ...").
void readSupervisorConfig(const yaml::MapReader& section, SupervisorConfig& config);

}  // namespace bi::autonomy
