// `bridgeinspect surfaces` and `bridgeinspect validate`, end to end.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/run_command.hpp"

namespace {

using bi::test::runCli;
using ::testing::HasSubstr;

std::string example(const std::string& name) {
  return std::string(BI_SOURCE_DIR) + "/examples/" + name;
}
std::string bad(const std::string& name) {
  return std::string(BI_SOURCE_DIR) + "/tests/bridge/bad/" + name;
}

TEST(CliSurfaces, JsonListsElevenSurfacesAToKOnThePaperBridge) {
  const auto result = runCli("surfaces " + example("paper-five-span.yaml") + " --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto json = nlohmann::json::parse(result.out);
  const auto& surfaces = json.at("surfaces");
  ASSERT_EQ(surfaces.size(), 11u);
  const std::string ids = "ABCDEFGHIJK";
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    const auto& s = surfaces[k];
    EXPECT_EQ(s.at("id"), std::string(1, ids[k]));
    EXPECT_EQ(s.at("kind"), k % 2 == 0 ? "column" : "girder");
    EXPECT_EQ(s.at("face"), "right");
    ASSERT_EQ(s.at("polygon").size(), 4u);
    EXPECT_EQ(s.at("polygon")[0].size(), 3u);
    ASSERT_EQ(s.at("nodes").size(), 2u);
    EXPECT_EQ(s.at("nodes")[0].at("id"), static_cast<int>(k) + 1);
    EXPECT_EQ(s.at("nodes")[1].at("position").size(), 3u);
    // Node at the standoff from the face y = -3.
    EXPECT_NEAR(s.at("nodes")[0].at("position")[1].get<double>(), -7.5, 1e-9);
    const auto& routines = s.at("routines");
    const std::string forward = k % 2 == 0 ? "CU" : "GR";
    const std::string back = k % 2 == 0 ? "CD" : "GL";
    EXPECT_EQ(routines.at(forward).at("from"), static_cast<int>(k) + 1);
    EXPECT_EQ(routines.at(forward).at("to"), static_cast<int>(k) + 12);
    EXPECT_EQ(routines.at(back).at("from"), static_cast<int>(k) + 12);
  }
  EXPECT_EQ(json.at("launch").size(), 3u);
}

TEST(CliSurfaces, TableHasOneRowPerSurface) {
  const auto result = runCli("surfaces " + example("vtti-smart-road.yaml"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("33 surfaces"));
  EXPECT_THAT(result.out, HasSubstr("BOT-C"));
  EXPECT_THAT(result.out, HasSubstr("TOP-I.2"));
  EXPECT_THAT(result.out, HasSubstr("L-F"));
}

TEST(CliSurfaces, PhotoFormJsonToo) {
  const auto result = runCli("surfaces " + example("paper-five-span-photo.yaml") + " --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json.at("surfaces").size(), 11u);
  EXPECT_EQ(json.at("form"), "photo");
}

TEST(CliSurfaces, BadInputExitsTwoWithOneLocatedLine) {
  const auto result = runCli("surfaces " + bad("zero-width.yaml") + " --json");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(result.out.empty());
  EXPECT_THAT(result.err, HasSubstr(bad("zero-width.yaml") +
                                    ":6:38: supports[1].width_m must be > 0 m"));
  const auto missing = runCli("surfaces /no/such.yaml");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("/no/such.yaml: no such file"));
}

TEST(CliValidate, GoodFilesSayOkWithASummary) {
  for (const auto& name : {"paper-five-span.yaml", "paper-five-span-photo.yaml",
                           "vtti-smart-road.yaml", "two-span-curve.yaml"}) {
    const auto result = runCli("validate " + example(name));
    EXPECT_EQ(result.exit_code, 0) << name << ": " << result.err;
    EXPECT_THAT(result.out, HasSubstr(": ok: "));
  }
  const auto paper = runCli("validate " + example("paper-five-span.yaml"));
  EXPECT_THAT(paper.out, HasSubstr("6 supports (6 columns), 5 spans"));
  EXPECT_THAT(paper.out, HasSubstr("11 surfaces (5 girder, 6 column, 0 bottom, 0 top)"));
}

TEST(CliValidate, BadFilesExitTwoWithTheMessage) {
  for (const auto& [file, message] : std::vector<std::pair<std::string, std::string>>{
           {"unknown-key-typo.yaml", ":8:1: unknown key 'grilder'; did you mean 'girder'?"},
           {"syntax-error.yaml", ":6:67: YAML syntax error"},
           {"empty.yaml", ":1:1: file is empty"},
           {"photo-not-simple.yaml", ":11:32: surfaces[1].polygon_px is not a simple polygon"},
           {"overlapping-columns.yaml", ":6:5: supports[1] (x 0.5 m to 2.5 m) overlaps"},
           {"spans-mismatch.yaml", ":13:15: spans_m[1] = 45 m does not match"}}) {
    const auto result = runCli("validate " + bad(file));
    EXPECT_EQ(result.exit_code, 2) << file;
    EXPECT_THAT(result.err, HasSubstr(bad(file) + message));
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  }
}

TEST(CliValidate, JsonReportsTheErrorFields) {
  const auto result = runCli("validate " + bad("nan-dimension.yaml") + " --json");
  EXPECT_EQ(result.exit_code, 2);
  const auto json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json.at("ok"), false);
  EXPECT_EQ(json.at("error").at("line"), 10);
  EXPECT_EQ(json.at("error").at("field"), "girder.bottom_width_m");
  const auto good = runCli("validate " + example("two-span-curve.yaml") + " --json");
  EXPECT_EQ(good.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(good.out).at("ok"), true);
}

TEST(CliHelp, SurfacesAndValidateExplainThemselves) {
  for (const auto& command : {"surfaces", "validate"}) {
    const auto result = runCli(std::string(command) + " --help");
    EXPECT_EQ(result.exit_code, 0);
    EXPECT_THAT(result.out, HasSubstr("Exit codes"));
    EXPECT_THAT(result.out, HasSubstr("docs/bridge-format.md"));
  }
}

}  // namespace
