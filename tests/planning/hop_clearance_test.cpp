// hop_clearance_m: a hop keeps its distance from every solid except near its own ends, and a
// blocked hop goes round (docs/planning.md, "Clearance").
#include <gtest/gtest.h>

#include <vector>

#include "bridge/load.hpp"
#include "core/input_error.hpp"
#include "paper_bridge.hpp"
#include "planning/planner.hpp"
#include "planning/structure_view.hpp"

namespace bi::planning {
namespace {

using geometry::Vec3;

ReferenceRules withoutClearance() {
  ReferenceRules rules;
  rules.hop_clearance_m = 0.0;
  return rules;
}

// The paper's bridge: column E spans x 88.5..91.5, y ±3, up to the soffit at z = 15.
TEST(HopClearance, AHopLeavingItsEndMayStartNearerThanTheClearance) {
  const auto bridge = test::paperSideFace();
  const StructureView view(bridge.surfaces, &bridge.solids, {});
  const Vec3 start(90.0, -5.0, 8.0);  // 2 m off column E's face
  ASSERT_NEAR(view.clearance(start), 2.0, 1e-9);
  // Straight out: the distance grows as fast as the hop flies.
  EXPECT_FALSE(view.checkFlight(start, Vec3(90.0, -15.0, 8.0)));
  // Out at 45°: it grows at 0.71 m per metre, faster than the rule's 0.25.
  EXPECT_FALSE(view.checkFlight(start, Vec3(95.0, -10.0, 8.0)));
  // Along the face: it stays 2 m off while the limit rises to 3 m.
  const auto along = view.checkFlight(start, Vec3(90.0, -5.0, 13.0));
  ASSERT_TRUE(along);
  EXPECT_EQ(along->reason, LossReason::TooClose);
  EXPECT_EQ(along->what, "column E");
  EXPECT_NEAR(along->distance_m, 2.0, 1e-6);
  EXPECT_GT(along->allowed_m, 2.0);
  // In towards the face is nearer than the end itself: refused at once.
  const auto in = view.checkFlight(start, Vec3(90.0, -4.0, 2.0));
  ASSERT_TRUE(in);
  EXPECT_EQ(in->reason, LossReason::TooClose);
  EXPECT_LT(in->distance_m, 2.0);
  // Flown the other way the same hop is refused the same: both ends are exempt alike.
  EXPECT_TRUE(view.checkFlight(Vec3(90.0, -5.0, 13.0), start));
}

TEST(HopClearance, ALaunchOnTheGroundClimbsButDoesNotSkimTheGround) {
  const auto bridge = test::paperSideFace();
  const StructureView view(bridge.surfaces, &bridge.solids, {});
  const Vec3 launch = test::paperLaunch();
  ASSERT_NEAR(view.clearance(launch), 0.0, 1e-9);
  EXPECT_FALSE(view.checkFlight(launch, launch + Vec3(0.0, 0.0, 8.0)));  // take-off
  EXPECT_FALSE(view.checkFlight(launch, launch + Vec3(-20.0, 0.0, 10.0)));  // climbing out
  // 20 m along the ground at 1 m: the limit is 3 m once 12 m from the launch point.
  const auto skim = view.checkFlight(launch + Vec3(0.0, 0.0, 1.0), launch + Vec3(-20.0, 0.0, 1.0));
  ASSERT_TRUE(skim);
  EXPECT_EQ(skim->reason, LossReason::TooClose);
  EXPECT_EQ(skim->what, "terrain");
  EXPECT_FALSE(StructureView(bridge.surfaces, &bridge.solids, withoutClearance())
                   .checkFlight(launch + Vec3(0.0, 0.0, 1.0), launch + Vec3(-20.0, 0.0, 1.0)));
}

TEST(HopClearance, ATurningHopIsCheckedAsOneFlightFromEndToEnd) {
  const auto bridge = test::paperSideFace();
  const StructureView view(bridge.surfaces, &bridge.solids, {});
  // Round column E's corner (x 91.5, y -3) at 1.5 m, then on: refused though each half alone
  // would start or end at that corner and so be exempt there.
  const Vec3 a(85.0, -4.5, 8.0);
  const Vec3 corner(93.0, -4.5, 8.0);
  const Vec3 b(93.0, -12.0, 8.0);
  const std::vector<Vec3> near{a, corner, b};
  const auto loss = view.checkHop(near);
  ASSERT_TRUE(loss);
  EXPECT_EQ(loss->reason, LossReason::TooClose);
  EXPECT_EQ(loss->what, "column E");
  EXPECT_FALSE(view.checkFlight(corner, b));
  // 3.5 m off the face, the same way round is clear.
  const std::vector<Vec3> wide{Vec3(85.0, -6.5, 8.0), Vec3(95.0, -6.5, 8.0), Vec3(95.0, -12.0, 8.0)};
  EXPECT_FALSE(view.checkHop(wide));
}

// The VTTI bridge, where the plan's hops passed 1.3-1.5 m from a pier's edge and the deck's.
class VttiHops : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    bridge_ = new bridge::LoadedBridge(
        bridge::loadBridge(std::string(BI_SOURCE_DIR) + "/examples/vtti-smart-road.yaml"));
  }
  static void TearDownTestSuite() {
    delete bridge_;
    bridge_ = nullptr;
  }
  static bridge::LoadedBridge* bridge_;
};
bridge::LoadedBridge* VttiHops::bridge_ = nullptr;

TEST_F(VttiHops, TheStraightHopPastThePierIsRefused) {
  const StructureView view(bridge_->surfaces, &*bridge_->solids, {});
  // Beside the pier at x = 235 (x 233..237, y ±4) to BOT-E's entry under the soffit.
  const Vec3 beside(235.0, 8.5, 59.85);
  const Vec3 soffit(241.545, 0.0, 51.138);
  EXPECT_FALSE(StructureView(bridge_->surfaces, &*bridge_->solids, withoutClearance())
                   .checkFlight(beside, soffit));
  const auto loss = view.checkFlight(beside, soffit);
  ASSERT_TRUE(loss);
  EXPECT_EQ(loss->reason, LossReason::TooClose);
  EXPECT_LT(loss->distance_m, 2.0);  // 1.05 m from the girder's bottom edge beside the pier
  // Down beside the pier to the soffit's level, then under it, is clear.
  const std::vector<Vec3> round{beside, Vec3(241.545, 8.5, 51.138), soffit};
  EXPECT_FALSE(view.checkHop(round));
}

TEST_F(VttiHops, EveryPlannedHopKeepsItsClearanceAndTheTopIsReachedByTurningTwice) {
  PlannerOptions options;
  options.launch = bridge_->launch;
  const auto result = planInspection(*bridge_, options);
  ASSERT_TRUE(result.plan) << result.failure;
  const StructureView view(bridge_->surfaces, &*bridge_->solids, {});
  const StructureView unchecked(bridge_->surfaces, &*bridge_->solids, withoutClearance());
  int hops = 0;
  int turning_twice = 0;
  for (std::size_t i = 0; i < result.plan->legs.size(); ++i) {
    const Leg& leg = result.plan->legs[i];
    if (leg.kind != LegKind::Hop) continue;
    ++hops;
    // The corners in the order flown: a way listed backwards would cut through structure.
    std::vector<Vec3> points{leg.entry.position};
    points.insert(points.end(), leg.waypoints.begin(), leg.waypoints.end());
    points.push_back(leg.exit.position);
    EXPECT_FALSE(view.checkHop(points)) << "leg " << i;
    turning_twice += leg.waypoints.size() == 2 ? 1 : 0;
    // Every turn was needed: the straight flight between its ends is refused.
    if (!leg.waypoints.empty()) {
      EXPECT_TRUE(view.checkFlight(leg.entry.position, leg.exit.position)) << "leg " << i;
    }
  }
  EXPECT_GT(hops, 10);
  // From under the deck's overhang (GR L-A's end) to the deck: out, up, over.
  EXPECT_GE(turning_twice, 1);
  // Without the clearance the same plan flies straight where it now turns: the rule bites.
  int straight_before = 0;
  for (const Leg& leg : result.plan->legs) {
    if (leg.kind == LegKind::Hop && !leg.waypoints.empty() &&
        !unchecked.checkFlight(leg.entry.position, leg.exit.position)) {
      ++straight_before;
    }
  }
  EXPECT_GT(straight_before, 0);
}

TEST(HopClearance, ThePaperBridgePlanIsUnchanged) {
  const auto bridge = test::paperSideFace();
  PlannerOptions options;
  options.launch = test::paperLaunch();
  options.solver = gtsp::Solver::kExact;
  const auto with = planInspection(bridge.surfaces, &bridge.solids, options, "paper");
  options.reference.hop_clearance_m = 0.0;
  const auto without = planInspection(bridge.surfaces, &bridge.solids, options, "paper");
  ASSERT_TRUE(with.plan) << with.failure;
  ASSERT_TRUE(without.plan) << without.failure;
  EXPECT_EQ(with.plan->tour, without.plan->tour);
  EXPECT_EQ(with.plan->nodes, without.plan->nodes);
  EXPECT_DOUBLE_EQ(with.plan->length_m, without.plan->length_m);
}

// A low bridge: its soffit's sweep runs 1.5 m above the ground near the abutments, so no
// straight hop from the side face reaches it 3 m clear of everything.
constexpr const char* kLowBridge = R"(format: model
name: low
supports:
  - {kind: abutment, x_m: 0,   width_m: 4, depth_m: 10, ground_z_m: 8}
  - {kind: column,   x_m: 50,  width_m: 2, depth_m: 5}
  - {kind: abutment, x_m: 100, width_m: 4, depth_m: 10, ground_z_m: 9}
girder: {depth_m: 2.5, bottom_width_m: 5.0, deck_width_m: 9.0, deck_thickness_m: 0.25}
profile: {start_z_m: 12.0, grade_pct: 3.0,
          vertical_curve: {start_x_m: 20, length_m: 60, end_grade_pct: -2.0}}
terrain:
  - {x_m: -20, z_m: 8}
  - {x_m: 50,  z_m: 0}
  - {x_m: 120, z_m: 9}
inspect: {faces: [right, bottom], standoff_m: 3.0, sweep_below_top_m: 1.5,
          column_foot_clearance_m: 3.0}
)";

// The low bridge's soffit sweep runs about 1.5 m above the ground near its ends: no straight
// hop or hop with one or two corners reaches it keeping 3 m, a path through free space does
// (docs/planning.md, "Hops through free space").
TEST(HopClearance, ALowSoffitIsReachedThroughFreeSpaceKeepingTheClearance) {
  const auto bridge = bridge::parseBridge(kLowBridge, "low.yaml");
  PlannerOptions options;
  const auto result = planInspection(bridge, options);
  ASSERT_TRUE(result.plan) << result.failure;
  EXPECT_EQ(result.plan->tour.size(), bridge.surfaces.surfaces.size());
  const StructureView view(bridge.surfaces, &*bridge.solids, options.reference);
  for (const Leg& leg : result.plan->legs) {
    if (leg.kind != LegKind::Hop) continue;
    std::vector<Vec3> points{leg.entry.position};
    points.insert(points.end(), leg.waypoints.begin(), leg.waypoints.end());
    points.push_back(leg.exit.position);
    EXPECT_FALSE(view.checkHop(points)) << "hop to " << leg.surface;
  }
}

}  // namespace
}  // namespace bi::planning
