// The bridge generator: every seed gives a description the format accepts, the same one each
// time, and together the seeds cover the format (docs/bridge-format.md, "Generated bridges").

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "bridge/generate.hpp"
#include "bridge/load.hpp"
#include "cli/run_command.hpp"

namespace {

using bi::bridge::generateBridge;
using bi::bridge::LoadedBridge;
using bi::bridge::Model;
using bi::bridge::parseBridge;
using bi::bridge::SupportKind;

LoadedBridge load(std::uint64_t seed) {
  const auto generated = generateBridge(seed);
  return parseBridge(generated.yaml, generated.name + ".yaml");
}

double shallowestDepth(const Model& m) {
  double d = *std::min_element(m.girder.depth_at_supports_m.begin(), m.girder.depth_at_supports_m.end());
  if (m.girder.mid_span_depth_m) d = std::min(d, *m.girder.mid_span_depth_m);
  return d;
}

TEST(Generate, TheSameSeedGivesTheSameFileAndOtherSeedsOthers) {
  EXPECT_EQ(generateBridge(42).yaml, generateBridge(42).yaml);
  EXPECT_EQ(generateBridge(42).name, "gen-42");
  std::set<std::string> files;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) files.insert(generateBridge(seed).yaml);
  EXPECT_EQ(files.size(), 50u);
}

// Every generated file validates: generateBridge parses its own text with parseBridge, as a
// user's `validate` would, and throws naming the seed when the format refuses it.
TEST(Generate, TenThousandSeedsAllValidate) {
#ifdef BI_SANITIZED_BUILD
  constexpr std::uint64_t kSeeds = 1000;  // the optimised build runs all 10,000
#else
  constexpr std::uint64_t kSeeds = 10000;
#endif
  std::uint64_t failures = 0;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    try {
      // generateBridge parses what it wrote and throws if the format refuses it.
      (void)generateBridge(seed);
    } catch (const std::exception& error) {
      if (++failures <= 5) ADD_FAILURE() << "seed " << seed << ": " << error.what();
    }
  }
  EXPECT_EQ(failures, 0u);
}

// Each drawn quantity stays inside the documented distribution, read back from the parsed
// model (not from the generator's own numbers).
TEST(Generate, EveryBridgeStaysInsideTheDocumentedRanges) {
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto bridge = load(seed);
    ASSERT_TRUE(bridge.model);
    const Model& m = *bridge.model;
    ASSERT_GE(m.spanCount(), 1u);
    ASSERT_LE(m.spanCount(), 9u);
    for (std::size_t s = 0; s < m.spanCount(); ++s) {
      EXPECT_GE(m.spanLength(s), 20.0);
      EXPECT_LE(m.spanLength(s), 120.0);
    }
    for (std::size_t i = 0; i < m.supports.size(); ++i) {
      const auto& s = m.supports[i];
      if (s.kind == SupportKind::Abutment) {
        EXPECT_TRUE(i == 0 || i + 1 == m.supports.size()) << "an abutment between the ends";
        continue;
      }
      EXPECT_GE(s.width_m, 1.5);
      EXPECT_LE(s.width_m, 5.0);
      EXPECT_GE(s.depth_m, 3.0);
      EXPECT_LE(s.depth_m, 9.0);
      const double height = m.girderBottomZ(s.x_m) - m.groundZ(s.x_m);
      EXPECT_GE(height, 6.0 - 0.01);
      EXPECT_LE(height, 60.0 + 0.01);
    }
    EXPECT_GE(shallowestDepth(m), 1.8);
    const double deepest = *std::max_element(m.girder.depth_at_supports_m.begin(),
                                             m.girder.depth_at_supports_m.end());
    EXPECT_LE(deepest, 2.2 * shallowestDepth(m) + 1e-9);
    EXPECT_LE(shallowestDepth(m), 5.0);
    EXPECT_GE(m.girder.bottom_width_m, 3.0);
    EXPECT_LE(m.girder.bottom_width_m, 8.0);
    EXPECT_LE(m.girder.web_inclination_rad, 20.0 * std::acos(-1.0) / 180.0 + 1e-12);
    const double overhang = 0.5 * m.girder.deck_width_m - m.webTopHalfWidth();
    EXPECT_GE(overhang, -1e-9);
    EXPECT_LE(overhang, 5.0 + 0.05 + 1e-9);  // rounded up to the next 0.1 m of deck width
    EXPECT_LE(std::abs(m.profile.grade), 0.06 + 1e-12);
    if (m.profile.curve) {
      EXPECT_LE(std::abs(m.profile.curve->end_grade), 0.06 + 1e-12);
    }
    for (const double s : {m.inspection.standoff.girder_m, m.inspection.standoff.column_m,
                           m.inspection.standoff.bottom_m, m.inspection.standoff.top_m}) {
      EXPECT_GE(s, 3.5);
      EXPECT_LE(s, 6.0);
    }
    EXPECT_TRUE(m.inspection.left || m.inspection.right || m.inspection.bottom || m.inspection.top);
    // The launch point: on the ground, beside the bridge (not under its deck).
    ASSERT_TRUE(bridge.launch);
    EXPECT_NEAR(bridge.launch->z(), m.groundZ(bridge.launch->x()), 0.011);
    EXPECT_GT(std::abs(bridge.launch->y()), 0.5 * m.girder.deck_width_m + 2.9);
    if (m.inspection.bottom) {
      // Room under every inspected soffit for its sweep and the planner's hop clearance.
      for (double x = m.girderStartX(); x <= m.girderEndX(); x += 1.0) {
        EXPECT_GE(m.girderBottomZ(x) - m.groundZ(x), m.inspection.standoff.bottom_m + 3.49) << x;
      }
    }
  }
}

// Over a few hundred seeds every kind the format offers appears.
TEST(Generate, TheSeedsCoverTheFormat) {
  std::set<std::string> seen;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    const auto generated = generateBridge(seed);
    const auto bridge = parseBridge(generated.yaml, generated.name + ".yaml");
    const Model& m = *bridge.model;
    seen.insert("spans " + std::to_string(m.spanCount()));
    seen.insert(m.supports.front().kind == SupportKind::Abutment ? "abutment end" : "column end");
    seen.insert(m.girder.mid_span_depth_m || m.girder.depth_at_supports_m.front() !=
                                                 m.girder.depth_at_supports_m.back()
                    ? "haunched"
                    : "constant depth");
    if (m.girder.web_inclination_rad > 0.0) seen.insert("leaning webs");
    if (0.5 * m.girder.deck_width_m - m.webTopHalfWidth() > 0.5) seen.insert("overhang");
    if (m.profile.curve) seen.insert("vertical curve");
    for (const char* kind : {"flat", "sloping", "valley", "river dip"}) {
      if (generated.yaml.find(std::string("terrain: ") + kind) != std::string::npos) seen.insert(kind);
    }
    if (m.inspection.left) seen.insert("left");
    if (m.inspection.right) seen.insert("right");
    if (m.inspection.bottom) seen.insert("bottom");
    if (m.inspection.top) seen.insert("top");
    if (m.inspection.left && m.inspection.right && !m.inspection.bottom) seen.insert("two sides, no soffit");
  }
  for (const char* wanted :
       {"spans 1", "spans 5", "spans 9", "abutment end", "column end", "haunched", "constant depth",
        "leaning webs", "overhang", "vertical curve", "flat", "sloping", "valley", "river dip",
        "left", "right", "bottom", "top", "two sides, no soffit"}) {
    EXPECT_TRUE(seen.count(wanted)) << "no generated bridge had: " << wanted;
  }
}

TEST(CliGenerate, WritesTheSameFileToStdoutAndToOutAndItValidates) {
  const auto printed = bi::test::runCli("generate --seed 17");
  ASSERT_EQ(printed.exit_code, 0) << printed.err;
  EXPECT_EQ(printed.out, generateBridge(17).yaml);
  const std::string path = ::testing::TempDir() + "generate-test/gen-17.yaml";
  const auto written = bi::test::runCli("generate --seed 17 --out " + path);
  ASSERT_EQ(written.exit_code, 0) << written.err;
  EXPECT_EQ(bi::test::readWholeFile(path), printed.out);
  const auto validated = bi::test::runCli("validate " + path);
  EXPECT_EQ(validated.exit_code, 0) << validated.err;
  std::remove(path.c_str());
}

TEST(CliGenerate, ASeedIsRequiredAndMustBeANumber) {
  EXPECT_EQ(bi::test::runCli("generate").exit_code, 2);
  EXPECT_EQ(bi::test::runCli("generate --seed many").exit_code, 2);
  EXPECT_EQ(bi::test::runCli("generate --seed -3").exit_code, 2);
}

}  // namespace
