// The model's geometric queries: haunches, deck profile, terrain, columns.

#include <gtest/gtest.h>

#include "bridge/model.hpp"
#include "bridge/test_support.hpp"

namespace {

using bi::bridge::Model;
using bi::bridge::parseBridge;
using bi::test::loadExample;

Model modelOf(const std::string& text) { return *parseBridge(text, "inline.yaml").model; }

TEST(Model, PaperFiveSpanIsAConstantDepthLevelBox) {
  const auto bridge = loadExample("paper-five-span.yaml");
  ASSERT_TRUE(bridge.model.has_value());
  const Model& m = *bridge.model;
  EXPECT_EQ(m.supports.size(), 6u);
  EXPECT_EQ(m.columnCount(), 6u);
  EXPECT_EQ(m.spanCount(), 5u);
  for (const double x : {-1.5, 0.0, 22.5, 112.0, 226.5}) {
    EXPECT_DOUBLE_EQ(m.girderTopZ(x), 20.0);
    EXPECT_DOUBLE_EQ(m.girderDepth(x), 4.0);
    EXPECT_DOUBLE_EQ(m.girderBottomZ(x), 16.0);
    EXPECT_DOUBLE_EQ(m.groundZ(x), 0.0);
  }
  EXPECT_DOUBLE_EQ(m.girderStartX(), -1.5);
  EXPECT_DOUBLE_EQ(m.girderEndX(), 226.5);
  ASSERT_TRUE(m.launch.has_value());
  EXPECT_DOUBLE_EQ(m.launch->x(), 225.0);
}

TEST(Model, ParabolicHaunchDepthsAtSupportsQuarterAndMidSpan) {
  const Model m = *loadExample("vtti-smart-road.yaml").model;
  // Over the piers 7.5 m, mid-span and abutments 3.5 m (the file's values).
  EXPECT_DOUBLE_EQ(m.girderDepth(98.0), 7.5);
  EXPECT_DOUBLE_EQ(m.girderDepth(235.0), 7.5);
  EXPECT_DOUBLE_EQ(m.girderDepth(0.0), 3.5);
  EXPECT_DOUBLE_EQ(m.girderDepth(609.0), 3.5);
  EXPECT_NEAR(m.girderDepth(0.5 * (98.0 + 235.0)), 3.5, 1e-12);
  // Parabola with a horizontal tangent at mid-span: a quarter span from the pier the depth is
  // 3.5 + 4 * (1/2)^2 = 4.5 m.
  EXPECT_NEAR(m.girderDepth(98.0 + 0.25 * 137.0), 4.5, 1e-12);
  EXPECT_NEAR(m.girderDepth(235.0 - 0.25 * 137.0), 4.5, 1e-12);
  // The soffit follows: deck top minus depth.
  EXPECT_NEAR(m.girderBottomZ(98.0), 60.0 + 0.98 - 7.5, 1e-9);
}

TEST(Model, LinearHaunchAndHaunchWithoutMidSpanDepth) {
  const std::string supports =
      "supports:\n"
      "  - {x_m: 0, width_m: 2, depth_m: 5, ground_z_m: 0}\n"
      "  - {x_m: 100, width_m: 2, depth_m: 5, ground_z_m: 0}\n"
      "profile: {start_z_m: 30}\n";
  const Model linear = modelOf(supports +
                               "girder: {depth_at_supports_m: [6, 6], mid_span_depth_m: 3, "
                               "haunch: linear, bottom_width_m: 5}\n");
  EXPECT_NEAR(linear.girderDepth(25.0), 4.5, 1e-12);
  EXPECT_NEAR(linear.girderDepth(50.0), 3.0, 1e-12);
  EXPECT_NEAR(linear.girderDepth(90.0), 5.4, 1e-12);
  const Model tapered = modelOf(supports +
                                "girder: {depth_at_supports_m: [3, 6], haunch: parabolic, "
                                "bottom_width_m: 5}\n");
  EXPECT_NEAR(tapered.girderDepth(0.0), 3.0, 1e-12);
  EXPECT_NEAR(tapered.girderDepth(50.0), 3.0 + 3.0 * 0.25, 1e-12);
  EXPECT_NEAR(tapered.girderDepth(100.0), 6.0, 1e-12);
  const Model straight = modelOf(supports +
                                 "girder: {depth_at_supports_m: [3, 6], bottom_width_m: 5}\n");
  EXPECT_NEAR(straight.girderDepth(50.0), 4.5, 1e-12);
}

TEST(Model, GradeAndCrestVerticalCurveElevations) {
  const Model m = *loadExample("two-span-curve.yaml").model;
  // +3 % up to x = 20, a 60 m curve to -2 %, then -2 %.
  EXPECT_NEAR(m.deckTopZ(0.0), 12.0, 1e-12);
  EXPECT_NEAR(m.deckTopZ(20.0), 12.6, 1e-12);
  EXPECT_NEAR(m.deckTopZ(-2.0), 12.0 - 0.06, 1e-12);
  // End of curve: 12.6 + 0.03 * 60 - 0.05 * 60^2 / (2 * 60) = 12.9.
  EXPECT_NEAR(m.deckTopZ(80.0), 12.9, 1e-12);
  EXPECT_NEAR(m.deckTopZ(100.0), 12.5, 1e-12);
  // The crest, where the grade passes through zero: 36 m into the curve.
  EXPECT_NEAR(m.deckTopZ(56.0), 12.6 + 0.03 * 36.0 - 0.05 * 36.0 * 36.0 / 120.0, 1e-12);
  EXPECT_GT(m.deckTopZ(56.0), m.deckTopZ(55.0));
  EXPECT_GT(m.deckTopZ(56.0), m.deckTopZ(57.0));
  // The grade is continuous at both ends of the curve (no kink).
  const double h = 1e-4;
  for (const double x : {20.0, 80.0}) {
    const double before = (m.deckTopZ(x) - m.deckTopZ(x - h)) / h;
    const double after = (m.deckTopZ(x + h) - m.deckTopZ(x)) / h;
    EXPECT_NEAR(before, after, 1e-3) << "at x = " << x;
  }
}

TEST(Model, TerrainInterpolatesAndFillsMissingSupportGround) {
  const Model m = *loadExample("two-span-curve.yaml").model;
  EXPECT_NEAR(m.groundZ(50.0), 0.0, 1e-12);
  EXPECT_NEAR(m.groundZ(15.0), 8.0 - 8.0 * 35.0 / 70.0, 1e-12);
  EXPECT_NEAR(m.groundZ(-500.0), 8.0, 1e-12);  // held beyond the ends
  EXPECT_NEAR(m.groundZ(500.0), 9.0, 1e-12);
  EXPECT_NEAR(m.supports[1].ground_z_m, 0.0, 1e-12);  // from the terrain
  EXPECT_NEAR(m.supports[0].ground_z_m, 8.0, 1e-12);  // given
}

TEST(Model, ColumnBoxesReachFromTheGroundIntoTheGirder) {
  const Model m = *loadExample("vtti-smart-road.yaml").model;
  for (std::size_t i = 1; i + 1 < m.supports.size(); ++i) {
    const auto box = m.columnBox(i);
    EXPECT_NEAR(box.min.z(), m.supports[i].ground_z_m, 1e-12);
    EXPECT_GT(box.max.z(), m.girderBottomZ(m.supports[i].x_m));
    EXPECT_LT(box.max.z(), m.deckUndersideZ(m.supports[i].x_m));
    EXPECT_NEAR(box.extent().x(), 4.0, 1e-12);
    EXPECT_NEAR(box.extent().y(), 8.0, 1e-12);
  }
  // The tallest pier is about 53 m, as the paper says of the real bridge.
  double tallest = 0.0;
  for (std::size_t i = 0; i < m.supports.size(); ++i) {
    tallest = std::max(tallest, m.girderBottomZ(m.supports[i].x_m) - m.supports[i].ground_z_m);
  }
  EXPECT_NEAR(tallest, 53.0, 0.5);
  // 609 m between the abutments' centre lines.
  EXPECT_DOUBLE_EQ(m.supports.back().x_m - m.supports.front().x_m, 609.0);
}

TEST(Model, InclinedWebsKeepTheTopWidthAndNarrowTheSoffitWhereDeep) {
  const Model m = *loadExample("vtti-smart-road.yaml").model;
  const double tan10 = std::tan(bi::geometry::degToRad(10.0));
  EXPECT_NEAR(m.webTopHalfWidth(), 3.25 + (3.5 - 0.3) * tan10, 1e-12);
  EXPECT_NEAR(m.bottomHalfWidth(303.5), 3.25, 1e-9);  // mid-span: the shallowest section
  EXPECT_NEAR(m.bottomHalfWidth(235.0), m.webTopHalfWidth() - (7.5 - 0.3) * tan10, 1e-9);
}

TEST(Model, BoundsCoverTheStructure) {
  const Model m = *loadExample("paper-five-span.yaml").model;
  const auto box = m.bounds();
  EXPECT_NEAR(box.min.x(), -1.5, 1e-12);
  EXPECT_NEAR(box.max.x(), 226.5, 1e-12);
  EXPECT_NEAR(box.min.y(), -3.0, 1e-12);
  EXPECT_NEAR(box.max.z(), 20.0, 1e-12);
  EXPECT_NEAR(box.min.z(), 0.0, 1e-12);
}

}  // namespace
