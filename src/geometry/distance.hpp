#pragma once
// Euclidean distances from a point to the simple shapes solids are made of: what a clearance
// check needs (the ray tests in ray.hpp only say whether a line passes through).

#include "geometry/types.hpp"

namespace bi::geometry {

// The point of triangle (a, b, c) nearest to p (Ericson, Real-Time Collision Detection, 5.1.5:
// by the Voronoi region of p). A degenerate triangle gives the nearest point of its edges.
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

inline double distanceToTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  return (p - closestPointOnTriangle(p, a, b, c)).norm();
}

// Distance from p to the box (0 inside it): a lower bound on the distance to anything in it.
inline double distanceToBox(const Aabb& box, const Vec3& p) {
  const Vec3 below = (box.min - p).cwiseMax(0.0);
  const Vec3 above = (p - box.max).cwiseMax(0.0);
  return (below + above).norm();
}

}  // namespace bi::geometry
