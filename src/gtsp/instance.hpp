#pragma once
// A Generalized TSP instance: n nodes partitioned into m disjoint clusters and an n x n cost
// matrix (row = from, column = to). Costs are doubles; integer instances stay exact because every
// integer up to 2^53 is a double. A forbidden edge costs +infinity (kForbidden). The diagonal
// and edges inside a cluster are never used by a tour that visits one node per cluster.
//
// Instances are built by the factories below, which never throw: call validate() (solve() does)
// to learn whether the data makes sense and, if not, what is wrong.

#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace bi::gtsp {

inline constexpr double kForbidden = std::numeric_limits<double>::infinity();

class Instance {
 public:
  Instance() = default;

  // cluster_of_node[v] in [0, m); costs is row-major n*n. m is 1 + the largest cluster id.
  static Instance fromClusterOfNode(std::vector<int> cluster_of_node, std::vector<double> costs,
                                    std::string name = {});
  // clusters[c] lists the 0-based nodes of cluster c; n is 1 + the largest node id listed.
  static Instance fromClusters(const std::vector<std::vector<int>>& clusters,
                               std::vector<double> costs, std::string name = {});
  static Instance fromClusters(const std::vector<std::vector<int>>& clusters,
                               const std::function<double(int from, int to)>& cost,
                               std::string name = {});

  // Empty when the instance is usable; otherwise one sentence saying what is wrong (the first
  // problem found): sizes that disagree, a node in no cluster or in two, an empty cluster, a NaN
  // or -inf cost.
  std::string validate() const;

  int nodeCount() const { return n_; }
  int clusterCount() const { return static_cast<int>(clusters_.size()); }
  const std::string& name() const { return name_; }
  void setName(std::string name) { name_ = std::move(name); }

  double cost(int from, int to) const {
    return costs_[static_cast<std::size_t>(from) * static_cast<std::size_t>(n_) +
                  static_cast<std::size_t>(to)];
  }
  bool allowed(int from, int to) const { return cost(from, to) < kForbidden; }
  // Row `from` of the matrix (n entries), for tight loops.
  const double* row(int from) const {
    return costs_.data() + static_cast<std::size_t>(from) * static_cast<std::size_t>(n_);
  }
  const std::vector<double>& costs() const { return costs_; }

  int clusterOf(int node) const { return cluster_of_node_[static_cast<std::size_t>(node)]; }
  const std::vector<int>& clusterOfNode() const { return cluster_of_node_; }
  const std::vector<int>& cluster(int c) const { return clusters_[static_cast<std::size_t>(c)]; }
  const std::vector<std::vector<int>>& clusters() const { return clusters_; }

  // cost(i, j) == cost(j, i) for every pair in different clusters (detected at construction).
  // Symmetric instances unlock moves (segment reversal) whose asymmetric version costs O(m).
  bool symmetric() const { return symmetric_; }
  // Every finite cost between different clusters is an integer.
  bool integral() const { return integral_; }
  // Some edge between different clusters is forbidden.
  bool hasForbiddenEdges() const { return has_forbidden_; }

 private:
  void finish();

  int n_ = 0;
  std::vector<int> cluster_of_node_;
  std::vector<std::vector<int>> clusters_;
  std::vector<double> costs_;
  std::string name_;
  std::string construction_error_;
  bool symmetric_ = true;
  bool integral_ = true;
  bool has_forbidden_ = false;
};

}  // namespace bi::gtsp
