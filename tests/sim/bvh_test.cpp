#include "sim/bvh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/mesh.hpp"
#include "sim/world.hpp"
#include "test_world.hpp"

namespace bi::sim {
namespace {

using geometry::Vec3;

geometry::TriangleMesh randomScene(std::mt19937_64& rng) {
  geometry::TriangleMesh mesh;
  std::uniform_real_distribution<double> pos(-30.0, 30.0);
  std::uniform_real_distribution<double> size(0.2, 8.0);
  for (std::uint32_t i = 0; i < 60; ++i) {
    const Vec3 lo(pos(rng), pos(rng), pos(rng));
    geometry::appendBox(mesh, lo, lo + Vec3(size(rng), size(rng), size(rng)), i);
  }
  std::uniform_real_distribution<double> jitter(-3.0, 3.0);
  for (std::uint32_t i = 0; i < 400; ++i) {  // loose triangles, some thin, some overlapping
    const Vec3 a(pos(rng), pos(rng), pos(rng));
    mesh.addTriangle(a, a + Vec3(jitter(rng), jitter(rng), jitter(rng)),
                     a + Vec3(jitter(rng), jitter(rng), jitter(rng)), 100 + i);
  }
  return mesh;
}

Vec3 randomDirection(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 d(n(rng), n(rng), n(rng));
  return d.normalized();
}

TEST(Bvh, NearestHitMatchesBruteForceOnRandomRays) {
  std::mt19937_64 rng(42);
  const auto mesh = randomScene(rng);
  const Bvh bvh(mesh);
  ASSERT_EQ(bvh.triangleCount(), mesh.size());
  std::uniform_real_distribution<double> pos(-40.0, 40.0);
  int hits = 0;
  int distance_mismatches = 0;
  for (int i = 0; i < 5000; ++i) {
    geometry::Ray ray{Vec3(pos(rng), pos(rng), pos(rng)), randomDirection(rng)};
    // Some rays axis-aligned: the slab test's zero-direction cases.
    if (i % 10 == 0) ray.direction = Vec3::Unit(i % 3) * (i % 20 == 0 ? 1.0 : -1.0);
    const double max_distance = i % 3 == 0 ? 15.0 : 200.0;
    const auto expected = geometry::intersectBruteForce(mesh, ray, max_distance);
    const auto actual = bvh.intersect(ray, max_distance);
    ASSERT_EQ(expected.has_value(), actual.has_value()) << "ray " << i;
    if (!expected) continue;
    ++hits;
    if (std::abs(expected->distance - actual->distance) > 1e-9) ++distance_mismatches;
    // The same triangle, unless the ray meets two at the same distance (a shared edge).
    if (expected->triangle != actual->triangle) {
      const auto& t = mesh.triangles[actual->triangle];
      const auto again = geometry::intersectTriangle(ray, mesh.vertices[t.a], mesh.vertices[t.b],
                                                     mesh.vertices[t.c]);
      EXPECT_TRUE(again && std::abs(*again - expected->distance) < 1e-9) << "ray " << i;
    }
  }
  EXPECT_GT(hits, 400);  // the test exercises hits, not only misses
  EXPECT_EQ(distance_mismatches, 0);
}

TEST(Bvh, NearestDistanceMatchesSampling) {
  std::mt19937_64 rng(7);
  const auto mesh = randomScene(rng);
  const Bvh bvh(mesh);
  std::uniform_real_distribution<double> pos(-40.0, 40.0);
  for (int i = 0; i < 300; ++i) {
    const Vec3 p(pos(rng), pos(rng), pos(rng));
    // Brute force through many rays is not a distance; use the vertices of a fine sampling
    // of each triangle instead: an upper bound that must be >= the BVH's exact answer, and
    // close to it.
    double bound = 1e300;
    for (const auto& t : mesh.triangles) {
      const Vec3& a = mesh.vertices[t.a];
      const Vec3& b = mesh.vertices[t.b];
      const Vec3& c = mesh.vertices[t.c];
      for (int u = 0; u <= 12; ++u) {
        for (int v = 0; u + v <= 12; ++v) {
          const Vec3 q = a + (b - a) * (u / 12.0) + (c - a) * (v / 12.0);
          bound = std::min(bound, (q - p).norm());
        }
      }
    }
    const auto exact = bvh.nearestDistance(p, 1e6);
    ASSERT_TRUE(exact.has_value());
    EXPECT_LE(*exact, bound + 1e-9);
    EXPECT_GT(*exact, bound - 1.0);  // sampling spacing is under 1 m on these triangles
  }
}

TEST(Bvh, DistanceToABoxIsExact) {
  geometry::TriangleMesh mesh;
  geometry::appendBox(mesh, {0, 0, 0}, {2, 2, 2}, 0);
  const Bvh bvh(mesh);
  EXPECT_NEAR(*bvh.nearestDistance({5, 1, 1}, 100.0), 3.0, 1e-12);
  EXPECT_NEAR(*bvh.nearestDistance({3, 3, 1}, 100.0), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(*bvh.nearestDistance({1, 1, 1}, 100.0), 1.0, 1e-12);  // inside: nearest face
  EXPECT_FALSE(bvh.nearestDistance({50, 1, 1}, 10.0).has_value());
}

TEST(Bvh, BadRaysAndEmptyMeshesHaveNoHit) {
  const Bvh empty;
  EXPECT_FALSE(empty.intersect({Vec3::Zero(), Vec3::UnitX()}, 10.0));
  geometry::TriangleMesh mesh;
  geometry::appendBox(mesh, {1, -1, -1}, {2, 1, 1}, 0);
  const Bvh bvh(mesh);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(bvh.intersect({Vec3(nan, 0, 0), Vec3::UnitX()}, 10.0));
  EXPECT_FALSE(bvh.intersect({Vec3::Zero(), Vec3(nan, 0, 0)}, 10.0));
  EXPECT_FALSE(bvh.intersect({Vec3::Zero(), Vec3::Zero()}, 10.0));
  EXPECT_FALSE(bvh.intersect({Vec3::Zero(), Vec3::UnitX()}, nan));
  EXPECT_FALSE(bvh.intersect({Vec3::Zero(), Vec3::UnitX()}, 0.5));  // beyond max distance
  EXPECT_NEAR(bvh.intersect({Vec3::Zero(), Vec3::UnitX()}, 10.0)->distance, 1.0, 1e-12);
  EXPECT_FALSE(bvh.nearestDistance(Vec3(nan, 0, 0), 10.0));
}

TEST(Bvh, MeshWithNonFiniteVerticesIsUsableForTheRest) {
  geometry::TriangleMesh mesh;
  geometry::appendBox(mesh, {1, -1, -1}, {2, 1, 1}, 0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  mesh.addTriangle({nan, 0, 0}, {0, 1, 0}, {0, 0, 1}, 1);
  const Bvh bvh(mesh);
  EXPECT_EQ(bvh.triangleCount(), mesh.size() - 1);
  EXPECT_NEAR(bvh.intersect({Vec3::Zero(), Vec3::UnitX()}, 10.0)->distance, 1.0, 1e-12);
}

TEST(World, ReportsThePartHitAndIgnoresTerrainForClearance) {
  bridge::Solids solids;
  solids.parts = {{bridge::SolidKind::Terrain, "terrain"}, {bridge::SolidKind::Column, "column"}};
  geometry::appendBox(solids.mesh, {-50, -50, -1}, {50, 50, 0}, 0);
  geometry::appendBox(solids.mesh, {10, -1, 0}, {12, 1, 30}, 1);
  const World world(std::move(solids));
  const auto down = world.castRay({Vec3(0, 0, 5), -Vec3::UnitZ()}, 100.0);
  ASSERT_TRUE(down);
  EXPECT_NEAR(down->distance, 5.0, 1e-12);
  EXPECT_EQ(world.kindOf(down->part), bridge::SolidKind::Terrain);
  const auto ahead = world.castRay({Vec3(0, 0, 5), Vec3::UnitX()}, 100.0);
  ASSERT_TRUE(ahead);
  EXPECT_EQ(world.kindOf(ahead->part), bridge::SolidKind::Column);
  // 5 m above the terrain but 10 m from the column: clearance is to structure.
  EXPECT_NEAR(*world.structureDistance(Vec3(0, 0, 5), 1000.0), 10.0, 1e-12);
}

}  // namespace
}  // namespace bi::sim
