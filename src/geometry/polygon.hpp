#pragma once
// Planar polygons in 3D (inspection surfaces) and simple polygons in 2D (photo outlines).

#include <optional>
#include <vector>

#include "geometry/types.hpp"

namespace bi::geometry {

// A simple polygon in 2D, vertices in order (either winding), not closed (last != first).
struct Polygon2 {
  std::vector<Vec2> vertices;

  double signedArea() const;  // > 0 counter-clockwise
  double area() const { return std::abs(signedArea()); }
  Vec2 centroid() const;
  // Index pair of the first two non-adjacent edges that cross or touch, if any. A polygon is
  // simple when it has at least three vertices, no repeated vertex and no such pair.
  std::optional<std::pair<std::size_t, std::size_t>> firstSelfIntersection() const;
  bool isSimple() const;
  bool contains(const Vec2& point) const;  // even-odd rule; boundary points are unspecified
};

// A planar polygon in 3D, vertices in order, not closed. The normal follows the right-hand
// rule over the vertex order.
struct Polygon3 {
  std::vector<Vec3> vertices;

  // Newell's method: robust for non-convex and slightly non-planar polygons. Zero for
  // degenerate input.
  Vec3 areaVector() const;
  double area() const { return areaVector().norm(); }
  Vec3 normal() const;  // unit; zero vector when degenerate
  Vec3 centroid() const;  // area-weighted
  Aabb bounds() const;
  // Largest distance of a vertex from the best-fit plane through the centroid.
  double planarityError() const;
};

// Distance from a point to a segment in 3D.
double distanceToSegment(const Vec3& point, const Vec3& a, const Vec3& b);

// True when segments ab and cd in 2D cross or touch (collinear overlap included).
bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

}  // namespace bi::geometry
