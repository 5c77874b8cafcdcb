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
  // The kind of a part, Clutter for unknown tags.
  bridge::SolidKind kindOf(std::uint32_t part) const;

 private:
  WorldHit tagged(const BvhHit& hit) const;

  bridge::Solids solids_;
  Bvh all_;
  Bvh structure_;
};

}  // namespace bi::sim
