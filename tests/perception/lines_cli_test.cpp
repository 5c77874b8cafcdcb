// End-to-end: `bridgeinspect lines` on scans written here.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../cli/run_command.hpp"

namespace {

using bi::test::runCli;

// A vertical scan of a girder web 4.5 m ahead from z = −1.5 m to +2 m, 360 rays, null = none.
std::string webScan() {
  nlohmann::json ranges = nlohmann::json::array();
  for (int i = 0; i < 360; ++i) {
    const double a = -M_PI + i * 2.0 * M_PI / 360.0;
    const double c = std::cos(a);
    if (c > 1e-9 && std::abs(4.5 / c * std::sin(a) - 0.25) <= 1.75) {
      ranges.push_back(std::round(4.5 / c * 100.0) / 100.0);
    } else {
      ranges.push_back(nullptr);
    }
  }
  return nlohmann::json{{"angle_min", -M_PI}, {"angle_increment", 2.0 * M_PI / 360.0},
                        {"range_min", 0.1}, {"range_max", 40.0}, {"ranges", ranges}}
      .dump();
}

// The same web with a column flush under it (examples/paper-five-span.yaml): one line from
// z = +2.5 m down to the ground 17.5 m below (cut by the region at 12 m range).
std::string flushScan() {
  nlohmann::json ranges = nlohmann::json::array();
  for (int i = 0; i < 720; ++i) {
    const double a = -M_PI + i * 2.0 * M_PI / 720.0;
    const double c = std::cos(a);
    const double z = c > 1e-9 ? 4.5 / c * std::sin(a) : 0.0;
    if (c > 1e-9 && z <= 2.5 && z >= -17.5) {
      ranges.push_back(std::round(4.5 / c * 100.0) / 100.0);
    } else {
      ranges.push_back(nullptr);
    }
  }
  return nlohmann::json{{"angle_min", -M_PI}, {"angle_increment", 2.0 * M_PI / 720.0},
                        {"range_min", 0.1}, {"range_max", 40.0}, {"ranges", ranges}}
      .dump();
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = std::string(::testing::TempDir()) + name;
  std::ofstream(path) << text;
  return path;
}

TEST(LinesCli, GivenGirderScanWhenJsonThenLineAndFixWithSignedEdges) {
  const auto path = write("bi_lines_web.json", webScan());
  const auto result = runCli("lines " + path + " --expect girder --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto out = nlohmann::json::parse(result.out);
  ASSERT_EQ(out["lines"].size(), 1U);
  EXPECT_NEAR(out["lines"][0]["rho_m"].get<double>(), 4.5, 0.01);
  EXPECT_NEAR(out["lines"][0]["theta_rad"].get<double>(), 0.0, 0.005);
  EXPECT_GT(out["lines"][0]["support"].get<int>(), 30);
  const auto& fix = out["fix"];
  EXPECT_TRUE(fix["valid"].get<bool>());
  EXPECT_NEAR(fix["standoff_m"].get<double>(), 4.5, 0.01);
  EXPECT_NEAR(fix["edges"]["top_m"].get<double>(), 2.0, 0.06);
  EXPECT_NEAR(fix["edges"]["bottom_m"].get<double>(), -1.5, 0.06);
  EXPECT_FALSE(fix["edges"].contains("left_m"));
}

TEST(LinesCli, GivenSameScanAsColumnWhenJsonThenLeftRightAndCentre) {
  const auto path = write("bi_lines_col.json", webScan());
  // 3.5 m wide is no column: no valid fix, exit 0 all the same.
  auto result = runCli("lines " + path + " --expect column --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_FALSE(nlohmann::json::parse(result.out)["fix"]["valid"].get<bool>());
  result = runCli("lines " + path + " --json");  // unclassified: read as a horizontal scan
  ASSERT_EQ(result.exit_code, 0);
  const auto fix = nlohmann::json::parse(result.out)["fix"];
  EXPECT_NEAR(fix["edges"]["left_m"].get<double>(), 2.0, 0.06);
  EXPECT_NEAR(fix["edges"]["right_m"].get<double>(), -1.5, 0.06);
  EXPECT_NEAR(fix["edges"]["centre_m"].get<double>(), 0.25, 0.06);
  result = runCli("lines " + path + " --expect girder");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("standoff 4.5"), std::string::npos);
}

TEST(LinesCli, GivenBadInputWhenRunThenOneLineAndExitTwo) {
  const std::string bad[] = {
      R"({"angle_min":0,"angle_increment":0.1,"range_min":0,"range_max":10,"ranges":[1,"x"]})",
      R"({"angle_min":0,"angle_increment":0,"range_min":0,"range_max":10,"ranges":[1]})",
      R"({"angle_increment":0.1,"range_min":0,"range_max":10,"ranges":[1]})",
      R"({"angle_min":0,"angle_increment":0.1,"range_min":5,"range_max":1,"ranges":[1]})",
      R"({"angle_min":0,"angle_increment":0.1,"range_min":0,"range_max":10,"ranges":[]})",
      R"({"angle_min":0,"angle_increment":0.1,"range_min":0,"range_max":10,"ranges":[1],"intensities":[1,2]})",
      R"({"angle_min":0, "ranges":[1,2)",
      R"([1,2,3])",
      "",
  };
  int n = 0;
  for (const auto& text : bad) {
    const auto path = write("bi_lines_bad" + std::to_string(n++) + ".json", text);
    const auto result = runCli("lines " + path + " --json");
    EXPECT_EQ(result.exit_code, 2) << text;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    EXPECT_NE(result.err.find(path), std::string::npos) << result.err;
  }
  const auto located = runCli("lines " + write("bi_lines_loc.json",
                                               "{\"angle_min\": 0,\n \"angle_increment\": 0.1,\n"
                                               " \"range_min\": 0, \"range_max\": 10,\n"
                                               " \"ranges\": [1, 2, true]}") + " --json");
  EXPECT_NE(located.err.find(":4:19: ranges[2]"), std::string::npos) << located.err;
  // A number no double holds (found by fuzz/lines_scan_fuzzer): located, not the JSON
  // library's own exception.
  const auto huge = runCli("lines " + write("bi_lines_huge.json",
                                            "{\"angle_min\": 0, \"angle_increment\": 0.1,\n"
                                            " \"range_min\": 0, \"range_max\": 6.9e317432,\n"
                                            " \"ranges\": [1]}") + " --json");
  EXPECT_EQ(huge.exit_code, 2);
  EXPECT_NE(huge.err.find("bi_lines_huge.json:2:31: a number beyond the range of a double"),
            std::string::npos) << huge.err;
  EXPECT_EQ(runCli("lines /nonexistent.json").exit_code, 2);
  EXPECT_EQ(runCli("lines " + write("bi_lines_ok.json", webScan()) + " --expect sideways").exit_code, 2);
}

TEST(LinesCli, GivenWebOverFlushColumnWhenJsonThenTopEdgeAndContinuationNoBottom) {
  const auto path = write("bi_lines_flush.json", flushScan());
  const auto result = runCli("lines " + path + " --expect girder --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto out = nlohmann::json::parse(result.out);
  const auto& fix = out["fix"];
  ASSERT_TRUE(fix["valid"].get<bool>()) << result.out;
  EXPECT_NEAR(fix["standoff_m"].get<double>(), 4.5, 0.01);
  EXPECT_NEAR(fix["edges"]["top_m"].get<double>(), 2.5, 0.06);
  EXPECT_FALSE(fix["edges"].contains("bottom_m"));
  ASSERT_TRUE(fix.contains("continuation_below"));
  EXPECT_GT(fix["continuation_below"]["length_m"].get<double>(), 5.0);
  EXPECT_NEAR(fix["continuation_below"]["rho_m"].get<double>(), 4.5, 0.01);
}

}  // namespace
