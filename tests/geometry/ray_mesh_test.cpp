#include <gtest/gtest.h>

#include <random>

#include "geometry/mesh.hpp"

namespace {

using bi::geometry::Ray;
using bi::geometry::TriangleMesh;
using bi::geometry::Vec3;

TEST(Ray, HitsTriangleAtExpectedDistance) {
  const Ray ray{{0, 0, 0}, {1, 0, 0}};
  const auto t = bi::geometry::intersectTriangle(ray, {5, -1, -1}, {5, 1, -1}, {5, 0, 1});
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 5.0, 1e-12);
}

TEST(Ray, MissesBehindAndBeside) {
  const Ray ray{{0, 0, 0}, {1, 0, 0}};
  EXPECT_FALSE(bi::geometry::intersectTriangle(ray, {-5, -1, -1}, {-5, 1, -1}, {-5, 0, 1}));
  EXPECT_FALSE(bi::geometry::intersectTriangle(ray, {5, 2, -1}, {5, 4, -1}, {5, 3, 1}));
}

TEST(Mesh, BoxIsClosedFromEveryDirection) {
  TriangleMesh mesh;
  bi::geometry::appendBox(mesh, {-1, -1, -1}, {1, 1, 1}, 7);
  EXPECT_EQ(mesh.size(), 12u);
  EXPECT_EQ(mesh.tags.front(), 7u);
  std::mt19937 rng(42);
  std::normal_distribution<double> gauss;
  for (int i = 0; i < 500; ++i) {
    const Vec3 direction = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const Ray ray{Vec3::Zero(), direction};  // from inside: every ray must leave the box
    const auto hit = bi::geometry::intersectBruteForce(mesh, ray, 100.0);
    ASSERT_TRUE(hit.has_value()) << "ray " << i << " escaped the box";
    const Vec3 point = ray.origin + hit->distance * direction;
    EXPECT_NEAR(point.cwiseAbs().maxCoeff(), 1.0, 1e-9);
  }
}

TEST(Mesh, LoftBetweenDifferentRingsIsHitOnItsSlopedSide) {
  // A girder segment 2 m deep at x = 0 and 4 m deep at x = 10, 2 m wide, top at z = 0.
  const std::vector<Vec3> a = {{0, -1, -2}, {0, 1, -2}, {0, 1, 0}, {0, -1, 0}};
  const std::vector<Vec3> b = {{10, -1, -4}, {10, 1, -4}, {10, 1, 0}, {10, -1, 0}};
  TriangleMesh mesh;
  bi::geometry::appendLoft(mesh, a, b, 1);
  // Straight up from below at x = 5: the soffit there is at z = -3.
  const Ray up{{5, 0, -10}, {0, 0, 1}};
  const auto hit = bi::geometry::intersectBruteForce(mesh, up, 100.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->distance, 7.0, 1e-9);
}

TEST(Mesh, AppendOffsetsIndicesAndKeepsTags) {
  TriangleMesh first;
  bi::geometry::appendBox(first, {0, 0, 0}, {1, 1, 1}, 1);
  TriangleMesh second;
  bi::geometry::appendBox(second, {5, 0, 0}, {6, 1, 1}, 2);
  first.append(second);
  EXPECT_EQ(first.size(), 24u);
  EXPECT_EQ(first.tags.back(), 2u);
  const Ray ray{{3, 0.5, 0.5}, {1, 0, 0}};
  const auto hit = bi::geometry::intersectBruteForce(first, ray, 100.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->distance, 2.0, 1e-12);
  EXPECT_EQ(first.tags[hit->triangle], 2u);
}

}  // namespace

namespace bi::geometry {
namespace {

// Every face of a box and of a loft between unlike rings, whichever way the rings run, has its
// normal pointing away from the solid.
TEST(Mesh, LoftsAndBoxesAreWoundOutwards) {
  TriangleMesh mesh;
  appendBox(mesh, Vec3(0, 0, 0), Vec3(4, 2, 1), 0);
  // A loft whose section grows from 3 × 2 to 4 × 3, and the same with both rings run the other
  // way round.
  const std::vector<Vec3> a = {{0, 0, 0}, {0, 3, 0}, {0, 3, 2}, {0, 0, 2}};
  const std::vector<Vec3> b = {{5, 0, 0}, {5, 4, 0}, {5, 4, 3}, {5, 0, 3}};
  appendLoft(mesh, a, b, 1);
  const std::vector<Vec3> reversed(a.rbegin(), a.rend());
  appendLoft(mesh, reversed, std::vector<Vec3>(b.rbegin(), b.rend()), 2);
  const Vec3 centres[] = {Vec3(2, 1, 0.5), Vec3(2.5, 1.75, 1.25), Vec3(2.5, 1.75, 1.25)};
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    const Triangle& t = mesh.triangles[i];
    const Vec3& p = mesh.vertices[t.a];
    const Vec3 n = (mesh.vertices[t.b] - p).cross(mesh.vertices[t.c] - p);
    EXPECT_GT(n.dot(p - centres[mesh.tags[i]]), 0.0) << "triangle " << i << " of solid " << mesh.tags[i];
  }
}

}  // namespace
}  // namespace bi::geometry
