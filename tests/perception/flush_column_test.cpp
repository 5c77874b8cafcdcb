// A column whose face is flush with the girder web (examples/paper-five-span.yaml): flying
// along the girder over it, the vertical scan sees one long line, web and column down to the
// ground. The web fix must stay valid (its top edge is still the line's upper end) and the
// "column below" cue must fire; climbing the column, the girder entering the horizontal plane
// continues the column face's line and must still raise the girder cue. Never a wrong fix.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <cstdio>
#include <random>

#include "perception/perception.hpp"
#include "referee.hpp"

namespace {

using bi::geometry::degToRad;
using bi::perception::FixStatus;
using bi::perception::Perception;
using bi::perception::SurfaceKind;
using bi::test::Clutter;
using bi::test::render;
using bi::test::Wall;

// Flush (to within ±2 cm: real columns are rarely exactly flush), ground far enough below that
// the web and column together clearly exceed the web's largest expected height.
Clutter flushClutter(std::mt19937_64& rng, const bi::test::GirderTruth& truth) {
  Clutter clutter = bi::test::randomClutter(rng);
  clutter.column_behind = true;
  clutter.column_setback_m = std::uniform_real_distribution<double>(-0.02, 0.02)(rng);
  const double min_depth = std::max(-truth.bottom_m + 2.5, 7.0 - truth.top_m);
  clutter.ground_depth_m = std::uniform_real_distribution<double>(min_depth, min_depth + 8.0)(rng);
  clutter.second_girder = false;  // its web would stand where the column is
  return clutter;
}

TEST(FlushColumn, GivenSeededFlushScenesWhenFlyingAlongThenWebFixValidAndColumnBelow) {
  std::mt19937_64 rng(777);
  Perception perception;
  bi::test::Tally tally;
  bi::test::Rms standoff_rms, top_rms, heading_rms;
  int column_below = 0;
  int bottom_claimed = 0;
  for (int i = 0; i < 400; ++i) {
    const auto truth = bi::test::randomGirderTruth(rng, {2.5, 8.0, 12.0});
    const Clutter clutter = flushClutter(rng, truth);
    const auto spec = bi::test::randomSpec(rng, i);
    const auto scans = bi::test::renderGirderCase(truth, clutter, spec, rng);
    const bool plain = bi::test::visibility(scans.vertical, scans.target).plain();
    const auto& result = perception.process(scans.horizontal, scans.vertical, SurfaceKind::kGirder);
    const auto& fix = result.fix;
    ++tally.scans;
    tally.plain += plain ? 1 : 0;
    if (!fix.valid) continue;
    ++tally.valid;
    tally.plain_valid += plain ? 1 : 0;
    const std::string why = bi::test::girderFixError(fix, truth, spec, false);
    if (!why.empty()) ADD_FAILURE() << "wrong flush fix in case " << i << ": " << why << "rays " << spec.rays;
    tally.wrong += why.empty() ? 0 : 1;
    bottom_claimed += fix.bottom.valid ? 1 : 0;
    column_below += result.cues.column_below.detected ? 1 : 0;
    if (result.cues.column_below.detected) {
      EXPECT_NEAR(result.cues.column_below.value, truth.standoff_m / std::cos(truth.heading_rad), 0.1)
          << "case " << i;
    }
    standoff_rms.add(fix.standoff_m - truth.standoff_m);
    if (fix.heading_valid) heading_rms.add(fix.heading_error_rad - truth.heading_rad);
    if (fix.top.valid) top_rms.add(fix.top.offset_m - truth.top_m);
  }
  bi::test::report("flush column under the web", tally);
  std::printf("flush: column_below on %d of %d valid fixes; standoff RMS %.2f mm, heading RMS "
              "%.3f deg, top edge RMS %.1f mm (n=%d)\n",
              column_below, tally.valid, 1e3 * standoff_rms.value(),
              bi::geometry::radToDeg(heading_rms.value()), 1e3 * top_rms.value(), top_rms.n);
  EXPECT_EQ(tally.wrong, 0);
  EXPECT_EQ(bottom_claimed, 0);
  // Measured 99.4% (310/312; was 97.8% before a line with a hidden lower end whose returns
  // alone span more than a web counted as a web over a column). The two misses: a 2.5 m piece
  // of vegetation-broken line in front (ambiguous), a 50-ray scan with 30% dropouts and no
  // edge seen.
  EXPECT_GE(tally.plain_valid, 0.98 * tally.plain);
  EXPECT_GT(tally.plain, 250);
  EXPECT_GE(column_below, tally.valid * 98 / 100);
}

TEST(FlushColumn, GivenNoColumnWhenFlyingAlongThenColumnBelowNeverFires) {
  std::mt19937_64 rng(778);
  Perception perception;
  int valid = 0;
  for (int i = 0; i < 200; ++i) {
    const auto truth = bi::test::randomGirderTruth(rng, {2.5, 8.0, 12.0});
    Clutter clutter = bi::test::randomClutter(rng);
    clutter.column_behind = false;
    clutter.second_girder = false;
    const auto spec = bi::test::randomSpec(rng, i);
    const auto scans = bi::test::renderGirderCase(truth, clutter, spec, rng);
    const auto& result = perception.process(scans.horizontal, scans.vertical, SurfaceKind::kGirder);
    EXPECT_FALSE(result.fix.continuation_below.seen) << "case " << i;
    // Without a web fix the cue looks below the drone, where a broken-up web may be.
    if (!result.fix.valid) continue;
    EXPECT_FALSE(result.cues.column_below.detected) << "case " << i;
    ++valid;
    EXPECT_EQ(bi::test::girderFixError(result.fix, truth, spec), "") << "case " << i;
  }
  EXPECT_GT(valid, 150);
}

TEST(FlushColumn, GivenPaperGeometryWhenOverTheColumnThenFixFromTheWebPart) {
  // The paper's bridge: web 4 m, top edge 2.5 m above the drone, column flush to the ground
  // 17.5 m below; the column face 3 cm proud, so that a whole-line fit would be off.
  std::vector<Wall> vertical{{{4.5, -1.5}, {4.5, 2.5}}, {{4.47, -17.5}, {4.47, -1.5}},
                             {{4.47, -1.5}, {4.5, -1.5}}, {{-30.0, -17.5}, {30.0, -17.5}}};
  std::vector<Wall> horizontal{{{4.5, -30.0}, {4.5, 30.0}}};
  Perception perception;
  const auto& r = perception.process(render(horizontal, 720, 1), render(vertical, 1000, 2),
                                     SurfaceKind::kGirder);
  ASSERT_TRUE(r.fix.valid) << bi::perception::toString(r.fix.status);
  EXPECT_NEAR(r.fix.standoff_m, 4.5, 0.01);
  ASSERT_TRUE(r.fix.top.valid);
  EXPECT_NEAR(r.fix.top.offset_m, 2.5, 0.05);
  EXPECT_FALSE(r.fix.bottom.valid);
  ASSERT_TRUE(r.fix.continuation_below.seen);
  EXPECT_GT(r.fix.continuation_below.length_m, 4.0);
  EXPECT_NEAR(r.fix.primary_line.line.rho, 4.5, 0.01);  // the web part, not the column
  EXPECT_TRUE(r.cues.column_below.detected);
  EXPECT_NEAR(r.cues.column_below.value, 4.47, 0.02);
  EXPECT_FALSE(r.cues.surface_end_bottom.detected);
  // The vertical scan alone (the `lines` command) gives the same fix.
  const auto& single = perception.processSingle(render(vertical, 1000, 2), SurfaceKind::kGirder);
  ASSERT_TRUE(single.fix.valid);
  EXPECT_NEAR(single.fix.standoff_m, 4.5, 0.01);
  EXPECT_NEAR(single.fix.top.offset_m, 2.5, 0.05);
}

TEST(FlushColumn, GivenLineJustPastTheWebHeightWhenFlyingAlongThenNoFix) {
  // 5.6 m: longer than any web (5 m) but not by the continuation margin (1 m): neither.
  std::vector<Wall> vertical{{{4.5, -3.6}, {4.5, 2.0}}};
  std::vector<Wall> horizontal{{{4.5, -30.0}, {4.5, 30.0}}};
  Perception perception;
  const auto& r = perception.process(render(horizontal, 720, 3), render(vertical, 1000, 4),
                                     SurfaceKind::kGirder);
  EXPECT_FALSE(r.fix.valid);
}

TEST(FlushColumn, GivenWebOverFlushColumnWithTheLowerPartHiddenWhenFlyingAlongThenWebFix) {
  // Web and column one line from 2.0 m down; a low growth in front (a slab at −3.5 m) hides
  // everything below it. The returns span 5.5 m: more than any web, and the line goes on out
  // of sight, so it is the web over something flush, although the margin past the web's
  // height (continuation_min_m) is not seen. A whole 5.6 m line is no fix (the test above).
  std::vector<Wall> vertical{{{4.5, -12.0}, {4.5, 2.0}}, {{1.0, -3.5}, {4.4, -3.5}}};
  std::vector<Wall> horizontal{{{4.5, -30.0}, {4.5, 30.0}}};
  for (const int rays : {360, 1000}) {
    Perception perception;
    const auto& r = perception.process(render(horizontal, 720, 11), render(vertical, rays, 12),
                                       SurfaceKind::kGirder);
    ASSERT_TRUE(r.fix.valid) << rays << ": " << bi::perception::toString(r.fix.status);
    EXPECT_NEAR(r.fix.standoff_m, 4.5, 0.01);
    ASSERT_TRUE(r.fix.top.valid);
    EXPECT_NEAR(r.fix.top.offset_m, 2.0, 0.05);
    EXPECT_FALSE(r.fix.bottom.valid);  // the web's lower edge is not seen
    EXPECT_TRUE(r.fix.continuation_below.seen);
  }
  // The same line ending in the open at −3.6 m (both ends seen, 5.6 m): neither a web nor a
  // web over a column.
  std::vector<Wall> whole{{{4.5, -3.6}, {4.5, 2.0}}};
  Perception perception;
  EXPECT_FALSE(perception.process(render(horizontal, 720, 13), render(whole, 1000, 14),
                                  SurfaceKind::kGirder).fix.valid);
}

TEST(FlushColumn, GivenOnlyDropoutsBelowTheWebWhenFlyingAlongThenNoLowerEdgeClaimed) {
  // The column under the web returns nothing but failed measurements (NaN): silence made of
  // dropouts proves no edge, however long, so the web's lower end stays unseen (a bottom edge
  // at the last return would be wrong: the column goes on).
  std::vector<Wall> vertical{{{4.5, -12.0}, {4.5, 2.5}}};
  std::vector<Wall> horizontal{{{4.5, -30.0}, {4.5, 30.0}}};
  for (const int rays : {50, 360, 1000}) {
    auto scan = render(vertical, rays, 21);
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
      if (std::sin(angle) * static_cast<double>(scan.ranges[i]) < -1.6) {
        scan.ranges[i] = std::numeric_limits<float>::quiet_NaN();
      }
    }
    Perception perception;
    const auto& r = perception.process(render(horizontal, 720, 22), scan, SurfaceKind::kGirder);
    ASSERT_TRUE(r.fix.valid) << rays << ": " << bi::perception::toString(r.fix.status);
    EXPECT_NEAR(r.fix.standoff_m, 4.5, 0.02) << rays;
    EXPECT_FALSE(r.fix.bottom.valid) << rays;
    EXPECT_FALSE(r.vertical.lines.lines[0].start_edge_seen) << rays;
    // With free rays (+inf) below instead, the same silence is an edge.
    for (float& range : scan.ranges) {
      if (std::isnan(range)) range = std::numeric_limits<float>::infinity();
    }
    const auto& seen = perception.process(render(horizontal, 720, 22), scan, SurfaceKind::kGirder);
    ASSERT_TRUE(seen.fix.valid) << rays;
    EXPECT_TRUE(seen.fix.bottom.valid) << rays;
  }
}

TEST(FlushColumn, GivenDropoutsThenTheColumnFarBelowWhenSparseThenNoLowerEdgeClaimed) {
  // A 50-ray scan: the web's few returns, five dropouts, then the column 8 m further down,
  // 8 cm behind the web's line (the column leans back 0.45°, as a fit of a few noisy returns
  // may tilt). The surface comes back there: the silence was dropouts, not the web's end.
  std::vector<Wall> vertical{{{4.5, -1.8}, {4.5, 2.0}}, {{4.5, -1.8}, {4.6, -14.0}}};
  std::vector<Wall> horizontal{{{4.5, -30.0}, {4.5, 30.0}}};
  int valid = 0;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    auto scan = render(vertical, 50, 30 + seed);
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
      const double z = std::sin(angle) * static_cast<double>(scan.ranges[i]);
      if (z < -2.0 && z > -9.0) scan.ranges[i] = std::numeric_limits<float>::quiet_NaN();
    }
    Perception perception;
    const auto& r = perception.process(render(horizontal, 720, 40 + seed), scan, SurfaceKind::kGirder);
    if (!r.fix.valid) continue;
    ++valid;
    EXPECT_NEAR(r.fix.standoff_m, 4.5, 0.05) << seed;
    EXPECT_FALSE(r.fix.bottom.valid) << seed << ": " << r.fix.bottom.offset_m;
  }
  EXPECT_GE(valid, 8);  // the web's upper edge and the horizontal scan make it a fix
}

TEST(FlushColumn, GivenTallWallSeenFromItsMiddleWhenFlyingAlongThenNoFix) {
  // Its upper end is 6 m above the drone: the drone is not beside a web's upper part.
  std::vector<Wall> vertical{{{4.5, -10.0}, {4.5, 6.0}}};
  std::vector<Wall> horizontal{{{4.5, -30.0}, {4.5, 30.0}}};
  Perception perception;
  const auto& r = perception.process(render(horizontal, 720, 5), render(vertical, 1000, 6),
                                     SurfaceKind::kGirder);
  EXPECT_FALSE(r.fix.valid);
}

TEST(FlushColumn, GivenLongLineButNoWebInTheHorizontalScanThenNoFix) {
  std::vector<Wall> vertical{{{4.5, -12.0}, {4.5, 2.0}}};
  Perception perception;
  const auto& r =
      perception.process(render({}, 720, 7), render(vertical, 1000, 8), SurfaceKind::kGirder);
  EXPECT_FALSE(r.fix.valid);
  EXPECT_EQ(r.fix.status, FixStatus::kAmbiguous);
}

TEST(FlushColumn, GivenColumnStandingProudOfTheWebThenNoWrongFix) {
  // The column face 0.4 m in front of the web: the long line is the column, its upper end the
  // girder's bottom, not its top.
  std::vector<Wall> vertical;
  bi::test::addBox(vertical, 4.5, -1.5, 9.5, 2.5);    // the box girder
  bi::test::addBox(vertical, 4.1, -17.5, 6.0, -1.5);  // the column under it
  std::vector<Wall> horizontal{{{4.5, -30.0}, {4.5, 30.0}}};
  Perception perception;
  for (int seed = 0; seed < 20; ++seed) {
    const auto& r = perception.process(render(horizontal, 720, 100 + seed),
                                       render(vertical, 360 + 32 * seed, 200 + seed),
                                       SurfaceKind::kGirder);
    if (!r.fix.valid) continue;
    EXPECT_NEAR(r.fix.standoff_m, 4.5, 0.05) << seed;
    if (r.fix.top.valid) {
      EXPECT_NEAR(r.fix.top.offset_m, 2.5, 0.1) << seed;
    }
    EXPECT_FALSE(r.fix.continuation_below.seen) << seed;
  }
}

TEST(FlushColumn, GivenClimbingFlushColumnWhenGirderEntersHorizontalPlaneThenCue) {
  // CU on the paper's bridge: a 3 m column, its face flush with the web; above the soffit the
  // horizontal plane cuts the web (and the far web), which continues the face's line.
  auto config = bi::perception::defaultPerceptionConfig();
  auto& column = config.expectation(SurfaceKind::kColumn);
  column.min_extent_m = 2.5;  // the bridge's column width, as the mission sets it
  column.max_extent_m = 3.5;
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> heading(degToRad(-8.0), degToRad(8.0));
  for (int run = 0; run < 12; ++run) {
    const double yaw = heading(rng);
    const double standoff = 3.0 + 0.5 * run;
    std::vector<Wall> below;
    bi::test::addBox(below, standoff, -1.5, standoff + 6.0, 1.5);
    std::vector<Wall> girder{{{standoff, -40.0}, {standoff, 40.0}},
                             {{standoff + 6.0, -40.0}, {standoff + 6.0, 40.0}}};
    // The vertical scan: the column face and the web above it, one line up to the deck top.
    const auto c = std::cos(yaw);
    std::vector<Wall> vertical_yawed{{{standoff / c, -8.0}, {standoff / c, 6.0}},
                                     {{-30.0, -8.0}, {30.0, -8.0}}};
    Perception perception(config);
    const int rays = run % 2 == 0 ? 360 : 1000;
    for (int step = 0; step < 5; ++step) {
      const auto& r = perception.process(
          render(bi::test::rotated(below, yaw), rays, 1000 + static_cast<std::uint64_t>(10 * run + step)),
          render(vertical_yawed, rays, 2000 + static_cast<std::uint64_t>(10 * run + step)),
          SurfaceKind::kColumn);
      ASSERT_TRUE(r.fix.valid) << "run " << run << " step " << step << ": "
                               << bi::perception::toString(r.fix.status);
      EXPECT_NEAR(r.fix.standoff_m, standoff, 0.02);
      EXPECT_NEAR(r.fix.heading_error_rad, yaw, degToRad(1.0));
      ASSERT_TRUE(r.fix.centre.valid);
      EXPECT_NEAR(r.fix.centre.offset_m, 0.0, 0.1);
      EXPECT_FALSE(r.cues.girder_in_horizontal.detected) << "run " << run << " step " << step;
    }
    const auto& r = perception.process(render(bi::test::rotated(girder, yaw), rays, 3000 + static_cast<std::uint64_t>(run)),
                                       render(vertical_yawed, rays, 4000 + static_cast<std::uint64_t>(run)),
                                       SurfaceKind::kColumn);
    EXPECT_TRUE(r.cues.girder_in_horizontal.detected) << "run " << run;
    EXPECT_DOUBLE_EQ(r.cues.girder_in_horizontal.confidence, 1.0) << "run " << run;
    EXPECT_FALSE(r.fix.valid) << "run " << run;  // a 20 m face is no column
  }
}

}  // namespace
