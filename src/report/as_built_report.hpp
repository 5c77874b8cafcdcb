#pragma once
// The as-built world beside the description: as-built.json (every perturbed quantity, nominal
// and as built) and the report's table of the differences (per support and for the deck).

#include <string>

#include <nlohmann/json.hpp>

#include "sim/as_built.hpp"

namespace bi::report {

nlohmann::json asBuiltJson(const sim::AsBuiltBridge& bridge);
// An HTML table: each support's position, size and soffit, then the deck's elevation, grade
// and section, nominal against as built with the difference.
std::string asBuiltTable(const sim::AsBuiltBridge& bridge);

}  // namespace bi::report
