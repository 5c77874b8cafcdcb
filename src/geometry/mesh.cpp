#include "geometry/mesh.hpp"

#include <stdexcept>
#include <utility>

namespace bi::geometry {

Aabb TriangleMesh::bounds() const {
  Aabb box;
  for (const auto& v : vertices) box.extend(v);
  return box;
}

void TriangleMesh::append(const TriangleMesh& other) {
  const auto offset = static_cast<std::uint32_t>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) {
    triangles.push_back({t.a + offset, t.b + offset, t.c + offset});
  }
  tags.insert(tags.end(), other.tags.begin(), other.tags.end());
}

void TriangleMesh::addTriangle(const Vec3& a, const Vec3& b, const Vec3& c,
                               std::uint32_t tag) {
  const auto first = static_cast<std::uint32_t>(vertices.size());
  vertices.push_back(a);
  vertices.push_back(b);
  vertices.push_back(c);
  triangles.push_back({first, first + 1, first + 2});
  tags.push_back(tag);
}

void TriangleMesh::addConvexPolygon(const std::vector<Vec3>& ring, std::uint32_t tag) {
  if (ring.size() < 3) throw std::invalid_argument("addConvexPolygon: fewer than 3 vertices");
  const auto first = static_cast<std::uint32_t>(vertices.size());
  vertices.insert(vertices.end(), ring.begin(), ring.end());
  for (std::uint32_t i = 1; i + 1 < ring.size(); ++i) {
    triangles.push_back({first, first + i, first + i + 1});
    tags.push_back(tag);
  }
}

void appendBox(TriangleMesh& mesh, const Vec3& min, const Vec3& max, std::uint32_t tag) {
  const std::vector<Vec3> bottom = {{min.x(), min.y(), min.z()},
                                    {max.x(), min.y(), min.z()},
                                    {max.x(), max.y(), min.z()},
                                    {min.x(), max.y(), min.z()}};
  std::vector<Vec3> top = bottom;
  for (auto& v : top) v.z() = max.z();
  appendLoft(mesh, bottom, top, tag);
}

void appendLoft(TriangleMesh& mesh, const std::vector<Vec3>& ring_a,
                const std::vector<Vec3>& ring_b, std::uint32_t tag) {
  if (ring_a.size() != ring_b.size() || ring_a.size() < 3) {
    throw std::invalid_argument("appendLoft: rings need the same vertex count, at least 3");
  }
  const std::size_t n = ring_a.size();
  const std::size_t first = mesh.triangles.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    mesh.addTriangle(ring_a[i], ring_a[j], ring_b[j], tag);
    mesh.addTriangle(ring_a[i], ring_b[j], ring_b[i], tag);
  }
  mesh.addConvexPolygon(ring_a, tag);
  mesh.addConvexPolygon(ring_b, tag);
  // Wound outwards: the solid is convex, so its vertices' mean is inside, and a face whose
  // normal points at it is turned round. Ray casting does not care; what a face's normal means
  // (which side a LiDAR can see it from, two solids meeting face to face) does.
  Vec3 centre = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) centre += ring_a[i] + ring_b[i];
  centre /= static_cast<double>(2 * n);
  for (std::size_t k = first; k < mesh.triangles.size(); ++k) {
    Triangle& t = mesh.triangles[k];
    const Vec3& a = mesh.vertices[t.a];
    const Vec3 normal = (mesh.vertices[t.b] - a).cross(mesh.vertices[t.c] - a);
    if (normal.dot(a - centre) < 0.0) std::swap(t.b, t.c);
  }
}

std::optional<MeshHit> intersectBruteForce(const TriangleMesh& mesh, const Ray& ray,
                                           double max_distance) {
  std::optional<MeshHit> best;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const Triangle& t = mesh.triangles[i];
    const auto hit =
        intersectTriangle(ray, mesh.vertices[t.a], mesh.vertices[t.b], mesh.vertices[t.c]);
    if (hit && *hit <= max_distance && (!best || *hit < best->distance)) {
      best = MeshHit{*hit, i};
    }
  }
  return best;
}

}  // namespace bi::geometry
