// Soffit and deck lanes: a slab wider than inspect.slab_lane_width_m is split across the bridge
// into equal lanes, each its own surface; every slab surface knows how far its sweep line is
// from the slab's two edges.

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "bridge/surface_ids.hpp"
#include "bridge/test_support.hpp"

namespace {

using bi::bridge::Face;
using bi::bridge::LoadedBridge;
using bi::bridge::Routine;
using bi::bridge::Surface;
using bi::bridge::SurfaceKind;
using bi::geometry::Vec3;
using bi::test::loadExample;

// The VTTI example with another lane width (the file's other fields unchanged).
LoadedBridge vttiWithLaneWidth(double lane_width_m) {
  std::string text = bi::test::readExampleText("vtti-smart-road.yaml");
  const std::string field = "  slab_lane_width_m: 7.0";
  const auto at = text.find(field);
  EXPECT_NE(at, std::string::npos);
  if (at != std::string::npos) {
    text.replace(at, field.size(), "  slab_lane_width_m: " + std::to_string(lane_width_m));
  }
  return bi::bridge::parseBridge(text, "vtti-lanes.yaml");
}

// The slab surfaces of one span and face, in lane order (-y first).
std::vector<const Surface*> lanesOf(const LoadedBridge& bridge, Face face, int span) {
  std::vector<const Surface*> lanes;
  for (const auto& s : bridge.surfaces.surfaces) {
    if (s.face == face && s.index_along_bridge == span) lanes.push_back(&s);
  }
  return lanes;
}

// A lane polygon's extent across the bridge at each of its stations: x → (min y, max y).
std::map<double, std::pair<double, double>> crossSections(const Surface& surface) {
  std::map<double, std::pair<double, double>> out;
  for (const auto& v : surface.polygon.vertices) {
    auto [it, fresh] = out.try_emplace(v.x(), v.y(), v.y());
    if (!fresh) {
      it->second.first = std::min(it->second.first, v.y());
      it->second.second = std::max(it->second.second, v.y());
    }
  }
  return out;
}

TEST(SlabLanes, LaneIdsKeepTheSpanIdForOneLaneAndNumberFromTheRightEdge) {
  EXPECT_EQ(bi::bridge::laneSurfaceId("TOP-B", 0, 1), "TOP-B");
  EXPECT_EQ(bi::bridge::laneSurfaceId("TOP-B", 0, 2), "TOP-B.1");
  EXPECT_EQ(bi::bridge::laneSurfaceId("BOT-AA", 11, 12), "BOT-AA.12");
}

TEST(SlabLanes, VttiDeckIsTwoLanesTheSoffitOneThirtyThreeSurfaces) {
  const auto bridge = loadExample("vtti-smart-road.yaml");
  const auto& surfaces = bridge.surfaces.surfaces;
  ASSERT_EQ(surfaces.size(), 33u);
  std::vector<std::string> slab_ids;
  for (const auto& s : surfaces) {
    if (s.kind == SurfaceKind::Bottom || s.kind == SurfaceKind::Top) slab_ids.push_back(s.id);
  }
  const std::vector<std::string> expected{
      "BOT-A",   "BOT-C",   "BOT-E",   "BOT-G",   "BOT-I",   "TOP-A.1", "TOP-A.2", "TOP-C.1",
      "TOP-C.2", "TOP-E.1", "TOP-E.2", "TOP-G.1", "TOP-G.2", "TOP-I.1", "TOP-I.2"};
  EXPECT_EQ(slab_ids, expected);
  EXPECT_EQ(bi::bridge::slabLaneCount(*bridge.model, 0, Face::Top), 2);
  EXPECT_EQ(bi::bridge::slabLaneCount(*bridge.model, 0, Face::Bottom), 1);  // 6.5 m <= 7 m
  EXPECT_EQ(bi::bridge::slabLaneCount(*bridge.model, 0, Face::Left), 1);
}

TEST(SlabLanes, FourteenMetreDeckInTwoLanesSweepsThreeAndAHalfMetresFromEachEdge) {
  const auto bridge = loadExample("vtti-smart-road.yaml");
  const Surface& right = *bridge.surfaces.find("TOP-C.1");
  const Surface& left = *bridge.surfaces.find("TOP-C.2");
  ASSERT_TRUE(right.slab_edges && left.slab_edges);
  EXPECT_NEAR(right.slab_edges->right_m, 3.5, 1e-12);
  EXPECT_NEAR(right.slab_edges->left_m, 10.5, 1e-12);
  EXPECT_NEAR(left.slab_edges->right_m, 10.5, 1e-12);
  EXPECT_NEAR(left.slab_edges->left_m, 3.5, 1e-12);
  for (const Surface* lane : {&right, &left}) {
    const double y = lane == &right ? -3.5 : 3.5;
    EXPECT_EQ(lane->routines, (std::array{Routine::TR, Routine::TL}));
    EXPECT_DOUBLE_EQ(lane->standoff_m, 5.0);
    for (const auto& node : lane->nodes) {
      EXPECT_NEAR(node.position.y(), y, 1e-9) << lane->id;
      EXPECT_NEAR(node.position.z(), bridge.model->deckTopZ(node.position.x()) + 5.0, 1e-3);
    }
    // Pier to pier (137 m), 7 m wide, on the 1 % grade.
    EXPECT_NEAR(lane->polygon.area(), 7.0 * 137.0 * std::sqrt(1.0 + 0.01 * 0.01), 1e-6) << lane->id;
  }
  // Both lanes sweep the same stretch of deck, side by side.
  EXPECT_NEAR(right.nodes[0].position.x(), left.nodes[0].position.x(), 1e-12);
  EXPECT_NEAR(right.nodes[1].position.x(), left.nodes[1].position.x(), 1e-12);
}

TEST(SlabLanes, OneLaneKeepsTheSurfacesOfAWholeSpanBitForBit) {
  // A narrow bridge (deck = box top = 5 m): the ids, nodes and polygons surfaces had before
  // lanes existed.
  const auto bridge = bi::bridge::parseBridge(
      bi::test::smallModelText() + "inspect: {faces: [bottom, top]}\n", "narrow.yaml");
  const auto& surfaces = bridge.surfaces.surfaces;
  ASSERT_EQ(surfaces.size(), 4u);
  EXPECT_EQ(surfaces[0].id, "BOT-B");  // columns A, C, E; spans B, D
  EXPECT_EQ(surfaces[1].id, "BOT-D");
  EXPECT_EQ(surfaces[2].id, "TOP-B");
  EXPECT_EQ(surfaces[3].id, "TOP-D");
  // Soffit z 12, a standoff (4.5 m) short of the 2 m wide supports' faces, on the axis.
  EXPECT_EQ(surfaces[0].nodes[0].position, Vec3(5.5, 0.0, 7.5));
  EXPECT_EQ(surfaces[0].nodes[1].position, Vec3(34.5, 0.0, 7.5));
  EXPECT_EQ(surfaces[1].nodes[0].position, Vec3(45.5, 0.0, 7.5));
  // Deck top z 15, over the supports' centre lines.
  EXPECT_EQ(surfaces[2].nodes[0].position, Vec3(0.0, 0.0, 19.5));
  EXPECT_EQ(surfaces[3].nodes[1].position, Vec3(80.0, 0.0, 19.5));
  EXPECT_EQ(surfaces[0].nodes[0].id, 1);
  EXPECT_EQ(surfaces[3].nodes[1].id, 8);
  for (const auto& s : surfaces) {
    ASSERT_TRUE(s.slab_edges) << s.id;
    EXPECT_EQ(s.slab_edges->left_m, 2.5) << s.id;
    EXPECT_EQ(s.slab_edges->right_m, 2.5) << s.id;
    for (const auto& v : s.polygon.vertices) EXPECT_EQ(std::abs(v.y()), 2.5) << s.id;
  }

  // And a wide lane width on VTTI gives back its 28 whole-span surfaces, identical to the ones
  // the default (which only splits the deck) leaves whole.
  const auto whole = vttiWithLaneWidth(1000.0);
  const auto split = loadExample("vtti-smart-road.yaml");
  ASSERT_EQ(whole.surfaces.surfaces.size(), 28u);
  for (const auto& s : whole.surfaces.surfaces) {
    const Surface* same = split.surfaces.find(s.id);
    if (s.kind == SurfaceKind::Top) {
      EXPECT_EQ(same, nullptr) << s.id << " is split on the default lane width";
      continue;
    }
    ASSERT_NE(same, nullptr) << s.id;
    EXPECT_EQ(same->polygon.vertices, s.polygon.vertices) << s.id;
    EXPECT_EQ(same->nodes[0].position, s.nodes[0].position) << s.id;
    EXPECT_EQ(same->nodes[1].position, s.nodes[1].position) << s.id;
    EXPECT_EQ(same->outward_normal, s.outward_normal) << s.id;
  }
}

TEST(SlabLanes, LanesTileTheSlabExactlyAndFollowTheSoffitsVaryingWidth) {
  const auto whole = vttiWithLaneWidth(1000.0);
  const auto split = vttiWithLaneWidth(2.0);  // soffit 6.5 m → 4 lanes, deck 14 m → 7
  EXPECT_EQ(split.surfaces.surfaces.size(), 18u + 5u * 4u + 5u * 7u);
  const auto& model = *split.model;
  for (const Face face : {Face::Bottom, Face::Top}) {
    for (int span = 0; span < 5; ++span) {
      const auto lanes = lanesOf(split, face, span);
      const auto one = lanesOf(whole, face, span);
      ASSERT_EQ(one.size(), 1u);
      ASSERT_EQ(lanes.size(), face == Face::Bottom ? 4u : 7u);
      // Areas sum to the whole span's, and the lanes' area vectors (normals) agree with it.
      double area = 0.0;
      Vec3 area_vector = Vec3::Zero();
      for (const Surface* lane : lanes) {
        area += lane->polygon.area();
        area_vector += lane->polygon.areaVector();
        EXPECT_GT(lane->polygon.normal().dot(one[0]->outward_normal), 1.0 - 1e-9) << lane->id;
      }
      EXPECT_NEAR(area, one[0]->polygon.area(), 1e-9 * one[0]->polygon.area());
      EXPECT_LT((area_vector - one[0]->polygon.areaVector()).norm(), 1e-9 * area);
      // No gap, no overlap: at every station lane k ends exactly where lane k+1 starts, the
      // first starts at the slab's -y edge and the last ends at its +y edge.
      const auto whole_sections = crossSections(*one[0]);
      std::vector<std::map<double, std::pair<double, double>>> sections;
      for (const Surface* lane : lanes) sections.push_back(crossSections(*lane));
      for (const auto& [x, extent] : whole_sections) {
        ASSERT_TRUE(sections.front().count(x)) << x;
        EXPECT_EQ(sections.front().at(x).first, extent.first) << x;
        EXPECT_EQ(sections.back().at(x).second, extent.second) << x;
        for (std::size_t k = 0; k + 1 < sections.size(); ++k) {
          EXPECT_EQ(sections[k].at(x).second, sections[k + 1].at(x).first) << x;
          // Equal lanes: each a fixed fraction of the local width.
          const double width = extent.second - extent.first;
          EXPECT_NEAR(sections[k].at(x).second - sections[k].at(x).first,
                      width / static_cast<double>(lanes.size()), 1e-9);
        }
      }
      // Nodes on each lane's centre line (at the fraction of the local half-width), at the
      // standoff; the edge distances are the centre line's, averaged over the sweep.
      const auto n = static_cast<double>(lanes.size());
      for (std::size_t k = 0; k < lanes.size(); ++k) {
        const Surface& lane = *lanes[k];
        const double centre = -1.0 + (2.0 * static_cast<double>(k) + 1.0) / n;
        for (const auto& node : lane.nodes) {
          // The normal leans along x on a grade or haunch: the foot is behind the node.
          const double x = node.position.x() - lane.standoff_m * lane.outward_normal.x();
          const double half = face == Face::Bottom ? model.bottomHalfWidth(x) : 7.0;
          const Vec3 foot(x, centre * half,
                          face == Face::Bottom ? model.girderBottomZ(x) : model.deckTopZ(x));
          EXPECT_LT((node.position - (foot + lane.standoff_m * lane.outward_normal)).norm(), 1e-9)
              << lane.id;
        }
        ASSERT_TRUE(lane.slab_edges);
        const auto& edges = *lane.slab_edges;
        const auto& whole_edges = *one[0]->slab_edges;
        EXPECT_NEAR(edges.left_m + edges.right_m, 2.0 * whole_edges.left_m, 1e-9) << lane.id;
        EXPECT_NEAR(edges.right_m, (1.0 + centre) * whole_edges.right_m, 1e-9) << lane.id;
        // Mirror lanes are mirror images.
        const auto& mirror = *lanes[lanes.size() - 1 - k]->slab_edges;
        EXPECT_NEAR(edges.left_m, mirror.right_m, 1e-9) << lane.id;
      }
    }
  }
}

TEST(SlabLanes, HaunchedSoffitEdgesAreTheMeanHalfWidthOverTheSweep) {
  // BOT-C runs pier to pier, 7.5 m deep at both ends and 3.5 m at mid-span: the soffit is
  // narrowest at the ends, so the mean half-width lies between the extremes.
  const auto bridge = loadExample("vtti-smart-road.yaml");
  const auto& model = *bridge.model;
  const Surface& soffit = *bridge.surfaces.find("BOT-C");
  ASSERT_TRUE(soffit.slab_edges);
  const double x0 = soffit.nodes[0].position.x();
  const double x1 = soffit.nodes[1].position.x();
  double sum = 0.0;
  constexpr int kSamples = 10000;
  for (int i = 0; i < kSamples; ++i) {
    sum += model.bottomHalfWidth(x0 + (x1 - x0) * (i + 0.5) / kSamples);
  }
  const double mean = sum / kSamples;
  EXPECT_NEAR(soffit.slab_edges->left_m, mean, 2e-3);
  EXPECT_EQ(soffit.slab_edges->left_m, soffit.slab_edges->right_m);
  EXPECT_LT(soffit.slab_edges->left_m, 3.25);
  EXPECT_GT(soffit.slab_edges->left_m, model.bottomHalfWidth(x0));
}

TEST(SlabLanes, OnlySlabsCarryEdgeDistances) {
  for (const std::string name : {"vtti-smart-road.yaml", "paper-five-span-photo.yaml"}) {
    for (const auto& s : loadExample(name).surfaces.surfaces) {
      const bool slab = s.kind == SurfaceKind::Bottom || s.kind == SurfaceKind::Top;
      EXPECT_EQ(s.slab_edges.has_value(), slab) << name << " " << s.id;
    }
  }
}

}  // namespace
