#include "perception/deskew.hpp"

#include <algorithm>
#include <cmath>

namespace bi::perception {
namespace {

// The body's orientation in the scan plane, in the plane's angle sense: yaw turns the
// horizontal plane (x towards y) with it; a nose-down pitch turns body x towards −z, against
// the vertical plane's angles (x towards +z).
double planeAngle(const msg::AttitudeSample& sample, ScanRole role) {
  return role == ScanRole::kHorizontal ? sample.yaw : -sample.pitch;
}

}  // namespace

bool deskewScan(const msg::LaserScan& scan, ScanRole role, const msg::AttitudeHistory& history,
                ScanPoints& points) {
  const std::size_t rays = scan.ranges.size();
  const int count = history.count;
  if (count < 2 || count > msg::AttitudeHistory::kCapacity || rays < 2 ||
      points.ray_dir.size() != rays || points.bearing.size() != rays) {
    return false;
  }
  if (!(scan.time_increment > 0.0) || !std::isfinite(scan.time_increment) ||
      !std::isfinite(scan.stamp_s)) {
    return false;
  }
  const auto& samples = history.samples;
  const msg::AttitudeSample& oldest = samples[0];
  const msg::AttitudeSample& newest = samples[static_cast<std::size_t>(count - 1)];
  const double period = (newest.stamp_s - oldest.stamp_s) / static_cast<double>(count - 1);
  const double first_t = scan.stamp_s;
  const double last_t = scan.stamp_s + static_cast<double>(rays - 1) * scan.time_increment;
  // A ray taken more than a sample period outside the stream would need extrapolation.
  if (!(period > 0.0) || first_t < oldest.stamp_s - period || last_t > newest.stamp_s + period) {
    return false;
  }

  // The plane angle of each sample, unwrapped along the stream, relative to the newest.
  const double reference = planeAngle(newest, role);
  auto relative = [&](int k) {
    return geometry::wrapAngle(planeAngle(samples[static_cast<std::size_t>(k)], role) - reference);
  };
  int k = 0;  // samples[k] is at or before the ray (rays come in time order)
  for (std::size_t i = 0; i < rays; ++i) {
    const double t = first_t + static_cast<double>(i) * scan.time_increment;
    while (k + 2 < count && samples[static_cast<std::size_t>(k + 1)].stamp_s <= t) ++k;
    const double t0 = samples[static_cast<std::size_t>(k)].stamp_s;
    const double t1 = samples[static_cast<std::size_t>(k + 1)].stamp_s;
    const double a0 = relative(k);
    const double a1 = a0 + geometry::wrapAngle(relative(k + 1) - a0);
    const double f = t1 > t0 ? std::clamp((t - t0) / (t1 - t0), 0.0, 1.0) : 1.0;
    // The body was turned by `turn` from now when the ray was taken: what it saw at bearing b
    // lies at b + turn in today's body frame.
    const double turn = a0 + f * (a1 - a0);
    const double c = std::cos(turn);
    const double s = std::sin(turn);
    const geometry::Vec2 d = points.ray_dir[i];
    points.ray_dir[i] = geometry::Vec2(c * d.x() - s * d.y(), s * d.x() + c * d.y());
    points.bearing[i] = geometry::wrapAngle(points.bearing[i] + turn);
  }
  for (std::size_t r = 0; r < points.plane.size(); ++r) {
    const auto ray = static_cast<std::size_t>(points.index[r]);
    points.plane[r] = points.origin + static_cast<double>(points.range[ray]) * points.ray_dir[ray];
  }
  points.bearing_step = kNaN;
  points.table_angle_min = kNaN;  // the table is this scan's now: rebuild it for the next
  return true;
}

}  // namespace bi::perception
