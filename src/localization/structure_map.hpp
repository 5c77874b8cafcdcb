#pragma once
// The drone's map: the bridge's solids as triangles, with a lookup that answers "which face of
// the structure is nearest to this point, and where on it" in constant time. Localization
// matches every scan point against it; the safety layer asks it what lies near the drone.
//
// The lookup is a dense grid of cubic cells over the structure's neighbourhood. Each cell
// lists every triangle within `band_m` of any point of the cell, so a query farther than the
// band from all faces finds nothing (an outlier: clutter, a tree, a point the estimate put in
// the air) without searching the whole mesh.
//
//   const auto map = bi::localization::StructureMap::fromSolids(bi::bridge::buildSolids(model));
//   if (auto near = map.nearest(point)) { near->distance_m; near->normal; }

#include <cstdint>
#include <optional>
#include <vector>

#include "bridge/surfaces.hpp"
#include "geometry/mesh.hpp"
#include "geometry/types.hpp"

namespace bi::localization {

struct MapGridConfig {
  double cell_m = 2.0;
  // Queries find faces up to this far. Above the scan matching's widest gate and the safety
  // layer's reach (its braking distance plus its minimum clearance).
  double band_m = 4.0;
  // How far around the structure the grid reaches (m): the LiDARs' range, so that the ground a
  // scan sees anywhere it can still see the bridge is in the map.
  double reach_m = 40.0;
};

struct MapMatch {
  geometry::Vec3 closest = geometry::Vec3::Zero();  // nearest point of the structure
  geometry::Vec3 normal = geometry::Vec3::UnitZ();  // the face's outward unit normal
  double distance_m = 0.0;                          // |query − closest|
  bool on_face = false;  // the closest point is inside the face, not on its edge or corner
  bool terrain = false;
};

class StructureMap {
 public:
  // Every solid of the bridge, the terrain included (the ground below is a face like any
  // other; clutter is not part of a bridge's description and is never in the map). Throws
  // std::invalid_argument for a non-positive cell or band, or a mesh with a non-finite vertex.
  static StructureMap fromSolids(const bridge::Solids& solids, const MapGridConfig& config = {});
  StructureMap(const geometry::TriangleMesh& mesh, std::vector<bool> terrain_tags,
               const MapGridConfig& config = {});

  // The nearest face within band_m of `point`, if any.
  std::optional<MapMatch> nearest(const geometry::Vec3& point) const;
  // The same among the faces turned towards `viewpoint` and not grazed by the ray from it to
  // `point` (a LiDAR sees only those): a scan point that the estimate puts inside a solid
  // belongs to the face in front of it, not to the solid's far side, and a horizontal scan
  // just above the ground to what it meets, not to the ground.
  std::optional<MapMatch> nearestSeenFrom(const geometry::Vec3& point,
                                          const geometry::Vec3& viewpoint) const;
  // Every face within `radius_m` (at most band_m) of `point`, nearest point each, for the safety
  // layer: several solids can be near at once (a pier below a girder).
  void near(const geometry::Vec3& point, double radius_m, std::vector<MapMatch>& out) const;

  const MapGridConfig& config() const { return config_; }
  std::size_t triangles() const { return faces_.size(); }
  std::size_t cells() const { return cell_begin_.empty() ? 0 : cell_begin_.size() - 1; }
  const geometry::Aabb& bounds() const { return grid_bounds_; }

 private:
  struct Face {
    geometry::Vec3 a, b, c;
    geometry::Vec3 normal;
    bool terrain = false;
  };
  void dropHiddenFaces();
  std::optional<std::size_t> cellOf(const geometry::Vec3& point) const;
  MapMatch match(const Face& face, const geometry::Vec3& point) const;

  MapGridConfig config_;
  std::vector<Face> faces_;
  geometry::Aabb grid_bounds_;
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();
  std::vector<std::uint32_t> cell_begin_;  // cells + 1 offsets into cell_faces_
  std::vector<std::uint32_t> cell_faces_;
};

}  // namespace bi::localization
