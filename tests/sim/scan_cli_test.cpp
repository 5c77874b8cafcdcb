// `bridgeinspect scan` end to end on the VTTI example.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <nlohmann/json.hpp>
#include <string>

#include "../cli/run_command.hpp"

namespace {

using bi::test::runCli;

const std::string kBridge = std::string(BI_SOURCE_DIR) + "/examples/vtti-smart-road.yaml";

TEST(ScanCli, HorizontalScanBesideTheGirderIsLaserScanJson) {
  // 4.5 m off the right girder face of the first span, facing it (+y), noise-free.
  const auto result = runCli("scan " + kBridge + " --pose 50,-8,57.5,90 --exact --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto scan = nlohmann::json::parse(result.out);
  for (const char* key : {"angle_min", "angle_increment", "time_increment", "scan_time",
                          "range_min", "range_max", "ranges"}) {
    EXPECT_TRUE(scan.contains(key)) << key;
  }
  const auto& ranges = scan["ranges"];
  ASSERT_EQ(ranges.size(), 500u);
  EXPECT_NEAR(scan["angle_min"].get<double>(), -std::numbers::pi, 1e-12);
  EXPECT_NEAR(scan["angle_increment"].get<double>() * 500, 2 * std::numbers::pi, 1e-9);
  // Straight ahead (index 250): the web, a few metres away; behind (index 0): open air.
  ASSERT_FALSE(ranges[250].is_null());
  EXPECT_GT(ranges[250].get<double>(), 3.0);
  EXPECT_LT(ranges[250].get<double>(), 6.0);
  EXPECT_TRUE(ranges[0].is_null());
}

TEST(ScanCli, TheSameSeedGivesTheSameScan) {
  const auto a = runCli("scan " + kBridge + " --pose 50,-8,57.5,90 --lidar vertical --json --seed 4");
  const auto b = runCli("scan " + kBridge + " --pose 50,-8,57.5,90 --lidar vertical --json --seed 4");
  const auto c = runCli("scan " + kBridge + " --pose 50,-8,57.5,90 --lidar vertical --json --seed 5");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, c.out);
}

TEST(ScanCli, BadInputIsExitTwoWithOneClearLine) {
  struct Case {
    std::string arguments;
    std::string says;
  };
  for (const auto& c : {Case{"--pose 50,-8,nan,90", "not a finite number"},
                        Case{"--pose 50,-8,5", "exactly four numbers"},
                        Case{"--pose 1,2,3,4,5", "exactly four numbers"},
                        Case{"--pose 50,-8,57.5,90 --lidar diagonal", "diagonal"},
                        Case{"--pose 50,-8,57.5,90 --rotation-hz 100", "rotation_rate_hz"}}) {
    const auto result = runCli("scan " + kBridge + " " + c.arguments);
    EXPECT_EQ(result.exit_code, 2) << c.arguments;
    EXPECT_NE(result.err.find(c.says), std::string::npos) << c.arguments << ": " << result.err;
  }
  const auto missing = runCli("scan /no/such/bridge.yaml --pose 1,2,3,4");
  EXPECT_EQ(missing.exit_code, 2);
  const auto photo = runCli("scan " + std::string(BI_SOURCE_DIR) +
                            "/examples/paper-five-span-photo.yaml --pose 1,2,3,4");
  EXPECT_EQ(photo.exit_code, 2);
  EXPECT_NE(photo.err.find("model form"), std::string::npos) << photo.err;
}

}  // namespace
