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

void SurfaceFollower::setStandoff(double standoff_m) {
  if (std::isfinite(standoff_m) && standoff_m > 0.0) standoff_m_ = standoff_m;
}

void SurfaceFollower::reset() {
  standoff_pid_.reset();
  edge_pid_.reset();
  heading_pid_.reset();
  output_ = FollowerOutput{};
}

double SurfaceFollower::edgeTarget() const {
  switch (spec().edge_target) {
    case EdgeTarget::kBelowGirderTop: return -config_.girder_below_top_m;
    case EdgeTarget::kColumnCentre: return config_.column_centre_offset_m;
    case EdgeTarget::kSoffitEdge: return config_.soffit_edge_offset_m;
    case EdgeTarget::kDeckEdge: return config_.deck_edge_offset_m;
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
  out.edge_valid = edge.valid && std::isfinite(edge.offset_m);
  if (out.edge_valid) {
    const double target = edgeTarget();
    out.edge_error_m = -edge.offset_m - target;
    out.correction_body[axisIndex(row.edge_axis)] += edge_pid_.update(target, -edge.offset_m, dt_s);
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
