// The girder web's lower edge is optional (GR/GL hold the standoff and the top edge): ground
// or a branch just past it hides that edge only, not the whole fix, as long as the top edge is
// seen beside the scanner and the horizontal scan confirms the web. Never a fix from a line
// that could be something else (a column behind ending at the soffit, a lone vertical line).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "perception/perception.hpp"
#include "scenes.hpp"

namespace {

using bi::perception::FixStatus;
using bi::perception::Perception;
using bi::perception::SurfaceKind;
using bi::test::Clutter;
using bi::test::render;
using bi::test::Wall;

// The default girder (web 4.5 m away, top 2 m above, lower edge 1.5 m below) with a branch
// in front of the web right past its lower edge: the rays that would show the edge hit it.
bi::test::GirderScene girderWithBranchBelowEdge() {
  std::mt19937_64 rng(31);
  auto scene = bi::test::makeGirderScene({}, Clutter{}, rng);
  scene.vertical.push_back({{3.7, -1.30}, {3.9, -1.50}});
  return scene;
}

TEST(HiddenEdge, GivenBranchPastTheWebLowerEdgeWhenStepThenFixWithoutBottomEdge) {
  const auto scene = girderWithBranchBelowEdge();
  Perception perception;
  const auto& r = perception.process(render(scene.horizontal, 720, 32),
                                     render(scene.vertical, 720, 33), SurfaceKind::kGirder);
  ASSERT_TRUE(r.fix.valid) << bi::perception::toString(r.fix.status);
  EXPECT_NEAR(r.fix.standoff_m, 4.5, 0.01);
  ASSERT_TRUE(r.fix.top.valid);
  EXPECT_NEAR(r.fix.top.offset_m, 2.0, 0.05);
  EXPECT_FALSE(r.fix.bottom.valid);  // hidden by the branch: unknown, not guessed
  EXPECT_FALSE(r.fix.continuation_below.seen);
  EXPECT_FALSE(r.cues.column_below.detected);
  EXPECT_FALSE(r.cues.surface_end_bottom.detected);
}

TEST(HiddenEdge, GivenWebBrokenByABranchAndLowerEdgeHiddenWhenStepThenOneSurface) {
  // A branch in front of the web's middle splits its line; the lower piece is the web too,
  // not a column below it.
  auto scene = girderWithBranchBelowEdge();
  scene.vertical.push_back({{3.0, 0.05}, {3.0, 0.35}});
  Perception perception;
  const auto& r = perception.process(render(scene.horizontal, 720, 34),
                                     render(scene.vertical, 1000, 35), SurfaceKind::kGirder);
  ASSERT_TRUE(r.fix.valid) << bi::perception::toString(r.fix.status);
  EXPECT_NEAR(r.fix.standoff_m, 4.5, 0.01);
  EXPECT_NEAR(r.fix.top.offset_m, 2.0, 0.05);
  EXPECT_FALSE(r.fix.bottom.valid);
  EXPECT_FALSE(r.cues.column_below.detected);
}

TEST(HiddenEdge, GivenHiddenLowerEdgeAndNoWebInTheHorizontalScanThenAmbiguous) {
  // Both scans processed and the horizontal one sees no web: a line with a hidden end could
  // be any tall wall. The vertical scan alone (the `lines` command) still gives the fix.
  const auto scene = girderWithBranchBelowEdge();
  Perception perception;
  const auto& r = perception.process(render({}, 720, 36), render(scene.vertical, 720, 37),
                                     SurfaceKind::kGirder);
  EXPECT_FALSE(r.fix.valid);
  EXPECT_EQ(r.fix.status, FixStatus::kAmbiguous);
  const auto& single = perception.processSingle(render(scene.vertical, 720, 37), SurfaceKind::kGirder);
  ASSERT_TRUE(single.fix.valid) << bi::perception::toString(single.fix.status);
  EXPECT_NEAR(single.fix.top.offset_m, 2.0, 0.05);
  EXPECT_FALSE(single.fix.bottom.valid);
}

TEST(HiddenEdge, GivenLineEndingBelowTheScannerWithHiddenStartThenNoFix) {
  // A column face (behind the web, which is out of view here) ending at the soffit 1.5 m
  // below the drone, its foot hidden by a branch: its upper end is no web top.
  std::vector<Wall> vertical{{{5.1, -5.5}, {5.1, -1.5}}, {{5.1, -1.5}, {9.0, -1.5}},
                             {{4.4, -4.80}, {4.5, -5.05}}};
  std::vector<Wall> horizontal{{{5.1, -30.0}, {5.1, 30.0}}};
  Perception perception;
  const auto& r = perception.process(render(horizontal, 720, 38), render(vertical, 1000, 39),
                                     SurfaceKind::kGirder);
  EXPECT_FALSE(r.fix.valid);
  ASSERT_EQ(r.vertical.lines.count, 1);  // the premise: one line, upper end seen, foot hidden
  EXPECT_TRUE(r.vertical.lines.lines[0].end_edge_seen);
  EXPECT_FALSE(r.vertical.lines.lines[0].start_edge_seen);
}

TEST(HiddenEdge, GivenDropoutsUpToTheOverhangCornerWhenStepThenTopEdgeAtTheCorner) {
  // The web's upper 0.4 m returns nothing (dropouts), then the overhang's underside: the web
  // may go on through the silence, so the edge is the corner, not the middle of the silence.
  std::mt19937_64 rng(41);
  const auto scene = bi::test::makeGirderScene({}, Clutter{}, rng);  // web top 2 m above
  auto vertical = render(scene.vertical, 500, 42);
  int silenced = 0;
  for (std::size_t i = 0; i < vertical.ranges.size(); ++i) {
    const double angle = vertical.angle_min + static_cast<double>(i) * vertical.angle_increment;
    const double z = 4.5 * std::tan(angle);
    if (std::cos(angle) > 0.0 && z > 1.6 && z < 2.0) {
      vertical.ranges[i] = std::numeric_limits<float>::quiet_NaN();
      ++silenced;
    }
  }
  ASSERT_GE(silenced, 4);
  ASSERT_LE(silenced, 8);  // a dropout run, not the surface's end
  Perception perception;
  const auto& r = perception.process(render(scene.horizontal, 720, 43), vertical, SurfaceKind::kGirder);
  ASSERT_TRUE(r.fix.valid) << bi::perception::toString(r.fix.status);
  ASSERT_TRUE(r.fix.top.valid);
  EXPECT_NEAR(r.fix.top.offset_m, 2.0, 0.05);
}

}  // namespace
