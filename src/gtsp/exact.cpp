#include "gtsp/exact.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>

#include "gtsp/shape_setup.hpp"
#include "gtsp/tour.hpp"

namespace bi::gtsp {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Which cluster is outside the subset DP (the fixed first one), or -1 if all are inside.
int outsideCluster(const Instance& instance, const SolveOptions& options) {
  if (options.shape == TourShape::kPath) return options.start_cluster.value_or(-1);
  int best = 0;  // a cycle may start anywhere: the smallest cluster means the fewest DP runs
  for (int c = 1; c < instance.clusterCount(); ++c)
    if (instance.cluster(c).size() < instance.cluster(best).size()) best = c;
  return best;
}

// A path's fixed end cluster is left out of the DP too and joined in one last step: the DP
// then enumerates half the subsets (the paper's plan, launch and landing both fixed: 2^11
// instead of 2^12). -1 when there is none or it is all that the DP would have left.
int finalCluster(const Instance& instance, const SolveOptions& options) {
  if (options.shape != TourShape::kPath || !options.end_cluster) return -1;
  const int inside = instance.clusterCount() - (options.start_cluster ? 1 : 0) - 1;
  return inside >= 1 ? *options.end_cluster : -1;
}

// The subset DP over the clusters except `outside` and `final`. Costs are re-indexed so that
// the nodes of each DP cluster are contiguous and the matrix is transposed (row = destination),
// which makes the inner minimum a contiguous scan.
class SubsetDp {
 public:
  SubsetDp(const Instance& instance, int outside, int final) {
    for (int c = 0; c < instance.clusterCount(); ++c) {
      if (c == outside || c == final) continue;
      cluster_begin_.push_back(static_cast<int>(nodes_.size()));
      for (int v : instance.cluster(c)) {
        nodes_.push_back(v);
        local_cluster_.push_back(static_cast<int>(cluster_begin_.size()) - 1);
      }
    }
    cluster_begin_.push_back(static_cast<int>(nodes_.size()));
    k_ = static_cast<int>(cluster_begin_.size()) - 1;
    np_ = nodes_.size();
    into_.assign(np_ * np_, kForbidden);
    for (std::size_t v = 0; v < np_; ++v)
      for (std::size_t u = 0; u < np_; ++u)
        if (local_cluster_[u] != local_cluster_[v]) into_[v * np_ + u] = instance.cost(nodes_[u], nodes_[v]);
  }

  int clusters() const { return k_; }
  std::size_t nodes() const { return np_; }
  int node(std::size_t local) const { return nodes_[local]; }

  // Fills the table from `init` (cost to reach each local node first). Returns false if the
  // deadline passed.
  bool run(const std::vector<double>& init, Clock::time_point deadline, bool has_deadline,
           std::int64_t& relaxations) {
    const std::size_t subsets = std::size_t{1} << k_;
    table_.assign(subsets * np_, kForbidden);
    // Per subset: some path through it avoids the forbidden edges. Pruned instances (the
    // planner's) leave many subsets unreachable; their successors are skipped.
    reachable_.assign(subsets, 0);
    for (int c = 0; c < k_; ++c) {
      double* row = table_.data() + (std::size_t{1} << c) * np_;
      for (int v = cluster_begin_[c]; v < cluster_begin_[c + 1]; ++v) {
        row[v] = init[static_cast<std::size_t>(v)];
        if (row[v] < kForbidden) reachable_[std::size_t{1} << c] = 1;
      }
    }
    std::vector<int> members;
    members.reserve(static_cast<std::size_t>(k_));
    for (std::size_t s = 1; s < subsets; ++s) {
      if ((s & (s - 1)) == 0) continue;  // singletons are the initial values
      if (has_deadline && (s & 1023) == 0 && Clock::now() > deadline) return false;
      members.clear();
      for (int c = 0; c < k_; ++c)
        if (s & (std::size_t{1} << c)) members.push_back(c);
      double* row = table_.data() + s * np_;
      bool any = false;
      for (int c : members) {
        const std::size_t prev = s & ~(std::size_t{1} << c);
        if (!reachable_[prev]) continue;
        const double* prev_row = table_.data() + prev * np_;
        for (int v = cluster_begin_[c]; v < cluster_begin_[c + 1]; ++v) {
          const double* into_v = into_.data() + static_cast<std::size_t>(v) * np_;
          // A scan over every node, not only prev's: entries of clusters outside prev are
          // +inf in its row (never written) and into_v is +inf inside v's cluster, so they
          // cannot win, and the branch-free scan with four independent minima runs faster
          // than the loops over prev's clusters.
          double m0 = kForbidden, m1 = kForbidden, m2 = kForbidden, m3 = kForbidden;
          std::size_t u = 0;
          for (; u + 4 <= np_; u += 4) {
            m0 = std::min(m0, prev_row[u] + into_v[u]);
            m1 = std::min(m1, prev_row[u + 1] + into_v[u + 1]);
            m2 = std::min(m2, prev_row[u + 2] + into_v[u + 2]);
            m3 = std::min(m3, prev_row[u + 3] + into_v[u + 3]);
          }
          for (; u < np_; ++u) m0 = std::min(m0, prev_row[u] + into_v[u]);
          relaxations += static_cast<std::int64_t>(np_);
          const double best = std::min(std::min(m0, m1), std::min(m2, m3));
          row[v] = best;
          any = any || best < kForbidden;
        }
      }
      reachable_[s] = any ? 1 : 0;
    }
    return true;
  }

  double value(std::size_t subset, std::size_t local) const { return table_[subset * np_ + local]; }
  std::size_t full() const { return (std::size_t{1} << k_) - 1; }

  // The local nodes of the best path ending at `last` over all DP clusters, first to last.
  std::vector<std::size_t> path(std::size_t last) const {
    std::vector<std::size_t> out{last};
    std::size_t s = full();
    std::size_t v = last;
    while ((s & (s - 1)) != 0) {
      const std::size_t prev = s & ~(std::size_t{1} << local_cluster_[v]);
      const double target = value(s, v);
      std::size_t found = np_;
      for (std::size_t u = 0; u < np_ && found == np_; ++u)
        if ((prev >> local_cluster_[u]) & 1U)
          if (value(prev, u) + into_[v * np_ + u] == target) found = u;
      if (found == np_) break;  // cannot happen: the same sum was stored
      out.push_back(found);
      s = prev;
      v = found;
    }
    std::reverse(out.begin(), out.end());
    return out;
  }

 private:
  std::vector<int> nodes_;
  std::vector<int> local_cluster_;
  std::vector<int> cluster_begin_;
  int k_ = 0;
  std::size_t np_ = 0;
  std::vector<double> into_;
  std::vector<double> table_;
  std::vector<char> reachable_;
};

}  // namespace

ExactEstimate estimateExact(const Instance& instance, const SolveOptions& options) {
  ExactEstimate out;
  const int outside = outsideCluster(instance, options);
  const int final = finalCluster(instance, options);
  double n_in = static_cast<double>(instance.nodeCount());
  for (int c : {outside, final})
    if (c >= 0) n_in -= static_cast<double>(instance.cluster(c).size());
  out.dp_clusters = instance.clusterCount() - (outside >= 0 ? 1 : 0) - (final >= 0 ? 1 : 0);
  const double subsets = std::ldexp(1.0, out.dp_clusters);
  const double runs = options.shape == TourShape::kCycle && outside >= 0
                          ? static_cast<double>(instance.cluster(outside).size())
                          : 1.0;
  out.work = runs * subsets * n_in * n_in / 4.0;
  out.memory_bytes = subsets * n_in * 8.0 + n_in * n_in * 8.0;
  return out;
}

std::string exactRefusal(const Instance& instance, const SolveOptions& options) {
  const ExactEstimate e = estimateExact(instance, options);
  if (e.dp_clusters > options.exact.max_clusters)
    return "too large for exact: " + std::to_string(e.dp_clusters) +
           " clusters in the subset DP (limit " + std::to_string(options.exact.max_clusters) + ")";
  if (e.memory_bytes > static_cast<double>(options.exact.max_memory_bytes))
    return "too large for exact: the DP table needs " +
           std::to_string(static_cast<long long>(e.memory_bytes / 1048576.0)) + " MiB (limit " +
           std::to_string(options.exact.max_memory_bytes / 1048576) + " MiB)";
  return {};
}

SolveResult solveExact(const Instance& instance, const SolveOptions& options) {
  const auto t0 = Clock::now();
  SolveResult result;
  result.solver = Solver::kExact;
  result.cost = kForbidden;
  auto finish = [&](SolveStatus status, std::string reason) {
    result.status = status;
    result.stop_reason = std::move(reason);
    result.time_s = secondsSince(t0);
    return result;
  };
  if (std::string problem = instance.validate(); !problem.empty())
    return finish(SolveStatus::kInvalidInput, "invalid instance: " + problem);
  if (std::string problem = detail::checkShapeOptions(instance, options); !problem.empty())
    return finish(SolveStatus::kInvalidInput, "invalid options: " + problem);
  if (std::string refusal = exactRefusal(instance, options); !refusal.empty())
    return finish(SolveStatus::kInvalidInput, refusal);

  const int m = instance.clusterCount();
  const bool cycle = options.shape == TourShape::kCycle;
  const int outside = outsideCluster(instance, options);
  const bool has_deadline = options.time_limit_s > 0.0;
  const auto deadline =
      t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
               has_deadline ? options.time_limit_s : 0.0));

  if (m == 1) {  // one node, no edge
    const int only = instance.cluster(0).front();
    result.tour = {only};
    result.cost = 0.0;
    result.time_to_best_s = secondsSince(t0);
    return finish(SolveStatus::kOptimal, "proven optimal");
  }

  const int final = finalCluster(instance, options);
  SubsetDp dp(instance, outside, final);
  const std::size_t np = dp.nodes();
  std::vector<double> init(np), final_cost(np, 0.0);
  std::vector<int> final_node(np, -1);  // with a final cluster: the node it is entered at
  std::vector<char> may_end(np, 1);
  if (final >= 0) {
    for (std::size_t v = 0; v < np; ++v) {
      final_cost[v] = kForbidden;
      for (int e : instance.cluster(final))
        if (instance.cost(dp.node(v), e) < final_cost[v]) {
          final_cost[v] = instance.cost(dp.node(v), e);
          final_node[v] = e;
        }
    }
  } else if (options.end_cluster) {
    for (std::size_t v = 0; v < np; ++v) may_end[v] = instance.clusterOf(dp.node(v)) == *options.end_cluster;
  }

  const std::vector<int> starts =
      outside < 0 ? std::vector<int>{-1}
                  : (cycle ? instance.cluster(outside) : std::vector<int>{-2});
  for (int s : starts) {
    // s >= 0: cycle from s; -2: path from the best node of the start cluster; -1: free start.
    std::vector<int> first_of(np, -1);
    for (std::size_t v = 0; v < np; ++v) {
      const int node = dp.node(v);
      if (s >= 0) {
        init[v] = instance.cost(s, node);
        final_cost[v] = instance.cost(node, s);
      } else if (s == -2) {
        init[v] = kForbidden;
        for (int a : instance.cluster(outside))
          if (instance.cost(a, node) < init[v]) {
            init[v] = instance.cost(a, node);
            first_of[v] = a;
          }
      } else {
        init[v] = 0.0;
      }
    }
    if (!dp.run(init, deadline, has_deadline, result.iterations))
      return finish(SolveStatus::kTimeout, "time limit before the DP finished");
    double best = kForbidden;
    std::size_t best_last = np;
    for (std::size_t v = 0; v < np; ++v) {
      if (!may_end[v]) continue;
      const double total = dp.value(dp.full(), v) + final_cost[v];
      if (total < best) {
        best = total;
        best_last = v;
      }
    }
    if (best < result.cost) {
      result.cost = best;
      result.tour.clear();
      const auto local_path = dp.path(best_last);
      if (s >= 0) result.tour.push_back(s);
      if (s == -2) result.tour.push_back(first_of[local_path.front()]);
      for (std::size_t v : local_path) result.tour.push_back(dp.node(v));
      if (final >= 0) result.tour.push_back(final_node[best_last]);
      result.time_to_best_s = secondsSince(t0);
    }
  }
  if (!(result.cost < kForbidden)) {
    result.tour.clear();
    return finish(SolveStatus::kInfeasible, "proven infeasible: no tour avoids the forbidden edges");
  }
  return finish(SolveStatus::kOptimal, "proven optimal");
}

}  // namespace bi::gtsp
