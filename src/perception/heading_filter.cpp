#include "perception/heading_filter.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace bi::perception {
namespace {

bool finite(const HeadingMeasurement& m) {
  return std::isfinite(m.stamp_s) && std::isfinite(m.yaw_rad) &&
         std::isfinite(m.heading_error_rad) && std::isfinite(m.variance_rad2) &&
         m.variance_rad2 > 0.0 && std::isfinite(m.standoff_m) && std::isfinite(m.start_offset_m) &&
         std::isfinite(m.end_offset_m);
}

bool inRange(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

}  // namespace

std::string checkHeadingFilterConfig(const HeadingFilterConfig& c) {
  std::ostringstream why;
  if (!inRange(c.range_sigma_m, 1e-4, 0.5)) why << "range_sigma_m must be in [1e-4, 0.5] m; ";
  if (!inRange(c.min_measurement_sigma_rad, 0.0, geometry::degToRad(1.0))) {
    why << "min_measurement_sigma_rad must be in [0, 1 deg]; ";
  }
  if (!inRange(c.process_noise_rad_per_sqrt_s, 0.0, geometry::degToRad(1.0))) {
    why << "process_noise_rad_per_sqrt_s must be in [0, 1 deg/sqrt(s)]; ";
  }
  if (!inRange(c.gate_sigmas, 2.0, 10.0)) why << "gate_sigmas must be in [2, 10]; ";
  if (!inRange(c.gate_floor_rad, 0.0, geometry::degToRad(10.0))) {
    why << "gate_floor_rad must be in [0, 10 deg]; ";
  }
  if (c.max_rejections < 2 || c.max_rejections > 10) why << "max_rejections must be in [2, 10]; ";
  if (!inRange(c.max_gap_s, 0.05, 10.0)) why << "max_gap_s must be in [0.05, 10] s; ";
  if (!inRange(c.standoff_jump_m, 0.05, 5.0)) why << "standoff_jump_m must be in [0.05, 5] m; ";
  if (!inRange(c.approach_speed_mps, 0.0, 10.0)) {
    why << "approach_speed_mps must be in [0, 10] m/s; ";
  }
  if (!inRange(c.max_scan_age_s, 0.0, 10.0)) why << "max_scan_age_s must be in [0, 10] s; ";
  std::string out = why.str();
  if (out.size() >= 2) out.resize(out.size() - 2);
  return out.empty() ? out : "heading filter: " + out;
}

double headingVariance(const LineSegment& line, const HeadingFilterConfig& config) {
  const double n = static_cast<double>(line.support);
  const double length = line.end_offset_m - line.start_offset_m;
  if (line.support < 3 || !std::isfinite(length) || length <= 1e-3 || !std::isfinite(line.rms_m)) {
    return kNaN;
  }
  const double sigma = std::max(config.range_sigma_m, line.rms_m);
  const double variance = 12.0 * sigma * sigma * (n - 1.0) / (n * (n + 1.0) * length * length);
  const double floor = config.min_measurement_sigma_rad * config.min_measurement_sigma_rad;
  return std::max(variance, floor);
}

std::string_view toString(HeadingUpdate update) {
  switch (update) {
    case HeadingUpdate::kNone: return "none";
    case HeadingUpdate::kRejected: return "rejected";
    case HeadingUpdate::kStarted: return "started";
    case HeadingUpdate::kFused: return "fused";
    case HeadingUpdate::kGated: return "gated";
    case HeadingUpdate::kFollowed: return "followed";
  }
  return "?";
}

void YawHistory::add(double stamp_s, double yaw_rad) {
  if (!std::isfinite(stamp_s) || !std::isfinite(yaw_rad)) {
    clear();
    return;
  }
  if (count_ > 0 && stamp_s == sample(count_ - 1).stamp_s) {
    // The same frame again (a repeated stamp): its latest yaw stands.
    samples_[static_cast<std::size_t>((head_ + kCapacity - 1) % kCapacity)].yaw_rad = yaw_rad;
    return;
  }
  if (count_ > 0 && stamp_s < sample(count_ - 1).stamp_s) clear();
  samples_[static_cast<std::size_t>(head_)] = {stamp_s, yaw_rad};
  head_ = (head_ + 1) % kCapacity;
  count_ = std::min(count_ + 1, kCapacity);
}

std::optional<double> YawHistory::at(double t_s) const {
  if (count_ == 0 || !std::isfinite(t_s)) return std::nullopt;
  if (t_s < sample(0).stamp_s || t_s > sample(count_ - 1).stamp_s) return std::nullopt;
  // Newest first: the scan's face was swept a fraction of a second ago.
  for (int k = count_ - 1; k > 0; --k) {
    const Sample& a = sample(k - 1);
    const Sample& b = sample(k);
    if (t_s < a.stamp_s) continue;
    const double u = (t_s - a.stamp_s) / (b.stamp_s - a.stamp_s);
    return geometry::wrapAngle(a.yaw_rad + u * geometry::wrapAngle(b.yaw_rad - a.yaw_rad));
  }
  return sample(0).yaw_rad;  // t_s is the only sample's stamp
}

HeadingFilter::HeadingFilter(const HeadingFilterConfig& config) : config_(config) {}

void HeadingFilter::reset() {
  has_estimate_ = false;
  fused_ = 0;
  pending_ = Pending{};
}

double HeadingFilter::sigma() const { return has_estimate_ ? std::sqrt(variance_) : kNaN; }

std::optional<double> HeadingFilter::headingError(double yaw_rad) const {
  if (!has_estimate_ || !std::isfinite(yaw_rad)) return std::nullopt;
  return geometry::wrapAngle(bearing_ - yaw_rad);
}

void HeadingFilter::start(const HeadingMeasurement& m, double bearing) {
  has_estimate_ = true;
  bearing_ = geometry::wrapAngle(bearing);
  variance_ = m.variance_rad2;
  fused_ = 1;
  last_ = m;
  pending_ = Pending{};
}

bool HeadingFilter::sameSurface(const HeadingMeasurement& m) const {
  const double dt = m.stamp_s - last_.stamp_s;
  const double slack = config_.standoff_jump_m + config_.approach_speed_mps * dt;
  if (std::abs(m.standoff_m - last_.standoff_m) > slack) return false;
  // The offsets run from the foot of the perpendicular, which moves with the drone: within
  // the same slack the two extents must still overlap.
  return m.start_offset_m <= last_.end_offset_m + slack &&
         m.end_offset_m >= last_.start_offset_m - slack;
}

HeadingUpdate HeadingFilter::update(const HeadingMeasurement& m) {
  if (!finite(m)) {
    // No gyro (or no time) is no filter: the caller publishes the scan's own value.
    if (!std::isfinite(m.yaw_rad) || !std::isfinite(m.stamp_s)) reset();
    return HeadingUpdate::kRejected;
  }
  const double z = geometry::wrapAngle(m.yaw_rad + m.heading_error_rad);
  const double dt = has_estimate_ ? m.stamp_s - last_.stamp_s : 0.0;
  if (!has_estimate_ || dt < 0.0 || dt > config_.max_gap_s || !sameSurface(m)) {
    start(m, z);
    return HeadingUpdate::kStarted;
  }
  const double q = config_.process_noise_rad_per_sqrt_s;
  const double predicted = variance_ + q * q * dt;
  auto gate = [&](double variance) {
    return std::max(config_.gate_sigmas * std::sqrt(variance), config_.gate_floor_rad);
  };
  if (pending_.held) {
    const double apart = geometry::wrapAngle(z - pending_.bearing);
    const double both = pending_.variance + m.variance_rad2;
    if (std::abs(apart) <= gate(both)) {
      // Two consecutive scans agree with each other; if together they leave the estimate's
      // gate, the surface really turned: restart on both (inverse-variance mean).
      const double mean = pending_.bearing + pending_.variance / both * apart;
      const double mean_variance = pending_.variance * m.variance_rad2 / both;
      if (std::abs(geometry::wrapAngle(mean - bearing_)) > gate(predicted + mean_variance)) {
        HeadingMeasurement merged = m;
        merged.variance_rad2 = mean_variance;
        start(merged, mean);
        fused_ = 2;
        return HeadingUpdate::kFollowed;
      }
    }
  }
  const double innovation = geometry::wrapAngle(z - bearing_);
  const double spread = predicted + m.variance_rad2;
  if (std::abs(innovation) <= gate(spread)) {
    const double gain = predicted / spread;
    bearing_ = geometry::wrapAngle(bearing_ + gain * innovation);
    variance_ = (1.0 - gain) * predicted;
    ++fused_;
    last_ = m;
    pending_ = Pending{};
    return HeadingUpdate::kFused;
  }
  if (pending_.held && pending_.count + 1 >= config_.max_rejections) {
    start(m, z);
    return HeadingUpdate::kStarted;
  }
  pending_.held = true;
  pending_.bearing = z;
  pending_.variance = m.variance_rad2;
  ++pending_.count;
  return HeadingUpdate::kGated;
}

}  // namespace bi::perception
