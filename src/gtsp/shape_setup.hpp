#pragma once
// Internal: checks the tour-shape options against an instance (shared by the solvers).

#include <string>

#include "gtsp/instance.hpp"
#include "gtsp/solve_types.hpp"

namespace bi::gtsp::detail {

// Empty when the options make sense for this instance, else what is wrong.
std::string checkShapeOptions(const Instance& instance, const SolveOptions& options);

}  // namespace bi::gtsp::detail
