#include <gtest/gtest.h>

#include "geometry/polygon.hpp"

namespace {

using bi::geometry::Polygon2;
using bi::geometry::Polygon3;
using bi::geometry::Vec2;
using bi::geometry::Vec3;

TEST(Polygon2, AreaAndCentroidOfRectangle) {
  const Polygon2 rect{{{0, 0}, {4, 0}, {4, 2}, {0, 2}}};
  EXPECT_DOUBLE_EQ(rect.signedArea(), 8.0);
  EXPECT_TRUE(rect.centroid().isApprox(Vec2(2, 1)));
  const Polygon2 clockwise{{{0, 0}, {0, 2}, {4, 2}, {4, 0}}};
  EXPECT_DOUBLE_EQ(clockwise.signedArea(), -8.0);
}

TEST(Polygon2, BowTieIsNotSimple) {
  const Polygon2 bow_tie{{{0, 0}, {2, 2}, {2, 0}, {0, 2}}};
  EXPECT_FALSE(bow_tie.isSimple());
  ASSERT_TRUE(bow_tie.firstSelfIntersection().has_value());
}

TEST(Polygon2, RepeatedVertexOrTooFewIsNotSimple) {
  EXPECT_FALSE((Polygon2{{{0, 0}, {1, 0}}}).isSimple());
  EXPECT_FALSE((Polygon2{{{0, 0}, {1, 0}, {1, 1}, {1, 0}}}).isSimple());
  EXPECT_FALSE((Polygon2{{{0, 0}, {1, 0}, {2, 0}}}).isSimple());  // zero area
}

TEST(Polygon2, NonConvexSimplePolygonIsSimple) {
  const Polygon2 l_shape{{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}}};
  EXPECT_TRUE(l_shape.isSimple());
  EXPECT_DOUBLE_EQ(l_shape.area(), 5.0);
  EXPECT_TRUE(l_shape.contains({0.5, 2.5}));
  EXPECT_FALSE(l_shape.contains({2.0, 2.0}));
}

TEST(Polygon2, SpikeFoldingBackIsNotSimple) {
  const Polygon2 spike{{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {6, 2}, {0, 2}}};
  EXPECT_FALSE(spike.isSimple());
}

TEST(Polygon3, NormalAreaAndCentroidOfVerticalFace) {
  // A 10 m x 4 m face in the x-z plane, counter-clockwise seen from -y.
  const Polygon3 face{{{0, 0, 0}, {10, 0, 0}, {10, 0, 4}, {0, 0, 4}}};
  EXPECT_NEAR(face.area(), 40.0, 1e-12);
  EXPECT_TRUE(face.normal().isApprox(Vec3(0, -1, 0)));
  EXPECT_TRUE(face.centroid().isApprox(Vec3(5, 0, 2)));
  EXPECT_NEAR(face.planarityError(), 0.0, 1e-12);
}

TEST(Polygon3, PlanarityErrorSeesAWarpedQuad) {
  const Polygon3 warped{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0.2}, {0, 1, 0}}};
  EXPECT_GT(warped.planarityError(), 0.01);
}

TEST(Polygon3, DegeneratePolygonHasZeroNormal) {
  const Polygon3 line{{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}};
  EXPECT_TRUE(line.normal().isZero());
  EXPECT_DOUBLE_EQ(line.area(), 0.0);
}

TEST(Geometry, DistanceToSegmentClampsToEnds) {
  EXPECT_DOUBLE_EQ(bi::geometry::distanceToSegment({5, 3, 0}, {0, 0, 0}, {10, 0, 0}), 3.0);
  EXPECT_DOUBLE_EQ(bi::geometry::distanceToSegment({13, 4, 0}, {0, 0, 0}, {10, 0, 0}), 5.0);
}

TEST(Geometry, WrapAngleStaysInHalfOpenInterval) {
  using bi::geometry::kPi;
  using bi::geometry::wrapAngle;
  EXPECT_NEAR(wrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(0.5), 0.5, 1e-15);
  EXPECT_NEAR(wrapAngle(-7.0), -7.0 + 2 * kPi, 1e-12);
}

}  // namespace
