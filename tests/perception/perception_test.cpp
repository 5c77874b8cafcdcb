#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/input_error.hpp"
#include "perception/perception.hpp"
#include "scenes.hpp"

namespace {

using bi::geometry::degToRad;
using bi::perception::FixStatus;
using bi::perception::Perception;
using bi::perception::SurfaceKind;
using bi::test::Clutter;
using bi::test::render;
using bi::test::Wall;

TEST(Perception, GivenGirderBesideWhenStepThenStandoffHeadingAndTopEdge) {
  std::mt19937_64 rng(1);
  bi::test::GirderTruth truth;
  truth.heading_rad = degToRad(4.0);
  const auto scene = bi::test::makeGirderScene(truth, Clutter{}, rng);
  Perception perception;
  const auto& result = perception.process(render(scene.horizontal, 720, 2),
                                          render(scene.vertical, 720, 3), SurfaceKind::kGirder);
  const auto& fix = result.fix;
  ASSERT_TRUE(fix.valid) << bi::perception::toString(fix.status);
  EXPECT_EQ(fix.primary, bi::perception::ScanRole::kVertical);
  EXPECT_TRUE(fix.secondary_seen);
  EXPECT_NEAR(fix.standoff_m, 4.5, 0.01);
  ASSERT_TRUE(fix.heading_valid);
  EXPECT_NEAR(fix.heading_error_rad, truth.heading_rad, degToRad(0.2));
  ASSERT_TRUE(fix.top.valid);
  EXPECT_NEAR(fix.top.offset_m, truth.top_m, 0.05);
  ASSERT_TRUE(fix.bottom.valid);
  EXPECT_NEAR(fix.bottom.offset_m, truth.bottom_m, 0.05);
  EXPECT_FALSE(fix.left.valid);  // the web runs beyond the region on both sides
  EXPECT_FALSE(result.cues.column_below.detected);
}

TEST(Perception, GivenColumnInFrontWhenStepThenSideEdgesAndCentre) {
  std::mt19937_64 rng(4);
  bi::test::ColumnTruth truth;
  truth.centre_m = 0.4;
  truth.heading_rad = degToRad(-3.0);
  const auto scene = bi::test::makeColumnScene(truth, Clutter{}, rng);
  Perception perception;
  const auto& fix = perception.process(render(scene.horizontal, 1000, 5),
                                       render(scene.vertical, 1000, 6), SurfaceKind::kColumn)
                        .fix;
  ASSERT_TRUE(fix.valid) << bi::perception::toString(fix.status);
  EXPECT_EQ(fix.primary, bi::perception::ScanRole::kHorizontal);
  EXPECT_NEAR(fix.standoff_m, 4.5, 0.01);
  EXPECT_NEAR(fix.heading_error_rad, truth.heading_rad, degToRad(0.5));
  ASSERT_TRUE(fix.left.valid && fix.right.valid && fix.centre.valid);
  EXPECT_NEAR(fix.left.offset_m, 1.4, 0.05);
  EXPECT_NEAR(fix.right.offset_m, -0.6, 0.05);
  EXPECT_NEAR(fix.centre.offset_m, 0.4, 0.05);
}

TEST(Perception, GivenSoffitAboveWhenBottomThenDistanceUpAndWebEdges) {
  std::vector<Wall> vertical;
  bi::test::addBox(vertical, -2.0, 3.0, 4.0, 6.0);  // box girder above: soffit at z = 3
  Perception perception;
  const auto& result =
      perception.process(render({}, 360, 7), render(vertical, 720, 8), SurfaceKind::kBottom);
  const auto& fix = result.fix;
  ASSERT_TRUE(fix.valid) << bi::perception::toString(fix.status);
  EXPECT_NEAR(fix.standoff_m, 3.0, 0.01);
  EXPECT_NEAR(fix.heading_error_rad, 0.0, degToRad(0.3));
  ASSERT_TRUE(fix.top.valid && fix.bottom.valid);
  EXPECT_NEAR(fix.top.offset_m, 4.0, 0.06);      // +x end: the far web
  EXPECT_NEAR(fix.bottom.offset_m, -2.0, 0.06);  // −x end
  EXPECT_TRUE(result.cues.soffit_above.detected);
  EXPECT_NEAR(result.cues.soffit_above.value, 3.0, 0.05);
}

TEST(Perception, GivenDeckBelowWhenTopThenHeightAndDeckEdges) {
  std::vector<Wall> vertical;
  bi::test::addBox(vertical, -3.0, -3.25, 3.5, -2.5);  // deck 2.5 m below, 6.5 m wide
  vertical.push_back({{-50.0, -30.0}, {50.0, -30.0}});
  Perception perception;
  const auto& result =
      perception.process(render({}, 360, 9), render(vertical, 720, 10), SurfaceKind::kTop);
  ASSERT_TRUE(result.fix.valid) << bi::perception::toString(result.fix.status);
  EXPECT_NEAR(result.fix.standoff_m, 2.5, 0.01);
  ASSERT_TRUE(result.fix.top.valid && result.fix.bottom.valid);
  EXPECT_NEAR(result.fix.top.offset_m, 3.5, 0.06);
  EXPECT_NEAR(result.fix.bottom.offset_m, -3.0, 0.06);
  EXPECT_TRUE(result.cues.deck_below.detected);
  EXPECT_FALSE(result.cues.ground_near.detected);
}

TEST(Perception, GivenTwoSimilarWebsSideBySideWhenStepThenAmbiguousAndInvalid) {
  std::vector<Wall> vertical{{{4.65, -1.5}, {4.65, 2.0}}, {{4.5, -7.5}, {4.5, -4.0}}};
  Perception perception;
  const auto& fix =
      perception.process(render({}, 360, 11), render(vertical, 720, 12), SurfaceKind::kGirder).fix;
  EXPECT_FALSE(fix.valid);
  EXPECT_EQ(fix.status, FixStatus::kAmbiguous);
}

// VTTI's piers are 8 m across under a soffit the leaning webs narrow to 5.2 m at the haunch:
// in the vertical scan the pier's face stands 0.7 m proud of the web's foot and ends where
// the web begins. That is the web with a column below, not two rival webs.
bi::perception::PerceptionConfig deepWebConfig() {
  auto config = bi::perception::defaultPerceptionConfig();
  auto& girder = config.expectation(SurfaceKind::kGirder);
  girder.min_extent_m = 3.0;
  girder.max_extent_m = 8.0;
  return config;
}

TEST(Perception, GivenAPierProudOfALeaningWebsFootWhenStepThenTheWebAndAColumnBelow) {
  const std::vector<Wall> vertical{{{5.11, -3.52}, {3.92, 3.24}},    // the web, leaning 10°
                                   {{3.73, -11.0}, {3.73, -3.59}}};  // the pier's face
  for (std::uint64_t seed = 40; seed < 45; ++seed) {
    Perception perception(deepWebConfig());
    const auto& r = perception.process(render({}, 360, seed), render(vertical, 720, seed + 100),
                                       SurfaceKind::kGirder);
    ASSERT_TRUE(r.fix.valid) << toString(r.fix.status) << " seed " << seed;
    EXPECT_NEAR(r.fix.standoff_m, 4.42, 0.05) << seed;  // the web's, not the pier's 3.73 m
    EXPECT_TRUE(r.fix.top.valid) << seed;
    EXPECT_TRUE(r.cues.column_below.detected) << seed;
    EXPECT_NEAR(r.cues.column_below.value, 3.73, 0.05) << seed;
  }
}

TEST(Perception, GivenAWebLikeFaceWellBelowTheWebWhenStepThenStillAmbiguous) {
  // The same two lines with 1.5 m between them: nothing says which one is the girder.
  const std::vector<Wall> vertical{{{5.11, -3.52}, {3.92, 3.24}}, {{3.73, -11.0}, {3.73, -5.0}}};
  Perception perception(deepWebConfig());
  const auto& fix = perception.process(render({}, 360, 46), render(vertical, 720, 146),
                                       SurfaceKind::kGirder).fix;
  EXPECT_FALSE(fix.valid);
  EXPECT_EQ(fix.status, FixStatus::kAmbiguous);
}

TEST(Perception, GivenWrongShapeWhenStepThenNoSurface) {
  // A wall far taller than a girder web is not the web.
  std::vector<Wall> vertical{{{4.5, -8.0}, {4.5, 8.0}}};
  Perception perception;
  const auto& fix =
      perception.process(render({}, 360, 13), render(vertical, 720, 14), SurfaceKind::kGirder).fix;
  EXPECT_FALSE(fix.valid);
  EXPECT_EQ(fix.status, FixStatus::kNoSurface);
  const auto& empty = perception.process(bi::msg::LaserScan{}, bi::msg::LaserScan{},
                                         SurfaceKind::kColumn);
  EXPECT_FALSE(empty.fix.valid);
  EXPECT_EQ(empty.fix.status, FixStatus::kNoPoints);
}

TEST(Perception, GivenClimbingColumnWhenGirderEntersHorizontalPlaneThenCue) {
  std::mt19937_64 rng(15);
  const auto column = bi::test::makeColumnScene({}, Clutter{}, rng);
  std::vector<Wall> girder{{{3.5, -30.0}, {3.5, 30.0}}};
  Perception perception;
  for (int i = 0; i < 5; ++i) {
    const auto& r = perception.process(render(column.horizontal, 360, 16 + i),
                                       render(column.vertical, 360, 30 + i), SurfaceKind::kColumn);
    EXPECT_FALSE(r.cues.girder_in_horizontal.detected);
  }
  const auto& r = perception.process(render(girder, 360, 40), render(column.vertical, 360, 41),
                                     SurfaceKind::kColumn);
  EXPECT_TRUE(r.cues.girder_in_horizontal.detected);
  EXPECT_DOUBLE_EQ(r.cues.girder_in_horizontal.confidence, 1.0);  // points and length jumped
  EXPECT_GT(r.cues.girder_in_horizontal.value, 6.0);
}

TEST(Perception, GivenGirderOverColumnWhenFlyingAlongThenColumnBelowCue) {
  std::mt19937_64 rng(17);
  Clutter clutter;
  clutter.column_behind = true;
  clutter.ground = true;
  const auto scene = bi::test::makeGirderScene({}, clutter, rng);
  Perception perception;
  const auto& r = perception.process(render(scene.horizontal, 720, 18),
                                     render(scene.vertical, 720, 19), SurfaceKind::kGirder);
  ASSERT_TRUE(r.fix.valid) << bi::perception::toString(r.fix.status);
  EXPECT_TRUE(r.cues.column_below.detected);
  EXPECT_NEAR(r.cues.column_below.value, 5.1, 0.05);
}

TEST(Perception, GivenGroundCloseBelowWhenStepThenGroundNear) {
  std::vector<Wall> vertical{{{-20.0, -1.2}, {20.0, -1.2}}};
  Perception perception;
  const auto& r =
      perception.process(render({}, 360, 20), render(vertical, 360, 21), SurfaceKind::kGirder);
  EXPECT_TRUE(r.cues.ground_near.detected);
  EXPECT_NEAR(r.cues.ground_near.value, 1.2, 0.03);
  EXPECT_GT(r.cues.ground_near.confidence, 0.9);
}

TEST(Perception, GivenWebEndingBesideWhenStepThenSurfaceEndCue) {
  std::mt19937_64 rng(22);
  const auto scene = bi::test::makeGirderScene({}, Clutter{}, rng);
  std::vector<Wall> horizontal{{{4.5, -20.0}, {4.5, 1.0}}};  // the web ends 1 m to the left
  Perception perception;
  const auto& r = perception.process(render(horizontal, 720, 23), render(scene.vertical, 720, 24),
                                     SurfaceKind::kGirder);
  ASSERT_TRUE(r.fix.valid);
  ASSERT_TRUE(r.fix.left.valid);
  EXPECT_NEAR(r.fix.left.offset_m, 1.0, 0.05);
  EXPECT_TRUE(r.cues.surface_end_left.detected);
  EXPECT_FALSE(r.cues.surface_end_right.detected);
}

TEST(Perception, GivenStaleScanWhenStepThenPreviousLinesReused) {
  std::mt19937_64 rng(25);
  const auto scene = bi::test::makeGirderScene({}, Clutter{}, rng);
  bi::msg::SensorFrame frame;
  frame.horizontal = render(scene.horizontal, 360, 26);
  frame.vertical = render(scene.vertical, 360, 27);
  frame.horizontal_fresh = frame.vertical_fresh = true;
  Perception perception;
  const double first = perception.step(frame, SurfaceKind::kGirder).fix.standoff_m;
  frame.horizontal.ranges.assign(frame.horizontal.ranges.size(), 1.0F);  // would change it
  frame.horizontal_fresh = frame.vertical_fresh = false;
  EXPECT_DOUBLE_EQ(perception.step(frame, SurfaceKind::kGirder).fix.standoff_m, first);
}

TEST(Perception, GivenBadConfigWhenConstructedThenInputError) {
  auto config = bi::perception::defaultPerceptionConfig();
  config.expectation(SurfaceKind::kColumn).primary_search.rho_step_m = std::nan("");
  EXPECT_THROW(Perception{config}, bi::InputError);
  config = bi::perception::defaultPerceptionConfig();
  config.expectation(SurfaceKind::kGirder).min_extent_m = 9.0;
  EXPECT_THROW(Perception{config}, bi::InputError);
}

}  // namespace

namespace {

TEST(Cues, GivenEvenlySpacedBearingsWhenConeThenSameAsVisitingEveryRay) {
  // The cone visits only the rays around it when the bearings are evenly spaced: it must
  // find exactly what a pass over every ray finds, across the seam of a full circle too.
  std::vector<Wall> walls{{{-20.0, -1.7}, {20.0, -1.7}}, {{-20.0, 2.9}, {20.0, 2.9}},
                          {{-3.0, -20.0}, {-3.0, 20.0}}};
  bi::perception::ScanConverter converter(bi::perception::ScanRole::kVertical,
                                          bi::perception::MountPose::vertical());
  bi::perception::CueTracker cues(bi::perception::CueConfig{});
  for (const double angle_min : {-M_PI, -1.0, 0.3}) {
    for (const int rays : {50, 360, 1000}) {
      std::mt19937_64 rng(static_cast<std::uint64_t>(rays));
      bi::test::ScanSpec spec;
      spec.rays = rays;
      spec.angle_min = angle_min;
      spec.fov = angle_min == -M_PI ? 2.0 * M_PI : 4.0;
      const auto scan = bi::test::renderScan(walls, spec, rng);
      bi::perception::ScanPoints points;
      converter.convert(scan, bi::perception::RegionOfInterest{}, points);
      ASSERT_TRUE(std::isfinite(points.bearing_step));
      bi::perception::ScanPoints every = points;
      every.bearing_step = std::nan("");
      for (const double bearing : {-M_PI / 2.0, M_PI / 2.0, M_PI, 0.1}) {
        const auto a = cues.cone(points, bearing, degToRad(15.0));
        const auto b = cues.cone(every, bearing, degToRad(15.0));
        EXPECT_EQ(a.rays, b.rays) << rays << " " << angle_min << " " << bearing;
        EXPECT_EQ(a.count, b.count);
        if (b.count > 0) {
          EXPECT_DOUBLE_EQ(a.median_m, b.median_m);
          EXPECT_DOUBLE_EQ(a.spread_m, b.spread_m);
        }
      }
    }
  }
}

}  // namespace
