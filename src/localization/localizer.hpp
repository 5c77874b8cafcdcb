#pragma once
// Where the drone is in the bridge frame, from both 2D scans matched against the bridge's
// solids (structure_map.hpp), the autopilot's velocity estimate and the IMU. No GPS, no
// compass: it starts from the launch point with a wide uncertainty and converges on the
// structure in view.
//
// An error-state Kalman filter on seven states: position (world, m), yaw (rad), and the bias
// of the velocity estimate (world, m/s; the autopilot's estimate without GPS wanders by a few
// cm/s over a minute). Roll and pitch are the IMU's: gravity observes them far better than
// any scan. Prediction integrates the velocity estimate less the bias, and the autopilot's
// integrated heading. Each fresh scan is one iterated update: its returns (deskewed by the
// motion over the scan's sweep) are matched to the nearest face of the map, point to plane
// (point to edge at a solid's edge), with a Huber loss so that clutter and the bridge's
// departures from its drawings pull less than the faces that fit. The scan's information is
// capped at a few independent points: neighbouring returns share the same map error and
// cannot each count as new evidence.
//
// Degeneracy is explicit: along a long web the scans say nothing about the position along
// it, and that direction keeps the velocity estimate's growing uncertainty; `estimate()`
// reports the worst-constrained direction and its 1σ.
//
//   Localizer loc(map, config, horizontal_mount, vertical_mount);
//   loc.reset(launch_point, launch_yaw, t0);
//   each frame:   loc.predict(frame, dt);
//                 if (frame.horizontal_fresh) loc.update(kHorizontal, frame.horizontal, frame);

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "core/messages.hpp"
#include "geometry/types.hpp"
#include "localization/structure_map.hpp"
#include "perception/config.hpp"
#include "perception/scan_points.hpp"

namespace bi::localization {

struct LocalizationConfig {
  bool enabled = true;
  // Prior at reset: what an operator knows of the launch (a point on the ground, the way it
  // faces by eye).
  double initial_position_sigma_m = 2.0;
  double initial_height_sigma_m = 0.5;
  double initial_yaw_sigma_rad = geometry::degToRad(10.0);
  // The velocity estimate: white noise on the integrated motion, and a bias following a
  // first-order Gauss–Markov process (PX4's estimate without GPS; sim's defaults).
  double velocity_noise_mps = 0.05;
  double velocity_bias_sigma_mps = 0.05;
  double velocity_bias_time_constant_s = 60.0;
  // The integrated heading's random walk (gyro noise and bias, rad per √s).
  double yaw_random_walk_rad_per_sqrt_s = 0.002;
  // Scan matching.
  int max_points_per_scan = 80;        // returns used, evenly spread over the scan
  int max_edges_per_scan = 8;          // face ends used, nearest first
  // A neighbouring return farther than this behind a return is background: the face ends.
  double edge_jump_m = 1.0;
  // A face end whose rays meet the face farther apart than this along it is not used.
  double max_edge_spacing_m = 0.5;
  double point_sigma_m = 0.05;         // 1σ of a return against its face (range noise, drawings)
  double effective_points_per_scan = 20.0;  // a scan counts at most as this many independent returns
  double huber_sigmas = 2.0;           // residuals beyond this many σ are down-weighted
  double min_range_m = 0.5;            // nearer returns are the airframe
  double gate_sigmas = 3.0;            // association gate: this many predicted σ ...
  double min_gate_m = 0.5;             // ... but at least this
  double max_gate_m = 3.0;             // ... and at most this (the map's band is wider)
  int iterations = 2;                  // re-associations per update once converged
  int converging_iterations = 6;       // while the position is uncertain (σ above healthy)
  int min_matches = 8;                 // fewer matched returns: the scan is not used
  // While the heading's 1σ exceeds this (after a reset: the launch), each update first searches
  // a grid of starts over the prior's ±2σ (2·search_steps + 1 per axis, heading and x, y)
  // scored by the distance of the scan to the map, truncated at search_truncation_m
  // (localizer.cpp). Not for the position alone: along a web it stays uncertain, and no start
  // fits better than another there.
  double search_above_yaw_sigma_rad = geometry::degToRad(3.0);
  int search_steps = 4;
  double search_truncation_m = 0.5;
  double search_gain = 0.7;  // the best start must cost less than this fraction of the prior's
  // More than this fraction of a scan's returns near the structure outside the gate: the
  // estimate is at the wrong place; it is widened to the launch prior and searched again.
  double relocalise_fraction = 0.5;
  // Confident enough to fly a hop on: every direction's 1σ below this.
  double healthy_sigma_m = 0.3;
  // A direction whose 1σ exceeds this is reported as unconstrained.
  double degenerate_sigma_m = 0.5;
};

// Empty when usable, else what is wrong (one sentence naming the field).
std::optional<std::string> validate(const LocalizationConfig& config);

struct PoseEstimate {
  double stamp_s = 0.0;
  geometry::Vec3 position = geometry::Vec3::Zero();  // world (bridge frame), m
  double yaw = 0.0;                                  // rad, world
  geometry::Vec3 velocity_bias = geometry::Vec3::Zero();  // of the autopilot's estimate, world
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Identity();  // x, y, z (m²), yaw (rad²)
  // The least-constrained horizontal-or-vertical direction (unit, world) and its 1σ (m).
  geometry::Vec3 worst_direction = geometry::Vec3::UnitX();
  double worst_sigma_m = 0.0;
  bool degenerate = false;  // worst_sigma_m > degenerate_sigma_m
  bool healthy = false;     // worst_sigma_m <= healthy_sigma_m
  int matched = 0;          // returns matched in the last update
  double last_update_s = -1.0;  // when a scan last corrected it (−1: never)
};

class Localizer {
 public:
  Localizer(std::shared_ptr<const StructureMap> map, const LocalizationConfig& config,
            const perception::MountPose& horizontal, const perception::MountPose& vertical);

  void reset(const geometry::Vec3& position, double yaw, double t_s);
  // Dead reckoning to the frame's time: the velocity estimate (body) less the bias, and the
  // change of the autopilot's integrated heading since the last frame (its yaw rate when the
  // integrated heading is not given).
  void predict(const msg::SensorFrame& frame);
  // One fresh scan. Returns the number of returns matched (0: not used).
  int update(perception::ScanRole role, const msg::LaserScan& scan, const msg::SensorFrame& frame);
  // predict, then update with whichever scans are fresh.
  void step(const msg::SensorFrame& frame);

  const PoseEstimate& estimate() const { return estimate_; }
  // Times the estimate was found inconsistent with a scan and widened (relocaliseIfInconsistent).
  int relocalisations() const { return relocalisations_; }
  const StructureMap& map() const { return *map_; }

 private:
  using State = Eigen::Matrix<double, 7, 1>;
  using Covariance = Eigen::Matrix<double, 7, 7>;
  struct Point {
    geometry::Vec3 level = geometry::Vec3::Zero();  // body point, levelled by roll and pitch
    geometry::Vec3 motion = geometry::Vec3::Zero(); // world displacement from its sweep to now
  };
  // The last return on a face before the scan's next ray finds nothing (or something far
  // behind): the face ends within one ray spacing of it. A flat face seen square-on fixes
  // only the distance to it; its edges fix the position across it (a column's width).
  struct Edge {
    Point point;
    geometry::Vec3 level_dir = geometry::Vec3::UnitY();  // towards the open ray, levelled, unit
    double gap_m = 0.0;  // between the return and its open neighbour at the same range
  };
  struct Row {
    Eigen::Matrix<double, 1, 4> j;
    double r = 0.0;
    double inv_var = 0.0;
    bool scaled = false;  // a surface return (its scan's information is capped)
  };
  void collectEdges(const Eigen::Matrix3d& level, const geometry::Vec3& velocity,
                    double yaw_rate, const msg::LaserScan& scan, double stamp_s, bool vertical);
  // Where the matched face ends along `dir` from `start` (on it), within `reach_m`.
  std::optional<double> faceEnd(const geometry::Vec3& start, const geometry::Vec3& normal,
                                const geometry::Vec3& dir, const geometry::Vec3& viewpoint,
                                double reach_m) const;
  int linearise(const State& op, double sigma_pos, double sigma_yaw);
  void searchStart();
  void relocaliseIfInconsistent();
  int collect(perception::ScanRole role, const msg::LaserScan& scan, const msg::SensorFrame& frame);
  geometry::Vec3 worldVelocity(const msg::SensorFrame& frame) const;
  void refreshEstimate();

  std::shared_ptr<const StructureMap> map_;
  LocalizationConfig config_;
  perception::ScanConverter horizontal_;
  perception::ScanConverter vertical_;
  perception::ScanPoints points_;
  perception::RegionOfInterest roi_;
  std::vector<Point> selected_;
  std::vector<Edge> edges_;
  std::vector<Row> rows_;
  int gated_out_ = 0;  // returns near a face but outside the gate, at the last linearise()
  int relocalisations_ = 0;
  State x_ = State::Zero();
  Covariance p_ = Covariance::Identity();
  double t_ = 0.0;
  double last_imu_yaw_ = std::numeric_limits<double>::quiet_NaN();
  bool started_ = false;
  PoseEstimate estimate_;
};

}  // namespace bi::localization
