#include "gtsp/tour.hpp"

#include <cstddef>

namespace bi::gtsp {

double tourCost(const Instance& instance, const std::vector<int>& tour, TourShape shape) {
  if (tour.size() < 2) return 0.0;
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < tour.size(); ++i) total += instance.cost(tour[i], tour[i + 1]);
  if (shape == TourShape::kCycle) total += instance.cost(tour.back(), tour.front());
  return total;
}

std::string checkTour(const Instance& instance, const std::vector<int>& tour,
                      const SolveOptions& options) {
  const int m = instance.clusterCount();
  if (static_cast<int>(tour.size()) != m)
    return "the tour has " + std::to_string(tour.size()) + " nodes, expected one per cluster (" +
           std::to_string(m) + ")";
  std::vector<char> seen(static_cast<std::size_t>(m), 0);
  for (int v : tour) {
    if (v < 0 || v >= instance.nodeCount()) return "node id " + std::to_string(v) + " out of range";
    auto& flag = seen[static_cast<std::size_t>(instance.clusterOf(v))];
    if (flag) return "cluster " + std::to_string(instance.clusterOf(v)) + " is visited twice";
    flag = 1;
  }
  if (options.shape == TourShape::kPath && !tour.empty()) {
    if (options.start_cluster && instance.clusterOf(tour.front()) != *options.start_cluster)
      return "the path does not start in cluster " + std::to_string(*options.start_cluster);
    if (options.end_cluster && instance.clusterOf(tour.back()) != *options.end_cluster)
      return "the path does not end in cluster " + std::to_string(*options.end_cluster);
  }
  return {};
}

}  // namespace bi::gtsp
