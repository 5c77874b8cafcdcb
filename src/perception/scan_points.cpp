#include "perception/scan_points.hpp"

#include <cmath>
#include <limits>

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
    out.index.clear();
    out.plane.clear();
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
  // Written by position, trimmed at the end (no per-return capacity checks). Not cleared
  // first: only the entries beyond the last scan's returns need filling.
  out.index.resize(rays);
  out.plane.resize(rays);
  std::size_t returns = 0;

  const double near = std::max(roi.min_range_m, scan.range_min);
  const double range_max = scan.range_max;
  const double region_max = roi.max_range_m;
  const Window window(roi);
  // Locals: the stores through `state` (bytes) would otherwise make the compiler reload every
  // vector's data pointer and every count on each ray.
  const float* ranges = scan.ranges.data();
  const double* bearing = out.bearing.data();
  const geometry::Vec2* ray_dir = out.ray_dir.data();
  const geometry::Vec2 origin = out.origin;
  RayState* states = out.state.data();
  float* range_out = out.range.data();
  int* index = out.index.data();
  geometry::Vec2* plane = out.plane.data();
  int n_no_return = 0;
  int n_too_near = 0;
  int n_beyond = 0;
  int n_outside = 0;
  bool nan_is_failure = false;
  const double zero = static_cast<double>(kZeroRange);
  constexpr float kInf = std::numeric_limits<float>::infinity();
  // A usable return passes every limit below at once: the common case, decided first.
  const double fast_lo = std::max(near, zero);
  const double fast_hi = std::min(range_max, region_max);
  for (std::size_t i = 0; i < rays; ++i) {
    const float r = ranges[i];
    const double rd = static_cast<double>(r);
    if (rd > fast_lo && rd <= fast_hi && window.contains(bearing[i])) {  // false for NaN
      states[i] = RayState::kReturn;
      range_out[i] = r;
      index[returns] = static_cast<int>(i);
      plane[returns] = origin + rd * ray_dir[i];
      ++returns;
      continue;
    }
    // The rest, by the first rule each meets: −inf (REP 117: too close to measure), no return
    // (NaN, +inf, 0 or a denormal, beyond range_max), nearer than the region, farther, outside
    // the bearing window; a return exactly at the near limit is still a return.
    if (!(rd <= range_max) || rd <= zero) {
      if (r == -kInf) {
        states[i] = RayState::kTooNear;
        range_out[i] = kInf;
        ++n_too_near;
      } else {
        states[i] = RayState::kNoReturn;
        const bool nan = std::isnan(r);
        range_out[i] = nan ? r : kInf;
        nan_is_failure = nan_is_failure || !nan;
        ++n_no_return;
      }
      continue;
    }
    range_out[i] = r;  // measured
    if (rd < near) {
      states[i] = RayState::kTooNear;
      ++n_too_near;
    } else if (rd > region_max) {
      states[i] = RayState::kBeyondRegion;
      ++n_beyond;
    } else if (!window.contains(bearing[i])) {
      states[i] = RayState::kOutsideWindow;
      ++n_outside;
    } else {
      states[i] = RayState::kReturn;
      index[returns] = static_cast<int>(i);
      plane[returns] = origin + rd * ray_dir[i];
      ++returns;
    }
  }
  out.counts.returns = static_cast<int>(returns);
  out.counts.no_return = n_no_return;
  out.counts.too_near = n_too_near;
  out.counts.beyond_region = n_beyond;
  out.counts.outside_window = n_outside;
  out.nan_is_failure = nan_is_failure;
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
