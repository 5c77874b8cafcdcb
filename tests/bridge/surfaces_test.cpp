// Surfaces from the model form: ids, kinds, nodes at standoff, planarity, outward normals.

#include <gtest/gtest.h>

#include <set>

#include "bridge/surface_ids.hpp"
#include "bridge/test_support.hpp"

namespace {

using bi::bridge::Face;
using bi::bridge::Routine;
using bi::bridge::Surface;
using bi::bridge::SurfaceKind;
using bi::geometry::Vec3;
using bi::test::loadExample;

const std::vector<std::string> kExamples{"paper-five-span.yaml", "vtti-smart-road.yaml",
                                         "two-span-curve.yaml"};

double planeDistance(const Surface& surface, const Vec3& point) {
  const auto plane = bi::geometry::Plane::throughPoint(surface.polygon.centroid(),
                                                       surface.polygon.normal());
  return plane.signedDistance(point);
}

TEST(SurfaceIds, SpreadsheetLettersAndFacePrefixes) {
  EXPECT_EQ(bi::bridge::positionLetters(0), "A");
  EXPECT_EQ(bi::bridge::positionLetters(10), "K");
  EXPECT_EQ(bi::bridge::positionLetters(25), "Z");
  EXPECT_EQ(bi::bridge::positionLetters(26), "AA");
  EXPECT_EQ(bi::bridge::positionLetters(701), "ZZ");
  EXPECT_EQ(bi::bridge::positionLetters(702), "AAA");
  EXPECT_EQ(bi::bridge::surfaceId(Face::Right, "C"), "C");
  EXPECT_EQ(bi::bridge::surfaceId(Face::Left, "C"), "L-C");
  EXPECT_EQ(bi::bridge::surfaceId(Face::Bottom, "B"), "BOT-B");
  EXPECT_EQ(bi::bridge::surfaceId(Face::Top, "B"), "TOP-B");
}

TEST(PaperFiveSpan, ElevenSurfacesAToKColumnsAndGirdersAlternate) {
  const auto bridge = loadExample("paper-five-span.yaml");
  const auto& surfaces = bridge.surfaces.surfaces;
  ASSERT_EQ(surfaces.size(), 11u);
  const std::string ids = "ABCDEFGHIJK";
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    const Surface& s = surfaces[k];
    EXPECT_EQ(s.id, std::string(1, ids[k]));
    EXPECT_EQ(s.kind, k % 2 == 0 ? SurfaceKind::Column : SurfaceKind::Girder) << s.id;
    EXPECT_EQ(s.face, Face::Right);
    EXPECT_DOUBLE_EQ(s.standoff_m, 4.5);
    // The paper's node numbers: surface k has nodes k+1 and k+12.
    EXPECT_EQ(s.nodes[0].id, static_cast<int>(k) + 1);
    EXPECT_EQ(s.nodes[1].id, static_cast<int>(k) + 12);
    EXPECT_NEAR(s.outward_normal.y(), -1.0, 1e-12);
    EXPECT_NEAR(s.nodes[0].position.y(), -3.0 - 4.5, 1e-12);
  }
  EXPECT_TRUE(bridge.surfaces.from_model);
  EXPECT_NE(bridge.surfaces.find("K"), nullptr);
  EXPECT_EQ(bridge.surfaces.find("L"), nullptr);
}

TEST(PaperFiveSpan, ColumnTopNodesMeetTheNeighbouringGirderEndNodes) {
  // The paper's tour K up, J left, I down ... needs the column tops and girder ends to meet.
  const auto bridge = loadExample("paper-five-span.yaml");
  const auto& s = bridge.surfaces;
  const Surface& k = *s.find("K");
  const Surface& j = *s.find("J");
  const Surface& i = *s.find("I");
  EXPECT_EQ(k.routines[0], Routine::CU);  // from the foot
  EXPECT_LT(k.nodes[0].position.z(), k.nodes[1].position.z());
  EXPECT_NEAR(k.nodes[0].position.z(), 3.0, 1e-12);            // foot clearance
  EXPECT_NEAR(k.nodes[1].position.z(), 20.0 - 2.5, 1e-12);     // the paper's sweep height
  EXPECT_NEAR((k.nodes[1].position - j.nodes[1].position).norm(), 0.0, 1e-9);
  EXPECT_EQ(j.routines[1], Routine::GL);  // GL sweeps J from its +x end towards I
  EXPECT_NEAR((j.nodes[0].position - i.nodes[1].position).norm(), 0.0, 1e-9);
  EXPECT_EQ(i.routines[1], Routine::CD);
}

TEST(Vtti, AllFacesThirtyThreeSurfacesTheDeckInTwoLanes) {
  const auto bridge = loadExample("vtti-smart-road.yaml");
  const auto& surfaces = bridge.surfaces.surfaces;
  ASSERT_EQ(surfaces.size(), 33u);
  std::vector<std::string> ids;
  for (const auto& s : surfaces) ids.push_back(s.id);
  const std::vector<std::string> expected{
      "A",     "B",     "C",     "D",     "E",     "F",     "G",     "H",     "I",    "L-A",
      "L-B",   "L-C",   "L-D",   "L-E",   "L-F",   "L-G",   "L-H",   "L-I",   "BOT-A", "BOT-C",
      "BOT-E", "BOT-G", "BOT-I", "TOP-A.1", "TOP-A.2", "TOP-C.1", "TOP-C.2", "TOP-E.1",
      "TOP-E.2", "TOP-G.1", "TOP-G.2", "TOP-I.1", "TOP-I.2"};
  EXPECT_EQ(ids, expected);
  int counts[4] = {0, 0, 0, 0};
  for (const auto& s : surfaces) ++counts[static_cast<int>(s.kind)];
  EXPECT_EQ(counts[static_cast<int>(SurfaceKind::Girder)], 10);
  EXPECT_EQ(counts[static_cast<int>(SurfaceKind::Column)], 8);
  EXPECT_EQ(counts[static_cast<int>(SurfaceKind::Bottom)], 5);
  EXPECT_EQ(counts[static_cast<int>(SurfaceKind::Top)], 10);
  EXPECT_DOUBLE_EQ(bridge.surfaces.find("TOP-C.1")->standoff_m, 5.0);
}

TEST(Vtti, RoutineDirectionsFollowTheConventions) {
  const auto bridge = loadExample("vtti-smart-road.yaml");
  for (const auto& s : bridge.surfaces.surfaces) {
    const Vec3 forward = s.nodes[1].position - s.nodes[0].position;  // what routines[0] does
    switch (s.kind) {
      case SurfaceKind::Column:
        EXPECT_EQ(s.routines[0], Routine::CU);
        EXPECT_GT(forward.z(), 0.0);
        break;
      case SurfaceKind::Girder:
        // Right face: GR moves +x. Left face: GR moves -x, so the +x sweep is GL.
        EXPECT_EQ(s.routines[0], s.face == Face::Right ? Routine::GR : Routine::GL) << s.id;
        EXPECT_GT(forward.x(), 0.0);
        break;
      case SurfaceKind::Bottom:
        EXPECT_EQ(s.routines[0], Routine::BR);
        EXPECT_GT(forward.x(), 0.0);
        break;
      case SurfaceKind::Top:
        EXPECT_EQ(s.routines[0], Routine::TR);
        EXPECT_GT(forward.x(), 0.0);
        break;
    }
  }
}

TEST(AllExamples, NodeIdsAreOneBasedUniqueAndDense) {
  for (const auto& name : kExamples) {
    const auto bridge = loadExample(name);
    std::set<int> ids;
    for (const auto& s : bridge.surfaces.surfaces) {
      ids.insert(s.nodes[0].id);
      ids.insert(s.nodes[1].id);
    }
    EXPECT_EQ(ids.size(), 2 * bridge.surfaces.surfaces.size()) << name;
    EXPECT_EQ(*ids.begin(), 1) << name;
    EXPECT_EQ(*ids.rbegin(), static_cast<int>(ids.size())) << name;
  }
}

TEST(AllExamples, SideAndColumnFacesArePlanarAndPrismaticHorizontalFacesToo) {
  for (const auto& name : kExamples) {
    const auto bridge = loadExample(name);
    for (const auto& s : bridge.surfaces.surfaces) {
      const double error = s.polygon.planarityError();
      if (s.kind == SurfaceKind::Girder || s.kind == SurfaceKind::Column) {
        EXPECT_LT(error, 1e-9) << name << " " << s.id;
      }
      EXPECT_GT(s.polygon.area(), 1.0) << name << " " << s.id;
    }
  }
  // Constant depth and a straight grade: the soffits are planes.
  for (const auto& s : loadExample("paper-five-span.yaml").surfaces.surfaces) {
    EXPECT_LT(s.polygon.planarityError(), 1e-9);
  }
}

TEST(Vtti, HaunchedSoffitPolygonsFollowTheHaunch) {
  const auto bridge = loadExample("vtti-smart-road.yaml");
  const auto& m = *bridge.model;
  const Surface& soffit = *bridge.surfaces.find("BOT-C");  // span 2, pier to pier
  double lowest = 1e9;
  double highest = -1e9;
  for (const auto& v : soffit.polygon.vertices) {
    EXPECT_NEAR(v.z(), m.girderBottomZ(v.x()), 1e-9);
    lowest = std::min(lowest, v.z());
    highest = std::max(highest, v.z());
  }
  EXPECT_NEAR(lowest, m.girderBottomZ(98.0), 1e-9);  // deepest over the first pier
  EXPECT_GT(highest - lowest, 3.5);                  // 4 m of haunch minus 1 % grade over it
  // A curved soffit is not a plane: the polygon says so rather than hiding it.
  EXPECT_GT(soffit.polygon.planarityError(), 0.5);
}

TEST(AllExamples, NormalsPointOutwardAndAgreeWithTheVertexOrder) {
  for (const auto& name : kExamples) {
    const auto bridge = loadExample(name);
    for (const auto& s : bridge.surfaces.surfaces) {
      EXPECT_NEAR(s.outward_normal.norm(), 1.0, 1e-12);
      EXPECT_GT(s.polygon.normal().dot(s.outward_normal), 0.99) << name << " " << s.id;
      switch (s.face) {
        case Face::Right: EXPECT_LT(s.outward_normal.y(), -0.9) << s.id; break;
        case Face::Left: EXPECT_GT(s.outward_normal.y(), 0.9) << s.id; break;
        case Face::Bottom: EXPECT_LT(s.outward_normal.z(), -0.99) << s.id; break;
        case Face::Top: EXPECT_GT(s.outward_normal.z(), 0.99) << s.id; break;
      }
    }
  }
}

TEST(AllExamples, NodesAreAtTheStandoffFromTheirSurfacePlane) {
  for (const auto& name : kExamples) {
    const auto bridge = loadExample(name);
    for (const auto& s : bridge.surfaces.surfaces) {
      if (s.polygon.planarityError() > 1e-9) continue;  // curved soffits: see the ray test
      for (const auto& node : s.nodes) {
        EXPECT_NEAR(planeDistance(s, node.position), s.standoff_m, 1e-9)
            << name << " " << s.id << " node " << node.id;
      }
    }
  }
}

TEST(AllExamples, ARayFromEachNodeBackAlongTheNormalMeetsTheStructureAtTheStandoff) {
  // The node's foot lies on the solid, so the surface is the first thing a ray from the node
  // meets. Column tops are beside the girder, not the column: only column feet are checked.
  for (const auto& name : kExamples) {
    const auto bridge = loadExample(name);
    ASSERT_TRUE(bridge.solids.has_value());
    for (const auto& s : bridge.surfaces.surfaces) {
      for (std::size_t i = 0; i < 2; ++i) {
        if (s.kind == SurfaceKind::Column && i == 1) continue;
        bi::geometry::Ray ray{s.nodes[i].position, -s.outward_normal};
        const auto hit = bi::geometry::intersectBruteForce(bridge.solids->mesh, ray, 100.0);
        ASSERT_TRUE(hit.has_value()) << name << " " << s.id;
        // A curved (haunched) soffit is meshed as chords between 2 m stations: within 1 cm.
        const double tolerance = s.polygon.planarityError() > 1e-9 ? 1e-2 : 1e-6;
        EXPECT_NEAR(hit->distance, s.standoff_m, tolerance)
            << name << " " << s.id << " node " << i;
      }
    }
  }
}

TEST(Vtti, ColumnTopNodesAreNearTheGirderEndNodes) {
  const auto bridge = loadExample("vtti-smart-road.yaml");
  const auto& s = bridge.surfaces;
  // Pier B sits between spans A and C; its top node is at their common end, offset only by
  // the pier being wider across than the girder's web.
  const Vec3 top = s.find("B")->nodes[1].position;
  EXPECT_LT((top - s.find("A")->nodes[1].position).norm(), 1.0);
  EXPECT_LT((top - s.find("C")->nodes[0].position).norm(), 1.0);
}

// VTTI's abutment seats are 16 m across under a 14 m deck: a side sweep ending over the seat's
// centre line would pass about a metre above it. It ends a standoff clear instead (to within the
// haunch's shift of the node), while a sweep ending over a pier keeps its node on the pier's
// centre line.
TEST(Vtti, SideSweepsEndClearOfTheAbutmentSeats) {
  const auto bridge = loadExample("vtti-smart-road.yaml");
  ASSERT_TRUE(bridge.model.has_value());
  const auto& model = *bridge.model;
  const auto distanceToBox = [](const Vec3& p, const bi::geometry::Aabb& box) {
    const Vec3 d = (box.min - p).cwiseMax(p - box.max).cwiseMax(Vec3::Zero());
    return d.norm();
  };
  const auto first_seat = model.columnBox(0);
  const auto last_seat = model.columnBox(model.supports.size() - 1);
  for (const char* id : {"A", "L-A"}) {
    const Surface& span = *bridge.surfaces.find(id);
    EXPECT_GE(distanceToBox(span.nodes[0].position, first_seat), span.standoff_m - 0.1) << id;
    EXPECT_NEAR(span.nodes[1].position.x(), 98.0, 0.05) << id;  // pier B's centre line
  }
  for (const char* id : {"I", "L-I"}) {
    const Surface& span = *bridge.surfaces.find(id);
    EXPECT_GE(distanceToBox(span.nodes[1].position, last_seat), span.standoff_m - 0.1) << id;
    EXPECT_LT(span.nodes[1].position.x(), 602.0) << id;  // the seat's face is at x = 606
    EXPECT_NEAR(span.nodes[0].position.x(), 509.0, 0.05) << id;  // pier H's centre line
  }
}

TEST(Inspection, StandoffAsOneNumberOrPerKind) {
  const auto one = bi::bridge::parseBridge(
      bi::test::smallModelText() + "inspect: {faces: [left, top], standoff_m: 6}\n", "one.yaml");
  for (const auto& s : one.surfaces.surfaces) EXPECT_DOUBLE_EQ(s.standoff_m, 6.0);
  EXPECT_EQ(one.surfaces.surfaces.size(), 5u + 2u);  // 3 columns + 2 spans on the left, 2 tops
  const auto per_kind = bi::bridge::parseBridge(
      bi::test::smallModelText() +
          "inspect: {faces: [right], standoff_m: {girder: 3, column: 5}}\n",
      "kinds.yaml");
  EXPECT_DOUBLE_EQ(per_kind.surfaces.find("A")->standoff_m, 5.0);
  EXPECT_DOUBLE_EQ(per_kind.surfaces.find("B")->standoff_m, 3.0);
}

TEST(Inspection, AbutmentsGetNoLettersAndSpansStartAtA) {
  const auto bridge = loadExample("two-span-curve.yaml");
  std::vector<std::string> ids;
  for (const auto& s : bridge.surfaces.surfaces) ids.push_back(s.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"A", "B", "C", "BOT-A", "BOT-C"}));
  EXPECT_EQ(bridge.surfaces.find("B")->kind, SurfaceKind::Column);
}

}  // namespace
