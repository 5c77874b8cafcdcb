#include "sim/world.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace bi::sim {
namespace {

bool isTerrain(const bridge::Solids& solids, std::uint32_t triangle) {
  const std::uint32_t tag = triangle < solids.mesh.tags.size() ? solids.mesh.tags[triangle] : 0;
  return tag < solids.parts.size() && solids.parts[tag].kind == bridge::SolidKind::Terrain;
}

std::vector<std::uint32_t> nonTerrainTriangles(const bridge::Solids& solids) {
  std::vector<std::uint32_t> ids;
  ids.reserve(solids.mesh.triangles.size());
  for (std::uint32_t i = 0; i < solids.mesh.triangles.size(); ++i) {
    if (!isTerrain(solids, i)) ids.push_back(i);
  }
  return ids;
}

// Unit normal pointing up (either winding), zero for a degenerate or non-finite triangle.
geometry::Vec3 upwardNormal(const geometry::TriangleMesh& mesh, std::uint32_t triangle) {
  if (triangle >= mesh.triangles.size()) return geometry::Vec3::Zero();
  const geometry::Triangle& t = mesh.triangles[triangle];
  const std::size_t n_vertices = mesh.vertices.size();
  if (t.a >= n_vertices || t.b >= n_vertices || t.c >= n_vertices) return geometry::Vec3::Zero();
  const geometry::Vec3 n =
      (mesh.vertices[t.b] - mesh.vertices[t.a]).cross(mesh.vertices[t.c] - mesh.vertices[t.a]);
  const double length = n.norm();
  if (!(length > 0.0) || !std::isfinite(length)) return geometry::Vec3::Zero();
  return n.z() < 0.0 ? geometry::Vec3(-n / length) : geometry::Vec3(n / length);
}

// Terrain triangles steeper than this are the slab's sides and underside, not ground to stand
// on; a vertical ray never meets a vertical side anyway.
constexpr double kMinGroundNormalZ = 1e-3;

std::vector<std::uint32_t> terrainTopTriangles(const bridge::Solids& solids) {
  std::vector<std::uint32_t> ids;
  for (std::uint32_t i = 0; i < solids.mesh.triangles.size(); ++i) {
    if (isTerrain(solids, i) && upwardNormal(solids.mesh, i).z() > kMinGroundNormalZ) {
      ids.push_back(i);
    }
  }
  return ids;
}

}  // namespace

World::World(bridge::Solids solids)
    : solids_(std::move(solids)),
      all_(solids_.mesh),
      structure_(solids_.mesh, nonTerrainTriangles(solids_)),
      terrain_(solids_.mesh, terrainTopTriangles(solids_)) {
  bool first = true;
  for (std::uint32_t i = 0; i < solids_.mesh.triangles.size(); ++i) {
    if (!isTerrain(solids_, i)) continue;
    const geometry::Triangle& t = solids_.mesh.triangles[i];
    for (const std::uint32_t v : {t.a, t.b, t.c}) {
      if (v >= solids_.mesh.vertices.size()) continue;
      const double z = solids_.mesh.vertices[v].z();
      if (!std::isfinite(z)) continue;
      terrain_top_ = first ? z : std::max(terrain_top_, z);
      terrain_bottom_ = first ? z : std::min(terrain_bottom_, z);
      first = false;
    }
    const geometry::Vec3 n = upwardNormal(solids_.mesh, i);
    if (n.z() > kMinGroundNormalZ) {
      max_terrain_grade_ = std::max(max_terrain_grade_, n.head<2>().norm() / n.z());
    }
  }
}

WorldHit World::tagged(const BvhHit& hit) const {
  const std::uint32_t tag =
      hit.triangle < solids_.mesh.tags.size() ? solids_.mesh.tags[hit.triangle] : 0;
  return WorldHit{hit.distance, hit.triangle, tag};
}

std::optional<WorldHit> World::castRay(const geometry::Ray& ray, double max_distance) const {
  const auto hit = all_.intersect(ray, max_distance);
  if (!hit) return std::nullopt;
  return tagged(*hit);
}

void World::castRays(const geometry::Ray* rays, std::size_t count, double max_distance,
                     std::optional<WorldHit>* hits) const {
  constexpr std::size_t kChunk = 64;
  std::array<std::optional<BvhHit>, kChunk> found;
  for (std::size_t begin = 0; begin < count; begin += kChunk) {
    const std::size_t n = std::min(kChunk, count - begin);
    all_.intersectBatch(rays + begin, n, max_distance, found.data());
    for (std::size_t i = 0; i < n; ++i) {
      hits[begin + i] = found[i] ? std::optional<WorldHit>(tagged(*found[i])) : std::nullopt;
    }
  }
}

std::optional<double> World::structureDistance(const geometry::Vec3& point,
                                               double max_distance) const {
  return structure_.nearestDistance(point, max_distance);
}

std::optional<TerrainSample> World::terrainAt(double x, double y) const {
  if (terrain_.empty() || !std::isfinite(x) || !std::isfinite(y)) return std::nullopt;
  // Down from just above the highest terrain vertex: the first hit is the top surface.
  const double start = terrain_top_ + 1.0;
  const geometry::Ray ray{geometry::Vec3(x, y, start), -geometry::Vec3::UnitZ()};
  const auto hit = terrain_.intersect(ray, start - terrain_bottom_ + 1.0);
  if (!hit) return std::nullopt;
  return TerrainSample{start - hit->distance, upwardNormal(solids_.mesh, hit->triangle)};
}

bridge::SolidKind World::kindOf(std::uint32_t part) const {
  return part < solids_.parts.size() ? solids_.parts[part].kind : bridge::SolidKind::Clutter;
}

}  // namespace bi::sim
