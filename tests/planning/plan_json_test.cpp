#include <gtest/gtest.h>

#include "core/input_error.hpp"
#include "paper_bridge.hpp"
#include "planning/plan_json.hpp"
#include "planning/planner.hpp"

namespace bi::planning {
namespace {

Plan paperPlan() {
  const auto bridge = test::paperSideFace();
  PlannerOptions options;
  options.launch = test::paperLaunch();
  options.landing = geometry::Vec3(0.0, -9.0, 0.0);
  auto result = planInspection(bridge.surfaces, &bridge.solids, options, "paper", "paper");
  return *result.plan;
}

void expectSame(const Plan& a, const Plan& b) {
  EXPECT_EQ(a.bridge, b.bridge);
  EXPECT_EQ(a.from_model, b.from_model);
  ASSERT_EQ(a.launch.has_value(), b.launch.has_value());
  if (a.launch) {
    EXPECT_EQ(*a.launch, *b.launch);
  }
  ASSERT_EQ(a.landing.has_value(), b.landing.has_value());
  if (a.landing) {
    EXPECT_EQ(*a.landing, *b.landing);
  }
  EXPECT_EQ(a.nominal_speed_mps, b.nominal_speed_mps);
  ASSERT_EQ(a.legs.size(), b.legs.size());
  for (std::size_t i = 0; i < a.legs.size(); ++i) {
    const Leg& x = a.legs[i];
    const Leg& y = b.legs[i];
    EXPECT_EQ(x.kind, y.kind);
    EXPECT_EQ(x.surface, y.surface);
    EXPECT_EQ(x.routine, y.routine);
    EXPECT_EQ(x.entry.id, y.entry.id);
    EXPECT_EQ(x.entry.position, y.entry.position);
    EXPECT_EQ(x.exit.id, y.exit.id);
    EXPECT_EQ(x.exit.position, y.exit.position);
    EXPECT_EQ(x.waypoints, y.waypoints);
    EXPECT_EQ(x.standoff_m, y.standoff_m);
    ASSERT_EQ(x.slab_edges.has_value(), y.slab_edges.has_value());
    if (x.slab_edges) {
      EXPECT_EQ(x.slab_edges->left_m, y.slab_edges->left_m);
      EXPECT_EQ(x.slab_edges->right_m, y.slab_edges->right_m);
    }
    EXPECT_EQ(x.surface_beyond_exit_m, y.surface_beyond_exit_m);
    EXPECT_EQ(x.length_m, y.length_m);
    EXPECT_EQ(x.duration_s, y.duration_s);
  }
  EXPECT_EQ(a.tour, b.tour);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.length_m, b.length_m);
  EXPECT_EQ(a.duration_s, b.duration_s);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.solver, b.solver);
  EXPECT_EQ(a.solve_time_s, b.solve_time_s);
}

TEST(PlanJson, RoundTripIsLossless) {
  const Plan plan = paperPlan();
  ASSERT_FALSE(plan.legs.empty());
  expectSame(plan, parsePlanJson(writePlanJson(plan, -1), "plan.json"));
  expectSame(plan, parsePlanJson(writePlanJson(plan, 2), "plan.json"));
}

// A girder sweep says how far its face runs on past its exit: nothing between spans (the next
// sweep begins there), the girder's overhang past the last column at the bridge's ends. A
// column's climb ends at the girder's sweep height, above the pier's head: CU's exit lies past
// the face's end (negative), while CD's foot node is above the ground the face runs on to.
TEST(PlanJson, GirderAndColumnLegsSayHowFarTheirFaceRunsOnPastTheirExit) {
  const Plan plan = paperPlan();
  int girder_legs = 0;
  int overhangs = 0;
  int climbs = 0;
  for (const auto& leg : plan.legs) {
    if (!leg.routine) {
      EXPECT_FALSE(leg.surface_beyond_exit_m.has_value());
      continue;
    }
    const bool girder = *leg.routine == bridge::Routine::GR || *leg.routine == bridge::Routine::GL;
    const bool column = *leg.routine == bridge::Routine::CU || *leg.routine == bridge::Routine::CD;
    ASSERT_EQ(leg.surface_beyond_exit_m.has_value(), girder || column) << leg.surface;
    if (column) {
      ++climbs;
      if (*leg.routine == bridge::Routine::CU) {
        EXPECT_LT(*leg.surface_beyond_exit_m, -0.5) << leg.surface;
      } else {
        EXPECT_GT(*leg.surface_beyond_exit_m, 0.5) << leg.surface;
      }
    }
    if (!girder) continue;
    ++girder_legs;
    // The paper's girder runs 1.5 m past the end columns' centre lines (3 m wide columns).
    if (*leg.surface_beyond_exit_m > 1e-9) {
      ++overhangs;
      EXPECT_NEAR(*leg.surface_beyond_exit_m, 1.5, 1e-9) << leg.surface;
    }
  }
  EXPECT_GE(girder_legs, 5);
  EXPECT_GE(overhangs, 1);
  EXPECT_GE(climbs, 1);
  const auto json = planToJson(plan);
  bool saw_null = false;
  for (const auto& leg : json.at("legs")) saw_null = saw_null || leg.at("surface_beyond_exit_m").is_null();
  EXPECT_TRUE(saw_null);  // the hops
}

TEST(PlanJson, LegsCarryTheDocumentedFields) {
  const auto json = planToJson(paperPlan());
  const auto& leg = json.at("legs").at(0);
  EXPECT_EQ(leg.at("standoff_m"), 0.0);  // the first leg is the hop from the launch point
  EXPECT_EQ(json.at("legs").at(1).at("standoff_m"), 4.5);
  for (const char* key : {"kind", "inspect", "surface", "routine", "entry", "exit", "length_m",
                          "duration_s", "waypoints", "slab_edges_m", "surface_beyond_exit_m"}) {
    EXPECT_TRUE(leg.contains(key)) << key;
  }
  EXPECT_EQ(json.at("status"), "optimal");
  EXPECT_TRUE(json.at("nodes").is_array());
  EXPECT_TRUE(json.at("cost").is_number());
  EXPECT_TRUE(json.at("solve_time_s").is_number());
}

TEST(PlanJson, SyntaxErrorsHaveLineAndColumn) {
  try {
    (void)parsePlanJson("{\n  \"bridge\": \"x\",\n  oops\n}", "bad.json");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.where().file, "bad.json");
    EXPECT_EQ(error.where().line, 3);
    EXPECT_GT(error.where().column, 0);
  }
}

TEST(PlanJson, FieldErrorsNameTheField) {
  auto json = planToJson(paperPlan());
  json["legs"][2]["routine"] = "XX";
  try {
    (void)planFromJson(json, "p.json");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "legs[2].routine");
  }
  json = planToJson(paperPlan());
  json["legs"][0]["entry"]["position"] = nlohmann::json::array({1.0, 2.0});
  EXPECT_THROW((void)planFromJson(json, "p.json"), InputError);
  json = planToJson(paperPlan());
  json["legs"][1]["length_m"] = nullptr;  // what a NaN becomes in JSON
  EXPECT_THROW((void)planFromJson(json, "p.json"), InputError);
  json = planToJson(paperPlan());
  json["status"] = "maybe";
  EXPECT_THROW((void)planFromJson(json, "p.json"), InputError);
  json = planToJson(paperPlan());
  json["nodes"].erase(0);
  EXPECT_THROW((void)planFromJson(json, "p.json"), InputError);
  EXPECT_THROW((void)parsePlanJson("[]", "p.json"), InputError);
  EXPECT_THROW((void)loadPlanJson("/nonexistent/plan.json"), InputError);
}

}  // namespace
}  // namespace bi::planning
