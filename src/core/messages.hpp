#pragma once
// What crosses the boundary between the drone's autonomy and the world it flies in — the
// simulator today, a real PX4 drone through ROS/mavros tomorrow. These mirror the ROS messages
// a real drone has (sensor_msgs/LaserScan, sensor_msgs/Imu, the mavros velocity setpoint), so
// nothing here can carry ground truth: the autonomy sees only what a real drone would.

#include <Eigen/Core>
#include <array>
#include <limits>
#include <vector>

namespace bi::msg {

// sensor_msgs/LaserScan semantics. Angles counter-clockwise about the sensor's z axis from its
// x axis (the vertical scanner is mounted so its scan plane is the body x–z plane). A range that
// is NaN, ±inf, 0 or outside [range_min, range_max] is no return.
struct LaserScan {
  double stamp_s = 0.0;          // time of the first sample
  double angle_min = 0.0;        // rad
  double angle_increment = 0.0;  // rad between samples
  double time_increment = 0.0;   // s between samples (a spinning LiDAR moves during a scan)
  double scan_time = 0.0;        // s between scans
  double range_min = 0.0;        // m
  double range_max = 0.0;        // m
  std::vector<float> ranges;       // m, float32 as in ROS
  std::vector<float> intensities;  // optional: empty or the size of ranges
};

// Attitude as the autopilot estimates it from gyro and accelerometer: roll and pitch are
// observable from gravity; yaw is not (no compass), so only the yaw rate is given.
struct Imu {
  double stamp_s = 0.0;
  double roll = 0.0;      // rad
  double pitch = 0.0;     // rad
  double yaw_rate = 0.0;  // rad/s about body z: one gyro sample, noisy
  // The autopilot's heading, integrated from every gyro sample since power-on (what PX4's
  // attitude estimate holds without a magnetometer): its origin is arbitrary and it drifts with
  // the gyro's bias, but it does not pick up the sampling noise of yaw_rate. NaN when not given.
  double yaw_integrated = std::numeric_limits<double>::quiet_NaN();
};

// The autopilot's own velocity estimate (what mavros publishes as local velocity). Without GPS
// it drifts: useful for damping and coarse progress, never as a position reference.
struct VelocityEstimate {
  double stamp_s = 0.0;
  Eigen::Vector3d velocity_body = Eigen::Vector3d::Zero();  // m/s, body FLU
  bool valid = false;
};

// The autopilot's attitude as it propagates it from the gyro alone, at a fixed rate (PX4
// publishes its attitude at 50 Hz or more; mavros passes it on): smooth over the second a
// scan takes, since it carries only the gyro's noise density, but drifting over minutes with
// the gyro's bias. Good for how far the body turned while a scan was taken (perception's
// deskew), not for where it points: absolute roll and pitch are Imu::roll and Imu::pitch.
struct AttitudeSample {
  double stamp_s = 0.0;
  double roll = 0.0;   // rad, Z-Y-X Euler angles
  double pitch = 0.0;  // rad
  double yaw = 0.0;    // rad, wrapped to (−π, π]
};

// The newest `count` samples, oldest first, evenly spaced. Fixed capacity: a frame never
// allocates. At 50 Hz it spans 2.56 s, more than a scan at the slowest rotation the perception
// deskews.
struct AttitudeHistory {
  static constexpr int kCapacity = 128;
  std::array<AttitudeSample, kCapacity> samples{};
  int count = 0;
};

// One control period's worth of sensing: the latest scan from each LiDAR (either may be stale
// or missing — check the stamps), the IMU, and the autopilot's velocity estimate.
struct SensorFrame {
  double stamp_s = 0.0;
  LaserScan horizontal;  // body x–y plane
  LaserScan vertical;    // body x–z plane
  bool horizontal_fresh = false;  // a new horizontal scan arrived since the last frame
  bool vertical_fresh = false;
  Imu imu;
  AttitudeHistory attitude;  // empty when the autopilot does not stream it
  VelocityEstimate velocity;
};

// A body-frame velocity setpoint with a yaw rate, as mavros' setpoint_velocity/cmd_vel takes
// it in PX4 offboard mode. PX4 holds position when setpoints stop for longer than its timeout.
struct VelocityCommand {
  double stamp_s = 0.0;
  Eigen::Vector3d linear_body = Eigen::Vector3d::Zero();  // m/s, body FLU (x forward, y left)
  double yaw_rate = 0.0;                                  // rad/s, counter-clockwise from above
};

// The inspection camera's gimbal set point, as PX4's gimbal manager takes it
// (MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW): the routine, not the mission file, knows whether the
// surface is ahead, above or below. The gimbal keeps the camera level in roll.
struct GimbalCommand {
  double stamp_s = 0.0;
  double pitch_rad = 0.0;  // optical axis above the horizon: +pi/2 straight up, -pi/2 down
  double yaw_rad = 0.0;    // relative to the body's heading, counter-clockwise from above
};

}  // namespace bi::msg
