#include "perception/deskew.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace bi::perception {
namespace {

// The body's orientation in the scan plane, in the plane's angle sense: yaw turns the
// horizontal plane (x towards y) with it; a nose-down pitch turns body x towards −z, against
// the vertical plane's angles (x towards +z).
double planeAngle(const msg::AttitudeSample& sample, ScanRole role) {
  return role == ScanRole::kHorizontal ? sample.yaw : -sample.pitch;
}

// Below this the body did not turn measurably during the scan (1 mm at 10 m).
constexpr double kNoTurn_rad = 1e-4;
// Turns within a scan are degrees: a short series is exact to 1e-9 there and costs no call.
constexpr double kSeries_rad = 0.1;

geometry::Vec2 turned(const geometry::Vec2& d, double angle) {
  double c = 0.0;
  double s = 0.0;
  if (std::abs(angle) < kSeries_rad) {
    const double a2 = angle * angle;
    c = 1.0 - a2 * (0.5 - a2 / 24.0);
    s = angle * (1.0 - a2 * (1.0 / 6.0 - a2 / 120.0));
  } else {
    c = std::cos(angle);
    s = std::sin(angle);
  }
  return {c * d.x() - s * d.y(), s * d.x() + c * d.y()};
}

double wrapped(double bearing) {
  if (bearing > geometry::kPi) return bearing - 2.0 * geometry::kPi;
  if (bearing <= -geometry::kPi) return bearing + 2.0 * geometry::kPi;
  return bearing;
}

}  // namespace

void ScanDeskew::restore(ScanPoints& points) {
  if (!turned_) return;
  turned_ = false;
  if (points.ray_dir.size() != plain_dir_.size() || points.bearing.size() != plain_bearing_.size()) {
    points.table_angle_min = kNaN;  // resized since: let the converter rebuild it
    return;
  }
  std::copy(plain_dir_.begin(), plain_dir_.end(), points.ray_dir.begin());
  std::copy(plain_bearing_.begin(), plain_bearing_.end(), points.bearing.begin());
  points.bearing_step = plain_bearing_step_;
}

bool ScanDeskew::apply(const msg::LaserScan& scan, ScanRole role,
                       const msg::AttitudeHistory& history, ScanPoints& points) {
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

  // Each sample's plane angle relative to the newest, unwrapped along the stream once, so
  // that the rays only interpolate.
  std::array<double, msg::AttitudeHistory::kCapacity> relative{};
  double largest = 0.0;
  for (int k = count - 1; k >= 0; --k) {
    const auto i = static_cast<std::size_t>(k);
    relative[i] = k == count - 1 ? 0.0
                                 : relative[i + 1] + geometry::wrapAngle(planeAngle(samples[i], role) -
                                                                         planeAngle(samples[i + 1], role));
    // A corrupt sample (a NaN angle or stamp from the stream) leaves the scan as it was.
    if (!std::isfinite(relative[i]) || !std::isfinite(samples[i].stamp_s)) return false;
    if (samples[i].stamp_s >= first_t - period) largest = std::max(largest, std::abs(relative[i]));
  }
  if (largest < kNoTurn_rad) return true;  // nothing to undo: already the body of now

  plain_dir_.assign(points.ray_dir.begin(), points.ray_dir.end());
  plain_bearing_.assign(points.bearing.begin(), points.bearing.end());
  plain_bearing_step_ = points.bearing_step;
  turned_ = true;
  int k = 0;  // samples[k] is at or before the ray (rays come in time order)
  for (std::size_t i = 0; i < rays; ++i) {
    const double t = first_t + static_cast<double>(i) * scan.time_increment;
    while (k + 2 < count && samples[static_cast<std::size_t>(k + 1)].stamp_s <= t) ++k;
    const double t0 = samples[static_cast<std::size_t>(k)].stamp_s;
    const double t1 = samples[static_cast<std::size_t>(k + 1)].stamp_s;
    const double a0 = relative[static_cast<std::size_t>(k)];
    const double a1 = relative[static_cast<std::size_t>(k + 1)];
    const double f = t1 > t0 ? std::clamp((t - t0) / (t1 - t0), 0.0, 1.0) : 1.0;
    // The body was turned by `turn` from now when the ray was taken: what it saw at bearing b
    // lies at b + turn in today's body frame.
    const double turn = a0 + f * (a1 - a0);
    points.ray_dir[i] = turned(points.ray_dir[i], turn);
    points.bearing[i] = wrapped(points.bearing[i] + turn);
  }
  for (std::size_t r = 0; r < points.plane.size(); ++r) {
    const auto ray = static_cast<std::size_t>(points.index[r]);
    points.plane[r] = points.origin + static_cast<double>(points.range[ray]) * points.ray_dir[ray];
  }
  points.bearing_step = kNaN;  // the bearings are no longer an even grid
  return true;
}

}  // namespace bi::perception
