#include <gtest/gtest.h>

#include <cmath>

#include "gtsp/solve.hpp"

namespace bi::gtsp {
namespace {

std::vector<double> zeros(int n) { return std::vector<double>(static_cast<std::size_t>(n * n), 1.0); }

TEST(Instance, ValidInstanceHasNoComplaint) {
  const auto instance = Instance::fromClusterOfNode({0, 0, 1, 2}, zeros(4));
  EXPECT_EQ(instance.validate(), "");
  EXPECT_EQ(instance.clusterCount(), 3);
  EXPECT_EQ(instance.nodeCount(), 4);
  EXPECT_EQ(instance.cluster(0), (std::vector<int>{0, 1}));
  EXPECT_TRUE(instance.symmetric());
  EXPECT_TRUE(instance.integral());
}

TEST(Instance, ValidationSaysWhatIsWrong) {
  EXPECT_NE(Instance::fromClusterOfNode({0, 2}, zeros(2)).validate().find("cluster 1 is empty"),
            std::string::npos);
  EXPECT_NE(Instance::fromClusterOfNode({0, 1}, zeros(3)).validate().find("expected n*n"),
            std::string::npos);
  EXPECT_NE(Instance::fromClusters({{0, 1}, {1}}, zeros(2)).validate().find("node 1 is in clusters"),
            std::string::npos);
  EXPECT_NE(Instance::fromClusters({{0}, {2}}, zeros(3)).validate().find("node 1 is in no cluster"),
            std::string::npos);
  EXPECT_NE(Instance::fromClusterOfNode({0, -1}, zeros(2)).validate().find("cluster id -1"),
            std::string::npos);
  EXPECT_NE(Instance{}.validate().find("no nodes"), std::string::npos);
  auto costs = zeros(2);
  costs[1] = std::nan("");
  EXPECT_NE(Instance::fromClusterOfNode({0, 1}, costs).validate().find("NaN"), std::string::npos);
  costs[1] = -kForbidden;
  EXPECT_NE(Instance::fromClusterOfNode({0, 1}, costs).validate().find("-infinity"), std::string::npos);
}

TEST(Instance, SolveNeverThrowsOnInvalidInstances) {
  auto costs = zeros(3);
  costs[1] = std::nan("");
  const auto bad = Instance::fromClusterOfNode({0, 1, 2}, costs);
  for (Solver solver : {Solver::kAuto, Solver::kExact, Solver::kLns}) {
    SolveOptions options;
    options.solver = solver;
    const auto result = solve(bad, options);
    EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
    EXPECT_NE(result.stop_reason.find("NaN"), std::string::npos);
    EXPECT_TRUE(result.tour.empty());
  }
  EXPECT_EQ(solve(Instance{}, SolveOptions{}).status, SolveStatus::kInvalidInput);
}

TEST(Instance, FunctionFactoryMarksForbiddenAndAsymmetry) {
  const auto instance = Instance::fromClusters({{0, 1}, {2}, {3}}, [](int from, int to) {
    if (from == 0 && to == 3) return kForbidden;
    return static_cast<double>(from * 10 + to) + 0.5;
  });
  EXPECT_EQ(instance.validate(), "");
  EXPECT_FALSE(instance.symmetric());
  EXPECT_FALSE(instance.integral());
  EXPECT_TRUE(instance.hasForbiddenEdges());
  EXPECT_FALSE(instance.allowed(0, 3));
  EXPECT_DOUBLE_EQ(instance.cost(2, 1), 21.5);
}

TEST(Instance, SingleClusterIsATrivialTour) {
  const auto instance = Instance::fromClusterOfNode({0, 0}, zeros(2));
  for (Solver solver : {Solver::kExact, Solver::kLns}) {
    SolveOptions options;
    options.solver = solver;
    const auto result = solve(instance, options);
    EXPECT_EQ(result.tour.size(), 1U);
    EXPECT_EQ(result.cost, 0.0);
  }
}

TEST(Instance, StatusNamesAreStable) {
  EXPECT_EQ(toString(SolveStatus::kOptimal), "optimal");
  EXPECT_EQ(toString(SolveStatus::kFeasible), "feasible");
  EXPECT_EQ(toString(SolveStatus::kInfeasible), "infeasible");
  EXPECT_EQ(toString(SolveStatus::kInvalidInput), "invalid_input");
  EXPECT_EQ(parseSolver("lns"), Solver::kLns);
  EXPECT_FALSE(parseSolver("glns").has_value());
}

}  // namespace
}  // namespace bi::gtsp
