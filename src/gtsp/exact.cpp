#include "gtsp/exact.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>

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
// the nodes of each DP cluster are contiguous and the matrix is transposed (row = destination).
//
// The table keeps, per subset, only its states that are reachable and not cut by the bound:
// (local node, value) pairs in one pool, in subset order. A state's minimum then scans only the
// previous subset's live states (on a dense instance the nodes of that subset, half the row on
// average; fewer where forbidden edges or the bound removed some), and a subset without live
// states costs nothing to its successors.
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

  // Fills the table from `init` (cost to reach each local node first) and `last` (cost of what
  // follows the DP after each local node: the way back to a cycle's start, the step into a
  // path's end cluster, or 0). States that cannot complete to a tour costing at most `bound`
  // are dropped (pass +inf to keep all). Returns false if the deadline passed.
  bool run(const std::vector<double>& init, const std::vector<double>& last, double bound,
           Clock::time_point deadline, bool has_deadline, std::int64_t& relaxations) {
    const std::size_t subsets = std::size_t{1} << k_;
    const Bounds bounds = lowerBounds(init, last);
    // Kept only if value + the rest's lower bound stays within the bound, with a margin for
    // the rounding of sums taken in another order (a tie with the bound must survive).
    const double limit = bound < kForbidden ? bound + 1e-9 * std::max(1.0, std::fabs(bound)) : kForbidden;
    start_.assign(subsets + 1, 0);
    // Subsets one cluster beyond a subset with live states: the only ones worth computing
    // (under a tight bound a few percent of them).
    candidate_.assign(subsets, 0);
    std::size_t size = 0;
    for (std::size_t s = 1; s < subsets; ++s) {
      start_[s] = size;
      const bool singleton = (s & (s - 1)) == 0;
      if (!singleton && !candidate_[s]) continue;
      if (has_deadline && (s & 1023) == 0 && Clock::now() > deadline) return false;
      // Room for every state of s, so that the loops below make no call (through a call GCC
      // keeps the minima on the stack: 5 ns a relaxation instead of about 1).
      if (size + np_ > capacity_) grow(size + np_);
      const std::size_t before = size;
      size = singleton ? fillSingleton(s, init, bounds, limit, size)
                       : fillSubset(s, bounds, limit, size, relaxations);
      if (size == before) continue;
      for (int c = 0; c < k_; ++c)
        if (!(s & (std::size_t{1} << c))) candidate_[s | (std::size_t{1} << c)] = 1;
    }
    start_[subsets] = size;
    return true;
  }

  // A lower bound of every tour: the cheapest first state plus what must follow it.
  double lowerBound(const std::vector<double>& init, const std::vector<double>& last) const {
    const Bounds bounds = lowerBounds(init, last);
    double best = kForbidden;
    for (std::size_t v = 0; v < np_; ++v) {
      double rest_in, rest_out;
      restBounds(std::size_t{1} << local_cluster_[v], bounds, rest_in, rest_out);
      best = std::min(best, init[v] + std::max(rest_in, rest_out + bounds.leave_node[v]));
    }
    return best;
  }

  // The cheapest nearest-neighbour tour in the DP's terms (init, the DP nodes one cluster at a
  // time by their cheapest allowed edge, then last), over every first node; +inf if each gets
  // stuck. An upper bound for run().
  double greedyCost(const std::vector<double>& init, const std::vector<double>& last) const {
    double best = kForbidden;
    for (std::size_t first = 0; first < np_; ++first) {
      if (!(init[first] < best)) continue;
      std::size_t visited = std::size_t{1} << local_cluster_[first];
      std::size_t v = first;
      double total = init[first];
      for (int step = 1; step < k_ && total < best; ++step) {
        double cheapest = kForbidden;
        std::size_t next = np_;
        for (std::size_t w = 0; w < np_; ++w) {
          if (visited & (std::size_t{1} << local_cluster_[w])) continue;
          if (into_[w * np_ + v] < cheapest) {
            cheapest = into_[w * np_ + v];
            next = w;
          }
        }
        total += cheapest;
        if (next == np_) break;
        visited |= std::size_t{1} << local_cluster_[next];
        v = next;
      }
      total += last[v];
      if (visited == full() && total < best) best = total;
    }
    return best;
  }

  std::size_t full() const { return (std::size_t{1} << k_) - 1; }
  // The live states of the subset of all DP clusters: (local node, value) by index.
  std::size_t liveCount(std::size_t subset) const { return start_[subset + 1] - start_[subset]; }
  std::size_t liveNode(std::size_t subset, std::size_t i) const {
    return static_cast<std::size_t>(live_node_[start_[subset] + i]);
  }
  double liveValue(std::size_t subset, std::size_t i) const { return live_value_[start_[subset] + i]; }

  // The local nodes of the best path ending at `last` (value `value`) over all DP clusters,
  // first to last.
  std::vector<std::size_t> path(std::size_t last, double value) const {
    std::vector<std::size_t> out{last};
    std::size_t s = full();
    std::size_t v = last;
    double target = value;
    while ((s & (s - 1)) != 0) {
      const std::size_t prev = s & ~(std::size_t{1} << local_cluster_[v]);
      const double* into_v = into_.data() + v * np_;
      std::size_t found = np_;
      for (std::size_t i = start_[prev]; i < start_[prev + 1] && found == np_; ++i)
        if (live_value_[i] + into_v[live_node_[i]] == target) {
          found = static_cast<std::size_t>(live_node_[i]);
          target = live_value_[i];
        }
      if (found == np_) break;  // cannot happen: the same sum was stored
      out.push_back(found);
      s = prev;
      v = found;
    }
    std::reverse(out.begin(), out.end());
    return out;
  }

 private:
  // Lower bounds of what a tour still pays after a state (S, v): one edge into each DP cluster
  // outside S and the step after the DP (`last`), or, counted by where the edges leave, one
  // edge out of v and out of each cluster outside S. The second sees each surface's own cost
  // where it is in every edge out of the surface (the planner's sweep), the first what a
  // cluster costs to reach.
  struct Bounds {
    std::vector<double> enter;       // per DP cluster: its cheapest edge in
    std::vector<double> leave;       // per DP cluster: its cheapest edge out (to DP or `last`)
    std::vector<double> leave_node;  // per local node: the same from that node
    double final_step = kForbidden;  // the cheapest `last`
    double first_step = kForbidden;  // the cheapest `init`
  };
  Bounds lowerBounds(const std::vector<double>& init, const std::vector<double>& last) const {
    Bounds out;
    out.enter.assign(static_cast<std::size_t>(k_), kForbidden);
    out.leave.assign(static_cast<std::size_t>(k_), kForbidden);
    out.leave_node.assign(np_, kForbidden);
    for (std::size_t v = 0; v < np_; ++v) {
      double& enter = out.enter[static_cast<std::size_t>(local_cluster_[v])];
      for (std::size_t u = 0; u < np_; ++u) {
        enter = std::min(enter, into_[v * np_ + u]);
        out.leave_node[u] = std::min(out.leave_node[u], into_[v * np_ + u]);
      }
      out.final_step = std::min(out.final_step, last[v]);
      out.first_step = std::min(out.first_step, init[v]);
    }
    for (std::size_t v = 0; v < np_; ++v) {
      out.leave_node[v] = std::min(out.leave_node[v], last[v]);
      double& leave = out.leave[static_cast<std::size_t>(local_cluster_[v])];
      leave = std::min(leave, out.leave_node[v]);
    }
    return out;
  }

  // What the edges after a state of `s` cost at least: into each cluster outside s and the
  // final step, or out of each cluster outside s (plus out of the state's node).
  void restBounds(std::size_t s, const Bounds& bounds, double& rest_in, double& rest_out) const {
    rest_in = bounds.final_step;
    rest_out = 0.0;
    for (int c = 0; c < k_; ++c)
      if (!(s & (std::size_t{1} << c))) {
        rest_in += bounds.enter[static_cast<std::size_t>(c)];
        rest_out += bounds.leave[static_cast<std::size_t>(c)];
      }
  }

  std::size_t fillSingleton(std::size_t s, const std::vector<double>& init, const Bounds& bounds, double limit,
                            std::size_t size) {
    double rest_in, rest_out;
    restBounds(s, bounds, rest_in, rest_out);
    const int c = lowestBit(s);
    for (int v = cluster_begin_[c]; v < cluster_begin_[c + 1]; ++v) {
      const double x = init[static_cast<std::size_t>(v)];
      if (x < kForbidden && x + rest_in <= limit && x + rest_out + bounds.leave_node[static_cast<std::size_t>(v)] <= limit) {
        live_node_[size] = v;
        live_value_[size++] = x;
      }
    }
    return size;
  }

  // The live states of subset s (more than one cluster) appended at `size`; returns the new size.
  std::size_t fillSubset(std::size_t s, const Bounds& bounds, double limit, std::size_t size,
                         std::int64_t& relaxations) {
    double rest_in, rest_out;
    restBounds(s, bounds, rest_in, rest_out);
    // A state (s, v) of value x is kept if x + max(rest_in, rest_out + leave_node[v]) <= limit.
    const double below_in = limit - rest_in, below_out = limit - rest_out;
    int* const node = live_node_.get();
    double* const value = live_value_.get();
    const double* const leave_node = bounds.leave_node.data();
    std::int64_t work = 0;
    for (int c = 0; c < k_; ++c) {
      if (!(s & (std::size_t{1} << c))) continue;
      const std::size_t prev = s & ~(std::size_t{1} << c);
      const std::size_t begin = start_[prev], end = start_[prev + 1];
      if (begin == end) continue;  // nothing reaches prev within the bound
      for (int v = cluster_begin_[c]; v < cluster_begin_[c + 1]; ++v) {
        const double x = liveMin(node, value, begin, end, into_.data() + static_cast<std::size_t>(v) * np_);
        if (x < kForbidden && x <= below_in && x + leave_node[v] <= below_out) {
          node[size] = v;
          value[size++] = x;
        }
      }
      work += static_cast<std::int64_t>((end - begin) * static_cast<std::size_t>(cluster_begin_[c + 1] - cluster_begin_[c]));
    }
    relaxations += work;
    return size;
  }

  // The pool grows by doubling (a tight bound keeps it small; the planner's plan needs a few
  // kB where room for every state would be 270 kB, mapped and unmapped by each solve).
  void grow(std::size_t needed) {
    std::size_t capacity = std::max<std::size_t>(capacity_ * 2, 4096);
    while (capacity < needed) capacity *= 2;
    std::unique_ptr<int[]> node(new int[capacity]);
    std::unique_ptr<double[]> value(new double[capacity]);
    std::copy(live_node_.get(), live_node_.get() + capacity_, node.get());
    std::copy(live_value_.get(), live_value_.get() + capacity_, value.get());
    live_node_ = std::move(node);
    live_value_ = std::move(value);
    capacity_ = capacity;
  }

  static int lowestBit(std::size_t s) {
    int c = 0;
    while (!(s & 1U)) {
      s >>= 1U;
      ++c;
    }
    return c;
  }


  // Cheapest way into a node (its row of the transposed matrix, `into_v`) from the live states
  // [begin, end) of the previous subset. Plain pointers, no call in the loop: through the
  // vectors (push_back in the same loop) GCC kept the minima on the stack, 5 ns a relaxation.
  static double liveMin(const int* __restrict node, const double* __restrict value, std::size_t begin,
                        std::size_t end, const double* __restrict into_v) {
    double m0 = kForbidden, m1 = kForbidden;
    std::size_t i = begin;
    for (; i + 2 <= end; i += 2) {  // two independent minima: the adds overlap
      const double a = value[i] + into_v[node[i]];
      const double b = value[i + 1] + into_v[node[i + 1]];
      m0 = a < m0 ? a : m0;
      m1 = b < m1 ? b : m1;
    }
    if (i < end) {
      const double a = value[i] + into_v[node[i]];
      m0 = a < m0 ? a : m0;
    }
    return m0 < m1 ? m0 : m1;
  }

  std::vector<int> nodes_;
  std::vector<int> local_cluster_;
  std::vector<int> cluster_begin_;
  int k_ = 0;
  std::size_t np_ = 0;
  std::vector<double> into_;
  std::vector<std::size_t> start_;   // per subset: its first live state in the pool
  std::unique_ptr<int[]> live_node_;      // the pool: local node ...
  std::unique_ptr<double[]> live_value_;  // ... and cheapest path through the subset ending there
  std::size_t capacity_ = 0;
  std::vector<char> candidate_;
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
  // Per subset its pool offset; the pool holds at most half the (subset, node) pairs, 12 bytes
  // each; the transposed matrix.
  out.memory_bytes = subsets * 8.0 + subsets * n_in * 6.0 + n_in * n_in * 8.0;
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

namespace {

// `ceiling` < +inf: only tours cheaper than it are wanted (the window polish asks whether a
// window can be improved); the DP then runs once under it.
SolveResult solveExactUnder(const Instance& instance, const SolveOptions& options, double ceiling) {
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
    std::vector<double> last(np);
    for (std::size_t v = 0; v < np; ++v) last[v] = may_end[v] ? final_cost[v] : kForbidden;
    // Only tours cheaper than the best in hand matter: the best of earlier runs, or a greedy
    // tour. States that cannot complete within a bound are dropped as the table fills; a run
    // under a bound that finds a tour within it has found the optimum (every state of an
    // optimal tour stays), so it starts with bounds just above the lower bound and widens them
    // only when nothing fits (the paper's plan: the DP under the greedy tour's bound keeps a
    // quarter of its states, under a bound 5 % over the optimum a hundredth).
    const double bound = options.exact.bounded ? std::min({ceiling, result.cost, dp.greedyCost(init, last)}) : kForbidden;
    std::vector<double> trials;
    if (bound < kForbidden && !(ceiling < kForbidden)) {
      const double floor = dp.lowerBound(init, last);
      for (const double share : {1.0 / 32.0, 1.0 / 8.0, 1.0 / 2.0})
        if (floor < kForbidden && floor + share * (bound - floor) < bound) trials.push_back(floor + share * (bound - floor));
    }
    trials.push_back(bound);
    double best = kForbidden;
    std::size_t best_last = np;
    for (const double limit : trials) {
      if (!dp.run(init, last, limit, deadline, has_deadline, result.iterations))
        return finish(SolveStatus::kTimeout, "time limit before the DP finished");
      const std::size_t full = dp.full();
      for (std::size_t i = 0; i < dp.liveCount(full); ++i) {
        const std::size_t v = dp.liveNode(full, i);
        const double total = dp.liveValue(full, i) + last[v];
        if (total < best) {
          best = total;
          best_last = i;
        }
      }
      // Within the bound: proven, nothing cheaper was dropped. Under the last bound (a tour's
      // cost) whatever was found is the optimum of this run, or no better than that tour.
      if (best <= limit || limit == trials.back()) break;
      best = kForbidden;  // states of a cheaper tour may have been dropped: widen
    }
    if (best < result.cost) {
      result.cost = best;
      result.tour.clear();
      const std::size_t last_node = dp.liveNode(dp.full(), best_last);
      const auto local_path = dp.path(last_node, dp.liveValue(dp.full(), best_last));
      if (s >= 0) result.tour.push_back(s);
      if (s == -2) result.tour.push_back(first_of[local_path.front()]);
      for (std::size_t v : local_path) result.tour.push_back(dp.node(v));
      if (final >= 0) result.tour.push_back(final_node[last_node]);
      result.time_to_best_s = secondsSince(t0);
    }
  }
  if (ceiling < kForbidden && !(result.cost <= ceiling + 1e-9 * std::max(1.0, std::fabs(ceiling)))) {
    result.tour.clear();
    return finish(SolveStatus::kInfeasible, "no tour below the bound");
  }
  if (!(result.cost < kForbidden)) {
    result.tour.clear();
    return finish(SolveStatus::kInfeasible, "proven infeasible: no tour avoids the forbidden edges");
  }
  return finish(SolveStatus::kOptimal, "proven optimal");
}

}  // namespace

SolveResult solveExact(const Instance& instance, const SolveOptions& options) {
  return solveExactUnder(instance, options, kForbidden);
}

namespace detail {

SolveResult solveExactBelow(const Instance& instance, const SolveOptions& options, double below) {
  return solveExactUnder(instance, options, below);
}

}  // namespace detail

}  // namespace bi::gtsp
