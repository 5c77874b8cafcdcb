#include "gtsp/noon_bean.hpp"

#include <cmath>

namespace bi::gtsp {

NoonBean noonBeanTransform(const Instance& gtsp) {
  const int n = gtsp.nodeCount();
  const int m = gtsp.clusterCount();
  double lo = 0.0, hi = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (gtsp.clusterOf(i) == gtsp.clusterOf(j)) continue;
      const double c = gtsp.cost(i, j);
      if (c == kForbidden) continue;
      lo = std::min(lo, c);
      hi = std::max(hi, c);
    }
  // Any tour with more than m inter-cluster arcs pays at least (m+1)(M + lo) > m(M + hi).
  const double big_m = std::ceil((hi - lo) * (m + 1) + 1.0);

  std::vector<int> next(static_cast<std::size_t>(n), 0);
  for (const auto& members : gtsp.clusters())
    for (std::size_t k = 0; k < members.size(); ++k)
      next[static_cast<std::size_t>(members[k])] = members[(k + 1) % members.size()];

  const std::size_t nn = static_cast<std::size_t>(n);
  std::vector<double> costs(nn * nn, kForbidden);
  for (int u = 0; u < n; ++u) {
    costs[static_cast<std::size_t>(u) * nn + static_cast<std::size_t>(u)] = 0.0;
    const int succ = next[static_cast<std::size_t>(u)];
    if (succ != u) costs[static_cast<std::size_t>(u) * nn + static_cast<std::size_t>(succ)] = 0.0;
    for (int w = 0; w < n; ++w) {
      if (gtsp.clusterOf(w) == gtsp.clusterOf(u)) continue;
      const double c = gtsp.cost(succ, w);
      costs[static_cast<std::size_t>(u) * nn + static_cast<std::size_t>(w)] =
          c == kForbidden ? kForbidden : c + big_m;
    }
  }
  std::vector<int> singleton(nn);
  for (int v = 0; v < n; ++v) singleton[static_cast<std::size_t>(v)] = v;
  NoonBean out;
  out.atsp = Instance::fromClusterOfNode(std::move(singleton), std::move(costs),
                                         gtsp.name() + "_noon_bean");
  out.big_m = big_m;
  out.clusters = m;
  return out;
}

std::vector<int> noonBeanTourToGtsp(const Instance& gtsp, const std::vector<int>& atsp_tour) {
  std::vector<int> out;
  const std::size_t len = atsp_tour.size();
  if (len == 0) return out;
  // Start right after a cluster change so no cluster's run is split by the cycle's seam.
  std::size_t start = 0;
  for (std::size_t k = 0; k < len; ++k) {
    const int prev = atsp_tour[(k + len - 1) % len];
    if (gtsp.clusterOf(prev) != gtsp.clusterOf(atsp_tour[k])) {
      start = k;
      break;
    }
  }
  for (std::size_t k = 0; k < len; ++k) {
    const int v = atsp_tour[(start + k) % len];
    const int prev = atsp_tour[(start + k + len - 1) % len];
    if (k == 0 || gtsp.clusterOf(prev) != gtsp.clusterOf(v)) out.push_back(v);
  }
  return out;
}

}  // namespace bi::gtsp
