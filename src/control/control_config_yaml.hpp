#pragma once
// The mission file's `control:` section into a ControlConfig (docs/missions.md, "control"):
// only the fields given change; every number is range-checked at its line and column, and the
// whole is validated at the section.

#include "control/control_config.hpp"
#include "core/yaml_reader.hpp"

namespace bi::control {

// Throws bi::InputError ("FILE:LINE:COL: control.standoff.kp ...").
void readControlConfig(const yaml::MapReader& section, ControlConfig& config);

}  // namespace bi::control
