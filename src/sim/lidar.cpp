#include "sim/lidar.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace bi::sim {
namespace {

constexpr double kBatchAngle = 8.0 * geometry::kPi / 180.0;  // rad
constexpr int kMinBatch = 4;
// A batch is first cast this much farther than the same samples reached a rotation ago
// (the vehicle moves and turns a little in between; a miss only costs a second cast).
constexpr double kReachMargin = 1.25;
constexpr double kReachSlack = 1.0;  // m

}  // namespace

Lidar::Lidar(const LidarConfig& config, std::uint64_t seed) : config_(config), noise_(seed) {
  validate(config_);
  mount_ = geometry::poseFromYawPitchRoll(config_.mount_position_m,
                                          geometry::degToRad(config_.mount_yaw_deg),
                                          geometry::degToRad(config_.mount_pitch_deg),
                                          geometry::degToRad(config_.mount_roll_deg));
  samples_per_scan_ =
      static_cast<int>(std::lround(config_.sample_rate_hz / config_.rotation_rate_hz));
  scan_time_ = 1.0 / config_.rotation_rate_hz;
  // A rotation holds a whole number of samples, so the effective sample rate is adjusted
  // slightly rather than letting the angles drift from scan to scan.
  time_increment_ = scan_time_ / samples_per_scan_;
  angle_min_ = geometry::degToRad(config_.angle_min_deg);
  angle_increment_ = 2.0 * geometry::kPi / samples_per_scan_;
  directions_.reserve(static_cast<std::size_t>(samples_per_scan_));
  cos_.reserve(static_cast<std::size_t>(samples_per_scan_));
  sin_.reserve(static_cast<std::size_t>(samples_per_scan_));
  for (int i = 0; i < samples_per_scan_; ++i) {
    const double angle = angle_min_ + i * angle_increment_;
    cos_.push_back(std::cos(angle));
    sin_.push_back(std::sin(angle));
    directions_.push_back(mount_.linear() * geometry::Vec3(cos_.back(), sin_.back(), 0.0));
  }
  // A batch spans a few degrees: wide enough to share one tree search, narrow enough that its
  // bounding volume stays a thin wedge.
  // Below a few rays per batch the shared search costs more than it saves.
  const int batch = static_cast<int>(kBatchAngle / angle_increment_);
  setBatchSize(batch >= kMinBatch ? batch : 1);
  start(0.0);
}

void Lidar::resetMessage(msg::LaserScan& scan, double stamp) const {
  scan.stamp_s = stamp;
  scan.angle_min = angle_min_;
  scan.angle_increment = angle_increment_;
  scan.time_increment = time_increment_;
  scan.scan_time = scan_time_;
  scan.range_min = config_.range_min_m;
  scan.range_max = config_.range_max_m;
  scan.ranges.resize(static_cast<std::size_t>(samples_per_scan_));
  scan.intensities.clear();
}

void Lidar::start(double t0) {
  scan_origin_ = t0;
  rotation_ = 0;
  scan_start_ = t0;
  next_sample_ = 0;
  resetMessage(building_, t0);
}

void Lidar::finishScan() {
  std::swap(building_, latest_);
  ++scan_count_;
  ++rotation_;
  next_sample_ = 0;
  // From the origin, not by accumulation, so long runs do not drift.
  scan_start_ = scan_origin_ + static_cast<double>(rotation_) * scan_time_;
  resetMessage(building_, scan_start_);
}

float Lidar::measure(const World& world, const geometry::Isometry3& body_pose, int index) {
  // Both draws happen for every sample so the random stream does not depend on the geometry.
  ++samples_taken_;
  const double gaussian = noise_.gaussian();
  const double dropout_draw = noise_.uniform();
  geometry::Ray ray;
  ray.origin = body_pose.linear() * mount_.translation() + body_pose.translation();
  ray.direction = body_pose.linear() * directions_[static_cast<std::size_t>(index)];
  if (dropout_draw < config_.dropout_probability) {
    return std::numeric_limits<float>::quiet_NaN();
  }
  return rangeFrom(world.castRay(ray, config_.range_max_m), gaussian);
}

int Lidar::advanceBetween(const World& world, double t_end, double t0,
                          const geometry::Isometry3& pose0, double t1,
                          const geometry::Isometry3& pose1) {
  // The sensor's origin and its scan plane's x and y axes in the world at both ends; a sample
  // at angle a points along cos(a)·x + sin(a)·y.
  const Eigen::Matrix3d axes0 = pose0.linear() * mount_.linear();
  const Eigen::Matrix3d axes1 = pose1.linear() * mount_.linear();
  const geometry::Vec3 x0 = axes0.col(0);
  const geometry::Vec3 y0 = axes0.col(1);
  const geometry::Vec3 dx = axes1.col(0) - x0;
  const geometry::Vec3 dy = axes1.col(1) - y0;
  const geometry::Vec3 origin0 = pose0.linear() * mount_.translation() + pose0.translation();
  const geometry::Vec3 d_origin =
      pose1.linear() * mount_.translation() + pose1.translation() - origin0;
  const double span = t1 - t0;
  const double inverse_span = span > 0.0 ? 1.0 / span : 0.0;
  return advanceWith(world, t_end, [&](double t, int index, geometry::Ray& ray) {
    const double s = std::clamp((t - t0) * inverse_span, 0.0, 1.0);
    const auto i = static_cast<std::size_t>(index);
    const geometry::Vec3 direction = cos_[i] * (x0 + s * dx) + sin_[i] * (y0 + s * dy);
    ray.origin = origin0 + s * d_origin;
    ray.direction = direction / std::sqrt(direction.squaredNorm());
  });
}

double Lidar::expectedReach(int count) const {
  // The same samples of the previous rotation, 1/rotation_rate ago: if all of them returned,
  // this batch most likely hits within a little more than the farthest of them.
  if (scan_count_ == 0 || latest_.ranges.size() != static_cast<std::size_t>(samples_per_scan_)) {
    return config_.range_max_m;
  }
  double farthest = 0.0;
  for (int slot = 0; slot < count; ++slot) {
    const float range = latest_.ranges[static_cast<std::size_t>(next_sample_ + slot)];
    if (std::isnan(range)) continue;  // a dropout says nothing
    if (range == std::numeric_limits<float>::infinity()) return config_.range_max_m;
    farthest = std::max(farthest, static_cast<double>(range));
  }
  return std::min(config_.range_max_m, kReachMargin * farthest + kReachSlack);
}

void Lidar::castBatch(const World& world, int count) {
  const auto cast = static_cast<std::size_t>(batch_cast_);
  if (cast == 1) {
    batch_hits_[0] = world.castRay(batch_rays_[0], config_.range_max_m);
  } else if (cast > 1) {
    // A shorter common volume holds far fewer triangles. The nearest hit within a shorter
    // reach is the nearest hit (the same distance, bit for bit); only the rays that find
    // nothing so near are cast again to the full range, so the ranges never depend on the
    // guess, only the speed does.
    const double reach = expectedReach(count);
    world.castRays(batch_rays_.data(), cast, reach, batch_hits_.data());
    if (reach < config_.range_max_m) {
      std::array<geometry::Ray, kMaxBatch> again;
      std::array<std::size_t, kMaxBatch> again_of;
      std::array<std::optional<WorldHit>, kMaxBatch> again_hits;
      std::size_t n = 0;
      for (std::size_t i = 0; i < cast; ++i) {
        if (batch_hits_[i]) continue;
        again[n] = batch_rays_[i];
        again_of[n++] = i;
      }
      if (n == 1) {
        batch_hits_[again_of[0]] = world.castRay(again[0], config_.range_max_m);
      } else if (n > 1) {
        world.castRays(again.data(), n, config_.range_max_m, again_hits.data());
        for (std::size_t j = 0; j < n; ++j) batch_hits_[again_of[j]] = again_hits[j];
      }
    }
  }
  for (int slot = 0; slot < count; ++slot) {
    const auto s = static_cast<std::size_t>(slot);
    const int ray = batch_ray_of_[s];
    building_.ranges[static_cast<std::size_t>(next_sample_ + slot)] =
        ray < 0 ? std::numeric_limits<float>::quiet_NaN()
                : rangeFrom(batch_hits_[static_cast<std::size_t>(ray)], batch_gaussian_[s]);
  }
  batch_cast_ = 0;
}

float Lidar::rangeFrom(const std::optional<WorldHit>& hit, double gaussian) const {
  if (!hit) return std::numeric_limits<float>::infinity();
  if (hit->distance < config_.range_min_m) return -std::numeric_limits<float>::infinity();
  double range = hit->distance + config_.noise_sigma_m * gaussian;
  if (config_.resolution_m > 0.0) {
    range = std::round(range / config_.resolution_m) * config_.resolution_m;
  }
  range = std::clamp(range, config_.range_min_m, config_.range_max_m);
  return static_cast<float>(range);
}

}  // namespace bi::sim
