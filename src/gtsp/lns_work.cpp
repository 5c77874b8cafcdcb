#include "gtsp/lns_work.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace bi::gtsp::detail {

LnsProblem makeLnsProblem(const Instance& instance, const SolveOptions& options, int neighbours) {
  LnsProblem p;
  const int n0 = instance.nodeCount();
  const bool path = options.shape == TourShape::kPath;
  p.n = n0 + (path ? 1 : 0);
  p.m = instance.clusterCount() + (path ? 1 : 0);
  double largest = 0.0;
  for (double c : instance.costs())
    if (c < kForbidden) largest = std::max(largest, std::fabs(c));
  p.penalty = std::ceil((largest + 1.0) * static_cast<double>(p.m + 1) * 2.0);
  const std::size_t nn = static_cast<std::size_t>(p.n);
  p.cost.assign(nn * nn, 0.0);
  for (int i = 0; i < n0; ++i) {
    const double* row = instance.row(i);
    double* out = p.cost.data() + static_cast<std::size_t>(i) * nn;
    for (int j = 0; j < n0; ++j) out[j] = i == j ? 0.0 : (row[j] < kForbidden ? row[j] : p.penalty);
  }
  p.cluster_of = instance.clusterOfNode();
  p.clusters = instance.clusters();
  p.symmetric = instance.symmetric();
  if (path) {
    p.depot = n0;
    p.cluster_of.push_back(p.m - 1);
    p.clusters.push_back({p.depot});
    for (int v = 0; v < n0; ++v) {
      const int cv = instance.clusterOf(v);
      const bool may_start = !options.start_cluster || *options.start_cluster == cv;
      const bool may_end = !options.end_cluster || *options.end_cluster == cv;
      p.cost[static_cast<std::size_t>(p.depot) * nn + static_cast<std::size_t>(v)] = may_start ? 0.0 : p.penalty;
      p.cost[static_cast<std::size_t>(v) * nn + static_cast<std::size_t>(p.depot)] = may_end ? 0.0 : p.penalty;
    }
    if (options.start_cluster || options.end_cluster) p.symmetric = false;
  }

  // Cluster neighbours by the closest pair of their nodes (either direction).
  const int m = p.m;
  std::vector<double> gap(static_cast<std::size_t>(m) * static_cast<std::size_t>(m), p.penalty * 4.0);
  for (int i = 0; i < p.n; ++i)
    for (int j = 0; j < p.n; ++j) {
      const int a = p.cluster_of[static_cast<std::size_t>(i)];
      const int b = p.cluster_of[static_cast<std::size_t>(j)];
      if (a == b) continue;
      const double d = std::min(p.c(i, j), p.c(j, i));
      double& slot = gap[static_cast<std::size_t>(a) * static_cast<std::size_t>(m) + static_cast<std::size_t>(b)];
      slot = std::min(slot, d);
    }
  const int k = std::max(1, std::min(neighbours, m - 1));
  p.near.assign(static_cast<std::size_t>(m), {});
  std::vector<int> order(static_cast<std::size_t>(m));
  for (int a = 0; a < m; ++a) {
    std::iota(order.begin(), order.end(), 0);
    order.erase(order.begin() + a);
    const double* row = gap.data() + static_cast<std::size_t>(a) * static_cast<std::size_t>(m);
    std::partial_sort(order.begin(), order.begin() + std::min<std::ptrdiff_t>(k, static_cast<std::ptrdiff_t>(order.size())), order.end(),
                      [&](int x, int y) { return row[x] < row[y] || (row[x] == row[y] && x < y); });
    order.resize(static_cast<std::size_t>(std::min<int>(k, static_cast<int>(order.size()))));
    p.near[static_cast<std::size_t>(a)] = order;
    order.resize(static_cast<std::size_t>(m));
  }
  return p;
}

}  // namespace bi::gtsp::detail
