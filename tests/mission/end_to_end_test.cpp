// The real thing on a short bridge: plan, fly with the Supervisor, write the outputs — both
// in-process (flyBridge) and through the `simulate` command.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "../cli/run_command.hpp"
#include "mission/loop.hpp"
#ifdef BI_HAVE_SUPERVISOR
#include "mission/fly_bridge.hpp"
#endif

namespace bi::mission {
namespace {

const std::string kOneSpan = std::string(BI_SOURCE_DIR) + "/tests/mission/one-span.yaml";

std::string tempDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "bi_mission_" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

#ifdef BI_HAVE_SUPERVISOR
TEST(FlyBridge, FliesTheOneSpanBridgeWithoutTouchingIt) {
  FlyOptions options;
  options.seed = 2;
  const auto flown = flyBridge(kOneSpan, options);
  ASSERT_TRUE(flown.plan.has_value()) << flown.plan_failure;
  const auto& r = flown.run.result;
  EXPECT_NE(r.outcome, Outcome::Collision);
  EXPECT_GT(r.min_clearance_m, 1.0);
  EXPECT_EQ(r.legs.size(), flown.plan->legs.size());
  EXPECT_GT(r.sim_time_s, 1.0);
  EXPECT_LE(r.sim_time_s, r.time_limit_s + 0.01);
  EXPECT_FALSE(flown.run.log.events.empty());  // the supervisor explains itself
  EXPECT_EQ(r.seed, 2u);
}

// Issue 7's acceptance figures on a short bridge, in the 3 m/s wind.
TEST(FlyBridge, CompletesTheOneSpanBridgeInThePlannedOrder) {
  FlyOptions options;
  options.wind_mps = 3.0;
  const auto flown = flyBridge(kOneSpan, options);
  ASSERT_TRUE(flown.plan.has_value());
  const auto& r = flown.run.result;
  EXPECT_TRUE(r.completed) << toString(r.outcome);
  EXPECT_TRUE(r.in_planned_order);
  EXPECT_GE(r.coverage_min_pct, 95.0);
  EXPECT_GE(r.min_clearance_m, 2.5);
  EXPECT_LE(r.standoff_rms_m, 0.15);
  EXPECT_LE(r.edge_rms_m, 0.20);
}

TEST(FlyBridge, SameSeedSameMission) {
  FlyOptions options;
  options.seed = 3;
  options.wind_mps = 3.0;
  const auto a = flyBridge(kOneSpan, options);
  const auto b = flyBridge(kOneSpan, options);
  ASSERT_EQ(a.run.log.trajectory.size(), b.run.log.trajectory.size());
  for (std::size_t i = 0; i < a.run.log.trajectory.size(); ++i) {
    ASSERT_EQ(a.run.log.trajectory[i].position, b.run.log.trajectory[i].position) << i;
    ASSERT_EQ(a.run.log.trajectory[i].command.linear_body,
              b.run.log.trajectory[i].command.linear_body);
  }
  EXPECT_EQ(a.run.log.events.size(), b.run.log.events.size());
  EXPECT_EQ(a.run.result.sim_time_s, b.run.result.sim_time_s);
}

TEST(FlyBridge, RefusesAPhotoBridgeAndABadWind) {
  EXPECT_THROW(flyBridge(std::string(BI_SOURCE_DIR) + "/examples/paper-five-span-photo.yaml", {}),
               InputError);
  FlyOptions options;
  options.wind_mps = std::nan("");
  EXPECT_THROW(flyBridge(kOneSpan, options), InputError);
}
#endif

TEST(SimulateCommand, HelpExplainsInputsOutputsAndExitCodes) {
  const auto result = test::runCli("simulate --help");
  EXPECT_EQ(result.exit_code, 0);
  for (const char* piece : {"--mission", "--out", "--seed", "--wind", "--json", "mission.json",
                            "trajectory.csv", "events.csv", "report.html", "Exit codes"}) {
    EXPECT_NE(result.out.find(piece), std::string::npos) << piece;
  }
}

TEST(SimulateCommand, BadInputExitsTwoWithTheLocation) {
  const std::string dir = tempDir("bad");
  std::filesystem::create_directories(dir);
  const std::string mission = dir + "/bad.yaml";
  {
    std::ofstream out(mission);
    out << "wind:\n  mean_speed_mps: 3\n  turbulance_scale: 1\n";
  }
  const auto result =
      test::runCli("simulate " + kOneSpan + " --out " + dir + "/o --mission " + mission);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find(mission + ":3:3:"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("turbulence_scale"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/o/mission.json"));

  EXPECT_EQ(test::runCli("simulate " + kOneSpan).exit_code, 2);  // no --out
  EXPECT_EQ(test::runCli("simulate " + kOneSpan + " --out " + dir + "/o --wind 99").exit_code, 2);
  EXPECT_EQ(test::runCli("simulate /nonexistent.yaml --out " + dir + "/o").exit_code, 2);
  EXPECT_EQ(test::runCli("simulate " + std::string(BI_SOURCE_DIR) +
                         "/examples/paper-five-span-photo.yaml --out " + dir + "/o")
                .exit_code,
            2);
}

#ifdef BI_HAVE_SUPERVISOR
TEST(SimulateCommand, WritesTheOutputsAndPrintsJson) {
  const std::string dir = tempDir("run");
  const auto result =
      test::runCli("simulate " + kOneSpan + " --out " + dir + " --seed 4 --wind 2 --json");
  ASSERT_TRUE(result.exit_code == 0 || result.exit_code == 1) << result.err;
  const auto json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["completed"].get<bool>(), result.exit_code == 0);
  EXPECT_EQ(json["seed"], 4);
  EXPECT_DOUBLE_EQ(json["wind_mean_mps"].get<double>(), 2.0);
  for (const char* file : {"mission.json", "trajectory.csv", "events.csv", "report.html"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + file)) << file;
  }
  const auto stored = nlohmann::json::parse(test::readWholeFile(dir + "/mission.json"));
  EXPECT_EQ(stored["sim_time_s"], json["sim_time_s"]);
  EXPECT_NE(result.err.find("simulate: 4 legs"), std::string::npos) << result.err;
}
#endif

}  // namespace
}  // namespace bi::mission
