#pragma once
// The whole simulated world, stepped at a fixed rate: the vehicle in the wind, the two LiDARs
// sampling along the vehicle's motion, the IMU and velocity estimate, and the camera coverage.
// The mission loop drives it with setCommand() and setGimbal() and reads sensorFrame(); ground
// truth (truth(), coverage(), minClearance()) is for logging and the report only.

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "bridge/surfaces.hpp"
#include "core/messages.hpp"
#include "sim/camera.hpp"
#include "sim/config.hpp"
#include "sim/faults.hpp"
#include "sim/lidar.hpp"
#include "sim/vehicle.hpp"
#include "sim/wind.hpp"
#include "sim/world.hpp"

namespace bi::sim {

struct StartState {
  geometry::Vec3 position = geometry::Vec3::Zero();  // world, m
  double yaw = 0.0;                                  // rad
};

// What the vehicle hit first: the structure (clearance below the radius) or the ground.
enum class CollisionKind : std::uint8_t { None, Structure, Terrain };

class Simulator {
 public:
  // Validates `config` (throws InputError). The world is shared: several simulators (e.g. runs
  // with different seeds) can fly in one.
  Simulator(std::shared_ptr<const World> world, const bridge::Surfaces& surfaces,
            const SimulatorConfig& config, const StartState& start);

  double time() const { return static_cast<double>(steps_) * dt_; }
  double stepSize() const { return dt_; }

  // One fixed physics step.
  void step();
  // Fixed steps until time() ≥ t (to within a step's rounding). Never steps backwards.
  void advanceTo(double t);

  // Dropped while an injected command loss lasts (the autopilot never receives it).
  void setCommand(const msg::VelocityCommand& command) {
    if (!faults_.empty() && faults_.commandsLost(time())) return;
    vehicle_.setCommand(command);
  }
  // The camera gimbal's set point (camera.gimbal: commanded; the fixed modes ignore it). The
  // gimbal slews towards it in step(); a non-finite command is ignored.
  void setGimbal(const msg::GimbalCommand& command) { gimbal_.command(command); }
  // Where the camera points now (for a fixed mode, that mode's angles).
  const GimbalState& gimbalState() const { return gimbal_.state(); }
  void setWind(const WindConfig& wind) { wind_.setConfig(wind); }

  // The latest scans, IMU and velocity estimate; the fresh flags say which scans arrived since
  // the previous call. Valid until the next call; reuses its buffers (no allocation once warm).
  const msg::SensorFrame& sensorFrame();

  const VehicleTruth& truth() const { return vehicle_.truth(); }
  const geometry::Isometry3& pose() const { return pose_; }
  std::vector<SurfaceCoverage> coverage() const { return camera_.coverage(); }
  const CameraCoverage& camera() const { return camera_; }
  // Closest distance from the vehicle's centre to any structure (terrain excluded) over all
  // steps so far; +inf when nothing came within 1 km.
  double minClearance() const { return min_clearance_; }
  // The distance now (an exact query, made here if the steps since could skip it).
  double currentClearance() const;
  // Clearance fell below vehicle.radius_m, or the vehicle hit the ground (docs/simulator.md:
  // within the radius of the terrain and closing faster than a touchdown, or sunk below it).
  bool collided() const { return collision_ != CollisionKind::None; }
  CollisionKind collisionKind() const { return collision_; }
  // Height of the vehicle's centre above the terrain surface straight below it (negative when
  // under it), now; none outside the terrain's footprint or without terrain.
  std::optional<double> heightAboveTerrain() const;

  const World& world() const { return *world_; }
  // The injected faults (config.faults) and when each started and ended so far.
  const FaultInjector& faults() const { return faults_; }
  const Lidar& horizontalLidar() const { return horizontal_; }
  const Lidar& verticalLidar() const { return vertical_; }
  // Rays cast so far by the LiDARs and the camera (clearance queries not included).
  std::uint64_t rayCasts() const {
    return horizontal_.samplesTaken() + vertical_.samplesTaken() + camera_.rayCasts();
  }

 private:
  void updateClearance();
  double measureClearance(const geometry::Vec3& position) const;
  void updateTerrainContact();
  void applyFaults(double t0, geometry::Vec3& wind);  // before the vehicle's step from t0

  std::shared_ptr<const World> world_;
  SimulatorConfig config_;
  double dt_ = 0.0;
  std::uint64_t steps_ = 0;
  Vehicle vehicle_;
  geometry::Isometry3 pose_ = geometry::Isometry3::Identity();  // vehicle_.pose(), kept
  Wind wind_;
  Lidar horizontal_;
  Lidar vertical_;
  CameraCoverage camera_;
  Gimbal gimbal_;
  FaultInjector faults_;
  std::uint64_t frames_taken_ = 0;
  // The autopilot's attitude stream (msg::AttitudeHistory): a ring of the newest samples.
  void recordAttitude();
  std::array<msg::AttitudeSample, msg::AttitudeHistory::kCapacity> attitude_ring_{};
  int attitude_next_ = 0;   // slot the next sample goes to
  int attitude_count_ = 0;
  std::uint64_t attitude_taken_ = 0;
  std::uint64_t horizontal_seen_ = 0;
  std::uint64_t vertical_seen_ = 0;
  msg::SensorFrame frame_;
  double min_clearance_ = std::numeric_limits<double>::infinity();
  // The last clearance query: its distance and where it was made; stale when steps since
  // skipped it (they could not have changed the minimum or the collision flag).
  mutable double measured_clearance_ = std::numeric_limits<double>::infinity();
  mutable geometry::Vec3 measured_position_ = geometry::Vec3::Zero();
  mutable bool clearance_stale_ = false;
  CollisionKind collision_ = CollisionKind::None;
  // The last terrain query: the height above terrain there (+inf when none) and where it was
  // made; steps that cannot have come within reach of the ground skip the query.
  double terrain_height_ = std::numeric_limits<double>::infinity();
  geometry::Vec3 terrain_position_ = geometry::Vec3::Zero();
  double terrain_reach_ = 0.0;  // heights above this cannot touch: radius · sqrt(1 + grade²)
};

}  // namespace bi::sim
