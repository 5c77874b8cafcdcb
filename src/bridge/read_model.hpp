#pragma once
// Reading the model form of a bridge description (docs/bridge-format.md, "Model form").

#include "bridge/model.hpp"
#include "core/yaml_reader.hpp"

namespace bi::bridge {

// Reads and checks every field; throws bi::InputError at the offending line and column.
Model readModel(const yaml::MapReader& root);

}  // namespace bi::bridge
