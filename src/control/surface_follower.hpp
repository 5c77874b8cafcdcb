#pragma once
// The one surface-following law of all eight routines: loop 1 holds the standoff, loop 2 the
// edge feature, loop 3 the heading, and a nominal velocity drives along the surface, all read
// from the routine's row in the table. Never throws, never allocates.
//
//   bi::control::SurfaceFollower follower(bi::control::defaultControlConfig());
//   follower.select(bi::control::RoutineId::kGR);
//   const auto& out = follower.step(fix, dt_s, /*move=*/true);   // out.command → mavros

#include <optional>

#include "control/control_config.hpp"
#include "control/pid.hpp"
#include "control/routine_table.hpp"
#include "core/messages.hpp"
#include "geometry/types.hpp"
#include "perception/types.hpp"

namespace bi::control {

// Height above the vertical scanner, in the level (world) frame, of a top or bottom edge of
// the fix: the point on the vertical scan's line at the edge's offset, levelled with the IMU's
// roll and pitch (rad, Z-Y-X). NaN when the edge or that line is not seen. On a web leaning
// out, the offset along the line is not the height (see the .cpp).
double edgeHeight(const perception::SurfaceFix& fix, const perception::EdgeFeature& edge,
                  double roll_rad, double pitch_rad);

struct FollowerOutput {
  msg::VelocityCommand command;  // the sum, limited; stamp left to the caller
  bool fix_valid = false;
  bool edge_valid = false;
  bool heading_valid = false;
  double standoff_error_m = perception::kNaN;  // measured − target (+ = too far)
  double edge_error_m = perception::kNaN;      // drone position relative to target along the edge axis
  double heading_error_rad = perception::kNaN;
  geometry::Vec3 correction_body = geometry::Vec3::Zero();  // loops 1 and 2, m/s, body FLU
  double yaw_correction = 0.0;                              // loop 3, rad/s
  geometry::Vec3 nominal_body = geometry::Vec3::Zero();     // m/s, body FLU
  bool moving = false;  // the nominal velocity was applied
};

class SurfaceFollower {
 public:
  explicit SurfaceFollower(const ControlConfig& config = defaultControlConfig());

  // Chooses the routine (resets the loops when it changes) and, optionally, a standoff other
  // than the configured one (a surface's own standoff).
  void select(RoutineId routine);
  void setStandoff(double standoff_m);
  // A slab routine's distance from the slab's near (−x) edge for this sweep, instead of the
  // config's soffit/deck_edge_offset_m (the plan knows where its sweep line is); none: the
  // config's. Non-finite or negative values are ignored.
  void setSlabEdgeOffset(std::optional<double> offset_m);
  // A girder routine's altitude below the top edge for this sweep, instead of the config's
  // girder_below_top_m (the planner may have moved the sweep clear of an overhang); none: the
  // config's. Non-finite or negative values are ignored.
  void setGirderBelowTop(std::optional<double> below_top_m);
  // The IMU's attitude at the next step: the girder's edge height is levelled with it.
  void setAttitude(double roll_rad, double pitch_rad);
  void reset();

  // One control step. With an invalid fix nothing of it is used: no nominal motion, zero
  // correction, and the loops forget their history (a stale value must not drive the next
  // step). `move` = false holds position on the surface (acquire, transitions) without the
  // nominal velocity.
  const FollowerOutput& step(const perception::SurfaceFix& fix, double dt_s, bool move);

  RoutineId routine() const { return routine_; }
  const RoutineSpec& spec() const { return routineSpec(routine_); }
  const ControlConfig& config() const { return config_; }
  const FollowerOutput& output() const { return output_; }
  double standoffTarget() const { return standoff_m_; }
  // The drone's target position relative to the edge feature along the edge axis.
  double edgeTarget() const;

 private:
  double edgeAlongAxis(const perception::SurfaceFix& fix, const perception::EdgeFeature& edge) const;
  std::optional<double> slab_edge_offset_m_;
  std::optional<double> girder_below_top_m_;
  double roll_rad_ = 0.0;
  double pitch_rad_ = 0.0;
  ControlConfig config_;
  RoutineId routine_ = RoutineId::kGR;
  double standoff_m_ = 4.5;
  Pid standoff_pid_;
  Pid edge_pid_;
  Pid heading_pid_;
  FollowerOutput output_;
};

}  // namespace bi::control
