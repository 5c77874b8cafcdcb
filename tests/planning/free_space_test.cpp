// Hops through free space: a hop whose straight line is blocked is planned round the
// structure (under the girder, round its end, over the deck) and every hop keeps the
// clearance rule. The rule is checked here by the test's own distance query: every triangle
// of the bridge's mesh (geometry::distanceToTriangle), every 5 cm along the leg's path — not
// the planner's figure.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "bridge/load.hpp"
#if __has_include("bridge/generate.hpp")
#include "bridge/generate.hpp"
#define BI_HAVE_GENERATOR 1
#endif
#include "core/input_error.hpp"
#include "geometry/distance.hpp"
#include "independent_clearance.hpp"
#include "planning/free_space.hpp"
#include "planning/plan_json.hpp"
#include "planning/planner.hpp"

namespace bi::planning {
namespace {

using geometry::Vec3;
using independent::HopCheck;
using independent::pathOf;
constexpr double kTolerance_m = independent::kHopTolerance_m;

std::string example(const std::string& name) {
  return std::string(BI_SOURCE_DIR) + "/examples/" + name;
}

HopCheck checkHop(const bridge::Solids& solids, const std::vector<Vec3>& path, double clearance) {
  return independent::checkHopPath(solids, path, clearance);
}

// Every hop of the plan keeps the rule, by the test's own query; every leg has its path from
// entry to exit and its clearance.
void expectEveryHopClear(const Plan& plan, const bridge::Solids& solids, double clearance,
                         const std::string& what) {
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    const Leg& leg = plan.legs[i];
    ASSERT_GE(leg.path.size(), 2u) << what << " leg " << i;
    EXPECT_TRUE(leg.path.front().isApprox(leg.entry.position)) << what << " leg " << i;
    EXPECT_TRUE(leg.path.back().isApprox(leg.exit.position)) << what << " leg " << i;
    ASSERT_TRUE(leg.clearance_m) << what << " leg " << i;
    if (leg.kind != LegKind::Hop) continue;
    const auto check = checkHop(solids, pathOf(leg), clearance);
    EXPECT_GE(check.worst_slack, -kTolerance_m)
        << what << " leg " << i << " (hop to " << leg.surface << ") at (" << check.where.x()
        << ", " << check.where.y() << ", " << check.where.z() << ")";
    // The leg's own figure agrees with the test's (it samples within 2.5 cm).
    EXPECT_NEAR(*leg.clearance_m, check.closest, 0.05) << what << " leg " << i;
  }
}

// Three 40 m spans on columns, both side faces and no soffit: the sides meet only under the
// girder, round its ends or over the deck.
constexpr const char* kTwoFaces = R"(format: model
name: two-faces
supports:
  - {kind: column, x_m: 0,   width_m: 2, depth_m: 5, ground_z_m: 0}
  - {kind: column, x_m: 40,  width_m: 2, depth_m: 5, ground_z_m: 0}
  - {kind: column, x_m: 80,  width_m: 2, depth_m: 5, ground_z_m: 0}
  - {kind: column, x_m: 120, width_m: 2, depth_m: 5, ground_z_m: 0}
spans_m: [40, 40, 40]
girder:
  depth_m: 3.0
  bottom_width_m: 5.0
  web_inclination_deg: 0
  deck_width_m: 8.0
  deck_thickness_m: 0.3
profile:
  start_z_m: 18.0
  grade_pct: 0
terrain:
  - {x_m: -60, z_m: 0}
  - {x_m: 180, z_m: 0}
inspect:
  faces: [left, right]
  standoff_m: 4.5
  sweep_below_top_m: 1.5
  column_foot_clearance_m: 3.0
launch: {x_m: 120, y_m: -9, z_m: 0}
)";

PlanningResult planText(const std::string& yaml, const PlannerOptions& options,
                        bridge::LoadedBridge& bridge) {
  bridge = bridge::parseBridge(yaml, "two-faces.yaml");
  PlannerOptions with_launch = options;
  with_launch.launch = bridge.launch;
  return planInspection(bridge, with_launch);
}

TEST(FreeSpace, TwoSideFacesWithoutASoffitPlanAndTheSidesAreJoinedRoundTheGirder) {
  bridge::LoadedBridge bridge;
  const PlannerOptions options;
  const auto result = planText(kTwoFaces, options, bridge);
  ASSERT_TRUE(result.plan) << result.failure;
  const Plan& plan = *result.plan;
  EXPECT_EQ(plan.inspectionOrder().size(), bridge.surfaces.surfaces.size());
  expectEveryHopClear(plan, *bridge.solids, options.reference.hop_clearance_m, "two faces");
  // A hop from one side to the other: under the girder (below its bottom at z = 15), round an
  // end (beyond x 0..120 at the deck) or over the deck (above its top at z = 18).
  int crossings = 0;
  for (const Leg& leg : plan.legs) {
    if (leg.kind != LegKind::Hop) continue;
    if (leg.entry.position.y() * leg.exit.position.y() >= 0.0) continue;
    if (std::abs(leg.entry.position.y()) < 4.0 || std::abs(leg.exit.position.y()) < 4.0) continue;
    ++crossings;
    bool round = false;
    for (const Vec3& p : leg.path) {
      round = round || p.z() < 15.0 || p.z() > 18.0 || p.x() < -1.0 || p.x() > 121.0;
    }
    EXPECT_TRUE(round) << "hop to " << leg.surface;
    EXPECT_FALSE(leg.waypoints.empty()) << "a hop round the girder turns";
    EXPECT_LE(leg.waypoints.size(), 6u) << "pulled tight: few corners";
  }
  EXPECT_GE(crossings, 1);
}

TEST(FreeSpace, TheSamePlanEveryTime) {
  bridge::LoadedBridge bridge;
  const auto a = planText(kTwoFaces, {}, bridge);
  const auto b = planText(kTwoFaces, {}, bridge);
  ASSERT_TRUE(a.plan && b.plan);
  auto x = planToJson(*a.plan);
  auto y = planToJson(*b.plan);
  x.erase("solve_time_s");  // wall time
  y.erase("solve_time_s");
  EXPECT_EQ(x.dump(), y.dump());
}

TEST(FreeSpace, WithNoPathTheFarSideIsRefusedSayingWhy) {
  // Hops of at most 17 m cannot go round a column (the sides' nearest nodes, at its foot,
  // are 14 m apart straight through it and about 19 m round it), under the girder or over it.
  bridge::LoadedBridge bridge;
  PlannerOptions options;
  options.reference.max_hop_m = 17.0;
  try {
    planText(kTwoFaces, options, bridge);
    FAIL() << "expected the far side to be refused";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot be reached"), std::string::npos) << what;
    EXPECT_NE(what.find("no path through free space of at most"), std::string::npos) << what;
  }
}

TEST(FreeSpace, APathIsFoundRoundAColumnAndNoneWhenTooShortAllowed) {
  const auto bridge = bridge::parseBridge(kTwoFaces, "two-faces.yaml");
  const StructureView view(bridge.surfaces, &*bridge.solids, {});
  const std::vector<Vec3> ends{Vec3(40.0, -8.0, 8.0), Vec3(40.0, 8.0, 8.0)};
  const FreeSpace space(*bridge.solids, view, ends);
  // Column at x 39..41, y ±2.5: straight through it, round it about 2 x 8.9 m.
  ASSERT_TRUE(view.checkFlight(ends[0], ends[1]));
  const auto found = space.plan(ends[0], ends[1], 40.0);
  ASSERT_TRUE(found.hop);
  EXPECT_FALSE(view.checkHop(found.hop->points));
  EXPECT_GT(found.hop->length_m, 16.0);
  EXPECT_LT(found.hop->length_m, 24.0);
  const auto check = checkHop(*bridge.solids, found.hop->points, 3.0);
  EXPECT_GE(check.worst_slack, -kTolerance_m);
  const auto none = space.plan(ends[0], ends[1], 16.0);
  EXPECT_FALSE(none.hop);
  EXPECT_EQ(none.reason, NoPathReason::NoPath);
}

TEST(FreeSpace, PathsSurviveTheJsonRoundTrip) {
  bridge::LoadedBridge bridge;
  const auto result = planText(kTwoFaces, {}, bridge);
  ASSERT_TRUE(result.plan);
  const Plan back = parsePlanJson(planToJson(*result.plan).dump(), "plan.json");
  ASSERT_EQ(back.legs.size(), result.plan->legs.size());
  for (std::size_t i = 0; i < back.legs.size(); ++i) {
    EXPECT_EQ(back.legs[i].path, result.plan->legs[i].path);
    EXPECT_EQ(back.legs[i].clearance_m, result.plan->legs[i].clearance_m);
  }
  auto json = planToJson(*result.plan);
  json["legs"][0]["path"] = nlohmann::json::array({nlohmann::json::array({1, 2, 3})});
  EXPECT_THROW(parsePlanJson(json.dump(), "plan.json"), InputError);
  json = planToJson(*result.plan);
  json["legs"][0]["clearance_m"] = -1.0;
  EXPECT_THROW(parsePlanJson(json.dump(), "plan.json"), InputError);
}

class ExampleHops : public ::testing::TestWithParam<const char*> {};

TEST_P(ExampleHops, EveryHopKeepsItsClearanceByAnIndependentQuery) {
  const auto bridge = bridge::loadBridge(example(GetParam()));
  PlannerOptions options;
  options.launch = bridge.launch;
  const auto result = planInspection(bridge, options);
  ASSERT_TRUE(result.plan) << result.failure;
  expectEveryHopClear(*result.plan, *bridge.solids, options.reference.hop_clearance_m, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleHops,
                         ::testing::Values("paper-five-span.yaml", "vtti-smart-road.yaml",
                                           "two-span-curve.yaml"));

#ifdef BI_HAVE_GENERATOR
// Generated bridges (bridge::generateBridge): the five of seeds 1-11 that plan fastest, every
// hop checked by the same independent query.
TEST(FreeSpace, GeneratedBridgesHopsKeepTheirClearanceByAnIndependentQuery) {
  for (const std::uint64_t seed : {1u, 2u, 3u, 9u, 11u}) {
    const auto generated = bridge::generateBridge(seed);
    const auto bridge = bridge::parseBridge(generated.yaml, generated.name + ".yaml");
    PlannerOptions options;
    options.launch = bridge.launch;
    const auto result = planInspection(bridge, options);
    ASSERT_TRUE(result.plan) << generated.name << ": " << result.failure;
    expectEveryHopClear(*result.plan, *bridge.solids, options.reference.hop_clearance_m,
                        generated.name);
  }
}
#endif

}  // namespace
}  // namespace bi::planning
