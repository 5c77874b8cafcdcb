// Each of the eight routines flown in its own scenario: one inspect leg between the surface's
// own nodes, in the simulator, through the real mission loop and Supervisor. Each asserts that
// the routine flies its surface (standoff and edge feature held, from truth), that its end cue
// fires where the surface ends, and that the vehicle never comes within the supervisor's
// minimum clearance of the structure.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "scenario.hpp"

namespace bi::scenario {
namespace {

using bridge::Routine;

struct RoutineCase {
  Routine routine;
  const char* bridge;
  const char* surface;
  const char* end_cue;     // the cue that must end the leg
  const char* other_cue;   // an equally right one (nullptr: none)
  // Where the leg must end, truth, along the sweep from the exit node (− short of it): each
  // cue fires at its own feature, which is not exactly the node.
  double end_min_m;
  double end_max_m;
  double wind_mps;
  std::uint64_t seed;
  // Fly GR along the girder from mid-span first and enter the column from it (the supervisor's
  // girder -> column transition: on to the centre line, descend until the column is fixed).
  bool via_girder = false;
};

// The edge error from truth. Side faces: the tracker's (the sweep line is at the sweep
// altitude / the column's centre line). Soffit and deck: the routine holds the drone
// soffit_edge_offset_m / deck_edge_offset_m (2 m) inside the slab's near (−y) edge at y = −3,
// while the planner's nodes sit on the axis, so the target is y = −1, not the node's y.
bool isSlab(Routine r) {
  return r == Routine::BR || r == Routine::BL || r == Routine::TR || r == Routine::TL;
}

double edgeError(const RoutineCase& c, const mission::TrajectorySample& s) {
  return isSlab(c.routine) ? s.position.y() - (-3.0 + 2.0) : s.edge_error_m;
}

void flyRoutine(const RoutineCase& c) {
  const Scene& s = scene(c.bridge);
  planning::Plan plan = oneLegPlan(s.bridge.surfaces, c.surface, c.routine);
  if (c.via_girder) {
    planning::Plan girder = oneLegPlan(s.bridge.surfaces, "B", Routine::GR);
    girder.legs.front().entry.position.x() = 12.0;
    girder.legs.front().length_m = 12.0;
    girder.legs.front().duration_s = 24.0;
    girder.legs.push_back(plan.legs.front());
    girder.length_m += plan.length_m - 12.0;
    girder.duration_s += plan.duration_s - 24.0;
    plan = girder;
  }
  const int leg_index = static_cast<int>(plan.legs.size()) - 1;
  FlightSetup setup;
  setup.simulator.sim.seed = c.seed;
  setup.simulator.wind.mean_speed_mps = c.wind_mps;
  const Flight f = fly(s, plan, setup);
  const auto& r = f.run.result;
  const Tracking t =
      tracking(f, [&](const mission::TrajectorySample& x) { return edgeError(c, x); },
               leg_index);
  const planning::Leg& leg = plan.legs.back();
  const geometry::Vec3 sweep = (leg.exit.position - leg.entry.position).normalized();
  const geometry::Vec3 end = legEndSample(f).position;
  const double along_end = (end - leg.exit.position).dot(sweep);
  printIfVerbose(f);
  std::printf("%s on %s: %s at %.1f s, cue %s, end %.2f m past the exit node, standoff RMS %.3f "
              "(max %.2f) m, edge RMS %.3f (max %.2f) m over %d samples, min clearance %.2f m\n",
              std::string(bridge::toString(c.routine)).c_str(), c.surface,
              std::string(mission::toString(r.outcome)).c_str(), r.sim_time_s,
              r.switches.empty() ? "-" : r.switches.back().cue.c_str(), along_end,
              t.standoff_rms_m, t.standoff_max_abs_m, t.edge_rms_m, t.edge_max_abs_m, t.samples,
              r.min_clearance_m);

  ASSERT_EQ(r.outcome, mission::Outcome::Completed) << describe(f);
  ASSERT_EQ(r.switches.size(), plan.legs.size()) << describe(f);
  if (c.via_girder) {
    // Over the last support the girder ending ahead is as right as the column below it.
    const std::string& first = r.switches.front().cue;
    EXPECT_TRUE(first == "column_below" || first == "surface_end_right") << describe(f);
  }
  const std::string cue = r.switches.back().cue;
  EXPECT_TRUE(cue == c.end_cue || (c.other_cue != nullptr && cue == c.other_cue))
      << cue << "\n" << describe(f);
  EXPECT_GE(along_end, c.end_min_m) << describe(f);
  EXPECT_LE(along_end, c.end_max_m) << describe(f);
  // Flown along the surface while following, not stuck at its entry: at least 80% of the
  // distance to where the cue may first fire, at the nominal speed. Entered from the girder, CD
  // follows only from below the soffit (1.5 m under the top node) once the descent fixed it.
  const double unseen_m = c.via_girder ? 2.0 : 0.0;
  EXPECT_GT(t.samples, static_cast<int>(0.8 * (leg.length_m - unseen_m + c.end_min_m) /
                                        plan.nominal_speed_mps * setup.loop.log_rate_hz));
  EXPECT_LE(t.standoff_rms_m, 0.15);
  // The issue bounds the girder edge (altitude below the top) at 0.20 m RMS; the column centre
  // line is held to the same. Soffit and deck edge offsets have no bound in the issue: 0.30 m
  // here (measured 0.14-0.21 m, mostly a steady offset outwards of the 2 m target).
  EXPECT_LE(t.edge_rms_m, isSlab(c.routine) ? 0.30 : 0.20);
  EXPECT_LE(t.standoff_max_abs_m, 0.5);
  EXPECT_LE(t.edge_max_abs_m, 0.6);
  EXPECT_GE(r.min_clearance_m, kMinClearanceM);
  if (::testing::Test::HasFailure()) std::printf("%s", describe(f).c_str());
}

// Calm air, fixed seeds. The end windows: each cue fires at its own feature, not exactly at
// the exit node.

// Right face: GR runs +x along girder B from column A and ends as column C comes under the
// web (its near face is 1.5 m short of the exit node on C's centre line); GL the other way.
// Both start beside a column as deep as the girder is wide (the paper's section), where the
// vertical scan sees the web and the column under it as one line.
TEST(RoutineScenario, GirderRightAlongTheRightFace) {
  flyRoutine({Routine::GR, "span-sides.yaml", "B", "column_below", "surface_end_left", -3.0, 0.5,
              0.0, 1});
}
TEST(RoutineScenario, GirderLeftAlongTheRightFace) {
  flyRoutine({Routine::GL, "span-sides.yaml", "B", "column_below", "surface_end_right", -3.0,
              0.5, 0.0, 1});
}

// Column A up until the horizontal scan (0.1 m above the drone) meets the soffit at z = 12,
// 1.6 m below the top node; column C down, entered from a GR sweep of girder B (the paper's
// girder -> column transition), until the ground is about as near as the foot node (3 m up;
// mission::autonomySetup adds a small margin, and confirming the cue over two steps 0.5 m).
//
// On the paper's 3 m wide columns: perception's column expectation is sized from the bridge
// (mission::autonomySetup); its defaults (1.5-2.5 m) never fix a 3 m column.
TEST(RoutineScenario, ColumnUpTheRightFace) {
  flyRoutine({Routine::CU, "span-sides.yaml", "A", "girder_in_horizontal", nullptr, -2.5, 0.5,
              0.0, 1});
}
TEST(RoutineScenario, ColumnDownTheRightFace) {
  flyRoutine({Routine::CD, "span-sides.yaml", "C", "ground_near", nullptr, -2.0, 1.0, 0.0, 1,
              true});
}
// CD as a plan's first leg: its entry node is the column's top node, at the
// girder's sweep altitude, where the horizontal scan (the column's primary) sees the web, not
// the column. The leg descends until the column is fixed, as from a girder (7624e52), then
// follows it down to the foot.
TEST(RoutineScenario, ColumnDownAsTheFirstLeg) {
  flyRoutine({Routine::CD, "span-narrow-columns.yaml", "C", "ground_near", nullptr, -2.0, 0.5,
              0.0, 1});
}

// The same two routines on columns 2 m wide (bridges/span-narrow-columns.yaml).
TEST(RoutineScenario, ColumnUpANarrowColumn) {
  flyRoutine({Routine::CU, "span-narrow-columns.yaml", "A", "girder_in_horizontal", nullptr,
              -2.5, 0.5, 0.0, 1});
}
TEST(RoutineScenario, ColumnDownANarrowColumn) {
  flyRoutine({Routine::CD, "span-narrow-columns.yaml", "C", "ground_near", nullptr, -2.0, 1.0,
              0.0, 1, true});
}

// Under the soffit: the column ahead within 4 m (0.5 m past the node; confirming the cue over
// two steps at 0.5 m/s adds 0.5 m) or the planned length, dead reckoned on the drifting
// velocity estimate, ends it.
TEST(RoutineScenario, BottomRightUnderTheSoffit) {
  flyRoutine({Routine::BR, "span-under-over.yaml", "BOT-B", "obstacle_ahead", "dead_reckoning",
              -3.0, 1.5, 0.0, 1});
}
TEST(RoutineScenario, BottomLeftUnderTheSoffit) {
  flyRoutine({Routine::BL, "span-under-over.yaml", "BOT-B", "obstacle_ahead", "dead_reckoning",
              -3.0, 1.5, 0.0, 1});
}

// Over the deck nothing stands ahead: the deck ending under the drone (deck_ended, once the
// vertical scan no longer sees it straight below) ends the sweep, about 2 m past the exit node
// where the slab overhangs it; the dead-reckoned length (its bias, sigma 0.05 m/s, is worth a
// few metres over 48 s) only bounds it at overrun_fraction, as for every other routine.
TEST(RoutineScenario, TopRightOverTheDeck) {
  flyRoutine({Routine::TR, "span-under-over.yaml", "TOP-B", "deck_ended", nullptr, -3.0, 3.0,
              0.0, 1});
}
TEST(RoutineScenario, TopLeftOverTheDeck) {
  flyRoutine({Routine::TL, "span-under-over.yaml", "TOP-B", "deck_ended", nullptr, -3.0, 3.0,
              0.0, 1});
}

}  // namespace
}  // namespace bi::scenario
