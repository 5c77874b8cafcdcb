#pragma once
// How well the flown path followed the plan, measured from ground truth (the report's
// figures, never the autonomy's input). On an inspect leg the standoff error is how much
// farther from the structure's face than the leg's standoff the drone is, along the surface's
// normal: a ray cast onto the face where a world is given, so that a curved face (a haunched
// soffit, metres off the straight line between its nodes) is measured where it really is; the
// distance from the leg's sweep line (the nodes sit at the standoff) where the ray meets no
// face near the standoff or without a world. The edge error is the offset from the sweep line
// across the sweep, in the surface's plane — the altitude below the girder's top edge on a
// girder, the offset from the column's centre line on a column.

#include <cstddef>
#include <optional>
#include <vector>

#include "bridge/surfaces.hpp"
#include "geometry/types.hpp"
#include "planning/plan.hpp"
#include "sim/world.hpp"

namespace bi::mission {

struct TrackingError {
  double standoff_m = 0.0;  // + farther from the surface than planned
  double edge_m = 0.0;      // + up on a girder face; + towards +x on a column
};

// The sweep line of every leg of a plan, precomputed once.
class LegTracker {
 public:
  // `world` (may be null) must outlive the tracker.
  LegTracker(const planning::Plan& plan, const bridge::Surfaces& surfaces,
             const sim::World* world = nullptr);
  // nullopt for hops, legs whose surface is unknown, or degenerate (zero-length) sweeps.
  std::optional<TrackingError> error(std::size_t leg, const geometry::Vec3& position) const;
  std::optional<bridge::SurfaceKind> kind(std::size_t leg) const;

 private:
  struct Line {
    bool valid = false;
    bridge::SurfaceKind kind = bridge::SurfaceKind::Girder;
    geometry::Vec3 entry = geometry::Vec3::Zero();
    geometry::Vec3 normal = geometry::Vec3::Zero();
    geometry::Vec3 across = geometry::Vec3::Zero();
    double standoff_m = 0.0;
  };
  std::vector<Line> lines_;
  const sim::World* world_ = nullptr;
};

// Root mean square of the samples added; NaN without samples.
class Rms {
 public:
  void add(double value) {
    sum_squares_ += value * value;
    ++count_;
  }
  double value() const;
  std::size_t count() const { return count_; }

 private:
  double sum_squares_ = 0.0;
  std::size_t count_ = 0;
};

}  // namespace bi::mission
