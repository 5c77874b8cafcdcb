#pragma once
// Blocks that both description forms share: `inspect` options and the `launch` point.

#include <optional>
#include <vector>

#include "bridge/model.hpp"
#include "core/yaml_reader.hpp"

namespace bi::bridge {

// Reads `inspect` (all optional). `allow_horizontal` is false for the photo form, which
// knows only side faces.
Inspection readInspection(const yaml::MapReader& root, bool allow_horizontal);

// Reads the optional `launch: {x_m, y_m, z_m}` block.
std::optional<geometry::Vec3> readLaunch(const yaml::MapReader& root);

// The file name without directories and extension, the default bridge name.
std::string fileStem(const std::string& path);

}  // namespace bi::bridge
