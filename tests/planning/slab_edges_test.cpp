// Legs over soffits and decks carry the distances from their sweep line to the slab's edges
// (from the bridge's surfaces), through the planner and through plan JSON.

#include <gtest/gtest.h>

#include "bridge/load.hpp"
#include "core/input_error.hpp"
#include "planning/plan_json.hpp"
#include "planning/plan_svg.hpp"
#include "planning/planner.hpp"

namespace bi::planning {
namespace {

// Two 40 m spans with a 14 m deck (4.5 m overhangs on a 5 m box): the deck top splits into
// two 7 m lanes per span, the right girder face and columns stay whole.
bridge::LoadedBridge wideDeck() {
  return bridge::parseBridge(
      "supports:\n"
      "  - {x_m: 0, width_m: 2, depth_m: 5, ground_z_m: 0}\n"
      "  - {x_m: 40, width_m: 2, depth_m: 5, ground_z_m: 0}\n"
      "  - {x_m: 80, width_m: 2, depth_m: 5, ground_z_m: 0}\n"
      "girder: {depth_m: 3, bottom_width_m: 5, deck_width_m: 14}\n"
      "profile: {start_z_m: 15}\n"
      "inspect: {faces: [right, top]}\n",
      "wide-deck.yaml");
}

Plan wideDeckPlan() {
  const auto bridge = wideDeck();
  PlannerOptions options;
  options.launch = geometry::Vec3(0.0, -12.0, 0.5);
  auto result = planInspection(bridge, options);
  EXPECT_TRUE(result.plan.has_value()) << result.failure;
  return result.plan ? *result.plan : Plan{};
}

const Leg* firstLegOver(const Plan& plan, const std::string& surface_prefix) {
  for (const auto& leg : plan.legs) {
    if (leg.kind != LegKind::Hop && leg.surface.rfind(surface_prefix, 0) == 0) return &leg;
  }
  return nullptr;
}

TEST(SlabEdges, LegsOverDeckLanesCarryTheirLanesEdgesAndNoOtherLegDoes) {
  const auto bridge = wideDeck();
  ASSERT_EQ(bridge.surfaces.surfaces.size(), 3u + 2u + 4u);
  const Plan plan = wideDeckPlan();
  ASSERT_FALSE(plan.legs.empty());
  int slab_legs = 0;
  for (const auto& leg : plan.legs) {
    const bridge::Surface* surface = bridge.surfaces.find(leg.surface);
    if (leg.kind == LegKind::Hop || surface == nullptr || !surface->slab_edges) {
      EXPECT_FALSE(leg.slab_edges.has_value()) << toString(leg.kind) << " " << leg.surface;
      continue;
    }
    ++slab_legs;
    ASSERT_TRUE(leg.slab_edges.has_value()) << leg.surface;
    EXPECT_EQ(leg.slab_edges->left_m, surface->slab_edges->left_m) << leg.surface;
    EXPECT_EQ(leg.slab_edges->right_m, surface->slab_edges->right_m) << leg.surface;
  }
  EXPECT_GE(slab_legs, 4);  // every lane is inspected once
  // The right lane's sweep is 3.5 m from the right (-y) deck edge and 10.5 m from the left.
  const Leg* right_lane = firstLegOver(plan, "TOP-B.1");  // columns A, C, E; spans B, D
  ASSERT_NE(right_lane, nullptr);
  EXPECT_NEAR(right_lane->slab_edges->right_m, 3.5, 1e-12);
  EXPECT_NEAR(right_lane->slab_edges->left_m, 10.5, 1e-12);
  EXPECT_NEAR(right_lane->entry.position.y(), -3.5, 1e-9);
}

TEST(SlabEdges, TheSvgSaysThemInEachSlabLegsTitle) {
  const std::string svg = planSvg(wideDeck().surfaces, wideDeckPlan());
  EXPECT_NE(svg.find("TOP-B.1 T"), std::string::npos);
  EXPECT_NE(svg.find("slab edges left 10.50 m, right 3.50 m</title>"), std::string::npos);
  EXPECT_NE(svg.find("slab edges left 3.50 m, right 10.50 m</title>"), std::string::npos);
}

TEST(SlabEdges, JsonWritesThemAndReadsThemBack) {
  const Plan plan = wideDeckPlan();
  const auto json = planToJson(plan);
  bool saw_edges = false;
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    const auto& field = json.at("legs").at(i).at("slab_edges_m");
    if (!plan.legs[i].slab_edges) {
      EXPECT_TRUE(field.is_null()) << i;
      continue;
    }
    saw_edges = true;
    EXPECT_EQ(field.at("left").get<double>(), plan.legs[i].slab_edges->left_m);
    EXPECT_EQ(field.at("right").get<double>(), plan.legs[i].slab_edges->right_m);
  }
  EXPECT_TRUE(saw_edges);
  for (const int indent : {-1, 2}) {
    const Plan back = parsePlanJson(writePlanJson(plan, indent), "plan.json");
    ASSERT_EQ(back.legs.size(), plan.legs.size());
    for (std::size_t i = 0; i < plan.legs.size(); ++i) {
      ASSERT_EQ(back.legs[i].slab_edges.has_value(), plan.legs[i].slab_edges.has_value()) << i;
      if (!plan.legs[i].slab_edges) continue;
      EXPECT_EQ(back.legs[i].slab_edges->left_m, plan.legs[i].slab_edges->left_m) << i;
      EXPECT_EQ(back.legs[i].slab_edges->right_m, plan.legs[i].slab_edges->right_m) << i;
    }
  }
}

TEST(SlabEdges, PlansWrittenBeforeTheFieldStillLoad) {
  auto json = planToJson(wideDeckPlan());
  for (auto& leg : json.at("legs")) leg.erase("slab_edges_m");
  const Plan old = planFromJson(json, "old.json");
  for (const auto& leg : old.legs) EXPECT_FALSE(leg.slab_edges.has_value());
}

std::string fieldOfError(const nlohmann::json& json) {
  try {
    (void)planFromJson(json, "p.json");
  } catch (const InputError& error) {
    return error.field();
  }
  return "<accepted>";
}

TEST(SlabEdges, BadValuesAreRefusedNamingTheField) {
  const auto good = planToJson(wideDeckPlan());
  std::size_t slab = 0;
  std::size_t hop = 0;
  for (std::size_t i = 0; i < good.at("legs").size(); ++i) {
    const auto& leg = good.at("legs").at(i);
    if (!leg.at("slab_edges_m").is_null() && slab == 0) slab = i;
    if (leg.at("kind") == "hop" && hop == 0) hop = i;
  }
  ASSERT_GT(slab, 0u);
  ASSERT_GT(hop, 0u);
  const std::string at = "legs[" + std::to_string(slab) + "].slab_edges_m";
  auto json = good;
  json["legs"][slab]["slab_edges_m"] = "3.5";
  EXPECT_EQ(fieldOfError(json), at);
  json = good;
  json["legs"][slab]["slab_edges_m"]["left"] = -1.0;
  EXPECT_EQ(fieldOfError(json), at + ".left");
  json = good;
  json["legs"][slab]["slab_edges_m"]["right"] = nullptr;  // what a NaN becomes in JSON
  EXPECT_EQ(fieldOfError(json), at + ".right");
  json = good;
  json["legs"][slab]["slab_edges_m"].erase("right");
  EXPECT_EQ(fieldOfError(json), at + ".right");
  json = good;
  json["legs"][slab]["slab_edges_m"]["centre"] = 7.0;
  EXPECT_EQ(fieldOfError(json), at + ".centre");
  json = good;
  json["legs"][hop]["slab_edges_m"] = {{"left", 1.0}, {"right", 1.0}};
  EXPECT_EQ(fieldOfError(json), "legs[" + std::to_string(hop) + "].slab_edges_m");
  json = good;
  json["legs"][slab]["slab_edges_m"] = nullptr;  // null: no edges, like a girder leg
  EXPECT_EQ(fieldOfError(json), "<accepted>");
}

}  // namespace
}  // namespace bi::planning
