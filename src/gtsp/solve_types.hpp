#pragma once
// Options and results shared by every gtsp solver (OMPL-style statuses: a solve that runs out of
// time is an answer, not an error).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bi::gtsp {

enum class Solver {
  kAuto,   // exact when it fits the exact solver's limits, else lns
  kExact,  // dynamic programming over cluster subsets: proves optimality
  kLns,    // large-neighbourhood search: best found, no proof
};

enum class TourShape {
  kCycle,  // closed tour back to the first node
  kPath,   // open path from start_cluster (if set) to end_cluster (if set)
};

enum class SolveStatus {
  kOptimal,       // proven optimal (exact solver)
  kFeasible,      // best tour found within the limits, no proof
  kInfeasible,    // proven: no tour exists with the forbidden edges
  kInvalidInput,  // the instance or the options are unusable (see stop_reason)
  kTimeout,       // the limit was reached before any tour was found (nothing proven)
};

// Limits of the exact solver. Work is counted in DP relaxations (one add + compare each).
struct ExactLimits {
  int max_clusters = 25;                         // beyond: refused (2^m states)
  std::size_t max_memory_bytes = std::size_t{1} << 30;  // DP table size
  // solver=auto only: the exact solver is chosen when its estimated work is below this (about 0.8 s on the
  // development machine), else the LNS runs.
  double auto_max_work = 4e8;
  // Drop DP states that cannot beat the best tour in hand (a greedy tour, then bounds just above
  // a lower bound, widened until one holds a tour). false: the plain DP over every reachable
  // state, the same optimum (kept for cross-checks and measurements).
  bool bounded = true;
};

// Tuning of the LNS. Defaults are the benchmarked settings; a user should not need to touch them.
struct LnsOptions {
  int min_restarts = 2;          // populations (memetic) or trials (memetic = false) always run, time permitting
  int stall_restarts = 5;        // memetic = false: then stop after this many trials without a new best
  int max_restarts = 50;         // hard cap on populations plus trials
  // A trial anneals over this many iterations per cluster, then ends once a quarter of that
  // passes without improving its best.
  double iterations_per_cluster = 20.0;
  // Neighbour-list length for local moves; 0 = adaptive: 6 on symmetric instances, 10 on
  // asymmetric ones (their cheap edges are directed, so fewer of the near list are useful).
  int neighbours = 0;
  double max_removal_fraction = 0.3;  // a destroy step removes 1 .. this share of the clusters
  // Simulated-annealing start temperature as a fraction of the tour's average edge; it cools
  // as a trial stalls.
  double start_temperature = 0.03;
  // Trials (memetic = false) after the first start from the best tour so far (re-heated)
  // instead of from scratch; with memetic = true the best tour joins each new population.
  bool warm_restarts = false;
  // Each new best of a trial is polished by the exact subset DP on every window of this many
  // consecutive clusters (order and nodes); 0 disables it.
  int polish_width = 8;
  // Total work: crossover children, destroy/repair steps and trial iterations; 0 = no cap. With
  // a cap (and no time limit reached) a run is fully deterministic.
  std::int64_t max_iterations = 0;
  // Memetic layer (Gutin & Karapetyan 2010) first: populations of locally optimal tours bred by
  // ordered crossover, then anneal_trials_after warm trials. false: cold annealed trials only.
  bool memetic = true;
  int population = 0;            // 0 = adaptive: m^2 / 128 tours, within 40 .. 320, grown as below
  // With the adaptive population, on asymmetric instances: each population that ends at a cost
  // other than the best so far (populations disagree) makes the next this many times larger,
  // up to 320; 1 = fixed. Symmetric instances keep the size (their 2-opt local search makes
  // populations agree more; growth cost GTSPLIB 1.3x the time for no better tour).
  double population_growth = 2.0;
  // A population ends after this many generations without a new best; 0 = adaptive: half the
  // cluster count, within 5 .. 25.
  int stall_generations = 0;
  // Populations after min_restarts: stop after this many in a row without a new best.
  int stall_populations = 3;
  int intensify_steps = 50;      // destroy/repair descent steps on the best after each generation
  // After the populations: annealed trials warm from the best, until this many in a row bring
  // no new best; 0 = none.
  int anneal_trials_after = 2;
};

struct SolveOptions {
  Solver solver = Solver::kAuto;
  // <= 0 (default): the LNS stops by its own rules (no progress in generations, populations
  // and trials), with only a safety-net cap far above that (defaultLnsTimeCap); the exact solver
  // is bounded by its size limits instead.
  double time_limit_s = 0.0;
  std::uint64_t seed = 1;
  TourShape shape = TourShape::kCycle;
  std::optional<int> start_cluster;  // kPath only: the path starts in this cluster
  std::optional<int> end_cluster;    // kPath only: the path ends in this cluster
  ExactLimits exact;
  LnsOptions lns;
};

struct SolveResult {
  SolveStatus status = SolveStatus::kInvalidInput;
  // One 0-based node per cluster in visiting order. A cycle starts anywhere (closing edge from
  // the last back to the first); a path starts in start_cluster and ends in end_cluster if set.
  std::vector<int> tour;
  double cost = 0.0;             // +inf when there is no tour
  double time_s = 0.0;           // wall time of the solve
  double time_to_best_s = 0.0;   // when the returned tour was found
  Solver solver = Solver::kAuto; // the solver that produced the result (exact or lns)
  std::string stop_reason;       // e.g. "proven optimal", "time limit", "3 restarts without improvement"
  std::int64_t iterations = 0;   // LNS destroy/repair steps, or exact DP relaxations
  int restarts = 0;              // LNS trials run
};

std::string_view toString(SolveStatus status);
std::string_view toString(Solver solver);
std::string_view toString(TourShape shape);
// Parse "auto" / "exact" / "lns"; nullopt otherwise.
std::optional<Solver> parseSolver(std::string_view text);

}  // namespace bi::gtsp
