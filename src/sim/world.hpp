#pragma once
// The world the simulated drone flies in: the bridge's solids plus clutter, with fast ray casts
// (nearest hit and what it hit) and the distance to the nearest structure.

#include <cstddef>
#include <cstdint>
#include <optional>

#include "bridge/surfaces.hpp"
#include "geometry/ray.hpp"
#include "sim/bvh.hpp"

namespace bi::sim {

// The terrain surface straight below (or above) a point: its elevation and upward unit normal.
struct TerrainSample {
  double elevation = 0.0;                             // m, world z of the surface
  geometry::Vec3 normal = geometry::Vec3::UnitZ();    // of the triangle found, n.z() > 0
};

struct WorldHit {
  double distance = 0.0;       // metres along the ray
  std::uint32_t triangle = 0;  // index into solids().mesh.triangles
  std::uint32_t part = 0;      // index into solids().parts (the triangle's tag)
};

class World {
 public:
  // Tags outside `parts` are kept and count as structure.
  explicit World(bridge::Solids solids);

  const bridge::Solids& solids() const { return solids_; }

  std::optional<WorldHit> castRay(const geometry::Ray& ray, double max_distance) const;
  // castRay() for each of `count` rays (hits[i] for rays[i], the same distances bit for bit),
  // faster when the rays are coherent: consecutive samples of a spinning LiDAR.
  void castRays(const geometry::Ray* rays, std::size_t count, double max_distance,
                std::optional<WorldHit>* hits) const;
  // Distance from a point to the nearest triangle that is not terrain, if within max_distance.
  std::optional<double> structureDistance(const geometry::Vec3& point, double max_distance) const;
  // The terrain's top surface at (x, y): the highest upward-facing terrain triangle over it,
  // whatever the point's own height (a point under the ground still finds the surface above
  // it). None outside the terrain's footprint or when there is no terrain.
  std::optional<TerrainSample> terrainAt(double x, double y) const;
  // The steepest slope (rise over run) of any upward-facing terrain triangle: bounds how fast
  // the height above terrain can change per metre flown sideways.
  double maxTerrainGrade() const { return max_terrain_grade_; }
  bool hasTerrain() const { return !terrain_.empty(); }
  // The kind of a part, Clutter for unknown tags.
  bridge::SolidKind kindOf(std::uint32_t part) const;

 private:
  WorldHit tagged(const BvhHit& hit) const;

  bridge::Solids solids_;
  Bvh all_;
  Bvh structure_;
  Bvh terrain_;  // upward-facing terrain triangles only
  double terrain_top_ = 0.0;
  double terrain_bottom_ = 0.0;
  double max_terrain_grade_ = 0.0;
};

}  // namespace bi::sim
