#include "sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>

namespace bi::sim {
namespace {

// Independent random streams from one seed (splitmix64), so adding a draw in one model never
// changes another's stream.
std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

constexpr double kClearanceSearch = 1000.0;  // m
// The attitude stream's rate: what PX4 publishes to an offboard computer by default.
constexpr double kAttitudeStreamHz = 50.0;
// Touching the ground is a landing, not a crash, while closing on it no faster than this
// (twice the supervisor's default landing speed) ...
constexpr double kTouchdownSpeed = 0.75;  // m/s
// ... and while the centre has not sunk deeper than this below the surface: the sim has no
// ground reaction, so a vehicle resting at the launch drifts down at its velocity bias.
constexpr double kGroundSink = 0.3;  // m

const SimulatorConfig& validated(const SimulatorConfig& config) {
  validate(config);
  return config;
}

}  // namespace

Simulator::Simulator(std::shared_ptr<const World> world, const bridge::Surfaces& surfaces,
                     const SimulatorConfig& config, const StartState& start)
    : world_(std::move(world)),
      config_(validated(config)),
      dt_(1.0 / config_.sim.physics_rate_hz),
      vehicle_(config_.vehicle, streamSeed(config_.sim.seed, 0)),
      wind_(config_.wind, streamSeed(config_.sim.seed, 1)),
      horizontal_(config_.horizontal, streamSeed(config_.sim.seed, 2)),
      vertical_(config_.vertical, streamSeed(config_.sim.seed, 3)),
      camera_(config_.camera, surfaces, world_.get()),
      gimbal_(config_.camera),
      faults_(config_.faults) {
  if (!world_) throw std::invalid_argument("Simulator: no world");
  if (!start.position.allFinite() || !std::isfinite(start.yaw)) {
    throw InputError({}, "start", "start pose must be finite");
  }
  vehicle_.reset(start.position, start.yaw, 0.0);
  pose_ = vehicle_.pose();
  horizontal_.start(0.0);
  vertical_.start(0.0);
  recordAttitude();
  frame_.horizontal.ranges.reserve(static_cast<std::size_t>(horizontal_.samplesPerScan()));
  frame_.vertical.ranges.reserve(static_cast<std::size_t>(vertical_.samplesPerScan()));
  const double grade = world_->maxTerrainGrade();
  terrain_reach_ = config_.vehicle.radius_m * std::sqrt(1.0 + grade * grade);
  updateClearance();
  updateTerrainContact();
}

void Simulator::updateTerrainContact() {
  const VehicleTruth& truth = vehicle_.truth();
  if (!world_->hasTerrain() || !truth.position.allFinite()) return;
  const double grade = world_->maxTerrainGrade();
  if (std::isfinite(terrain_height_)) {
    // The height above a piecewise-linear surface changes by at most the climb plus the grade
    // times the way flown sideways: while even the lowest it can be is out of reach, the step
    // cannot have touched (margin far beyond rounding).
    const double moved = (truth.position - terrain_position_).norm();
    const double lowest = terrain_height_ - moved * (1.0 + grade) -
                          1e-9 * (1.0 + std::abs(terrain_height_));
    if (lowest > terrain_reach_) return;
  }
  terrain_position_ = truth.position;
  const auto ground = world_->terrainAt(truth.position.x(), truth.position.y());
  if (!ground) {
    terrain_height_ = std::numeric_limits<double>::infinity();
    return;
  }
  terrain_height_ = truth.position.z() - ground->elevation;
  if (collision_ != CollisionKind::None) return;
  // Distance to the triangle's plane, the contact test; below the surface it is negative.
  const double distance = terrain_height_ * ground->normal.z();
  if (distance >= config_.vehicle.radius_m) return;
  const double closing = -truth.velocity.dot(ground->normal);
  if (closing > kTouchdownSpeed || terrain_height_ < -kGroundSink || !std::isfinite(closing)) {
    collision_ = CollisionKind::Terrain;
  }
}

std::optional<double> Simulator::heightAboveTerrain() const {
  const geometry::Vec3& position = vehicle_.truth().position;
  const auto ground = world_->terrainAt(position.x(), position.y());
  if (!ground) return std::nullopt;
  return position.z() - ground->elevation;
}

double Simulator::measureClearance(const geometry::Vec3& position) const {
  // The distance to a set moves no faster than the point does, so the last distance plus the
  // way flown since bounds the search: the tree is pruned from the start. The bound is padded
  // far beyond rounding and only limits which triangles are looked at, so the distance found
  // is the same as an unbounded search's, bit for bit.
  double search = kClearanceSearch;
  if (std::isfinite(measured_clearance_)) {
    const double moved = (position - measured_position_).norm();
    search = std::min(search, (measured_clearance_ + moved) * (1.0 + 1e-9) + 1e-6);
  }
  auto distance = world_->structureDistance(position, search);
  if (!distance && search < kClearanceSearch) {
    distance = world_->structureDistance(position, kClearanceSearch);
  }
  measured_position_ = position;
  measured_clearance_ = distance ? *distance : std::numeric_limits<double>::infinity();
  clearance_stale_ = false;
  return measured_clearance_;
}

void Simulator::updateClearance() {
  const geometry::Vec3& position = vehicle_.truth().position;
  if (std::isfinite(measured_clearance_)) {
    // When even the nearest the structure can have come (the last distance less the way flown
    // since, less a margin far beyond rounding) is farther than the closest approach so far
    // and than the collision radius, this step can change neither: the query waits until
    // currentClearance() asks. Every distance reported is still an exact query's.
    const double moved = (position - measured_position_).norm();
    const double nearest_possible = measured_clearance_ - moved - 1e-9 * (1.0 + measured_clearance_);
    if (nearest_possible > min_clearance_ && nearest_possible >= config_.vehicle.radius_m) {
      clearance_stale_ = true;
      return;
    }
  }
  const double clearance = measureClearance(position);
  min_clearance_ = std::min(min_clearance_, clearance);
  if (clearance < config_.vehicle.radius_m && collision_ == CollisionKind::None) {
    collision_ = CollisionKind::Structure;
  }
}

double Simulator::currentClearance() const {
  return clearance_stale_ ? measureClearance(vehicle_.truth().position) : measured_clearance_;
}

void Simulator::step() {
  const double t0 = time();
  const VehicleTruth& truth = vehicle_.truth();
  geometry::Vec3 wind = wind_.step(t0, dt_, truth.position, truth.velocity);
  if (!faults_.empty()) applyFaults(t0, wind);
  vehicle_.step(dt_, wind);
  ++steps_;
  // Time from the step count, so long runs do not accumulate rounding.
  const double t1 = static_cast<double>(steps_) * dt_;
  // The step's start pose is the previous step's end pose (the same bits, no trigonometry).
  const geometry::Isometry3 pose0 = pose_;
  pose_ = vehicle_.pose();
  const geometry::Isometry3& pose1 = pose_;

  // The LiDARs sample at their own times within the step, from the pose interpolated between
  // the step's ends.
  horizontal_.advanceBetween(*world_, t1, t0, pose0, t1, pose1);
  vertical_.advanceBetween(*world_, t1, t0, pose0, t1, pose1);

  // Camera frames at their own rate, from the pose and gimbal at the end of the step.
  gimbal_.step(dt_);
  const double frame_period = 1.0 / config_.camera.frame_rate_hz;
  if (static_cast<double>(frames_taken_) * frame_period < t1) {
    ++frames_taken_;
    camera_.capture(*world_, pose1, gimbal_.state());
  }
  if (static_cast<double>(attitude_taken_) * (1.0 / kAttitudeStreamHz) <= t1 + 0.5 * dt_) {
    recordAttitude();
  }
  updateClearance();
  updateTerrainContact();
}

void Simulator::applyFaults(double t0, geometry::Vec3& wind) {
  const double t1 = t0 + dt_;
  faults_.update(t1, vehicle_.truth().yaw);
  wind += faults_.gustWind(t1);
  vehicle_.setInjectedBiases(faults_.velocityBias(t0, vehicle_.truth().yaw), faults_.gyroBias(t0));
}

void Simulator::recordAttitude() {
  ++attitude_taken_;
  attitude_ring_[static_cast<std::size_t>(attitude_next_)] = vehicle_.gyroAttitude();
  attitude_next_ = (attitude_next_ + 1) % msg::AttitudeHistory::kCapacity;
  attitude_count_ = std::min(attitude_count_ + 1, msg::AttitudeHistory::kCapacity);
}

void Simulator::advanceTo(double t) {
  if (!std::isfinite(t)) return;
  // Whole steps; a half-step tolerance keeps t = k·dt from taking an extra step.
  while (time() + 0.5 * dt_ < t) step();
}

const msg::SensorFrame& Simulator::sensorFrame() {
  frame_.stamp_s = time();
  frame_.horizontal_fresh = horizontal_.scanCount() > horizontal_seen_;
  frame_.vertical_fresh = vertical_.scanCount() > vertical_seen_;
  if (!faults_.empty()) {
    // A dead LiDAR delivers no scan that ends after it died.
    auto scanEnd = [](const msg::LaserScan& scan) { return scan.stamp_s + scan.scan_time; };
    if (frame_.horizontal_fresh && faults_.silenced(LidarSelect::Horizontal, scanEnd(horizontal_.latest()))) {
      frame_.horizontal_fresh = false;
    }
    if (frame_.vertical_fresh && faults_.silenced(LidarSelect::Vertical, scanEnd(vertical_.latest()))) {
      frame_.vertical_fresh = false;
    }
  }
  if (frame_.horizontal_fresh) frame_.horizontal = horizontal_.latest();
  if (frame_.vertical_fresh) frame_.vertical = vertical_.latest();
  if (!faults_.empty()) {
    if (frame_.horizontal_fresh) faults_.blank(frame_.horizontal, LidarSelect::Horizontal);
    if (frame_.vertical_fresh) faults_.blank(frame_.vertical, LidarSelect::Vertical);
  }
  horizontal_seen_ = horizontal_.scanCount();
  vertical_seen_ = vertical_.scanCount();
  frame_.imu = vehicle_.imu();
  msg::AttitudeHistory& history = frame_.attitude;
  history.count = attitude_count_;
  const int oldest = (attitude_next_ - attitude_count_ + msg::AttitudeHistory::kCapacity) %
                     msg::AttitudeHistory::kCapacity;
  for (int k = 0; k < attitude_count_; ++k) {
    history.samples[static_cast<std::size_t>(k)] =
        attitude_ring_[static_cast<std::size_t>((oldest + k) % msg::AttitudeHistory::kCapacity)];
  }
  frame_.velocity = vehicle_.velocityEstimate();
  return frame_;
}

}  // namespace bi::sim
