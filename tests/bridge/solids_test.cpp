// Solids: closed meshes, one part per piece, and ray casts that hit what they should.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include "bridge/test_support.hpp"

namespace {

using bi::bridge::SolidKind;
using bi::bridge::Solids;
using bi::geometry::Ray;
using bi::geometry::Vec3;
using bi::test::loadExample;

using Key = std::tuple<long long, long long, long long>;

Key keyOf(const Vec3& v) {
  auto q = [](double value) { return static_cast<long long>(std::llround(value * 1e6)); };
  return {q(v.x()), q(v.y()), q(v.z())};
}

// A closed triangle soup: every undirected edge of a part is used an even number of times.
void expectClosed(const Solids& solids, const std::string& name) {
  std::map<std::uint32_t, std::map<std::pair<Key, Key>, int>> edges;
  const auto& mesh = solids.mesh;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const std::uint32_t corners[3] = {tri.a, tri.b, tri.c};
    for (int e = 0; e < 3; ++e) {
      Key a = keyOf(mesh.vertices[corners[e]]);
      Key b = keyOf(mesh.vertices[corners[(e + 1) % 3]]);
      if (b < a) std::swap(a, b);
      ++edges[mesh.tags[t]][{a, b}];
    }
  }
  EXPECT_EQ(edges.size(), solids.parts.size()) << name;
  for (const auto& [tag, counts] : edges) {
    int odd = 0;
    for (const auto& [edge, count] : counts) odd += count % 2;
    EXPECT_EQ(odd, 0) << name << ": part " << solids.parts[tag].name << " is not closed";
  }
}

struct Hit {
  double distance = 0.0;
  SolidKind kind = SolidKind::Clutter;
};

std::optional<Hit> cast(const Solids& solids, const Vec3& origin, const Vec3& direction) {
  const auto hit = bi::geometry::intersectBruteForce(solids.mesh, Ray{origin, direction.normalized()},
                                                     1000.0);
  if (!hit) return std::nullopt;
  return Hit{hit->distance, solids.parts[solids.mesh.tags[hit->triangle]].kind};
}

TEST(Solids, AllExamplesAreClosedAndTagged) {
  for (const auto& name : {"paper-five-span.yaml", "vtti-smart-road.yaml", "two-span-curve.yaml"}) {
    const auto bridge = loadExample(name);
    ASSERT_TRUE(bridge.solids.has_value());
    ASSERT_EQ(bridge.solids->mesh.tags.size(), bridge.solids->mesh.triangles.size());
    for (const auto tag : bridge.solids->mesh.tags) ASSERT_LT(tag, bridge.solids->parts.size());
    expectClosed(*bridge.solids, name);
  }
}

TEST(Solids, PaperFiveSpanHasOnePartPerPiece) {
  const auto solids = *loadExample("paper-five-span.yaml").solids;
  int counts[6] = {0, 0, 0, 0, 0, 0};
  for (const auto& part : solids.parts) ++counts[static_cast<int>(part.kind)];
  EXPECT_EQ(counts[static_cast<int>(SolidKind::Girder)], 5);
  EXPECT_EQ(counts[static_cast<int>(SolidKind::Deck)], 5);
  EXPECT_EQ(counts[static_cast<int>(SolidKind::Column)], 6);
  EXPECT_EQ(counts[static_cast<int>(SolidKind::Terrain)], 1);
  EXPECT_EQ(counts[static_cast<int>(SolidKind::Abutment)], 0);
  EXPECT_EQ(solids.parts[10].name, "column A");
  EXPECT_EQ(solids.parts[15].name, "column K");
}

TEST(Solids, RaysFromOutsideHitWhereExpected) {
  const auto solids = *loadExample("paper-five-span.yaml").solids;
  // Towards column E's right face (y = -3) from 50 m out.
  auto hit = cast(solids, {90.0, -50.0, 8.0}, {0.0, 1.0, 0.0});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 47.0, 1e-9);
  EXPECT_EQ(hit->kind, SolidKind::Column);
  // Between columns, at girder height: the girder's side.
  hit = cast(solids, {60.0, -50.0, 17.0}, {0.0, 1.0, 0.0});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 47.0, 1e-9);
  EXPECT_EQ(hit->kind, SolidKind::Girder);
  // Straight down onto the deck (z = 20) and up onto the soffit (z = 16).
  hit = cast(solids, {60.0, 0.0, 100.0}, {0.0, 0.0, -1.0});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 80.0, 1e-9);
  EXPECT_EQ(hit->kind, SolidKind::Deck);
  hit = cast(solids, {60.0, 0.0, 10.0}, {0.0, 0.0, 1.0});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 6.0, 1e-9);
  EXPECT_EQ(hit->kind, SolidKind::Girder);
  // Beside the bridge, down: the ground.
  hit = cast(solids, {60.0, -40.0, 10.0}, {0.0, 0.0, -1.0});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 10.0, 1e-9);
  EXPECT_EQ(hit->kind, SolidKind::Terrain);
  // Above the deck, level: nothing.
  EXPECT_FALSE(cast(solids, {60.0, -50.0, 25.0}, {0.0, 1.0, 0.0}));
  // An oblique ray under the girder between columns reaches the far-side ground, not a column.
  hit = cast(solids, {22.5, -50.0, 10.0}, {0.0, 1.0, -0.1});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->kind, SolidKind::Terrain);
}

TEST(Solids, VttiHaunchedSoffitAndInclinedWebsAreWhereTheModelSaysTheyAre) {
  const auto bridge = loadExample("vtti-smart-road.yaml");
  const auto& m = *bridge.model;
  const auto& solids = *bridge.solids;
  for (const double x : {150.0, 166.5, 200.0, 303.5}) {
    const double z0 = m.groundZ(x) + 0.5;
    const auto up2 = cast(solids, {x, 0.0, z0}, {0.0, 0.0, 1.0});
    ASSERT_TRUE(up2) << x;
    // The mesh is linear between 2 m stations: within a few mm of the parabola.
    EXPECT_NEAR(z0 + up2->distance, m.girderBottomZ(x), 5e-3) << x;
    EXPECT_EQ(up2->kind, SolidKind::Girder);
  }
  // Horizontally at the web's mid-height at mid-span: hits the inclined web where it should.
  const double x = 303.5;
  const double z = 0.5 * (m.girderBottomZ(x) + m.deckUndersideZ(x));
  const auto side = cast(solids, {x, -60.0, z}, {0.0, 1.0, 0.0});
  ASSERT_TRUE(side);
  EXPECT_NEAR(-60.0 + side->distance, -m.webHalfWidthAt(x, z), 1e-6);
}

TEST(Solids, TerrainFollowsThePolylineAndExtendsBeyondTheBridge) {
  const auto bridge = loadExample("two-span-curve.yaml");
  const auto& solids = *bridge.solids;
  for (const double x : {-60.0, 25.0, 75.0, 160.0}) {
    const auto down = cast(solids, {x, -30.0, 50.0}, {0.0, 0.0, -1.0});
    ASSERT_TRUE(down) << x;
    EXPECT_EQ(down->kind, SolidKind::Terrain);
    EXPECT_NEAR(50.0 - down->distance, bridge.model->groundZ(x), 1e-9) << x;
  }
}

}  // namespace
