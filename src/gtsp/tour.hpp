#pragma once
// Tour evaluation and checks, shared by the solvers, the tests and the CLI.

#include <string>
#include <vector>

#include "gtsp/instance.hpp"
#include "gtsp/solve_types.hpp"

namespace bi::gtsp {

// Cost of visiting `tour` (0-based nodes) in order; for kCycle including the closing edge.
// +inf if an edge is forbidden. Does not check that the tour is valid.
double tourCost(const Instance& instance, const std::vector<int>& tour, TourShape shape);

// Empty when `tour` visits every cluster exactly once with valid node ids and respects the
// start/end clusters of a path, otherwise what is wrong.
std::string checkTour(const Instance& instance, const std::vector<int>& tour,
                      const SolveOptions& options);

}  // namespace bi::gtsp
