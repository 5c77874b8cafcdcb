// Sweep placement: every sweep a plan flies keeps planning.sweep_clearance_m from every solid,
// checked here by a distance query of the test's own (every triangle of the bridge's mesh,
// along the sweep as the bridge description says the routine flies it), not the planner's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "bridge/generate.hpp"
#include "bridge/load.hpp"
#include "geometry/distance.hpp"
#include "independent_clearance.hpp"
#include "planning/plan_json.hpp"
#include "planning/planner.hpp"
#include "planning/sweep_placement.hpp"

namespace bi::planning {
namespace {

using geometry::Vec3;
using independent::flownSweep;
using independent::meshClearance;
constexpr double kInf = std::numeric_limits<double>::infinity();

bridge::LoadedBridge bridgeFrom(const std::string& yaml) { return bridge::parseBridge(yaml, "test.yaml"); }

// A box girder with webs leaning 15 deg under a deck overhanging them: at 4.5 m from the web
// and 0.45 of its depth under the deck top the sweep passes under the overhang's edge. The
// deck top is at 30 m, the ground at `ground_m`.
std::string overhangBridge(double depth_m, double overhang_m, const std::string& faces,
                           double span_m = 60.0, double ground_m = 0.0) {
  const auto x = [&](int i) { return std::to_string(i * span_m); };
  const std::string ground = std::to_string(ground_m);
  const double top_width = 5.0 + 2.0 * (depth_m - 0.3) * std::tan(15.0 * std::acos(-1.0) / 180.0);
  return "supports:\n"
         "  - {kind: column, x_m: 0, width_m: 2.5, depth_m: 5, ground_z_m: " + ground + "}\n"
         "  - {kind: column, x_m: " + x(1) + ", width_m: 2.5, depth_m: 5, ground_z_m: " + ground + "}\n"
         "  - {kind: column, x_m: " + x(2) + ", width_m: 2.5, depth_m: 5, ground_z_m: " + ground + "}\n"
         "girder: {depth_m: " + std::to_string(depth_m) +
         ", bottom_width_m: 5, web_inclination_deg: 15, deck_width_m: " +
         std::to_string(top_width + 2.0 * overhang_m) + ", deck_thickness_m: 0.3}\n"
         "profile: {start_z_m: 30}\n"
         "terrain: [{x_m: -50, z_m: " + ground + "}, {x_m: " + x(3) + ", z_m: " + ground + "}]\n"
         "inspect: {faces: [" + faces + "], standoff_m: 4.5, sweep_below_top_m: " +
         std::to_string(0.45 * depth_m) + "}\n"
         "launch: {x_m: " + x(1) + ", y_m: -14, z_m: " + ground + "}\n";
}

// Whether the camera images the whole depth of a girder leg's web from where the routine flies
// it, by the model's own section: its top and bottom edges no more than 45 deg off square and
// at most 6.2 m / cos(incidence) away (3 mm per pixel for the default camera).
void expectWebImagedWithinTheCameraLimits(const bridge::Model& m, const Leg& leg) {
  const double theta = m.girder.web_inclination_rad;
  const double sign = leg.entry.position.y() < 0.0 ? -1.0 : 1.0;
  const Vec3 normal(0.0, sign * std::cos(theta), -std::sin(theta));
  for (const Vec3& p : flownSweep(m, leg, 2.0)) {
    const Vec3 bottom(p.x(), sign * m.bottomHalfWidth(p.x()), m.girderBottomZ(p.x()));
    const Vec3 top(p.x(), sign * m.webTopHalfWidth(), m.deckUndersideZ(p.x()));
    for (const Vec3& q : {bottom, top}) {
      const Vec3 view = q - p;
      const double cos_incidence = -view.dot(normal) / view.norm();
      EXPECT_GE(cos_incidence, std::cos(std::acos(-1.0) / 4.0) - 1e-9) << p.transpose();
      EXPECT_LE(view.norm() / cos_incidence, SweepRules{}.max_standoff_m + 1e-9) << p.transpose();
    }
  }
}

void expectEverySweepClear(const bridge::LoadedBridge& bridge, const Plan& plan, double limit) {
  for (const Leg& leg : plan.legs) {
    if (leg.kind == LegKind::Hop) continue;
    SCOPED_TRACE(leg.surface);
    ASSERT_TRUE(leg.sweep_clearance_m);
    EXPECT_GE(*leg.sweep_clearance_m, limit - 1e-6);
    // The routine follows the curve the model gives; the planner's own figure is not used.
    EXPECT_GE(meshClearance(*bridge.solids, flownSweep(*bridge.model, leg)), limit - 0.05);
  }
}

TEST(SweepPlacement, TheDefaultCameraResolvesThreeMillimetresToAboutSixMetres) {
  EXPECT_NEAR(resolutionLimitedStandoff(3840, 85.8 * std::acos(-1.0) / 180.0, 0.003), 6.197, 0.01);
  EXPECT_NEAR(SweepRules{}.max_standoff_m, 6.2, 1e-12);
}

TEST(SweepPlacement, ASweepUnderAnOverhangIsMovedClearAndTheLegSaysHow) {
  const auto bridge = bridgeFrom(overhangBridge(3.0, 3.0, "right"));
  PlannerOptions options;
  options.launch = bridge.launch;
  // Nominally the girder sweeps pass nearer than the limit: the case under test.
  options.sweeps.clearance_m = 0.0;
  const auto nominal = planInspection(bridge, options);
  ASSERT_TRUE(nominal.plan);
  double nearest = kInf;
  for (const Leg& leg : nominal.plan->legs) {
    if (leg.inspect() && leg.below_top_m) nearest = std::min(nearest, *leg.sweep_clearance_m);
  }
  ASSERT_LT(nearest, 3.0);

  options.sweeps = SweepRules{};
  const auto placed = planInspection(bridge, options);
  ASSERT_TRUE(placed.plan);
  EXPECT_TRUE(placed.plan->refused.empty());
  int moved = 0;
  for (const Leg& leg : placed.plan->legs) {
    if (!leg.inspect() || !leg.below_top_m) continue;  // the girder faces
    ASSERT_TRUE(leg.below_top_m);
    EXPECT_FALSE(leg.adjusted_because.empty());
    EXPECT_NE(leg.adjusted_because.find("deck span"), std::string::npos) << leg.adjusted_because;
    // Moved lower on its face or out, not past the camera's resolution limit.
    EXPECT_TRUE(*leg.below_top_m > 0.45 * 3.0 + 1e-9 || leg.standoff_m > 4.5 + 1e-9);
    EXPECT_LE(leg.standoff_m, SweepRules{}.max_standoff_m + 1e-9);
    ++moved;
  }
  EXPECT_EQ(moved, 2);
  expectEverySweepClear(bridge, *placed.plan, 3.0);
}

// A web 1.8 m deep under a 5 m overhang: from nowhere on the face within 6.2 m of it does a
// sweep keep 3 m from the overhang's edge. From 3 m under the overhang, below the web's
// bottom edge, the camera looking up images the whole web within its limits: the girder
// faces are flown there, and the leg says so.
TEST(SweepPlacement, AShallowWebUnderADeepOverhangIsImagedFromBelowItsBottomEdge) {
  const auto bridge = bridgeFrom(overhangBridge(1.8, 5.0, "right", 30.0));
  PlannerOptions options;
  options.launch = bridge.launch;
  const auto result = planInspection(bridge, options);
  ASSERT_TRUE(result.plan) << result.failure;
  const Plan& plan = *result.plan;
  EXPECT_TRUE(plan.refused.empty());
  int below = 0;
  for (const Leg& leg : plan.legs) {
    if (!leg.inspect() || !leg.below_top_m) continue;
    SCOPED_TRACE(leg.surface);
    // Under the web's bottom edge (1.8 m under the deck top), not shortened.
    EXPECT_GT(*leg.below_top_m, 1.8);
    EXPECT_EQ(leg.not_flown_m, 0.0);
    EXPECT_NE(leg.adjusted_because.find("camera looks up"), std::string::npos) << leg.adjusted_because;
    EXPECT_TRUE(leg.off_face);
    expectWebImagedWithinTheCameraLimits(*bridge.model, leg);
    ++below;
  }
  EXPECT_EQ(below, 2);
  expectEverySweepClear(bridge, plan, 3.0);
  const Plan back = parsePlanJson(writePlanJson(plan, -1), "plan.json");
  ASSERT_EQ(back.legs.size(), plan.legs.size());
  for (std::size_t i = 0; i < back.legs.size(); ++i) EXPECT_EQ(back.legs[i].off_face, plan.legs[i].off_face);
}

// The same girder 4.2 m above flat ground: under the overhang there is no room for 3 m above
// the ground and 3 m below the overhang, and on the face none clear of the overhang. The
// girder faces are refused with the reason (the columns, 4.2 m tall, too), and the deck is
// planned.
TEST(SweepPlacement, AFaceNoPlacementClearsIsRefusedAndTheRestPlanned) {
  const auto bridge = bridgeFrom(overhangBridge(1.8, 5.0, "right, top", 30.0, 24.0));
  PlannerOptions options;
  options.launch = bridge.launch;
  const auto result = planInspection(bridge, options);
  ASSERT_TRUE(result.plan) << result.failure;
  const Plan& plan = *result.plan;
  ASSERT_GE(plan.refused.size(), 2u);
  int girders = 0;
  for (const auto& refusal : plan.refused) {
    if (refusal.surface != "B" && refusal.surface != "D") continue;
    ++girders;
    EXPECT_NE(refusal.reason.find("resolution limit"), std::string::npos) << refusal.reason;
    EXPECT_NE(refusal.reason.find("off it below"), std::string::npos) << refusal.reason;
  }
  EXPECT_EQ(girders, 2);
  const auto order = plan.inspectionOrder();
  ASSERT_FALSE(order.empty());
  for (const auto& surface : order) EXPECT_EQ(surface.rfind("TOP-", 0), 0u) << surface;
  expectEverySweepClear(bridge, plan, 3.0);
  const auto notes = placementNotes(plan);
  ASSERT_GE(notes.size(), 2u);
  EXPECT_EQ(notes[0].rfind("warning: surface ", 0), 0u) << notes[0];
}

TEST(SweepPlacement, TheLegsFieldsSurviveTheJsonRoundTrip) {
  const auto bridge = bridgeFrom(overhangBridge(1.8, 5.0, "right, top", 30.0, 24.0));
  PlannerOptions options;
  options.launch = bridge.launch;
  const auto result = planInspection(bridge, options);
  ASSERT_TRUE(result.plan);
  const Plan back = parsePlanJson(writePlanJson(*result.plan, -1), "plan.json");
  ASSERT_EQ(back.refused.size(), result.plan->refused.size());
  EXPECT_EQ(back.refused[0].reason, result.plan->refused[0].reason);
  for (std::size_t i = 0; i < back.legs.size(); ++i) {
    EXPECT_EQ(back.legs[i].below_top_m, result.plan->legs[i].below_top_m);
    EXPECT_EQ(back.legs[i].adjusted_because, result.plan->legs[i].adjusted_because);
    EXPECT_EQ(back.legs[i].not_flown_m, result.plan->legs[i].not_flown_m);
  }
}

// Bridges the planner has never seen: whatever they plan, no sweep is nearer than the limit.
TEST(SweepPlacement, GeneratedBridgesSweepsAllKeepTheirClearance) {
#ifdef BI_SANITIZED_BUILD
  constexpr std::uint64_t kSeeds = 3;
#else
  constexpr std::uint64_t kSeeds = 6;
#endif
  int planned = 0;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE("generated seed " + std::to_string(seed));
    const auto generated = bridge::generateBridge(seed);
    const auto bridge = bridge::parseBridge(generated.yaml, generated.name + ".yaml");
    PlannerOptions options;
    options.launch = bridge.launch;
    try {
      const auto result = planInspection(bridge, options);
      if (!result.plan) continue;
      ++planned;
      expectEverySweepClear(bridge, *result.plan, options.sweeps.clearance_m);
    } catch (const InputError&) {
      // Refused at planning (a transition no hop makes): not this test's concern.
    }
  }
  EXPECT_GT(planned, 0);
}

}  // namespace
}  // namespace bi::planning
