#include <gtest/gtest.h>

#include <cmath>

#include "gtsp/noon_bean.hpp"
#include "gtsp/solve.hpp"
#include "random_instances.hpp"

namespace bi::gtsp {
namespace {

TEST(NoonBean, AtspOptimumEqualsGtspOptimumOnSmallInstances) {
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    test::RandomSpec spec;
    spec.clusters = 2 + static_cast<int>(seed % 4);
    spec.max_cluster_size = 3;
    spec.symmetric = seed % 2 == 0;
    spec.forbidden_probability = seed % 3 == 0 ? 0.2 : 0.0;
    const Instance gtsp = test::randomInstance(spec, seed);
    const NoonBean transformed = noonBeanTransform(gtsp);
    ASSERT_EQ(transformed.atsp.validate(), "");
    ASSERT_EQ(transformed.atsp.clusterCount(), gtsp.nodeCount());

    SolveOptions options;
    options.solver = Solver::kExact;
    const SolveResult direct = solve(gtsp, options);
    const SolveResult via_atsp = solve(transformed.atsp, options);
    const std::string what = "seed " + std::to_string(seed);
    if (direct.status == SolveStatus::kInfeasible) {
      // Without a finite tour the ATSP optimum (if any) must use a forbidden arc's stand-in.
      EXPECT_NE(via_atsp.status, SolveStatus::kOptimal) << what;
      continue;
    }
    ASSERT_EQ(direct.status, SolveStatus::kOptimal) << what;
    ASSERT_EQ(via_atsp.status, SolveStatus::kOptimal) << what;
    EXPECT_NEAR(via_atsp.cost - transformed.offset(), direct.cost, 1e-6) << what;

    const std::vector<int> mapped = noonBeanTourToGtsp(gtsp, via_atsp.tour);
    EXPECT_EQ(checkTour(gtsp, mapped, options), "") << what;
    EXPECT_NEAR(tourCost(gtsp, mapped, TourShape::kCycle), direct.cost, 1e-6) << what;
  }
}

TEST(NoonBean, TourMappingTakesTheEntryNodeOfEachCluster) {
  const auto gtsp = Instance::fromClusters({{0, 1}, {2, 3, 4}}, [](int, int) { return 1.0; });
  // The seam of the cycle falls inside cluster 0's run: 1 | 2 3 4 | 0 → entries 2 then 0.
  EXPECT_EQ(noonBeanTourToGtsp(gtsp, {1, 2, 3, 4, 0}), (std::vector<int>{2, 0}));
  EXPECT_EQ(noonBeanTourToGtsp(gtsp, {3, 4, 2, 1, 0}), (std::vector<int>{3, 1}));
}

}  // namespace
}  // namespace bi::gtsp
