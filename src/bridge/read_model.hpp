#pragma once
// Reading the model form of a bridge description (docs/bridge-format.md, "Model form").

#include "bridge/model.hpp"
#include "core/yaml_reader.hpp"

namespace bi::bridge {

// Reads and checks every field; throws bi::InputError at the offending line and column.
Model readModel(const yaml::MapReader& root);

// Checks that every node of `surfaces` (built from `model`) is somewhere a drone can be: at
// least 0.5 m above the ground and outside every support. Throws bi::InputError at the
// file's `inspect` block (or its top) naming the surface and node.
void checkNodesClear(const Model& model, const Surfaces& surfaces, const yaml::MapReader& root);

}  // namespace bi::bridge
