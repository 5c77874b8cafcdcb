// Leg::sweep_clearance_m: how near each sweep's line passes to the structure, and the warnings
// `plan` and `simulate` print for those nearer than the supervisor backs away.
#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "../cli/run_command.hpp"
#include "bridge/load.hpp"
#include "paper_bridge.hpp"
#include "planning/plan_json.hpp"
#include "planning/planner.hpp"
#include "planning/structure_view.hpp"

namespace bi::planning {
namespace {

using geometry::Vec3;

std::string example(const std::string& name) {
  return std::string(BI_SOURCE_DIR) + "/examples/" + name;
}

// The least clearance along the leg's line, sampled every 5 cm.
double denseClearance(const StructureView& view, const Leg& leg) {
  double least = std::numeric_limits<double>::infinity();
  const Vec3 d = leg.exit.position - leg.entry.position;
  const int n = static_cast<int>(d.norm() / 0.05) + 1;
  for (int i = 0; i <= n; ++i) {
    least = std::min(least, view.clearance(leg.entry.position + d * (static_cast<double>(i) / n)));
  }
  return least;
}

TEST(SweepClearance, EverySweepOfTheSideFaceIsMeasuredAndNoneIsTooNear) {
  const auto bridge = test::paperSideFace();
  PlannerOptions options;
  const auto result = planInspection(bridge.surfaces, &bridge.solids, options, "paper");
  ASSERT_TRUE(result.plan);
  const StructureView view(bridge.surfaces, &bridge.solids, options.reference);
  int measured = 0;
  for (const Leg& leg : result.plan->legs) {
    if (leg.kind == LegKind::Hop) {
      EXPECT_FALSE(leg.sweep_clearance_m);
      continue;
    }
    ASSERT_TRUE(leg.sweep_clearance_m) << leg.surface;
    ASSERT_TRUE(leg.sweep_closest);
    ++measured;
    // The adaptive search finds the dense sampling's least distance (it may find a lower one
    // between the dense samples, never miss one by more than the sampling).
    EXPECT_LE(*leg.sweep_clearance_m, denseClearance(view, leg) + 1e-9) << leg.surface;
    EXPECT_NEAR(*leg.sweep_clearance_m, view.clearance(*leg.sweep_closest), 1e-9);
    // Columns and webs 4.5 m off; the column feet 2 m above the ground (kFootZ).
    EXPECT_GE(*leg.sweep_clearance_m, 2.0 - 1e-9) << leg.surface;
  }
  EXPECT_GE(measured, 11);  // the 11 inspections and the transits
}

TEST(SweepClearance, NoSolidsNothingMeasured) {
  const auto bridge = test::paperSideFace();
  const auto result = planInspection(bridge.surfaces, nullptr, PlannerOptions{}, "paper");
  ASSERT_TRUE(result.plan);
  for (const Leg& leg : result.plan->legs) EXPECT_FALSE(leg.sweep_clearance_m);
  EXPECT_TRUE(sweepClearanceWarnings(*result.plan).empty());
}

TEST(SweepClearance, WarningsNameTheLegTheDistanceAndWhere) {
  Plan plan;
  Leg far;
  far.kind = LegKind::Inspect;
  far.surface = "A";
  far.routine = bridge::Routine::CU;
  far.sweep_clearance_m = 4.5;
  Leg near = far;
  near.surface = "B";
  near.routine = bridge::Routine::GL;
  near.sweep_clearance_m = 2.41;
  near.sweep_closest = Vec3(235.3, 8.0, 59.9);
  plan.legs = {far, near};
  const auto warnings = sweepClearanceWarnings(plan, 2.5);
  ASSERT_EQ(warnings.size(), 1U);
  EXPECT_NE(warnings[0].find("leg 2 (GL B)"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("2.41 m"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("(235.3, 8.0, 59.9)"), std::string::npos) << warnings[0];
  EXPECT_TRUE(sweepClearanceWarnings(plan, 2.4).empty());
}

TEST(SweepClearance, SurvivesTheJsonRoundTrip) {
  const auto bridge = test::paperSideFace();
  const auto result = planInspection(bridge.surfaces, &bridge.solids, PlannerOptions{}, "paper");
  ASSERT_TRUE(result.plan);
  const Plan back = parsePlanJson(writePlanJson(*result.plan, -1), "plan.json");
  ASSERT_EQ(back.legs.size(), result.plan->legs.size());
  for (std::size_t i = 0; i < back.legs.size(); ++i) {
    EXPECT_EQ(back.legs[i].sweep_clearance_m, result.plan->legs[i].sweep_clearance_m);
    EXPECT_EQ(back.legs[i].sweep_closest.has_value(), result.plan->legs[i].sweep_closest.has_value());
  }
}

// VTTI's girder sweeps at the paper's 4.5 m standoff, 2.5 m under the deck's top, would pass
// 2.41 m from the 14 m deck's edge at mid-span: the planner moves them and says so on stderr
// (a note per moved sweep), and no sweep is left nearer than the supervisor backs away.
TEST(SweepClearance, PlanMovesSweepsThatWouldPassTooNearAndSaysHow) {
  for (const char* name : {"vtti-smart-road.yaml", "paper-five-span.yaml"}) {
    const auto plan = bi::test::runCli(std::string("plan ") + example(name));
    ASSERT_EQ(plan.exit_code, 0) << plan.err;
    EXPECT_EQ(plan.err.find("warning:"), std::string::npos) << name << ": " << plan.err;
    const bool vtti = std::string(name) == "vtti-smart-road.yaml";
    EXPECT_EQ(plan.err.find("note: leg ") != std::string::npos, vtti) << name << ": " << plan.err;
    if (vtti) {
      EXPECT_NE(plan.err.find("the nominal sweep passes 2.4"), std::string::npos) << plan.err;
    }
  }
}

}  // namespace
}  // namespace bi::planning
