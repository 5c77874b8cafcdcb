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
#include "planning/plan_json.hpp"
#include "planning/planner.hpp"
#include "planning/sweep_placement.hpp"

namespace bi::planning {
namespace {

using geometry::Vec3;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The least distance from any of `points` to the mesh, by brute force over the triangles near
// them.
double meshClearance(const bridge::Solids& solids, const std::vector<Vec3>& points) {
  if (points.empty()) return kInf;
  geometry::Aabb box;
  for (const auto& p : points) box.extend(p);
  constexpr double kReach = 8.0;  // farther than any clearance asked for
  const auto& mesh = solids.mesh;
  double least = kInf;
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t.a];
    const Vec3& b = mesh.vertices[t.b];
    const Vec3& c = mesh.vertices[t.c];
    const Vec3 lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
    if ((lo.array() > box.max.array() + kReach).any() || (hi.array() < box.min.array() - kReach).any()) {
      continue;
    }
    for (const auto& p : points) least = std::min(least, geometry::distanceToTriangle(p, a, b, c));
  }
  return least;
}

// Where the routine flies a leg, from the bridge model: up a column in a straight line; along a
// girder face at the leg's altitude under the deck top, on the web's plane; along a soffit or
// deck at the standoff from it.
std::vector<Vec3> flownSweep(const bridge::Model& m, const Leg& leg) {
  std::vector<Vec3> points;
  const Vec3& a = leg.entry.position;
  const Vec3& b = leg.exit.position;
  constexpr double kStep = 0.25;
  if (leg.routine == bridge::Routine::CU || leg.routine == bridge::Routine::CD) {
    const int n = std::max(1, static_cast<int>((b - a).norm() / kStep));
    for (int i = 0; i <= n; ++i) points.push_back(a + (b - a) * (static_cast<double>(i) / n));
    return points;
  }
  const int n = std::max(1, static_cast<int>(std::abs(b.x() - a.x()) / kStep));
  const bool girder = leg.routine == bridge::Routine::GR || leg.routine == bridge::Routine::GL;
  for (int i = 0; i <= n; ++i) {
    const double x = a.x() + (b.x() - a.x()) * (static_cast<double>(i) / n);
    if (girder) {
      // At a fixed depth under the deck top, so at a fixed distance out from the web.
      points.emplace_back(x, a.y(), m.deckTopZ(x) - *leg.below_top_m);
    } else {
      const bool bottom = leg.routine == bridge::Routine::BR || leg.routine == bridge::Routine::BL;
      const double z = bottom ? m.girderBottomZ(x) - leg.standoff_m : m.deckTopZ(x) + leg.standoff_m;
      points.emplace_back(x, a.y(), z);
    }
  }
  return points;
}

bridge::LoadedBridge bridgeFrom(const std::string& yaml) { return bridge::parseBridge(yaml, "test.yaml"); }

// A box girder with webs leaning 15 deg under a deck overhanging them: at 4.5 m from the web
// and 0.45 of its depth under the deck top the sweep passes under the overhang's edge.
std::string overhangBridge(double depth_m, double overhang_m, const std::string& faces,
                           double span_m = 60.0) {
  const auto x = [&](int i) { return std::to_string(i * span_m); };
  const double top_width = 5.0 + 2.0 * (depth_m - 0.3) * std::tan(15.0 * std::acos(-1.0) / 180.0);
  return "supports:\n"
         "  - {kind: column, x_m: 0, width_m: 2.5, depth_m: 5, ground_z_m: 0}\n"
         "  - {kind: column, x_m: " + x(1) + ", width_m: 2.5, depth_m: 5, ground_z_m: 0}\n"
         "  - {kind: column, x_m: " + x(2) + ", width_m: 2.5, depth_m: 5, ground_z_m: 0}\n"
         "girder: {depth_m: " + std::to_string(depth_m) +
         ", bottom_width_m: 5, web_inclination_deg: 15, deck_width_m: " +
         std::to_string(top_width + 2.0 * overhang_m) + ", deck_thickness_m: 0.3}\n"
         "profile: {start_z_m: 30}\n"
         "terrain: [{x_m: -50, z_m: 0}, {x_m: " + x(3) + ", z_m: 0}]\n"
         "inspect: {faces: [" + faces + "], standoff_m: 4.5, sweep_below_top_m: " +
         std::to_string(0.45 * depth_m) + "}\n"
         "launch: {x_m: " + x(1) + ", y_m: -14, z_m: 0}\n";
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
// sweep keep 3 m from the overhang's edge. The girder faces are refused with the reason; the
// columns (30 m apart: a hop joins them) are still planned.
TEST(SweepPlacement, AFaceNoPlacementClearsIsRefusedAndTheRestPlanned) {
  const auto bridge = bridgeFrom(overhangBridge(1.8, 5.0, "right", 30.0));
  PlannerOptions options;
  options.launch = bridge.launch;
  const auto result = planInspection(bridge, options);
  ASSERT_TRUE(result.plan) << result.failure;
  const Plan& plan = *result.plan;
  ASSERT_EQ(plan.refused.size(), 2u);
  for (const auto& refusal : plan.refused) {
    EXPECT_TRUE(refusal.surface == "B" || refusal.surface == "D") << refusal.surface;
    EXPECT_NE(refusal.reason.find("resolution limit"), std::string::npos) << refusal.reason;
  }
  EXPECT_EQ(plan.inspectionOrder().size(), 3u);  // the three columns
  expectEverySweepClear(bridge, plan, 3.0);
  const auto notes = placementNotes(plan);
  ASSERT_GE(notes.size(), 2u);
  EXPECT_EQ(notes[0].rfind("warning: surface B is not planned: ", 0), 0u) << notes[0];
}

TEST(SweepPlacement, TheLegsFieldsSurviveTheJsonRoundTrip) {
  const auto bridge = bridgeFrom(overhangBridge(1.8, 5.0, "right", 30.0));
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
