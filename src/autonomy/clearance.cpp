#include "autonomy/clearance.hpp"

#include <algorithm>
#include <cmath>

namespace bi::autonomy {

geometry::Vec3 levelUp(const msg::Imu& imu) {
  const double roll = std::isfinite(imu.roll) ? imu.roll : 0.0;
  const double pitch = std::isfinite(imu.pitch) ? imu.pitch : 0.0;
  return geometry::Vec3(-std::sin(pitch), std::cos(pitch) * std::sin(roll),
                        std::cos(pitch) * std::cos(roll));
}

ClearanceMonitor::ClearanceMonitor(const perception::PerceptionConfig& perception,
                                   const ClearanceConfig& config)
    : config_(config),
      horizontal_(perception::ScanRole::kHorizontal, perception.horizontal_mount),
      vertical_(perception::ScanRole::kVertical, perception.vertical_mount) {
  roi_.min_range_m = config.airframe_m;
  roi_.max_range_m = 1.0e6;  // every measured return counts: the structure is wherever it is
}

void ClearanceMonitor::accumulate(const perception::ScanPoints& points, bool vertical,
                                  double margin_m, const geometry::Vec3& level_z,
                                  geometry::Vec3& sum, geometry::Vec3& soft_sum) {
  const bool ground_filter = level_z.allFinite();
  last_.returns += points.counts.returns;
  for (const geometry::Vec2& p : points.plane) {
    const double r = p.norm();
    if (!std::isfinite(r) || r <= 0.0) continue;
    const geometry::Vec3 body = bodyPoint(p, vertical);
    if (ground_filter && level_z.dot(body) < -config_.ground_band_m) continue;
    if (std::isnan(last_.min_range_m) || r < last_.min_range_m) last_.min_range_m = r;
    if (r < config_.min_clearance_m + last_.lead_m) ++last_.close_returns;
    if (r < config_.soft_clearance_m) {
      ++last_.soft_returns;
      soft_sum += body / r;
      if (std::isnan(last_.soft_min_range_m) || r < last_.soft_min_range_m) {
        last_.soft_min_range_m = r;
      }
    }
    if (r < config_.min_clearance_m + last_.lead_m + margin_m) {
      // The direction comes from the whole hysteresis band, so backing away continues until
      // the drone is clear of it, not only of the minimum.
      ++last_.near_returns;
      sum += body / r;
    }
  }
}

bool ClearanceMonitor::rangeRates(const msg::LaserScan& scan, double reach_m,
                                   std::vector<float>& previous, double& previous_stamp_s) {
  const double dt = scan.stamp_s - previous_stamp_s;
  if (!std::isfinite(scan.stamp_s) || (std::isfinite(dt) && dt <= 1e-3)) return false;
  const auto usable = [&](float range) {
    const double r = static_cast<double>(range);
    return std::isfinite(r) && r > config_.airframe_m && r < reach_m;
  };
  if (std::isfinite(dt) && previous.size() == scan.ranges.size()) {
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      if (usable(scan.ranges[i]) && usable(previous[i])) {
        rates_.push_back(static_cast<double>(previous[i] - scan.ranges[i]) / dt);
      }
    }
  }
  previous.assign(scan.ranges.begin(), scan.ranges.end());
  previous_stamp_s = scan.stamp_s;
  return true;
}

const Clearance& ClearanceMonitor::update(const msg::SensorFrame& frame, double margin_m,
                                          bool ground_below_ok) {
  horizontal_.convert(frame.horizontal, roi_, horizontal_points_);
  vertical_.convert(frame.vertical, roi_, vertical_points_);
  last_ = Clearance{};
  geometry::Vec3 sum = geometry::Vec3::Zero();
  const geometry::Vec3 level_z =
      ground_below_ok ? levelUp(frame.imu) : geometry::Vec3::Constant(perception::kNaN);
  geometry::Vec3 soft_sum = geometry::Vec3::Zero();
  // The drone's momentum, from the scans that have changed since the last update.
  const double reach_m = config_.min_clearance_m + margin_m + config_.max_lead_m;
  rates_.clear();
  const bool h =
      rangeRates(frame.horizontal, reach_m, previous_horizontal_, previous_horizontal_s_);
  const bool v = rangeRates(frame.vertical, reach_m, previous_vertical_, previous_vertical_s_);
  if (static_cast<int>(rates_.size()) >= config_.min_close_returns) {
    const auto middle = rates_.begin() + static_cast<std::ptrdiff_t>(rates_.size() / 2);
    std::nth_element(rates_.begin(), middle, rates_.end());
    closing_speed_mps_ = std::max(0.0, *middle);
  } else if (h || v) {
    closing_speed_mps_ = 0.0;  // new scans with nothing near to compare: nothing closing in
  }
  last_.closing_speed_mps = closing_speed_mps_;
  // Taking off and landing the ground is meant to come near.
  if (!ground_below_ok && closing_speed_mps_ > config_.closing_speed_floor_mps) {
    last_.lead_m = std::min(config_.max_lead_m, closing_speed_mps_ * config_.reaction_time_s);
  }
  accumulate(horizontal_points_, false, margin_m, level_z, sum, soft_sum);
  accumulate(vertical_points_, true, margin_m, level_z, sum, soft_sum);
  if (soft_sum.norm() > 1e-9) last_.soft_away_body = -soft_sum.normalized();
  if (last_.near_returns > 0) {
    const geometry::Vec3 mean = sum / static_cast<double>(last_.near_returns);
    last_.coherence = std::min(1.0, mean.norm());
    if (mean.norm() > 1e-9) last_.away_body = -mean.normalized();
  }
  return last_;
}

int ClearanceMonitor::returnsAhead(const geometry::Vec3& direction, double range_m) const {
  const geometry::Vec2 axis(direction.x(), direction.y());
  if (axis.norm() < 1e-9) return 0;
  const geometry::Vec2 unit = axis.normalized();
  const double cos_limit = std::cos(config_.ahead_cone_rad);
  int count = 0;
  for (const geometry::Vec2& p : horizontal_points_.plane) {
    const double r = p.norm();
    if (r <= 0.0 || r >= range_m) continue;
    if (p.dot(unit) >= cos_limit * r) ++count;
  }
  return count;
}

}  // namespace bi::autonomy
