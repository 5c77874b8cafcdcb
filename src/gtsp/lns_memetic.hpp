#pragma once
// Internal to the LNS: a memetic layer in the manner of Gutin & Karapetyan (2010) on top of the
// LNS moves. A population of locally optimal tours evolves by an ordered crossover that keeps a
// segment of one parent's cluster order and takes the rest in the other parent's order; every
// child goes through the full local search (which re-selects the nodes exactly for its cluster
// order), duplicates are perturbed by a destroy/repair step, the best third survives.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "gtsp/lns_search.hpp"

namespace bi::gtsp::detail {

struct MemeticSettings {
  int population = 30;
  int stall_generations = 10;    // a population ends after this many generations without a new best
  int polish_width = 8;          // exact window polish of each new best; 0 = off
  std::int64_t max_children = 0; // 0 = no cap (counts every crossover child)
  double time_cap_s = 1.0;
  // Destroy/repair descent steps spent on the population's best after every generation.
  int intensify_steps = 50;
};

struct MemeticOutcome {
  std::vector<int> best;
  double best_cost = 1e300;
  double time_to_best_s = 0.0;
  std::int64_t children = 0;
  int generations = 0;
  bool stopped_by_clock = false;
  bool stopped_by_cap = false;
};

class Memetic {
 public:
  Memetic(LnsSearch& search, const LnsProblem& problem);
  // One population from fresh random tours until it stalls or a cap hits. `children_before`
  // counts children of earlier populations against `max_children`.
  // `seeds` (tours of earlier populations) join the first generation beside fresh tours.
  MemeticOutcome run(const MemeticSettings& settings, std::int64_t children_before,
                     const std::vector<std::vector<int>>& seeds, const std::function<double()>& elapsed);

 private:
  void crossover(const std::vector<int>& first, const std::vector<int>& second, std::vector<int>& child);
  int pickParent(int size);

  LnsSearch& search_;
  const LnsProblem& p_;
  // Clusters beside the child's edges that neither parent has: the only places where the
  // child is not already locally optimal, so its local search starts there.
  void collectJunctions(const std::vector<int>& first, const std::vector<int>& second,
                        const std::vector<int>& child);

  // Destroy/repair descent from `tour` (cost `cost`); returns the new cost.
  double intensify(std::vector<int>& tour, double cost, int steps);

  std::vector<char> taken_;  // per cluster: already in the child
  std::vector<int> next1_, next2_;  // per cluster: the following cluster in each parent
  std::vector<int> junctions_;
  std::vector<int> candidate_;
};

}  // namespace bi::gtsp::detail
