#pragma once
// What the drone's LiDARs can keep in view, and what it must not fly through: the test behind
// pruning. A straight flight keeps its reference when every point on it is within LiDAR range of
// some inspection surface and it passes through no solid and no surface polygon's interior; a
// hop (straight or turning) must also keep its clearance from every solid.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "bridge/surfaces.hpp"
#include "geometry/types.hpp"
#include "planning/triangle_bvh.hpp"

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
  // A hop (a blind flight between nodes) passes no nearer than this to any solid — girder,
  // deck, column, abutment, terrain, clutter — except near its own ends, which may sit nearer
  // (a girder sweep's end under the deck's overhang is 2.6 m from its edge, a launch point is
  // on the ground). There the limit is as near as the end is, growing with the distance flown
  // from it: at a point s metres along a hop of length L whose ends are e_a and e_b from the
  // nearest solid, the hop keeps min(clearance, e_a + kClearanceGrowth s,
  // e_b + kClearanceGrowth (L - s)) from every solid (docs/planning.md, "Clearance"). 3 m: above the 2.5 m at which the
  // supervisor backs away, below the 4.5 m standoff at which hops start and end; without it
  // VTTI's hops passed 1.3-1.5 m from a pier's edge and the deck's. 0: no such check.
  double hop_clearance_m = 3.0;
  // A stricter clearance from columns and abutments alone (max of the two applies to them);
  // the same end rule. 0: hop_clearance_m for them too. Kept from before hop_clearance_m,
  // when it was the only clearance check.
  double support_clearance_m = 0.0;
};

// How fast the allowed distance grows with the distance flown from an end nearer than the
// clearance: a hop must leave at least a quarter as fast as it flies. Slow enough that flying
// straight out from under the deck's overhang (away from its edge at about 0.4 m per metre)
// passes; fast enough that a launch point on the ground exempts only its own climb.
inline constexpr double kClearanceGrowth = 0.25;

enum class LossReason { None, OutOfRange, ThroughSolid, ThroughSurface, TooClose };

// The closest a flight comes to the solids, and where.
struct ClosestApproach {
  double distance_m = 0.0;
  geometry::Vec3 where = geometry::Vec3::Zero();
};

// Why a hop loses its reference or its clearance, and where.
struct ReferenceLoss {
  LossReason reason = LossReason::None;
  geometry::Vec3 where = geometry::Vec3::Zero();
  double distance_m = 0.0;  // OutOfRange: distance to the nearest surface there; TooClose: to `what`
  double allowed_m = 0.0;   // TooClose: the nearest the clearance rule allows there
  std::string what;         // the solid part or surface crossed, or passed too near
};

class StructureView {
 public:
  // `solids` may be null (a photo description has none).
  StructureView(const bridge::Surfaces& surfaces, const bridge::Solids* solids,
                ReferenceRules rules);

  const ReferenceRules& rules() const { return rules_; }
  // The solids the view was built from (null for a photo description). Borrowed: valid as
  // long as the solids passed to the constructor; the reference graph plans hops through
  // them while the view's owner is being built.
  const bridge::Solids* solids() const { return solids_; }

  // Distance to the nearest inspection surface polygon; +inf when there are none.
  double distanceToSurfaces(const geometry::Vec3& point) const;
  // Distance to the nearest part of the structure the LiDARs can hold on to: an inspection
  // surface, or any solid but the terrain (a pier the drone climbs beside to reach a deck is in
  // view although only the deck is inspected). The pruning rule's range is measured to this.
  double distanceInView(const geometry::Vec3& point) const;
  // Distance, in the horizontal plane through the point, to the nearest solid in view that the
  // plane cuts (what the horizontal LiDAR, level at that height, can hold on to: a pier's
  // faces beside a climb); +inf when the plane cuts none.
  double horizontalDistanceInView(const geometry::Vec3& point) const;
  // Distance to the nearest solid; +inf without solids.
  double clearance(const geometry::Vec3& point) const;
  // The same, or `bound` when that is less (a bounded search is cheaper far from the solids).
  double clearanceWithin(const geometry::Vec3& point, double bound) const {
    return nearestSolid(point, bound, false);
  }
  // nullopt when the straight hop a → b keeps its reference and its clearance.
  std::optional<ReferenceLoss> checkFlight(const geometry::Vec3& a, const geometry::Vec3& b) const;
  // The same for a hop turning at corners: `points` from the first end through the corners to
  // the last end. Every segment keeps the reference; the clearance's ends are the hop's ends.
  std::optional<ReferenceLoss> checkHop(std::span<const geometry::Vec3> points) const;
  // The least distance from a flight along `points` (straight between them) to any solid,
  // within 2.5 cm (the distance is 1-Lipschitz: each sample is as far on as the last one is
  // above the least so far, at least 5 cm); nullopt without solids.
  std::optional<ClosestApproach> closestApproach(std::span<const geometry::Vec3> points) const;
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
  double distanceTo(const FlatPolygon& polygon, const geometry::Vec3& point) const;
  double nearestSolid(const geometry::Vec3& point, double best, bool in_view_only) const;
  bool crossesInterior(const FlatPolygon& polygon, const geometry::Vec3& a,
                       const geometry::Vec3& b) const;
  std::optional<ReferenceLoss> checkSegment(const geometry::Vec3& a, const geometry::Vec3& b) const;
  std::optional<ReferenceLoss> throughSolid(const geometry::Vec3& a, const geometry::Vec3& b) const;
  std::optional<ReferenceLoss> tooClose(std::span<const geometry::Vec3> points) const;
  const std::string& partName(std::size_t part) const;

  ReferenceRules rules_;
  const bridge::Solids* solids_ = nullptr;
  std::vector<FlatPolygon> polygons_;
  std::vector<std::string> part_names_;
  // Per part, and one more for triangles without a part: hop_clearance_m, or more for supports.
  std::vector<double> part_clearance_;
  double max_part_clearance_ = 0.0;
  // Per part (and one more for triangles without a part): whether it counts as structure in
  // view (not the terrain, not clutter).
  std::vector<bool> part_in_view_;
  // Every solid triangle, and those of the parts in view, each under a hierarchy of boxes:
  // distance and crossing queries visit the few triangles near the point or the segment.
  TriangleBvh solids_bvh_;
  TriangleBvh in_view_bvh_;
  geometry::Aabb solids_box_;
};

}  // namespace bi::planning
