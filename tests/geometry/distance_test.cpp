#include <gtest/gtest.h>

#include <random>

#include "geometry/distance.hpp"

namespace {

using bi::geometry::Aabb;
using bi::geometry::closestPointOnTriangle;
using bi::geometry::distanceToBox;
using bi::geometry::distanceToTriangle;
using bi::geometry::Vec3;

const Vec3 kA(0, 0, 0);
const Vec3 kB(4, 0, 0);
const Vec3 kC(0, 3, 0);

TEST(DistanceToTriangle, EachVoronoiRegion) {
  EXPECT_DOUBLE_EQ(distanceToTriangle(Vec3(1, 1, 2), kA, kB, kC), 2.0);       // over the face
  EXPECT_DOUBLE_EQ(distanceToTriangle(Vec3(1, 1, -2), kA, kB, kC), 2.0);      // under it
  EXPECT_DOUBLE_EQ(distanceToTriangle(Vec3(-3, -4, 0), kA, kB, kC), 5.0);     // vertex a
  EXPECT_DOUBLE_EQ(distanceToTriangle(Vec3(7, -4, 0), kA, kB, kC), 5.0);      // vertex b
  EXPECT_DOUBLE_EQ(distanceToTriangle(Vec3(0, 6, 4), kA, kB, kC), 5.0);       // vertex c
  EXPECT_DOUBLE_EQ(distanceToTriangle(Vec3(2, -3, 4), kA, kB, kC), 5.0);      // edge ab
  EXPECT_DOUBLE_EQ(distanceToTriangle(Vec3(-3, 1, 4), kA, kB, kC), 5.0);      // edge ac
  // Edge bc: the hypotenuse x/4 + y/3 = 1; (4, 3, 0) is 12/5 from it in the plane.
  EXPECT_NEAR(distanceToTriangle(Vec3(4, 3, 0), kA, kB, kC), 2.4, 1e-12);
  EXPECT_TRUE(closestPointOnTriangle(Vec3(1, 1, 2), kA, kB, kC).isApprox(Vec3(1, 1, 0)));
}

// Against brute force: the nearest of many points spread over the triangle.
TEST(DistanceToTriangle, MatchesDenseSampling) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> coordinate(-5.0, 5.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 a(coordinate(random), coordinate(random), coordinate(random));
    const Vec3 b(coordinate(random), coordinate(random), coordinate(random));
    const Vec3 c(coordinate(random), coordinate(random), coordinate(random));
    const Vec3 p(coordinate(random), coordinate(random), coordinate(random));
    double sampled = 1e300;
    constexpr int kSteps = 200;
    for (int i = 0; i <= kSteps; ++i) {
      for (int j = 0; i + j <= kSteps; ++j) {
        const double u = static_cast<double>(i) / kSteps;
        const double v = static_cast<double>(j) / kSteps;
        sampled = std::min(sampled, (p - (a + u * (b - a) + v * (c - a))).norm());
      }
    }
    const double exact = distanceToTriangle(p, a, b, c);
    EXPECT_LE(exact, sampled + 1e-12) << "trial " << trial;
    EXPECT_NEAR(exact, sampled, 0.1) << "trial " << trial;
  }
}

TEST(DistanceToTriangle, DegenerateTriangleIsItsSegment) {
  const Vec3 a(0, 0, 0);
  const Vec3 b(2, 0, 0);
  EXPECT_DOUBLE_EQ(distanceToTriangle(Vec3(1, 3, 0), a, b, Vec3(1, 0, 0)), 3.0);
  EXPECT_DOUBLE_EQ(distanceToTriangle(Vec3(5, 4, 0), a, a, a), std::sqrt(41.0));
}

TEST(DistanceToBox, ZeroInsideAndEuclideanOutside) {
  Aabb box;
  box.extend(Vec3(0, 0, 0));
  box.extend(Vec3(2, 2, 2));
  EXPECT_DOUBLE_EQ(distanceToBox(box, Vec3(1, 1, 1)), 0.0);
  EXPECT_DOUBLE_EQ(distanceToBox(box, Vec3(1, 1, 5)), 3.0);
  EXPECT_DOUBLE_EQ(distanceToBox(box, Vec3(5, 6, 1)), 5.0);  // past an edge: 3, 4
}

}  // namespace
