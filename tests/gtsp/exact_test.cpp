// The exact solver against brute force on thousands of seeded random instances: asymmetric,
// symmetric, real costs, forbidden edges, cycles and open paths with fixed ends.

#include <gtest/gtest.h>

#include <cmath>

#include "brute_force.hpp"
#include "gtsp/exact.hpp"
#include "gtsp/solve.hpp"
#include "gtsp/tour.hpp"
#include "random_instances.hpp"
#include "referee.hpp"

namespace bi::gtsp {
namespace {

TEST(ExactSolver, AgreesWithBruteForceOnThousandsOfRandomInstances) {
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 800; ++seed) {
    const int clusters = 1 + static_cast<int>(seed % 6);
    const Instance instance = test::randomInstance(test::variedSpec(seed, clusters, clusters >= 6 ? 2 : 3), seed);
    ASSERT_EQ(instance.validate(), "");
    for (int variant = 0; variant < test::kShapeVariants; ++variant) {
      const auto options = test::shapeVariant(seed, clusters, variant);
      if (!options) continue;
      // The exact solver rejects equal start and end clusters (m > 1) as invalid options.
      if (options->start_cluster && options->end_cluster && clusters > 1 &&
          *options->start_cluster == *options->end_cluster)
        continue;
      const std::string what = "seed " + std::to_string(seed) + " shape variant " + std::to_string(variant);
      test::expectMatchesReference(instance, *options, solveExact(instance, *options),
                                   test::bruteForce(instance, *options), SolveStatus::kOptimal, what);
      ++checked;
    }
  }
  EXPECT_GE(checked, 3000);
}

// The bounds only drop states that cannot beat a tour in hand, so the bounded DP must give the
// plain DP's cost on every instance, and a tour of that cost; beyond brute force's reach
// (7-12 clusters), on every family of random instance and tour shape.
TEST(ExactSolver, BoundedDpGivesThePlainDpsOptimum) {
  int checked = 0;
  const int instances = 150;
  for (std::uint64_t seed = 1; seed <= instances; ++seed) {
    const int clusters = 7 + static_cast<int>(seed % 6);
    const Instance instance = test::randomInstance(test::variedSpec(seed, clusters, 3), seed);
    const SolveOptions options = test::variedShape(seed, clusters);
    if (options.start_cluster && options.end_cluster && *options.start_cluster == *options.end_cluster) continue;
    SolveOptions plain = options;
    plain.exact.bounded = false;
    const SolveResult bounded = solveExact(instance, options);
    const SolveResult reference = solveExact(instance, plain);
    const std::string what = "seed " + std::to_string(seed);
    ASSERT_EQ(bounded.status, reference.status) << what;
    if (reference.status != SolveStatus::kOptimal) continue;
    EXPECT_EQ(bounded.cost, reference.cost) << what;
    EXPECT_DOUBLE_EQ(tourCost(instance, bounded.tour, options.shape), bounded.cost) << what;
    EXPECT_EQ(checkTour(instance, bounded.tour, options), "") << what;
    ++checked;
  }
  EXPECT_GE(checked, 100);
}

// The window polish's question: the optimum when some tour is at most the bound, else none.
TEST(ExactSolver, BelowABoundGivesTheOptimumOrNothing) {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const int clusters = 4 + static_cast<int>(seed % 6);
    const Instance instance = test::randomInstance(test::variedSpec(seed, clusters, 3), seed);
    const SolveOptions options = test::variedShape(seed, clusters);
    if (options.start_cluster && options.end_cluster && *options.start_cluster == *options.end_cluster) continue;
    const SolveResult optimum = solveExact(instance, options);
    if (optimum.status != SolveStatus::kOptimal) continue;
    const std::string what = "seed " + std::to_string(seed);
    const SolveResult at = detail::solveExactBelow(instance, options, optimum.cost);
    EXPECT_EQ(at.status, SolveStatus::kOptimal) << what;
    EXPECT_EQ(at.cost, optimum.cost) << what;
    EXPECT_EQ(at.tour, optimum.tour) << what;
    const double under = optimum.cost - 1e-6 * std::max(1.0, std::fabs(optimum.cost));
    const SolveResult none = detail::solveExactBelow(instance, options, under);
    EXPECT_EQ(none.status, SolveStatus::kInfeasible) << what;
    EXPECT_EQ(none.stop_reason, "no tour below the bound") << what;
  }
}

TEST(ExactSolver, SymmetricFlagIsDetected) {
  test::RandomSpec spec;
  spec.symmetric = true;
  EXPECT_TRUE(test::randomInstance(spec, 7).symmetric());
  spec.symmetric = false;
  spec.clusters = 5;
  EXPECT_FALSE(test::randomInstance(spec, 7).symmetric());
}

TEST(ExactSolver, RefusesBeyondItsLimitsInsteadOfRunning) {
  test::RandomSpec spec;
  spec.clusters = 40;
  spec.max_cluster_size = 2;
  const Instance instance = test::randomInstance(spec, 3);
  SolveOptions options;
  options.solver = Solver::kExact;
  const SolveResult result = solve(instance, options);
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  EXPECT_NE(result.stop_reason.find("too large for exact"), std::string::npos) << result.stop_reason;
  EXPECT_LT(result.time_s, 0.1);

  options.exact.max_clusters = 60;
  const SolveResult memory = solve(instance, options);
  EXPECT_EQ(memory.status, SolveStatus::kInvalidInput);
  EXPECT_NE(memory.stop_reason.find("MiB"), std::string::npos) << memory.stop_reason;
}

TEST(ExactSolver, TimeLimitGivesTimeoutNotAHang) {
  test::RandomSpec spec;
  spec.clusters = 18;
  spec.max_cluster_size = 4;
  const Instance instance = test::randomInstance(spec, 11);
  SolveOptions options;
  options.solver = Solver::kExact;
  options.time_limit_s = 0.01;
  const SolveResult result = solve(instance, options);
  EXPECT_EQ(result.status, SolveStatus::kTimeout) << result.stop_reason;
  EXPECT_LT(result.time_s, 1.0);
}

TEST(ExactSolver, AutoPicksExactWhenItFitsAndLabelsItOptimal) {
  test::RandomSpec spec;
  spec.clusters = 9;
  const Instance instance = test::randomInstance(spec, 5);
  const SolveResult result = solve(instance, SolveOptions{});
  EXPECT_EQ(result.status, SolveStatus::kOptimal);
  EXPECT_EQ(result.solver, Solver::kExact);
  EXPECT_EQ(result.stop_reason, "proven optimal");
}

TEST(ExactSolver, BadOptionsAreInvalidInput) {
  test::RandomSpec spec;
  const Instance instance = test::randomInstance(spec, 5);
  SolveOptions options;
  options.start_cluster = 0;  // a cycle has no start
  EXPECT_EQ(solveExact(instance, options).status, SolveStatus::kInvalidInput);
  options.shape = TourShape::kPath;
  options.start_cluster = 9;
  EXPECT_EQ(solveExact(instance, options).status, SolveStatus::kInvalidInput);
  options.start_cluster = 1;
  options.end_cluster = 1;
  EXPECT_EQ(solveExact(instance, options).status, SolveStatus::kInvalidInput);
  options.end_cluster.reset();
  options.time_limit_s = std::nan("");
  EXPECT_EQ(solve(instance, options).status, SolveStatus::kInvalidInput);
}

}  // namespace
}  // namespace bi::gtsp
