#pragma once
// Exact GTSP by dynamic programming over cluster subsets (Held–Karp generalised to clusters):
// state (set of visited clusters, last node). Time O(2^k * n^2 / 4) and memory 8 * 2^k * n' bytes,
// where k is the number of clusters the DP enumerates (m, less one for a cycle's fixed first
// cluster or a path's start cluster, less one more for a path's end cluster) and n' the nodes
// in them. Beyond ExactLimits the solver refuses
// (status kInvalidInput, stop_reason "too large for exact: ...") instead of running for hours.

#include "gtsp/instance.hpp"
#include "gtsp/solve_types.hpp"

namespace bi::gtsp {

// Estimated DP relaxations and table bytes for this instance and tour shape.
struct ExactEstimate {
  int dp_clusters = 0;
  double work = 0.0;
  double memory_bytes = 0.0;
};
ExactEstimate estimateExact(const Instance& instance, const SolveOptions& options);
// Empty when the exact solver accepts the instance, else the reason it refuses.
std::string exactRefusal(const Instance& instance, const SolveOptions& options);

// Status kOptimal with the optimum, kInfeasible when no tour exists, kInvalidInput when refused,
// kTimeout when options.time_limit_s (> 0) ran out first.
SolveResult solveExact(const Instance& instance, const SolveOptions& options);

namespace detail {
// The LNS's window polish: the optimum (status kOptimal) if some tour costs at most `below`
// (within rounding), else status kInfeasible, stop_reason "no tour below the bound". One DP run
// that drops every state unable to beat `below`, instead of the search for a bound.
SolveResult solveExactBelow(const Instance& instance, const SolveOptions& options, double below);
}  // namespace detail

}  // namespace bi::gtsp
