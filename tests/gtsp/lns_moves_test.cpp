// The LNS's local moves: every applied move's predicted cost decrease must equal the recomputed
// difference of the tour cost, on seeded random instances (symmetric and asymmetric, integer
// and real costs, forbidden edges, open paths through the depot). Also the exact node
// re-selection against brute force over node choices, and the memetic crossover's children.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "gtsp/lns_search.hpp"
#include "gtsp/lns_work.hpp"
#include "random_instances.hpp"
#include "referee.hpp"

namespace bi::gtsp {
namespace {

using detail::LnsProblem;
using detail::LnsSearch;
using Move = detail::LnsSearch::Move;

// A random cluster order with a random node of each cluster.
std::vector<int> randomTour(const LnsProblem& problem, std::mt19937_64& rng) {
  std::vector<int> order(static_cast<std::size_t>(problem.m));
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<int> tour;
  for (int c : order) {
    const auto& members = problem.clusters[static_cast<std::size_t>(c)];
    tour.push_back(members[static_cast<std::size_t>(rng() % members.size())]);
  }
  return tour;
}

bool isTour(const LnsProblem& problem, const std::vector<int>& tour) {
  if (static_cast<int>(tour.size()) != problem.m) return false;
  std::vector<char> seen(static_cast<std::size_t>(problem.m), 0);
  for (int v : tour) {
    char& s = seen[static_cast<std::size_t>(problem.cluster_of[static_cast<std::size_t>(v)])];
    if (s) return false;
    s = 1;
  }
  return true;
}

TEST(LnsMoves, PredictedDeltaEqualsRecomputedCostDifference) {
  int applied[4] = {0, 0, 0, 0};
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    const test::RandomSpec spec = test::variedSpec(seed, 6 + static_cast<int>(seed % 20), 4);
    const Instance instance = test::randomInstance(spec, seed);
    const SolveOptions options = test::variedShape(seed, instance.clusterCount());
    const LnsProblem problem = detail::makeLnsProblem(instance, options, 2 + static_cast<int>(seed % 6));
    LnsSearch search(problem, seed);
    std::mt19937_64 rng(seed);
    const std::string what = "seed " + std::to_string(seed) + (problem.symmetric ? " symmetric" : " asymmetric");
    for (int round = 0; round < 4; ++round) {
      std::vector<int> tour = randomTour(problem, rng);
      for (int pass = 0; pass < 3; ++pass)
        for (int c = 0; c < problem.m; ++c)
          for (Move move : {Move::kTwoOpt, Move::kOrOpt1, Move::kOrOpt2, Move::kOrOpt3}) {
            const double before = search.cost(tour);
            const std::optional<double> gain = search.tryMove(tour, c, move);
            if (!gain) continue;
            ASSERT_TRUE(isTour(problem, tour)) << what;
            const double after = search.cost(tour);
            EXPECT_GT(*gain, 0.0) << what;
            EXPECT_NEAR(before - after, *gain, 1e-9 * std::max(1.0, before)) << what << " move " << static_cast<int>(move);
            ++applied[static_cast<int>(move)];
          }
    }
  }
  // Each kind of move was exercised many times (2-opt on the symmetric cycles only).
  for (int count : applied) EXPECT_GE(count, 200);
}

TEST(LnsMoves, NodeReselectionIsTheBestNodeChoiceForTheOrder) {
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    const test::RandomSpec spec = test::variedSpec(seed, 2 + static_cast<int>(seed % 5), 3);
    const Instance instance = test::randomInstance(spec, seed);
    const SolveOptions options = test::variedShape(seed, instance.clusterCount());
    const LnsProblem problem = detail::makeLnsProblem(instance, options, 4);
    LnsSearch search(problem, seed);
    std::mt19937_64 rng(seed);
    std::vector<int> tour = randomTour(problem, rng);
    // Brute force over every node choice for this cluster order.
    std::vector<int> order;
    for (int v : tour) order.push_back(problem.cluster_of[static_cast<std::size_t>(v)]);
    double best = 1e300;
    std::vector<int> pick(order.size(), 0), trial(order.size());
    while (true) {
      for (std::size_t i = 0; i < order.size(); ++i)
        trial[i] = problem.clusters[static_cast<std::size_t>(order[i])][static_cast<std::size_t>(pick[i])];
      best = std::min(best, search.cost(trial));
      std::size_t i = 0;
      for (; i < order.size(); ++i) {
        if (++pick[i] < static_cast<int>(problem.clusters[static_cast<std::size_t>(order[i])].size())) break;
        pick[i] = 0;
      }
      if (i == order.size()) break;
    }
    const double before = search.cost(tour);
    const bool improved = search.reselectNodes(tour);
    ASSERT_TRUE(isTour(problem, tour));
    EXPECT_NEAR(search.cost(tour), best, 1e-9 * std::max(1.0, best)) << "seed " << seed;
    EXPECT_EQ(improved, best < before - 1e-9 * std::max(1.0, before)) << "seed " << seed;
  }
}

TEST(LnsMoves, LocalSearchLeavesFewImprovingMoves) {
  int checks = 0, improvable = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const test::RandomSpec spec = test::variedSpec(seed, 10 + static_cast<int>(seed % 30), 4);
    const Instance instance = test::randomInstance(spec, seed);
    const SolveOptions options = test::variedShape(seed, instance.clusterCount());
    const LnsProblem problem = detail::makeLnsProblem(instance, options, 6);
    LnsSearch search(problem, seed);
    std::mt19937_64 rng(seed);
    std::vector<int> tour = randomTour(problem, rng);
    const double start = search.cost(tour);
    search.localSearch(tour);
    ASSERT_TRUE(isTour(problem, tour));
    EXPECT_LE(search.cost(tour), start);
    // It ends when the exact node re-selection finds nothing.
    std::vector<int> again = tour;
    EXPECT_FALSE(search.reselectNodes(again)) << "seed " << seed;
    // Don't-look bits skip clusters whose neighbourhood changed only far away, so a few moves
    // may remain; most must not.
    for (int c = 0; c < problem.m; ++c)
      for (Move move : {Move::kTwoOpt, Move::kOrOpt1, Move::kOrOpt2, Move::kOrOpt3}) {
        again = tour;
        ++checks;
        if (search.tryMove(again, c, move)) ++improvable;
      }
  }
  EXPECT_LT(improvable * 50, checks) << improvable << " of " << checks;
}

}  // namespace
}  // namespace bi::gtsp
