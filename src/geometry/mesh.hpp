#pragma once
// Triangle meshes with a tag per triangle: the solid geometry the simulator ray-casts.

#include <cstdint>
#include <vector>

#include "geometry/polygon.hpp"
#include "geometry/ray.hpp"

namespace bi::geometry {

struct Triangle {
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  std::uint32_t c = 0;
};

// A soup of triangles. `tags[i]` says which solid triangle i belongs to (the meaning is the
// producer's: the bridge module maps tags to girders, columns, terrain, ...).
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<Triangle> triangles;
  std::vector<std::uint32_t> tags;

  std::size_t size() const { return triangles.size(); }
  Aabb bounds() const;
  void append(const TriangleMesh& other);
  void addTriangle(const Vec3& a, const Vec3& b, const Vec3& c, std::uint32_t tag);
  // A planar polygon, fan-triangulated from its first vertex (convex input expected).
  void addConvexPolygon(const std::vector<Vec3>& ring, std::uint32_t tag);
};

// Closed box between two corners.
void appendBox(TriangleMesh& mesh, const Vec3& min, const Vec3& max, std::uint32_t tag);

// A closed solid between two rings of equal vertex count (matching vertices joined by side
// quads), both rings convex and planar, capped at both ends. With equal rings translated it is
// a prism; with different rings it is a loft, e.g. a girder segment whose depth changes.
// Every triangle is wound counter-clockwise seen from outside: its normal points out.
void appendLoft(TriangleMesh& mesh, const std::vector<Vec3>& ring_a,
                const std::vector<Vec3>& ring_b, std::uint32_t tag);

// Nearest hit of a ray on any triangle, by brute force. The reference the simulator's
// accelerated ray caster is tested against.
struct MeshHit {
  double distance = 0.0;
  std::size_t triangle = 0;
};
std::optional<MeshHit> intersectBruteForce(const TriangleMesh& mesh, const Ray& ray,
                                           double max_distance);

}  // namespace bi::geometry
