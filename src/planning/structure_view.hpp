#pragma once
// What the drone's LiDARs can keep in view, and what it must not fly through: the test behind
// pruning. A straight flight keeps its reference when every point on it is within LiDAR range of
// some inspection surface and it passes through no solid and no surface polygon's interior.

#include <optional>
#include <string>
#include <vector>

#include "bridge/surfaces.hpp"
#include "geometry/types.hpp"

namespace bi::planning {

struct ReferenceRules {
  double lidar_range_m = 40.0;  // the Scanse Sweep's range (the paper's sensors)
  // Sampling along a flight: the next sample is as far on as the last one's slack below the
  // range allows (distance is 1-Lipschitz), but never closer than this.
  double min_sample_step_m = 0.25;
  // Crossings this close to a surface's edge, or a segment's ends, do not count as "through":
  // flights between nodes that sit on a surface's outline (photo form) graze it.
  double contact_tolerance_m = 0.05;
  // A hop is flown by dead reckoning: without GPS its error grows with its length (about 10 %
  // of it at the routines' speed in the simulator's default drift). Longer flights follow a
  // surface instead (a transit), or are not planned. 0: no limit (the paper's pruning alone).
  double max_hop_m = 40.0;
  // Where a way between two nodes is chosen, a hop's metres beyond this weigh double: a
  // transit along a surface of about the same length wins over a long blind hop (VTTI's 26 m
  // and 32 m hops up beside a column drifted 6–7 m out on one seed in five), while a bridge
  // whose only way is a long hop still gets it. The plan's lengths stay true lengths.
  // 0: no such weighting.
  double long_hop_m = 20.0;
  // A hop passes no nearer than this to a column or an abutment (their boxes), nor nearer than
  // its own ends are. Without it the plan checks a hop only for passing through structure:
  // VTTI's hops from a pier's top to the soffit pass 1.8 m from the pier's corner. Girders are
  // left out: hops start and end at their standoff. Off by default: on VTTI, 3 m raised the
  // closest approach over 20 seeds from 1.52 to 1.89 m but completed 15 missions instead of
  // 18 (docs/planning.md). 0: no such check.
  double support_clearance_m = 0.0;
};

enum class LossReason { None, OutOfRange, ThroughSolid, ThroughSurface, NearSupport };

// Why a straight flight loses its reference, and where.
struct ReferenceLoss {
  LossReason reason = LossReason::None;
  geometry::Vec3 where = geometry::Vec3::Zero();
  double distance_m = 0.0;  // OutOfRange: distance to the nearest surface there; NearSupport: to it
  std::string what;         // the solid part or surface crossed
};

class StructureView {
 public:
  // `solids` may be null (a photo description has none).
  StructureView(const bridge::Surfaces& surfaces, const bridge::Solids* solids,
                ReferenceRules rules);

  const ReferenceRules& rules() const { return rules_; }

  // Distance to the nearest inspection surface polygon; +inf when there are none.
  double distanceToSurfaces(const geometry::Vec3& point) const;
  // nullopt when the flight a → b keeps its reference.
  std::optional<ReferenceLoss> checkFlight(const geometry::Vec3& a, const geometry::Vec3& b) const;
  // The solid part (or, without solids, the surface outline) containing the point.
  std::optional<std::string> containingStructure(const geometry::Vec3& point) const;

 private:
  struct FlatPolygon {
    std::string name;
    geometry::Vec3 origin;
    geometry::Vec3 u, v, normal;  // in-plane axes and unit normal
    std::vector<geometry::Vec2> ring;  // vertices in (u, v)
    geometry::Aabb bounds;
  };
  struct SolidTriangle {
    geometry::Vec3 a, b, c;
    geometry::Aabb bounds;
    std::size_t part = 0;
  };

  double distanceTo(const FlatPolygon& polygon, const geometry::Vec3& point) const;
  bool crossesInterior(const FlatPolygon& polygon, const geometry::Vec3& a,
                       const geometry::Vec3& b) const;
  std::optional<ReferenceLoss> throughSolid(const geometry::Vec3& a, const geometry::Vec3& b) const;
  std::optional<ReferenceLoss> nearSupport(const geometry::Vec3& a, const geometry::Vec3& b) const;

  ReferenceRules rules_;
  std::vector<FlatPolygon> polygons_;
  std::vector<SolidTriangle> triangles_;
  std::vector<std::string> part_names_;
  struct SupportBox {
    geometry::Aabb box;
    std::string name;
  };
  std::vector<SupportBox> supports_;  // columns and abutments
};

}  // namespace bi::planning
