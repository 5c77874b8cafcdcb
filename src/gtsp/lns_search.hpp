#pragma once
// Internal to the LNS: the moves on one tour (a cycle over LnsProblem's clusters, one node
// each). Buffers are allocated once per search, so an iteration does not allocate.

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "gtsp/lns_work.hpp"

namespace bi::gtsp::detail {

enum class Removal { kRandom, kSegment, kWorst, kDistance, kCount };
enum class Insertion { kCheapest, kNearest, kFarthest, kRandom, kCount };

class LnsSearch {
 public:
  LnsSearch(const LnsProblem& problem, std::uint64_t seed);

  double cost(const std::vector<int>& tour) const;
  // A random-order cheapest-position construction followed by local search.
  std::vector<int> initialTour();
  // Destroy `k` clusters of `tour` and repair it; then local search. `noise` >= 0 scales random
  // perturbation of insertion costs.
  void destroyRepair(std::vector<int>& tour, Removal removal, Insertion insertion, double noise,
                     int k);
  // 2-opt (symmetric), or-opt, cluster re-insertion and node re-selection until none improves.
  void localSearch(std::vector<int>& tour);
  // The same, starting with only `clusters` examined (the rest become active when a move
  // touches them): for tours that are locally optimal except around a few places.
  void localSearchAround(std::vector<int>& tour, const std::vector<int>& clusters);
  // Exact best nodes for the tour's cluster order (shortest path through the cluster sequence,
  // started from every node of the smallest cluster). Returns true if it improved.
  bool reselectNodes(std::vector<int>& tour);

  // Exact re-optimisation (subset DP) of every window of `width` consecutive clusters between
  // its two fixed neighbours: order and nodes. Returns true if the tour improved.
  bool windowPolish(std::vector<int>& tour, int width);

  // One local move from `cluster`'s position, applied if it improves: kTwoOpt (symmetric only),
  // kOrOpt1..3 (move a segment of 1..3 clusters; one cluster also re-chooses its node). Returns
  // the cost decrease the move predicted, or nullopt when none applied. For tests: each
  // prediction must equal the recomputed cost difference.
  enum class Move { kTwoOpt, kOrOpt1, kOrOpt2, kOrOpt3 };
  std::optional<double> tryMove(std::vector<int>& tour, int cluster, Move move);

  std::mt19937_64& rng() { return rng_; }
  double uniform() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_); }
  int below(int bound) { return static_cast<int>(std::uniform_int_distribution<int>(0, bound - 1)(rng_)); }

 private:
  void removeClusters(std::vector<int>& tour, Removal removal, int k);
  void insertClusters(std::vector<int>& tour, Insertion insertion, double noise);
  void bestInsertion(const std::vector<int>& tour, int cluster, double noise, double& delta,
                     int& node, int& after) const;
  // Don't-look bits: only clusters whose surroundings changed are examined again.
  void activate(int cluster);
  void activateNode(int node);
  void drainQueue(std::vector<int>& tour);
  void settle(std::vector<int>& tour);
  bool improveFrom(std::vector<int>& tour, int cluster);
  bool tryTwoOpt(std::vector<int>& tour, int i);
  bool tryOrOpt(std::vector<int>& tour, int p, int s);
  void reverseSegment(std::vector<int>& tour, int from, int to);
  void indexPositions(const std::vector<int>& tour);
  double noisy(double delta, double noise) const;

  const LnsProblem& p_;
  std::mt19937_64 rng_;
  mutable std::uint64_t noise_state_ = 0x9e3779b97f4a7c15ULL;
  double edge_scale_ = 1.0;
  double eps_ = 1e-9;
  double last_gain_ = 0.0;        // predicted decrease of the last applied move
  std::vector<int> pos_;          // per cluster: position in the tour, -1 if removed
  std::vector<int> removed_;      // clusters awaiting insertion
  std::vector<double> key_;       // per cluster scratch (gains, distances)
  std::vector<int> order_;        // scratch
  std::vector<double> best_delta_;
  std::vector<int> best_node_, best_after_;
  std::vector<double> dist_;      // reselection
  std::vector<int> parent_;
  std::vector<int> offset_;
  std::vector<int> rotated_;
  std::vector<int> scratch_;
  std::vector<char> active_;
  std::vector<int> queue_;
  std::vector<int> inserted_;
  std::vector<int> chosen_;       // per cluster: its node before a re-selection
};

}  // namespace bi::gtsp::detail
