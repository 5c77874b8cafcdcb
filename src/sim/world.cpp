#include "sim/world.hpp"

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

namespace bi::sim {
namespace {

std::vector<std::uint32_t> nonTerrainTriangles(const bridge::Solids& solids) {
  std::vector<std::uint32_t> ids;
  ids.reserve(solids.mesh.triangles.size());
  for (std::uint32_t i = 0; i < solids.mesh.triangles.size(); ++i) {
    const std::uint32_t tag = i < solids.mesh.tags.size() ? solids.mesh.tags[i] : 0;
    const bool terrain =
        tag < solids.parts.size() && solids.parts[tag].kind == bridge::SolidKind::Terrain;
    if (!terrain) ids.push_back(i);
  }
  return ids;
}

}  // namespace

World::World(bridge::Solids solids)
    : solids_(std::move(solids)),
      all_(solids_.mesh),
      structure_(solids_.mesh, nonTerrainTriangles(solids_)) {}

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

bridge::SolidKind World::kindOf(std::uint32_t part) const {
  return part < solids_.parts.size() ? solids_.parts[part].kind : bridge::SolidKind::Clutter;
}

}  // namespace bi::sim
