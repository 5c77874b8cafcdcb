#include "gtsp/instance.hpp"

#include <cmath>
#include <utility>

namespace bi::gtsp {

Instance Instance::fromClusterOfNode(std::vector<int> cluster_of_node, std::vector<double> costs,
                                     std::string name) {
  Instance out;
  out.name_ = std::move(name);
  out.n_ = static_cast<int>(cluster_of_node.size());
  out.cluster_of_node_ = std::move(cluster_of_node);
  out.costs_ = std::move(costs);
  int m = 0;
  for (std::size_t v = 0; v < out.cluster_of_node_.size(); ++v) {
    const int c = out.cluster_of_node_[v];
    if (c < 0 || c > out.n_) {  // more clusters than nodes cannot all be non-empty
      out.construction_error_ = "node " + std::to_string(v) + " has cluster id " +
                                std::to_string(c) + ", outside [0, " + std::to_string(out.n_) + ")";
      return out;
    }
    if (c + 1 > m) m = c + 1;
  }
  out.clusters_.assign(static_cast<std::size_t>(m), {});
  for (int v = 0; v < out.n_; ++v) out.clusters_[static_cast<std::size_t>(out.clusterOf(v))].push_back(v);
  out.finish();
  return out;
}

Instance Instance::fromClusters(const std::vector<std::vector<int>>& clusters,
                                std::vector<double> costs, std::string name) {
  Instance out;
  out.name_ = std::move(name);
  int n = 0;
  for (const auto& members : clusters)
    for (int v : members) {
      if (v < 0) {
        out.construction_error_ = "negative node id " + std::to_string(v) + " in a cluster";
        return out;
      }
      if (v + 1 > n) n = v + 1;
    }
  out.n_ = n;
  out.clusters_ = clusters;
  out.cluster_of_node_.assign(static_cast<std::size_t>(n), -1);
  for (std::size_t c = 0; c < clusters.size(); ++c)
    for (int v : clusters[c]) {
      int& slot = out.cluster_of_node_[static_cast<std::size_t>(v)];
      if (slot >= 0 && out.construction_error_.empty())
        out.construction_error_ = "node " + std::to_string(v) + " is in clusters " +
                                  std::to_string(slot) + " and " + std::to_string(c);
      slot = static_cast<int>(c);
    }
  out.costs_ = std::move(costs);
  out.finish();
  return out;
}

Instance Instance::fromClusters(const std::vector<std::vector<int>>& clusters,
                                const std::function<double(int, int)>& cost, std::string name) {
  int n = 0;
  for (const auto& members : clusters)
    for (int v : members)
      if (v + 1 > n) n = v + 1;
  std::vector<double> costs(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j) costs[static_cast<std::size_t>(i) * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)] = cost(i, j);
  return fromClusters(clusters, std::move(costs), std::move(name));
}

void Instance::finish() {
  symmetric_ = true;
  integral_ = true;
  has_forbidden_ = false;
  if (!construction_error_.empty()) return;
  if (costs_.size() != static_cast<std::size_t>(n_) * static_cast<std::size_t>(n_)) return;
  for (int i = 0; i < n_; ++i) {
    for (int j = 0; j < n_; ++j) {
      if (cluster_of_node_[static_cast<std::size_t>(i)] == cluster_of_node_[static_cast<std::size_t>(j)]) continue;
      const double c = cost(i, j);
      if (c == kForbidden) {
        has_forbidden_ = true;
      } else if (std::isfinite(c) && c != std::floor(c)) {
        integral_ = false;
      }
      if (j > i && !(c == cost(j, i))) symmetric_ = false;
    }
  }
}

std::string Instance::validate() const {
  if (!construction_error_.empty()) return construction_error_;
  if (n_ <= 0) return "the instance has no nodes";
  if (clusters_.empty()) return "the instance has no clusters";
  const std::size_t expected = static_cast<std::size_t>(n_) * static_cast<std::size_t>(n_);
  if (costs_.size() != expected)
    return "the cost matrix has " + std::to_string(costs_.size()) + " entries, expected n*n = " +
           std::to_string(expected);
  for (std::size_t c = 0; c < clusters_.size(); ++c)
    if (clusters_[c].empty()) return "cluster " + std::to_string(c) + " is empty";
  for (int v = 0; v < n_; ++v)
    if (cluster_of_node_[static_cast<std::size_t>(v)] < 0)
      return "node " + std::to_string(v) + " is in no cluster";
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j < n_; ++j) {
      if (i == j) continue;
      const double c = cost(i, j);
      if (std::isnan(c))
        return "cost(" + std::to_string(i) + ", " + std::to_string(j) + ") is NaN";
      if (c == -kForbidden)
        return "cost(" + std::to_string(i) + ", " + std::to_string(j) + ") is -infinity";
    }
  return {};
}

}  // namespace bi::gtsp
