#pragma once
// Internal to the LNS: the working copy of an instance as a closed cycle problem. Forbidden
// edges become a finite penalty larger than any allowed tour, so move arithmetic never meets
// inf - inf; a tour is feasible iff its cost is below the penalty. An open path is solved as a
// cycle through one extra "depot" node in its own cluster whose edges encode the start/end rules.

#include <cstddef>
#include <vector>

#include "gtsp/instance.hpp"
#include "gtsp/solve_types.hpp"

namespace bi::gtsp::detail {

struct LnsProblem {
  int n = 0;                          // nodes, including the depot for a path
  int m = 0;                          // clusters, including the depot's
  std::vector<double> cost;           // n*n, penalty for forbidden
  std::vector<int> cluster_of;        // n
  std::vector<std::vector<int>> clusters;
  double penalty = 0.0;
  bool symmetric = true;
  int depot = -1;                     // the extra node of a path, or -1
  std::vector<std::vector<int>> near; // per cluster: nearest other clusters

  double c(int from, int to) const {
    return cost[static_cast<std::size_t>(from) * static_cast<std::size_t>(n) + static_cast<std::size_t>(to)];
  }
};

LnsProblem makeLnsProblem(const Instance& instance, const SolveOptions& options, int neighbours);

}  // namespace bi::gtsp::detail
