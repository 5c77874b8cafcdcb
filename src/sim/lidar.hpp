#pragma once
// A spinning 2D LiDAR (Scanse Sweep-like) ray-cast against the world. Every sample is taken at
// its own time, from the pose the vehicle has at that time, so a scan taken while flying is
// skewed exactly as a real one is. Ranges are quantised, noisy (Gaussian, clamped to the limits
// as Gazebo does) and occasionally dropped. Consecutive samples are cast in small batches
// (World::castRays), which changes only the speed: the ranges are those of one cast per sample.

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/messages.hpp"
#include "geometry/types.hpp"
#include "sim/config.hpp"
#include "sim/sample_noise.hpp"
#include "sim/world.hpp"

namespace bi::sim {

class Lidar {
 public:
  // Validates the config (throws InputError). `seed` drives noise and dropouts.
  Lidar(const LidarConfig& config, std::uint64_t seed);

  const LidarConfig& config() const { return config_; }
  const geometry::Isometry3& mount() const { return mount_; }  // sensor in body frame
  int samplesPerScan() const { return samples_per_scan_; }
  double scanTime() const { return scan_time_; }
  double timeIncrement() const { return time_increment_; }

  // The first rotation starts at t0; forgets any scan in progress.
  void start(double t0);

  // Takes every sample whose time is before t_end. `body_pose_at(t)` returns the body pose in
  // the world at time t (an Isometry3). Returns how many rotations completed; the newest is
  // latest(). Allocates only for the first two scans.
  template <class PoseAt>
  int advanceTo(const World& world, double t_end, const PoseAt& body_pose_at) {
    return advanceWith(world, t_end, [&](double t, int index, geometry::Ray& ray) {
      const geometry::Isometry3 pose = body_pose_at(t);
      ray.origin = pose.linear() * mount_.translation() + pose.translation();
      ray.direction = pose.linear() * directions_[static_cast<std::size_t>(index)];
    });
  }

  // advanceTo() for a body that moves from `pose0` at t0 to `pose1` at t1 (one physics step):
  // each sample's sensor origin and scan-plane axes are interpolated linearly between the
  // step's ends and its direction normalised. Over a step the body turns by well under a
  // degree, where this differs from slerp by ~1e-9 rad (1e-8 m at 40 m), at a fraction of the
  // cost of a rotation per sample. Samples outside [t0, t1] take the nearer end's pose.
  int advanceBetween(const World& world, double t_end, double t0, const geometry::Isometry3& pose0,
                     double t1, const geometry::Isometry3& pose1);

  // One whole rotation starting at t0, independent of any scan in progress.
  template <class PoseAt>
  msg::LaserScan scanOnce(const World& world, double t0, const PoseAt& body_pose_at) {
    start(t0);
    advanceTo(world, t0 + scan_time_ - 0.5 * time_increment_, body_pose_at);
    return latest_;
  }

  const msg::LaserScan& latest() const { return latest_; }
  std::uint64_t scanCount() const { return scan_count_; }
  std::uint64_t samplesTaken() const { return samples_taken_; }

  // One sample: the range along sample `index`'s direction from the sensor at this body pose,
  // with noise, quantisation, limits and dropouts applied. NaN = dropout, +inf = nothing
  // within range_max, -inf = closer than range_min.
  float measure(const World& world, const geometry::Isometry3& body_pose, int index);

  // How many consecutive samples advanceTo() casts together (1: one at a time, as measure()
  // does). The results do not depend on it, only the speed; the default suits the angular step.
  int batchSize() const { return batch_size_; }
  void setBatchSize(int samples) { batch_size_ = std::clamp(samples, 1, kMaxBatch); }
  static constexpr int kMaxBatch = 32;

 private:
  // Takes the samples before t_end in batches; `ray_of(t, index, ray)` sets sample `index`'s
  // ray (sensor origin, unit direction, world frame) at its time t.
  template <class RayOf>
  int advanceWith(const World& world, double t_end, const RayOf& ray_of) {
    int completed = 0;
    while (true) {
      // Up to batch_size_ consecutive samples of this rotation, cast together; each still from
      // the pose at its own time, with its own draws in sample order.
      int n = 0;
      while (n < batch_size_ && next_sample_ + n < samples_per_scan_) {
        const int index = next_sample_ + n;
        const double t = scan_start_ + index * time_increment_;
        if (!(t < t_end)) break;
        geometry::Ray* ray = prepareSample(n);
        if (ray != nullptr) ray_of(t, index, *ray);
        ++n;
      }
      if (n == 0) break;
      castBatch(world, n);
      next_sample_ += n;
      if (next_sample_ == samples_per_scan_) {
        finishScan();
        ++completed;
      }
    }
    return completed;
  }
  // The random draws of the next sample, into batch slot `slot` (the same draws, in the same
  // order, as measure()); the ray to fill in, or null for a dropout (nothing to cast). Inline:
  // it runs for every sample.
  geometry::Ray* prepareSample(int slot) {
    ++samples_taken_;
    const auto s = static_cast<std::size_t>(slot);
    if (slot == 0) batch_cast_ = 0;
    batch_gaussian_[s] = noise_.gaussian();
    const double dropout_draw = noise_.uniform();
    if (dropout_draw < config_.dropout_probability) {
      batch_ray_of_[s] = -1;
      return nullptr;
    }
    batch_ray_of_[s] = batch_cast_;
    return &batch_rays_[static_cast<std::size_t>(batch_cast_++)];
  }
  // Casts the first `count` prepared samples and stores their ranges from next_sample_ on.
  void castBatch(const World& world, int count);
  // How far the next `count` samples are first cast (at most range_max).
  double expectedReach(int count) const;
  float rangeFrom(const std::optional<WorldHit>& hit, double gaussian) const;
  void finishScan();
  void resetMessage(msg::LaserScan& scan, double stamp) const;

  LidarConfig config_;
  geometry::Isometry3 mount_ = geometry::Isometry3::Identity();
  int samples_per_scan_ = 0;
  double scan_time_ = 0.0;
  double time_increment_ = 0.0;
  double angle_min_ = 0.0;
  double angle_increment_ = 0.0;
  std::vector<geometry::Vec3> directions_;  // per sample, body frame
  std::vector<double> cos_, sin_;           // per sample, of its angle in the sensor frame
  SampleNoise noise_;

  double scan_origin_ = 0.0;  // start of the first rotation
  std::uint64_t rotation_ = 0;  // rotations since scan_origin_
  double scan_start_ = 0.0;
  int next_sample_ = 0;
  std::uint64_t scan_count_ = 0;
  std::uint64_t samples_taken_ = 0;
  int batch_size_ = 1;
  std::array<geometry::Ray, kMaxBatch> batch_rays_{};     // the batch's rays that are cast
  std::array<int, kMaxBatch> batch_ray_of_{};             // slot -> index into batch_rays_, -1: dropout
  std::array<double, kMaxBatch> batch_gaussian_{};
  std::array<std::optional<WorldHit>, kMaxBatch> batch_hits_{};
  int batch_cast_ = 0;
  msg::LaserScan building_;
  msg::LaserScan latest_;
};

}  // namespace bi::sim
