#include "gtsp/lns.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "gtsp/lns_memetic.hpp"
#include "gtsp/lns_search.hpp"
#include "gtsp/lns_work.hpp"
#include "gtsp/shape_setup.hpp"
#include "gtsp/tour.hpp"

namespace bi::gtsp {
namespace {

using Clock = std::chrono::steady_clock;
using detail::Insertion;
using detail::Removal;

constexpr std::array<double, 2> kNoiseLevels{0.25, 0.75};
constexpr int kRemovals = static_cast<int>(Removal::kCount);
constexpr int kInsertions = static_cast<int>(Insertion::kCount) * static_cast<int>(kNoiseLevels.size());

// GLNS-style adaptive roulette: weights follow the recent success of each heuristic.
template <int N>
class Roulette {
 public:
  explicit Roulette(const std::array<double, N>& initial) : weight_(initial) {
    score_.fill(0.0);
    uses_.fill(0);
  }
  int pick(detail::LnsSearch& search) {
    double total = 0.0;
    for (double w : weight_) total += w;
    double r = search.uniform() * total;
    for (int i = 0; i < N; ++i) {
      r -= weight_[static_cast<std::size_t>(i)];
      if (r <= 0.0) return i;
    }
    return N - 1;
  }
  void reward(int arm, double score) {
    score_[static_cast<std::size_t>(arm)] += score;
    uses_[static_cast<std::size_t>(arm)] += 1;
  }
  void update() {
    for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
      if (uses_[i] > 0)
        weight_[i] = std::max(0.05, 0.7 * weight_[i] + 0.3 * score_[i] / uses_[i]);
      score_[i] = 0.0;
      uses_[i] = 0;
    }
  }

 private:
  std::array<double, N> weight_;
  std::array<double, N> score_;
  std::array<int, N> uses_;
};

// The best tour over every phase and why the search stopped.
struct Progress {
  std::vector<int> best;
  double best_cost = 1e300;
  std::string reason;
  bool stopped = false;  // by a cap (time or iterations): no later phase runs

  void consider(const std::vector<int>& tour, double cost, SolveResult& result, double now) {
    if (cost < best_cost) {
      best_cost = cost;
      best = tour;
      result.time_to_best_s = now;
    }
  }
};

// Whether `after` improves on `before` beyond rounding.
bool improves(double after, double before, int m) {
  return after < before - 1e-9 * std::max(1.0, std::fabs(before) / m);
}

// Memetic populations until `stall_populations` in a row bring no new best (after
// min_restarts), or a cap.
void runPopulations(detail::LnsSearch& search, const detail::LnsProblem& problem, const LnsOptions& tuning,
                    double cap, const std::function<double()>& elapsed, Progress& progress,
                    SolveResult& result) {
  detail::Memetic memetic(search, problem);
  detail::MemeticSettings settings;
  // Larger populations keep more diversity and found more optima on the big GTSPLIB instances
  // (157rat783: 2 of 3 seeds with 320 tours against 0 of 3 with 157), but on mid-size ones
  // under their time caps fewer generations cost more than diversity gains (65rbg323: 5 of 5
  // with 40 tours, 4 of 5 with 66 and 80; 99d493: 3 of 5 with 76, 2 of 5 with 153): so
  // m^2 / 128, within 40 .. 320.
  const int grown = problem.m * problem.m / 128;
  settings.population = tuning.population > 0 ? tuning.population : std::clamp(grown, 40, 320);
  // Tiny instances converge in a few generations; waiting 25 more wastes their time.
  settings.stall_generations = tuning.stall_generations > 0 ? tuning.stall_generations
                                                            : std::clamp(problem.m / 2, 5, 25);
  settings.intensify_steps = tuning.intensify_steps;
  settings.polish_width = tuning.polish_width;
  settings.max_children = tuning.max_iterations;
  settings.time_cap_s = cap;
  std::vector<std::vector<int>> seeds;
  int stale = 0;
  // Independent populations that end at different costs show that a population of this size
  // does not reliably reach the best basin (the asymmetric generated families: five
  // populations of 50 tours at 10976-11079 on sweep-080-s1, whose best known is 10933): each
  // population that ends off the best so far makes the next one `population_growth` times
  // larger, up to 320 tours. Asymmetric instances only: their local search has no 2-opt, and
  // there it paid (sweep-120: mean gap 0.225 -> 0.037 %); on symmetric GTSPLIB it cost 1.3x
  // the CPU of a pass for no better tour (157rat783 even lost one seed, docs/gtsp.md).
  const int max_population = std::max(settings.population, 320);
  const double growth = problem.symmetric ? 1.0 : tuning.population_growth;
  while (true) {
    if (result.restarts >= tuning.max_restarts) {
      progress.reason = "restart cap (" + std::to_string(tuning.max_restarts) + ")";
      return;
    }
    if (result.restarts >= tuning.min_restarts && stale >= tuning.stall_populations) {
      progress.reason = std::to_string(stale) + " populations without improvement";
      return;
    }
    ++result.restarts;
    seeds.clear();
    if (tuning.warm_restarts && !progress.best.empty()) seeds.push_back(progress.best);
    const detail::MemeticOutcome out = memetic.run(settings, result.iterations, seeds, elapsed);
    result.iterations += out.children;
    const bool first = progress.best.empty();
    const bool better = improves(out.best_cost, progress.best_cost, problem.m);
    const bool worse = improves(progress.best_cost, out.best_cost, problem.m);
    stale = better ? 0 : stale + 1;
    if (!first && (better || worse) && tuning.population <= 0)
      settings.population = std::min(max_population, static_cast<int>(std::lround(settings.population * growth)));
    if (out.best_cost < progress.best_cost) {
      progress.best_cost = out.best_cost;
      progress.best = out.best;
      result.time_to_best_s = out.time_to_best_s;
    }
    if (out.stopped_by_clock || out.stopped_by_cap) {
      progress.stopped = true;
      progress.reason = out.stopped_by_clock ? "time limit (" + std::to_string(cap) + " s)"
                                             : "iteration cap (" + std::to_string(tuning.max_iterations) + ")";
      return;
    }
  }
}

// Annealed destroy/repair trials (GLNS-style): cold from a fresh tour each, or warm from the
// best so far; they end after `stall_trials` trials in a row without a new best (once
// `min_trials` ran), or a cap.
void runTrials(detail::LnsSearch& search, const detail::LnsProblem& problem, const LnsOptions& tuning,
               double cap, int min_trials, int stall_trials, bool warm,
               const std::function<double()>& elapsed, Progress& progress, SolveResult& result) {
  const int m = problem.m;
  // Small instances get a floor on both: their neighbourhoods are tiny, iterations cheap.
  const int stale_limit = std::max(300, static_cast<int>(tuning.iterations_per_cluster * m));
  const int max_removal = std::max(std::min(m - 1, 6), static_cast<int>(tuning.max_removal_fraction * m));
  const int polish_width = tuning.polish_width;
  const int polish_after = std::max(10, stale_limit / 20);
  std::vector<int> tour, candidate;
  tour.reserve(static_cast<std::size_t>(m));
  candidate.reserve(static_cast<std::size_t>(m));
  auto consider = [&](const std::vector<int>& t, double c) { progress.consider(t, c, result, elapsed()); };
  int stale_trials = 0;
  for (int trial = 0;; ++trial) {
    if (result.restarts >= tuning.max_restarts) {
      progress.reason = "restart cap (" + std::to_string(tuning.max_restarts) + ")";
      return;
    }
    if (trial >= min_trials && stale_trials >= stall_trials) {
      progress.reason = std::to_string(stale_trials) + " restarts without improvement";
      return;
    }
    ++result.restarts;
    const double before = progress.best_cost;
    tour = warm && !progress.best.empty() ? progress.best : search.initialTour();
    double current = search.cost(tour);
    double trial_best = current;
    consider(tour, current);
    const double eps = 1e-9 * std::max(1.0, std::fabs(current) / m);
    const double t_start = tuning.start_temperature * std::max(current, 1e-12) / m;  // a fraction of an average edge
    // Start biased to the spatially local removals, which measured best on GTSPLIB; the
    // weights then adapt.
    Roulette<kRemovals> removals({0.2, 1.0, 0.2, 1.0});
    std::array<double, kInsertions> insertion_start;
    insertion_start.fill(1.0);
    Roulette<kInsertions> insertions(insertion_start);
    int stale = 0;
    // Annealing over a planned number of iterations, cooling by 1000x; then descent until the
    // trial stalls.
    const double planned = static_cast<double>(stale_limit);
    for (std::int64_t it = 0; static_cast<double>(it) < planned || stale < stale_limit / 4; ++it) {
      if (tuning.max_iterations > 0 && result.iterations >= tuning.max_iterations) {
        progress.stopped = true;
        progress.reason = "iteration cap (" + std::to_string(tuning.max_iterations) + ")";
        return;
      }
      if (elapsed() > cap) {
        progress.stopped = true;
        progress.reason = "time limit (" + std::to_string(cap) + " s)";
        return;
      }
      const int r = removals.pick(search);
      const int ins = insertions.pick(search);
      const int k = 1 + search.below(max_removal);
      candidate = tour;
      search.destroyRepair(candidate, static_cast<Removal>(r),
                           static_cast<Insertion>(ins % static_cast<int>(Insertion::kCount)),
                           kNoiseLevels[static_cast<std::size_t>(ins / static_cast<int>(Insertion::kCount))], k);
      ++result.iterations;
      double c = search.cost(candidate);
      const double temperature =
          t_start * std::exp(-6.9 * std::min(1.0, static_cast<double>(it) / planned));
      double score = 0.0;
      const bool accept = c < current - eps ||
                          search.uniform() < std::exp(-(c - current) / std::max(temperature, 1e-300));
      if (c < progress.best_cost - eps) score = 3.0;
      else if (c < current - eps) score = 1.0;
      else if (accept && c > current + eps) score = 0.3;  // a real move, not the same tour back
      if (c < trial_best - eps) {
        // The exact window polish costs about a hundred iterations' worth of work: spend it on
        // improvements that came after a while, not on the easy early descent.
        if (polish_width > 0 && stale >= polish_after && search.windowPolish(candidate, polish_width)) {
          search.localSearch(candidate);
          c = search.cost(candidate);
        }
        trial_best = c;
        stale = 0;
      } else {
        ++stale;
      }
      consider(candidate, c);
      if (accept) {
        std::swap(tour, candidate);
        current = c;
      }
      removals.reward(r, score);
      insertions.reward(ins, score);
      if (it % 50 == 49) {
        removals.update();
        insertions.update();
      }
    }
    if (polish_width > 0) {  // the trial's end point gets a last exact polish
      candidate = tour;
      if (search.windowPolish(candidate, polish_width)) {
        search.localSearch(candidate);
        consider(candidate, search.cost(candidate));
      }
    }
    stale_trials = progress.best_cost < before - eps ? 0 : stale_trials + 1;
  }
}

}  // namespace

double defaultLnsTimeCap(int clusters) {
  // A safety net, not a budget: the search ends by its own rules (generations, populations and
  // trials without progress). The cap only stops a run that something has gone wrong with, so
  // it sits far above the slowest convergence measured on every instance family we have
  // (GTSPLIB and the generated set, docs/gtsp.md "Budget"): 300 s x (m / 100)^2 within
  // 30 s .. 1 h, at least 9x the slowest run of each size at load 10 on the 2-core machine.
  const double m = static_cast<double>(std::max(1, clusters));
  return std::clamp(300.0 * (m / 100.0) * (m / 100.0), 30.0, 3600.0);
}

SolveResult solveLns(const Instance& instance, const SolveOptions& options) {
  const auto t0 = Clock::now();
  const std::function<double()> elapsed = [&] {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  SolveResult result;
  result.solver = Solver::kLns;
  result.cost = kForbidden;
  auto finish = [&](SolveStatus status, std::string reason) {
    result.status = status;
    result.stop_reason = std::move(reason);
    result.time_s = elapsed();
    return result;
  };
  if (std::string problem = instance.validate(); !problem.empty())
    return finish(SolveStatus::kInvalidInput, "invalid instance: " + problem);
  if (std::string problem = detail::checkShapeOptions(instance, options); !problem.empty())
    return finish(SolveStatus::kInvalidInput, "invalid options: " + problem);
  if (instance.clusterCount() == 1) {
    result.tour = {instance.cluster(0).front()};
    result.cost = 0.0;
    return finish(SolveStatus::kFeasible, "single cluster");
  }

  const LnsOptions& tuning = options.lns;
  const detail::LnsProblem problem = detail::makeLnsProblem(
      instance, options, tuning.neighbours > 0 ? tuning.neighbours : (instance.symmetric() ? 6 : 10));
  detail::LnsSearch search(problem, options.seed);
  const double cap = options.time_limit_s > 0.0 ? options.time_limit_s
                                                : defaultLnsTimeCap(instance.clusterCount());
  Progress progress;
  if (tuning.memetic) {
    runPopulations(search, problem, tuning, cap, elapsed, progress, result);
    if (!progress.stopped && tuning.anneal_trials_after > 0)
      runTrials(search, problem, tuning, cap, 1, tuning.anneal_trials_after, true, elapsed, progress, result);
  } else {
    runTrials(search, problem, tuning, cap, tuning.min_restarts, tuning.stall_restarts, tuning.warm_restarts,
              elapsed, progress, result);
  }

  // Back to the caller's nodes: drop the depot of a path, starting right after it.
  std::vector<int>& best = progress.best;
  if (problem.depot >= 0 && !best.empty()) {
    const auto it = std::find(best.begin(), best.end(), problem.depot);
    std::rotate(best.begin(), it, best.end());
    best.erase(best.begin());
  }
  result.tour = best;
  if (best.empty() || progress.best_cost >= problem.penalty) {
    result.tour.clear();
    return finish(SolveStatus::kTimeout, "no tour avoiding the forbidden edges found (" + progress.reason + ")");
  }
  result.cost = tourCost(instance, result.tour, options.shape);
  return finish(SolveStatus::kFeasible, progress.reason);
}

}  // namespace bi::gtsp
