#include "sim/camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/input_error.hpp"

namespace bi::sim {
namespace {

using geometry::Vec3;

constexpr std::size_t kMaxCells = 20'000'000;
// Cell centres sit this far in front of their face so the visibility ray does not start
// inside the solid; a hit within kVisibilitySlack of the cell counts as the cell itself.
constexpr double kCellLift = 0.02;
constexpr double kVisibilitySlack = 0.05;
// A polygon whose vertices stay this close to its plane is flat: its cells stay on the plane.
constexpr double kFlatEnough = 0.05;  // m
// How far beyond the polygon's spread off its plane the face is looked for.
constexpr double kLiftSearchMargin = 0.5;  // m

}  // namespace

double groundSampleDistance(const CameraFrame& frame, double ifov, const Vec3& point,
                            const Vec3& normal) {
  const Vec3 view = point - frame.position;
  const double depth = view.dot(frame.forward);
  const double facing = view.dot(normal);
  if (!(depth > 0.0) || !(std::abs(facing) > 1e-12 * view.squaredNorm())) {
    return std::numeric_limits<double>::infinity();
  }
  // Image point (u, v) = (right·w, down·w) / (forward·w); the surface point seen at (u, v) is
  // P = C + s·r with r = forward + u·right + v·down and s = n·(P − C) / n·r. Differentiating,
  // one step of ifov along an image axis e moves P by ifov · depth · (e − (n·e / n·w) · w).
  const auto side = [&](const Vec3& axis) {
    return (axis - (normal.dot(axis) / facing) * view).norm();
  };
  return ifov * depth * std::max(side(frame.right), side(frame.down));
}

Gimbal::Gimbal(const CameraConfig& config)
    : commanded_(config.gimbal == GimbalMode::Commanded),
      pitch_min_(geometry::degToRad(config.gimbal_pitch_min_deg)),
      pitch_max_(geometry::degToRad(config.gimbal_pitch_max_deg)),
      yaw_max_(geometry::degToRad(config.gimbal_yaw_max_deg)),
      rate_(geometry::degToRad(config.gimbal_rate_deg_s)) {
  validate(config);  // the clamps below need pitch_min <= pitch_max
  // The fixed modes' angles, so a log shows where the camera looks whichever the mode.
  if (config.gimbal == GimbalMode::Up) state_.pitch_rad = 0.5 * geometry::kPi;
  if (config.gimbal == GimbalMode::Down) state_.pitch_rad = -0.5 * geometry::kPi;
  if (commanded_) {
    // Forward is the rest position, unless the limits exclude it.
    state_.pitch_rad = std::clamp(0.0, pitch_min_, pitch_max_);
  }
  set_point_ = state_;
}

void Gimbal::command(const msg::GimbalCommand& command) {
  if (!commanded_ || !std::isfinite(command.pitch_rad) || !std::isfinite(command.yaw_rad)) return;
  set_point_.pitch_rad = std::clamp(command.pitch_rad, pitch_min_, pitch_max_);
  set_point_.yaw_rad = std::clamp(geometry::wrapAngle(command.yaw_rad), -yaw_max_, yaw_max_);
}

void Gimbal::step(double dt) {
  if (!commanded_ || !(dt > 0.0) || !std::isfinite(dt)) return;
  // Each axis has its own motor: both slew at the rate, independently. The yaw travels
  // within its stops (no wrap through the back), as a gimbal without a slip ring must.
  const double reach = rate_ * dt;
  state_.pitch_rad += std::clamp(set_point_.pitch_rad - state_.pitch_rad, -reach, reach);
  state_.yaw_rad += std::clamp(set_point_.yaw_rad - state_.yaw_rad, -reach, reach);
}

CameraFrame cameraFrame(const CameraConfig& config, const geometry::Isometry3& body_pose,
                        const GimbalState& gimbal) {
  const double body_yaw = std::atan2(body_pose.linear()(1, 0), body_pose.linear()(0, 0));
  // The fixed modes keep their frames to the bit: no gimbal angle enters their arithmetic.
  const double yaw = config.gimbal == GimbalMode::Commanded ? body_yaw + gimbal.yaw_rad : body_yaw;
  const Vec3 heading(std::cos(yaw), std::sin(yaw), 0.0);
  const Vec3 right(std::sin(yaw), -std::cos(yaw), 0.0);
  CameraFrame frame;
  frame.position = body_pose * config.mount_position_m;
  frame.right = right;
  switch (config.gimbal) {
    case GimbalMode::Commanded:
      frame.forward =
          std::cos(gimbal.pitch_rad) * heading + std::sin(gimbal.pitch_rad) * Vec3::UnitZ();
      break;
    case GimbalMode::Forward:
      frame.forward = heading;
      break;
    case GimbalMode::Up:
      frame.forward = Vec3::UnitZ();
      break;
    case GimbalMode::Down:
      frame.forward = -Vec3::UnitZ();
      break;
  }
  frame.down = frame.forward.cross(frame.right);
  return frame;
}

CameraCoverage::CameraCoverage(const CameraConfig& config, const bridge::Surfaces& surfaces,
                               const World* world)
    : config_(config) {
  validate(config_);
  tan_half_h_ = std::tan(0.5 * geometry::degToRad(config_.horizontal_fov_deg));
  tan_half_v_ = tan_half_h_ * config_.height_px / config_.width_px;
  ifov_ = 2.0 * tan_half_h_ / config_.width_px;
  cos_incidence_ = std::cos(geometry::degToRad(config_.max_incidence_deg));
  // The finest a pixel can image a face at distance d is ifov · d · cos^1.5 of its angle off
  // the optical axis: its footprint's area is (ifov · depth)² · cos(off-axis) / cos(incidence),
  // and the longer side is at least the root of that. The frame's corner bounds the angle.
  const double cos_corner =
      1.0 / std::sqrt(1.0 + tan_half_h_ * tan_half_h_ + tan_half_v_ * tan_half_v_);
  max_range_ = config_.max_gsd_mm * 1e-3 / (ifov_ * std::pow(cos_corner, 1.5));

  const double cell = config_.cell_size_m;
  std::size_t total = 0;
  for (const auto& surface : surfaces.surfaces) {
    Grid grid;
    grid.id = surface.id;
    const auto& ring = surface.polygon.vertices;
    Vec3 normal = surface.outward_normal;
    if (!normal.allFinite() || normal.norm() < 1e-9) normal = surface.polygon.normal();
    if (ring.size() >= 3 && normal.norm() > 1e-9 && surface.polygon.area() > 0.0) {
      grid.normal = normal.normalized();
      Vec3 u = Vec3::Zero();
      for (std::size_t i = 0; i + 1 < ring.size() && u.norm() < 1e-9; ++i) {
        const Vec3 edge = ring[i + 1] - ring[i];
        u = edge - edge.dot(grid.normal) * grid.normal;
      }
      if (u.allFinite() && u.norm() > 1e-9) {
        grid.u = u.normalized();
        grid.v = grid.normal.cross(grid.u);
        geometry::Polygon2 flat;
        double u_min = 1e300, u_max = -1e300, v_min = 1e300, v_max = -1e300;
        for (const auto& p : ring) {
          const Vec3 d = p - ring[0];
          const geometry::Vec2 q(d.dot(grid.u), d.dot(grid.v));
          flat.vertices.push_back(q);
          u_min = std::min(u_min, q.x());
          u_max = std::max(u_max, q.x());
          v_min = std::min(v_min, q.y());
          v_max = std::max(v_max, q.y());
        }
        const double nu = std::ceil((u_max - u_min) / cell);
        const double nv = std::ceil((v_max - v_min) / cell);
        if (!(nu * nv <= static_cast<double>(kMaxCells))) {
          throw InputError({}, "camera.cell_size_m",
                           "camera.cell_size_m = " + std::to_string(cell).substr(0, 6) + " gives surface " +
                               surface.id + " more than 20 million coverage cells");
        }
        grid.nu = std::max(1, static_cast<int>(nu));
        grid.nv = std::max(1, static_cast<int>(nv));
        grid.origin = ring[0] + u_min * grid.u + v_min * grid.v;
        grid.state.assign(static_cast<std::size_t>(grid.nu) * static_cast<std::size_t>(grid.nv), 0);
        for (int j = 0; j < grid.nv; ++j) {
          for (int i = 0; i < grid.nu; ++i) {
            const geometry::Vec2 centre(u_min + (i + 0.5) * cell, v_min + (j + 0.5) * cell);
            if (flat.contains(centre)) {
              grid.state[static_cast<std::size_t>(j * grid.nu + i)] = 1;
              ++grid.cells;
            }
          }
        }
      }
    }
    if (world != nullptr && grid.cells > 0) liftOntoFace(*world, ring, grid);
    total += grid.cells;
    if (total > kMaxCells) {
      throw InputError({}, "camera.cell_size_m",
                       "camera.cell_size_m = " + std::to_string(cell).substr(0, 6) +
                           " gives more than 20 million coverage cells in all");
    }
    grids_.push_back(std::move(grid));
  }
}

void CameraCoverage::liftOntoFace(const World& world, const std::vector<Vec3>& ring, Grid& grid) {
  double off_plane = 0.0;
  for (const Vec3& p : ring) off_plane = std::max(off_plane, std::abs((p - ring[0]).dot(grid.normal)));
  if (off_plane < kFlatEnough) return;
  // Look for the face from outside, down the normal, a little beyond the polygon's own spread;
  // a hit farther off than that is other structure (a pier under the soffit), not this face.
  const double start = off_plane + kLiftSearchMargin;
  const double cell = config_.cell_size_m;
  grid.lift.assign(grid.state.size(), 0.0F);
  for (int j = 0; j < grid.nv; ++j) {
    for (int i = 0; i < grid.nu; ++i) {
      const std::size_t k = static_cast<std::size_t>(j * grid.nu + i);
      if (grid.state[k] == 0) continue;
      const Vec3 planar = grid.origin + (i + 0.5) * cell * grid.u + (j + 0.5) * cell * grid.v;
      const geometry::Ray ray{planar + start * grid.normal, -grid.normal};
      const auto hit = world.castRay(ray, 2.0 * start);
      if (!hit) continue;
      const double lift = start - hit->distance;
      if (std::abs(lift) > off_plane + 0.5 * kLiftSearchMargin) continue;
      grid.lift[k] = static_cast<float>(lift);
      grid.max_lift = std::max(grid.max_lift, std::abs(lift));
    }
  }
}

std::size_t CameraCoverage::capture(const World& world, const geometry::Isometry3& body_pose,
                                    const GimbalState& gimbal) {
  const CameraFrame frame = cameraFrame(config_, body_pose, gimbal);
  if (!frame.forward.allFinite()) return 0;
  if (!frame.position.allFinite()) return 0;
  const double cell = config_.cell_size_m;
  std::size_t newly = 0;
  for (auto& grid : grids_) {
    if (grid.covered == grid.cells) continue;
    const Vec3 rel = frame.position - grid.origin;
    const double height = rel.dot(grid.normal);  // in front of the face?
    if (height <= -grid.max_lift || height - grid.max_lift > max_range_) continue;
    // Only cells within max_range_ of the camera can qualify: a disc on the plane.
    const double nearest = std::max(0.0, height - grid.max_lift);
    const double radius = std::sqrt(max_range_ * max_range_ - nearest * nearest);
    const double cu = rel.dot(grid.u);
    const double cv = rel.dot(grid.v);
    const int i0 = std::max(0, static_cast<int>(std::floor((cu - radius) / cell)));
    const int i1 = std::min(grid.nu - 1, static_cast<int>(std::floor((cu + radius) / cell)));
    const int j0 = std::max(0, static_cast<int>(std::floor((cv - radius) / cell)));
    const int j1 = std::min(grid.nv - 1, static_cast<int>(std::floor((cv + radius) / cell)));
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const std::size_t k = static_cast<std::size_t>(j * grid.nu + i);
        std::uint8_t& state = grid.state[k];
        if (state != 1) continue;
        const double lift = grid.lift.empty() ? 0.0 : static_cast<double>(grid.lift[k]);
        const Vec3 point = grid.origin + (i + 0.5) * cell * grid.u + (j + 0.5) * cell * grid.v +
                           (kCellLift + lift) * grid.normal;
        const Vec3 view = point - frame.position;
        const double z = view.dot(frame.forward);
        if (z <= 0.0) continue;
        if (std::abs(view.dot(frame.right)) > z * tan_half_h_) continue;
        if (std::abs(view.dot(frame.down)) > z * tan_half_v_) continue;
        const double distance = view.norm();
        const double cos_incidence = -view.dot(grid.normal) / distance;
        if (cos_incidence < cos_incidence_) continue;
        if (groundSampleDistance(frame, ifov_, point, grid.normal) > config_.max_gsd_mm * 1e-3) {
          continue;
        }
        geometry::Ray ray{frame.position, view / distance};
        ++ray_casts_;
        const auto hit = world.castRay(ray, distance);
        if (hit && hit->distance < distance - kVisibilitySlack) continue;  // occluded
        state = 2;
        ++grid.covered;
        ++newly;
      }
    }
  }
  return newly;
}

std::vector<SurfaceCoverage> CameraCoverage::coverage() const {
  std::vector<SurfaceCoverage> out;
  out.reserve(grids_.size());
  for (const auto& grid : grids_) {
    SurfaceCoverage entry;
    entry.id = grid.id;
    entry.cells = grid.cells;
    entry.covered = grid.covered;
    entry.coverage_pct =
        grid.cells > 0 ? 100.0 * static_cast<double>(grid.covered) / static_cast<double>(grid.cells) : 0.0;
    out.push_back(entry);
  }
  return out;
}

std::size_t CameraCoverage::totalCells() const {
  std::size_t sum = 0;
  for (const auto& grid : grids_) sum += grid.cells;
  return sum;
}

std::size_t CameraCoverage::totalCovered() const {
  std::size_t sum = 0;
  for (const auto& grid : grids_) sum += grid.covered;
  return sum;
}

}  // namespace bi::sim
