// The exact solver referees the LNS: on every instance both can solve they must agree.

#include <gtest/gtest.h>

#include <cmath>

#include "gtsp/solve.hpp"
#include "random_instances.hpp"
#include "referee.hpp"

namespace bi::gtsp {
namespace {

// Both search modes: the default memetic populations and the annealed trials alone.
void expectLnsFindsTheOptimum(bool memetic) {
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 80; ++seed) {
    const Instance instance = test::randomInstance(test::variedSpec(seed, 2 + static_cast<int>(seed % 9), 4), seed);
    SolveOptions options = test::variedShape(seed, instance.clusterCount());
    options.seed = seed;
    options.lns.memetic = memetic;
    // Far away: the search ends by its own rules, so the result does not depend on the
    // machine's speed (sanitizers, load).
    options.time_limit_s = 60.0;
    const SolveResult exact = solveExact(instance, options);
    if (exact.status == SolveStatus::kInvalidInput) continue;  // start = end cluster
    const std::string what = "seed " + std::to_string(seed);
    test::expectMatchesReference(instance, options, solveLns(instance, options),
                                 exact.status == SolveStatus::kInfeasible ? kForbidden : exact.cost,
                                 SolveStatus::kFeasible, what);
    if (exact.status == SolveStatus::kOptimal) ++compared;
  }
  EXPECT_GE(compared, 50);
}

TEST(LnsSolver, FindsTheExactOptimumOnRandomSmallInstances) { expectLnsFindsTheOptimum(true); }

TEST(LnsSolver, AnnealedTrialsAloneFindTheExactOptimumToo) { expectLnsFindsTheOptimum(false); }

TEST(LnsSolver, SameSeedSameTour) {
  test::RandomSpec spec;
  spec.clusters = 30;
  spec.max_cluster_size = 4;
  spec.symmetric = true;
  const Instance instance = test::randomInstance(spec, 42);
  SolveOptions options;
  options.solver = Solver::kLns;
  options.seed = 9;
  options.time_limit_s = 120.0;  // far away: the search ends by its restart rule
  const SolveResult a = solve(instance, options);
  const SolveResult b = solve(instance, options);
  ASSERT_EQ(a.status, SolveStatus::kFeasible);
  // Stopped by the restart rule, not by the clock, so the runs are identical.
  ASSERT_EQ(a.stop_reason.find("time limit"), std::string::npos) << a.stop_reason;
  EXPECT_EQ(a.tour, b.tour);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.iterations, b.iterations);
}

TEST(LnsSolver, RespectsTheTimeLimit) {
  test::RandomSpec spec;
  spec.clusters = 150;
  spec.max_cluster_size = 5;
  const Instance instance = test::randomInstance(spec, 1);
  SolveOptions options;
  options.solver = Solver::kLns;
  options.time_limit_s = 0.2;
  const SolveResult result = solve(instance, options);
  EXPECT_EQ(result.status, SolveStatus::kFeasible);
  EXPECT_LT(result.time_s, 1.5);  // the limit plus one iteration and set-up, generously
  EXPECT_NE(result.stop_reason.find("time limit"), std::string::npos) << result.stop_reason;
  EXPECT_EQ(checkTour(instance, result.tour, options), "");
}

TEST(LnsSolver, ReportsNoTourWhenEveryEdgeIsForbidden) {
  const auto instance = Instance::fromClusters({{0, 1}, {2}, {3, 4}}, [](int, int) { return kForbidden; });
  SolveOptions options;
  options.solver = Solver::kLns;
  const SolveResult lns = solve(instance, options);
  EXPECT_EQ(lns.status, SolveStatus::kTimeout);
  EXPECT_TRUE(lns.tour.empty());
  options.solver = Solver::kAuto;
  EXPECT_EQ(solve(instance, options).status, SolveStatus::kInfeasible);
}

TEST(LnsSolver, OpenPathHonoursFixedEnds) {
  test::RandomSpec spec;
  spec.clusters = 25;
  spec.max_cluster_size = 3;
  const Instance instance = test::randomInstance(spec, 77);
  SolveOptions options;
  options.solver = Solver::kLns;
  options.shape = TourShape::kPath;
  options.start_cluster = 3;
  options.end_cluster = 17;
  const SolveResult result = solve(instance, options);
  ASSERT_EQ(result.status, SolveStatus::kFeasible);
  EXPECT_EQ(checkTour(instance, result.tour, options), "");
  EXPECT_EQ(instance.clusterOf(result.tour.front()), 3);
  EXPECT_EQ(instance.clusterOf(result.tour.back()), 17);
}

}  // namespace
}  // namespace bi::gtsp
