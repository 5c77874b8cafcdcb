#include "perception/scan_points.hpp"

#include <cmath>

namespace bi::perception {
namespace {

// A bearing window, wrapped once per scan (not per ray).
struct Window {
  bool all = true;
  double lo = 0.0;
  double hi = 0.0;
  explicit Window(const RegionOfInterest& roi)
      : all(roi.max_bearing_rad - roi.min_bearing_rad >= 2.0 * geometry::kPi),
        lo(geometry::wrapAngle(roi.min_bearing_rad)),
        hi(geometry::wrapAngle(roi.max_bearing_rad)) {}
  bool contains(double bearing) const {
    if (all) return true;
    return lo <= hi ? (bearing >= lo && bearing <= hi) : (bearing >= lo || bearing <= hi);
  }
};

// Values this small are the "no return" zero of cheap scanners written as a denormal.
constexpr float kZeroRange = 1e-6F;

}  // namespace

bool isReturn(float range, double range_min, double range_max) {
  if (!std::isfinite(range) || range <= kZeroRange) return false;
  const double r = static_cast<double>(range);
  return r >= range_min && r <= range_max;
}

MountPose MountPose::horizontal(const geometry::Vec3& offset) {
  MountPose mount;
  mount.sensor_to_body.translation() = offset;
  return mount;
}

MountPose MountPose::vertical(const geometry::Vec3& offset) {
  MountPose mount;
  // Sensor y → body z: the scan's angles then run from body x towards +z.
  mount.sensor_to_body.linear() =
      Eigen::AngleAxisd(geometry::kPi / 2.0, geometry::Vec3::UnitX()).toRotationMatrix();
  mount.sensor_to_body.translation() = offset;
  return mount;
}

ScanConverter::ScanConverter(ScanRole role, const MountPose& mount)
    : role_(role), mount_(mount), axis_b_(role == ScanRole::kHorizontal ? 1 : 2) {}

void ScanConverter::rebuildDirections(const msg::LaserScan& scan, ScanPoints& out) {
  const std::size_t rays = scan.ranges.size();
  out.ray_dir.resize(rays);
  out.bearing.resize(rays);
  const auto& rotation = mount_.sensor_to_body.linear();
  for (std::size_t i = 0; i < rays; ++i) {
    const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const geometry::Vec3 body = rotation * geometry::Vec3(std::cos(angle), std::sin(angle), 0.0);
    geometry::Vec2 dir(body.x(), body(axis_b_));
    const double norm = dir.norm();
    // A mount tilted out of its plane shortens the in-plane direction; keep it a unit ray.
    dir = norm > 1e-9 ? geometry::Vec2(dir / norm) : geometry::Vec2::UnitX();
    out.ray_dir[i] = dir;
    out.bearing[i] = std::atan2(dir.y(), dir.x());
  }
  out.bearing_step = kNaN;
  if (rays >= 2) {
    const double step = geometry::wrapAngle(out.bearing[1] - out.bearing[0]);
    bool linear = std::abs(step) > 1e-9;
    for (std::size_t i = 2; linear && i < rays; ++i) {
      const double expected = out.bearing[0] + static_cast<double>(i) * step;
      linear = std::abs(geometry::wrapAngle(out.bearing[i] - expected)) < 1e-6;
    }
    if (linear) out.bearing_step = step;
  }
  out.table_angle_min = scan.angle_min;
  out.table_increment = scan.angle_increment;
}

void ScanConverter::convert(const msg::LaserScan& scan, const RegionOfInterest& roi,
                            ScanPoints& out) {
  const std::size_t rays = scan.ranges.size();
  out.counts = ScanCounts{};
  out.nan_is_failure = false;
  out.counts.rays = static_cast<int>(rays);
  out.index.clear();
  out.plane.clear();
  out.state.resize(rays);
  out.range.resize(rays);
  const geometry::Vec3& t = mount_.sensor_to_body.translation();
  out.origin = geometry::Vec2(t.x(), t(axis_b_));

  const bool geometry_ok = std::isfinite(scan.angle_min) && std::isfinite(scan.angle_increment) &&
                           scan.angle_increment != 0.0 &&
                           std::abs(scan.angle_increment) <= geometry::kPi;
  const bool limits_ok = std::isfinite(scan.range_min) && std::isfinite(scan.range_max) &&
                         scan.range_min >= 0.0 && scan.range_max > scan.range_min;
  if (!geometry_ok || !limits_ok) {
    for (std::size_t i = 0; i < rays; ++i) {
      out.state[i] = RayState::kNoReturn;
      out.range[i] = std::numeric_limits<float>::infinity();
    }
    out.counts.no_return = static_cast<int>(rays);
    out.full_circle = false;
    out.angle_increment = 0.0;
    out.max_range = 0.0;
    return;
  }
  if (out.ray_dir.size() != rays || out.table_angle_min != scan.angle_min ||
      out.table_increment != scan.angle_increment) {
    rebuildDirections(scan, out);
  }
  out.angle_increment = std::abs(scan.angle_increment);
  out.max_range = scan.range_max;
  out.full_circle =
      static_cast<double>(rays) * out.angle_increment >= 2.0 * geometry::kPi - 1.5 * out.angle_increment;
  // Written by position, trimmed at the end (no per-return capacity checks).
  out.index.resize(rays);
  out.plane.resize(rays);
  std::size_t returns = 0;

  const double near = std::max(roi.min_range_m, scan.range_min);
  const Window window(roi);
  for (std::size_t i = 0; i < rays; ++i) {
    const float r = scan.ranges[i];
    RayState state = RayState::kReturn;
    if (r == -std::numeric_limits<float>::infinity()) {
      state = RayState::kTooNear;  // REP 117: −inf means an object too close to measure
    } else if (!std::isfinite(r) || r <= kZeroRange) {
      state = RayState::kNoReturn;
    } else if (static_cast<double>(r) > scan.range_max) {
      state = RayState::kNoReturn;
    } else if (static_cast<double>(r) < near) {
      state = RayState::kTooNear;
    } else if (static_cast<double>(r) > roi.max_range_m) {
      state = RayState::kBeyondRegion;
    } else if (!window.contains(out.bearing[i])) {
      state = RayState::kOutsideWindow;
    }
    out.state[i] = state;
    const bool measured = state == RayState::kReturn || state == RayState::kBeyondRegion ||
                          state == RayState::kOutsideWindow ||
                          (state == RayState::kTooNear && std::isfinite(r) && r > kZeroRange);
    out.range[i] = measured || std::isnan(r) ? r : std::numeric_limits<float>::infinity();
    switch (state) {
      case RayState::kReturn:
        ++out.counts.returns;
        out.index[returns] = static_cast<int>(i);
        out.plane[returns] = out.origin + static_cast<double>(r) * out.ray_dir[i];
        ++returns;
        break;
      case RayState::kNoReturn:
        ++out.counts.no_return;
        out.nan_is_failure = out.nan_is_failure || !std::isnan(r);
        break;
      case RayState::kTooNear: ++out.counts.too_near; break;
      case RayState::kBeyondRegion: ++out.counts.beyond_region; break;
      case RayState::kOutsideWindow: ++out.counts.outside_window; break;
    }
  }
  out.index.resize(returns);
  out.plane.resize(returns);
}

std::vector<geometry::Vec2> sensorPoints(const msg::LaserScan& scan) {
  std::vector<geometry::Vec2> points;
  if (!std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_increment)) return points;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!isReturn(scan.ranges[i], scan.range_min, scan.range_max)) continue;
    const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const double r = static_cast<double>(scan.ranges[i]);
    points.emplace_back(r * std::cos(angle), r * std::sin(angle));
  }
  return points;
}

std::vector<geometry::Vec3> bodyPoints(const msg::LaserScan& scan, const MountPose& mount) {
  std::vector<geometry::Vec3> points;
  for (const geometry::Vec2& p : sensorPoints(scan)) {
    points.push_back(mount.sensor_to_body * geometry::Vec3(p.x(), p.y(), 0.0));
  }
  return points;
}

}  // namespace bi::perception
