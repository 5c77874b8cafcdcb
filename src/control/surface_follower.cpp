#include "control/surface_follower.hpp"

#include <algorithm>
#include <cmath>

namespace bi::control {
namespace {

const perception::EdgeFeature& edgeOf(const perception::SurfaceFix& fix, EdgeSource source) {
  switch (source) {
    case EdgeSource::kTop: return fix.top;
    case EdgeSource::kBottom: return fix.bottom;
    case EdgeSource::kLeft: return fix.left;
    case EdgeSource::kRight: return fix.right;
    case EdgeSource::kCentre: return fix.centre;
  }
  return fix.centre;
}

}  // namespace

SurfaceFollower::SurfaceFollower(const ControlConfig& config)
    : config_(config),
      standoff_m_(config.standoff_m),
      standoff_pid_(config.standoff),
      edge_pid_(config.edge),
      heading_pid_(config.heading) {}

void SurfaceFollower::select(RoutineId routine) {
  if (routine != routine_) {
    routine_ = routine;
    reset();
  }
}

void SurfaceFollower::setGirderBelowTop(std::optional<double> below_top_m) {
  girder_below_top_m_.reset();
  if (below_top_m && std::isfinite(*below_top_m) && *below_top_m >= 0.0) {
    girder_below_top_m_ = below_top_m;
  }
}

void SurfaceFollower::setStandoff(double standoff_m) {
  if (std::isfinite(standoff_m) && standoff_m > 0.0) standoff_m_ = standoff_m;
}

void SurfaceFollower::reset() {
  standoff_pid_.reset();
  edge_pid_.reset();
  heading_pid_.reset();
  output_ = FollowerOutput{};
}

// The fix gives an edge as an offset along the fitted line from the foot of the perpendicular.
// On a vertical web that is the height the routine holds; on a web leaning out by a few degrees
// the foot itself sits rho·sin(theta) above the sensor and the offset runs up the slope, so the
// girder's top would be held about a metre too low at 4.5 m. The height of the edge point is
// what "2.5 m below the top" means.
double edgeHeight(const perception::SurfaceFix& fix, const perception::EdgeFeature& edge,
                  double roll_rad, double pitch_rad) {
  if (!edge.valid || !std::isfinite(edge.offset_m)) return perception::kNaN;
  // Top and bottom come from the vertical scan's line, the primary or the secondary one.
  const bool vertical_primary = fix.primary == perception::ScanRole::kVertical;
  if (!vertical_primary && !fix.secondary_seen) return perception::kNaN;
  const geometry::Line2& line = vertical_primary ? fix.primary_line.line : fix.secondary_line.line;
  if (!std::isfinite(line.rho) || !std::isfinite(line.theta)) return perception::kNaN;
  // The scan plane is body x–z; its point (x, 0, z) is at height −sin(p)·x + cos(r)·cos(p)·z
  // in the level frame (the third row of R_y(p)·R_x(r)). Pitch turns the plane within itself,
  // so on a vertical web this is the offset along the line again, whatever the tilt.
  const geometry::Vec2 point = line.foot() + edge.offset_m * line.direction();
  const double r = std::isfinite(roll_rad) ? roll_rad : 0.0;
  const double p = std::isfinite(pitch_rad) ? pitch_rad : 0.0;
  return -std::sin(p) * point.x() + std::cos(r) * std::cos(p) * point.y();
}

void SurfaceFollower::setSlabEdgeOffset(std::optional<double> offset_m) {
  slab_edge_offset_m_.reset();
  if (offset_m && std::isfinite(*offset_m) && *offset_m >= 0.0) slab_edge_offset_m_ = offset_m;
}

void SurfaceFollower::setAttitude(double roll_rad, double pitch_rad) {
  roll_rad_ = roll_rad;
  pitch_rad_ = pitch_rad;
}

double SurfaceFollower::edgeAlongAxis(const perception::SurfaceFix& fix,
                                      const perception::EdgeFeature& edge) const {
  if (!edge.valid || !std::isfinite(edge.offset_m)) return perception::kNaN;
  if (spec().edge_target != EdgeTarget::kBelowGirderTop) return edge.offset_m;
  const double height = edgeHeight(fix, edge, roll_rad_, pitch_rad_);
  return std::isfinite(height) ? height : edge.offset_m;
}

double SurfaceFollower::edgeTarget() const {
  switch (spec().edge_target) {
    case EdgeTarget::kBelowGirderTop:
      return -(girder_below_top_m_ ? *girder_below_top_m_ : config_.girder_below_top_m);
    case EdgeTarget::kColumnCentre: return config_.column_centre_offset_m;
    case EdgeTarget::kSoffitEdge:
      return slab_edge_offset_m_ ? *slab_edge_offset_m_ : config_.soffit_edge_offset_m;
    case EdgeTarget::kDeckEdge:
      return slab_edge_offset_m_ ? *slab_edge_offset_m_ : config_.deck_edge_offset_m;
  }
  return 0.0;
}

const FollowerOutput& SurfaceFollower::step(const perception::SurfaceFix& fix, double dt_s,
                                            bool move) {
  const RoutineSpec& row = spec();
  FollowerOutput out;
  out.fix_valid = fix.valid && fix.kind == row.surface && std::isfinite(fix.standoff_m);
  if (!out.fix_valid) {
    // Hold: nothing of an invalid fix is used, and no history survives it.
    reset();
    return output_;
  }

  // Loop 1: the drone's position relative to the surface along the standoff axis is
  // −sign·standoff; the PID drives it to −sign·target.
  const double sign = row.surface_sign;
  out.standoff_error_m = fix.standoff_m - standoff_m_;
  const double standoff_velocity =
      standoff_pid_.update(-sign * standoff_m_, -sign * fix.standoff_m, dt_s);
  out.correction_body[axisIndex(row.standoff_axis)] += standoff_velocity;

  // Loop 2: the feature lies at +offset along the edge axis, so the drone is at −offset from it.
  const perception::EdgeFeature& edge = edgeOf(fix, row.edge_source);
  const double offset = edgeAlongAxis(fix, edge);
  out.edge_valid = edge.valid && std::isfinite(offset);
  if (out.edge_valid) {
    const double target = edgeTarget();
    out.edge_error_m = -offset - target;
    out.correction_body[axisIndex(row.edge_axis)] += edge_pid_.update(target, -offset, dt_s);
  } else {
    edge_pid_.reset();
  }

  // Loop 3: a surface normal rotated counter-clockwise by e is faced by yawing +e.
  out.heading_valid =
      row.heading_loop && fix.heading_valid && std::isfinite(fix.heading_error_rad);
  if (out.heading_valid) {
    out.heading_error_rad = fix.heading_error_rad;
    out.yaw_correction = heading_pid_.update(0.0, -fix.heading_error_rad, dt_s);
  } else {
    heading_pid_.reset();
  }

  out.moving = move && std::abs(out.standoff_error_m) < config_.nominal_gate_m;
  if (out.moving) {
    out.nominal_body[axisIndex(row.nominal_axis)] = row.nominal_sign * config_.nominal_speed_mps;
  }

  const geometry::Vec3 total = out.correction_body + out.nominal_body;
  const double v = config_.max_speed_mps;
  out.command.linear_body = total.cwiseMax(geometry::Vec3::Constant(-v))
                                .cwiseMin(geometry::Vec3::Constant(v));
  out.command.yaw_rate =
      std::clamp(out.yaw_correction, -config_.max_yaw_rate_rad_s, config_.max_yaw_rate_rad_s);
  output_ = out;
  return output_;
}

}  // namespace bi::control
