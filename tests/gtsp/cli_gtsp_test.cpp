// End to end: `bridgeinspect gtsp FILE ...`.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../cli/run_command.hpp"

namespace {

using bi::test::runCli;

const std::string kData = std::string(BI_SOURCE_DIR) + "/tests/gtsp/data/";

TEST(CliGtsp, JsonHasCostTourStatusTimesAndSolver) {
  const auto result = runCli("gtsp " + kData + "tiny.gtsp --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto json = nlohmann::json::parse(result.out);
  // The inner square (0,0) (10,0) (10,10) (0,10) is the optimum: 40.
  EXPECT_EQ(json.at("cost").get<double>(), 40.0);
  EXPECT_EQ(json.at("status"), "optimal");
  EXPECT_EQ(json.at("solver"), "exact");
  const auto tour = json.at("tour").get<std::vector<int>>();
  ASSERT_EQ(tour.size(), 4U);
  for (int v : tour) EXPECT_EQ(v % 2, 1) << "1-based ids of the inner nodes are odd";
  EXPECT_GE(json.at("time_s").get<double>(), 0.0);
  EXPECT_GE(json.at("time_to_best_s").get<double>(), 0.0);
}

TEST(CliGtsp, LnsWithSeedAndTimeLimit) {
  const auto result =
      runCli("gtsp " + kData + "tiny.gtsp --solver lns --seed 3 --time-limit 0.5 --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json.at("cost").get<double>(), 40.0);
  EXPECT_EQ(json.at("status"), "feasible");
  EXPECT_EQ(json.at("solver"), "lns");
}

TEST(CliGtsp, PlainOutputPrintsCostAndTour) {
  const auto result = runCli("gtsp " + kData + "tiny.gtsp");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("cost: 40"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("tour:"), std::string::npos) << result.out;
}

TEST(CliGtsp, OpenPathFromAStartCluster) {
  const auto result = runCli("gtsp " + kData + "tiny.gtsp --path --start-cluster 2 --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json.at("cost").get<double>(), 30.0);
  const auto tour = json.at("tour").get<std::vector<int>>();
  ASSERT_FALSE(tour.empty());
  EXPECT_TRUE(tour.front() == 3 || tour.front() == 4);  // cluster 2 holds nodes 3 and 4
}

TEST(CliGtsp, MalformedFileIsOneLineAndExitTwo) {
  const std::string bad = std::string(BI_SOURCE_DIR) + "/tests/gtsp/bad/node_in_two_sets.gtsp";
  const auto result = runCli("gtsp " + bad);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("node_in_two_sets.gtsp:13:3: node 2 is in GTSP sets 1 and 2"),
            std::string::npos)
      << result.err;
  EXPECT_EQ(result.err.find('\n'), result.err.size() - 1) << "exactly one line";
}

TEST(CliGtsp, MissingFileAndBadOptionsExitTwo) {
  EXPECT_EQ(runCli("gtsp /nonexistent.gtsp").exit_code, 2);
  EXPECT_EQ(runCli("gtsp " + kData + "tiny.gtsp --solver glns").exit_code, 2);
  EXPECT_EQ(runCli("gtsp " + kData + "tiny.gtsp --time-limit -1").exit_code, 2);
  EXPECT_EQ(runCli("gtsp " + kData + "tiny.gtsp --start-cluster 9 --path").exit_code, 2);
}

TEST(CliGtsp, InfeasibleExitsOne) {
  const auto result = runCli("gtsp " + kData + "tiny_infeasible.gtsp --json");
  EXPECT_EQ(result.exit_code, 1) << result.out << result.err;
  const auto json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json.at("status"), "infeasible");
  EXPECT_TRUE(json.at("cost").is_null());
  EXPECT_TRUE(json.at("tour").empty());
}

TEST(CliGtsp, WritesTheGlnsForm) {
  const std::string out = std::string(::testing::TempDir()) + "bi_cli_gtsp_written.gtsp";
  const auto result = runCli("gtsp " + kData + "tiny.gtsp --write-gtsp " + out + " --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::string text = bi::test::readWholeFile(out);
  EXPECT_NE(text.find("EDGE_WEIGHT_FORMAT : FULL_MATRIX"), std::string::npos);
  const auto again = runCli("gtsp " + out + " --json");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(again.out).at("cost").get<double>(), 40.0);
  std::remove(out.c_str());
}

}  // namespace
