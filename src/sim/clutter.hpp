#pragma once
// Clutter from the mission file: trees (an octagonal trunk under an octagonal crown) and second
// structures (boxes), added to the bridge's solids as parts of kind Clutter.

#include "bridge/surfaces.hpp"
#include "sim/config.hpp"

namespace bi::sim {

// Validates `clutter` (throws InputError) and appends its solids. Random trees are placed with
// `clutter.random_seed`, so the same settings give the same forest.
void appendClutter(bridge::Solids& solids, const ClutterConfig& clutter);

}  // namespace bi::sim
