#include "gtsp/lns.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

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

}  // namespace

double defaultLnsTimeCap(int clusters) {
  const double m = static_cast<double>(std::max(1, clusters));
  return std::clamp(2.3e-6 * m * m * m, 0.1, 120.0);
}

SolveResult solveLns(const Instance& instance, const SolveOptions& options) {
  const auto t0 = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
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
  const detail::LnsProblem problem = detail::makeLnsProblem(instance, options, tuning.neighbours);
  detail::LnsSearch search(problem, options.seed);
  const double cap = options.time_limit_s > 0.0 ? options.time_limit_s
                                                : defaultLnsTimeCap(instance.clusterCount());
  const int m = problem.m;
  // Small instances get a floor on both: their neighbourhoods are tiny, iterations cheap.
  const int stale_limit = std::max(300, static_cast<int>(tuning.iterations_per_cluster * m));
  const int max_removal = std::max(std::min(m - 1, 6), static_cast<int>(tuning.max_removal_fraction * m));

  const int polish_width = tuning.polish_width;
  const int polish_after = std::max(10, stale_limit / 20);
  std::vector<int> best;
  double best_cost = 1e300;
  std::vector<int> tour, candidate;
  tour.reserve(static_cast<std::size_t>(m));
  candidate.reserve(static_cast<std::size_t>(m));
  int stale_trials = 0;
  std::string reason;
  bool out_of_time = false;
  while (!out_of_time) {
    if (result.restarts >= tuning.max_restarts) {
      reason = "restart cap (" + std::to_string(tuning.max_restarts) + ")";
      break;
    }
    if (result.restarts >= tuning.min_restarts && stale_trials >= tuning.stall_restarts) {
      reason = std::to_string(stale_trials) + " restarts without improvement";
      break;
    }
    ++result.restarts;
    const double before = best_cost;
    if (tuning.warm_restarts && !best.empty()) {
      tour = best;
    } else {
      tour = search.initialTour();
    }
    double current = search.cost(tour);
    double trial_best = current;
    auto consider = [&](const std::vector<int>& t, double c) {
      if (c < best_cost) {
        best_cost = c;
        best = t;
        result.time_to_best_s = elapsed();
      }
    };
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
        out_of_time = true;
        reason = "iteration cap (" + std::to_string(tuning.max_iterations) + ")";
        break;
      }
      if (elapsed() > cap) {
        out_of_time = true;
        reason = "time limit (" + std::to_string(cap) + " s)";
        break;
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
      if (c < best_cost - eps) score = 3.0;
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
    if (!out_of_time && polish_width > 0) {  // the trial's end point gets a last exact polish
      candidate = tour;
      if (search.windowPolish(candidate, polish_width)) {
        search.localSearch(candidate);
        consider(candidate, search.cost(candidate));
      }
    }
    stale_trials = best_cost < before - eps ? 0 : stale_trials + 1;
  }

  // Back to the caller's nodes: drop the depot of a path, starting right after it.
  if (problem.depot >= 0 && !best.empty()) {
    const auto it = std::find(best.begin(), best.end(), problem.depot);
    std::rotate(best.begin(), it, best.end());
    best.erase(best.begin());
  }
  result.tour = best;
  if (best.empty() || best_cost >= problem.penalty) {
    result.tour.clear();
    return finish(SolveStatus::kTimeout, "no tour avoiding the forbidden edges found (" + reason + ")");
  }
  result.cost = tourCost(instance, result.tour, options.shape);
  return finish(SolveStatus::kFeasible, reason);
}

}  // namespace bi::gtsp
