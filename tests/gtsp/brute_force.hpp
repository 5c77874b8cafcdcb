#pragma once
// The referee: enumerate every cluster order and node choice. Exponential; tiny instances only.

#include <limits>
#include <vector>

#include "gtsp/instance.hpp"
#include "gtsp/solve_types.hpp"
#include "gtsp/tour.hpp"

namespace bi::gtsp::test {

inline double bruteForce(const Instance& instance, const SolveOptions& options) {
  const int m = instance.clusterCount();
  double best = kForbidden;
  std::vector<int> tour;
  std::vector<char> used(static_cast<std::size_t>(m), 0);
  auto recurse = [&](auto&& self) -> void {
    if (static_cast<int>(tour.size()) == m) {
      // Every cluster is used once by construction; only the path's ends need checking.
      if (options.shape == TourShape::kPath) {
        if (options.start_cluster && instance.clusterOf(tour.front()) != *options.start_cluster) return;
        if (options.end_cluster && instance.clusterOf(tour.back()) != *options.end_cluster) return;
      }
      const double c = tourCost(instance, tour, options.shape);
      if (c < best) best = c;
      return;
    }
    for (int c = 0; c < m; ++c) {
      if (used[static_cast<std::size_t>(c)]) continue;
      used[static_cast<std::size_t>(c)] = 1;
      for (int v : instance.cluster(c)) {
        tour.push_back(v);
        self(self);
        tour.pop_back();
      }
      used[static_cast<std::size_t>(c)] = 0;
      // A cycle's rotation does not matter: fix the first cluster.
      if (options.shape == TourShape::kCycle && tour.empty()) break;
    }
  };
  recurse(recurse);
  return best;
}

}  // namespace bi::gtsp::test
