#pragma once
// Settings of the simulated world: the vehicle, the two LiDARs, the camera, the wind, the clutter
// and the simulator's own rates. Plain structs with the documented defaults (docs/simulator.md
// lists every field with unit, default and allowed range); `validate*` throws bi::InputError
// naming the offending field, so a loader only has to fill the structs.

#include <cstdint>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "geometry/types.hpp"
#include "sim/faults.hpp"

namespace bi::sim {

// A multirotor flown by PX4 in offboard velocity mode. Defaults: the paper's DJI S900.
struct VehicleConfig {
  std::string preset = "s900";
  double mass_kg = 3.5;
  double max_thrust_to_weight = 2.0;   // PX4 MPC_THR_MAX relative to hover
  double tilt_max_deg = 45.0;          // PX4 MPC_TILTMAX_AIR
  double max_speed_horizontal_mps = 12.0;  // PX4 MPC_XY_VEL_MAX
  double max_speed_up_mps = 3.0;           // PX4 MPC_Z_VEL_MAX_UP
  double max_speed_down_mps = 1.0;         // PX4 MPC_Z_VEL_MAX_DN
  double max_yaw_rate_deg_s = 60.0;
  // PX4's velocity PID, in acceleration units (MPC_XY_VEL_*_ACC, MPC_Z_VEL_*_ACC).
  double horizontal_p = 1.8;
  double horizontal_i = 0.4;
  double horizontal_d = 0.2;
  double vertical_p = 4.0;
  double vertical_i = 2.0;
  double vertical_d = 0.0;
  // PX4 MPC_VELD_LP: the D term acts on the velocity's derivative low-passed at this cutoff
  // (0: unfiltered).
  double velocity_d_lowpass_hz = 5.0;
  double hold_position_p = 0.95;  // PX4 MPC_XY_P, used while holding after a setpoint timeout
  double attitude_time_constant_s = 0.15;  // roll/pitch follow the demanded tilt with this lag
  double thrust_time_constant_s = 0.05;    // motor spin-up
  double yaw_time_constant_s = 0.2;
  double rotor_drag_per_s = 0.35;          // horizontal: a = -k * v_air (blade flapping, induced)
  double vertical_drag_per_s = 0.15;
  double quadratic_drag_per_m = 0.02;      // body drag: a = -c * |v_air| * v_air
  double radius_m = 0.55;                  // frame + propellers, for collision reporting
  double setpoint_timeout_s = 1.0;         // PX4 COM_OF_LOSS_T: older setpoints → hold
  // The autopilot's velocity estimate without GPS: v_est = v + bias + noise, bias a
  // first-order Gauss–Markov process (drifts with this sigma and time constant).
  double velocity_noise_sigma_mps = 0.03;
  double velocity_bias_sigma_mps = 0.05;
  double velocity_bias_time_constant_s = 60.0;
  // IMU (what the autonomy sees as attitude): white noise on roll, pitch and yaw rate.
  double imu_attitude_noise_deg = 0.3;
  double imu_yaw_rate_noise_deg_s = 0.5;
  // The autopilot's gyro-integrated heading (msg::Imu::yaw_integrated), drifting as a MEMS
  // gyro's does: angle random walk from the noise density, plus a bias that wanders as a
  // Gauss–Markov process with this stationary sigma and time constant.
  double gyro_noise_density_deg_s_rthz = 0.01;
  double gyro_bias_sigma_deg_h = 10.0;
  double gyro_bias_time_constant_s = 600.0;
};

// "s900" (DJI S900, 3.5 kg, the paper's platform) or "iris" (PX4 SITL 3DR Iris, 1.5 kg).
// Throws InputError for any other name.
VehicleConfig vehiclePreset(const std::string& name);

// A spinning 2D LiDAR. Defaults: Scanse Sweep at the paper's 2 Hz.
struct LidarConfig {
  std::string name = "horizontal";
  geometry::Vec3 mount_position_m = geometry::Vec3(0.0, 0.0, 0.1);  // body frame
  double mount_roll_deg = 0.0;  // sensor frame relative to body, Z-Y-X Euler angles
  double mount_pitch_deg = 0.0;
  double mount_yaw_deg = 0.0;
  double rotation_rate_hz = 2.0;  // scans per second (Sweep: 1–10)
  double sample_rate_hz = 1000.0;  // samples per second (Sweep: 500–1,050)
  double angle_min_deg = -180.0;   // first sample of a rotation; a rotation covers 360°
  double range_min_m = 0.1;
  double range_max_m = 40.0;
  double resolution_m = 0.01;  // ranges are quantised to this
  double noise_sigma_m = 0.01;
  double dropout_probability = 0.01;  // a sample returns nothing (NaN)
};
LidarConfig horizontalLidarDefaults();  // scans the body x–y plane
LidarConfig verticalLidarDefaults();    // scans the body x–z plane (roll +90°)

// Commanded: the autonomy points the camera (Simulator::setGimbal) within the gimbal's limits.
// Forward, up and down hold the camera fixed for the whole mission and ignore commands.
enum class GimbalMode { Commanded, Forward, Up, Down };

// The inspection camera. Defaults: GoPro Hero7 Black, 4K 16:9, linear field of view.
struct CameraConfig {
  int width_px = 3840;
  int height_px = 2160;
  double horizontal_fov_deg = 85.8;  // the vertical FOV follows from the aspect ratio
  double frame_rate_hz = 2.0;        // how often coverage is evaluated
  GimbalMode gimbal = GimbalMode::Commanded;  // roll stabilised; yaw relative to the body
  // A three-axis inspection gimbal that can look up as well as down (mechanical limits, each
  // axis slewing at the rate); pitch is the optical axis above the horizon.
  double gimbal_pitch_min_deg = -90.0;
  double gimbal_pitch_max_deg = 90.0;
  double gimbal_yaw_max_deg = 180.0;  // symmetric, either side of the body's heading
  double gimbal_rate_deg_s = 90.0;
  geometry::Vec3 mount_position_m = geometry::Vec3(0.15, 0.0, -0.1);
  double max_gsd_mm = 3.0;          // a cell counts only when imaged finer than this
  double max_incidence_deg = 45.0;  // between the view ray and the surface normal
  double cell_size_m = 0.5;         // coverage grid on every surface
};

// A discrete gust: a (1 − cos) pulse of the given peak, horizontal, in a random direction.
struct GustEvent {
  double start_s = 0.0;
  double duration_s = 2.0;
  double peak_mps = 3.0;
  double toward_deg = 0.0;
};

// Mean wind plus Dryden turbulence (MIL-F-8785C low altitude) plus gusts.
struct WindConfig {
  double mean_speed_mps = 0.0;
  double toward_deg = 0.0;      // direction the air moves to, from world +x counter-clockwise
  double w20_mps = -1.0;        // wind speed at 20 ft for the turbulence; < 0: the mean speed
  double turbulence_scale = 1.0;  // multiplies the Dryden intensities; 0 turns turbulence off
  double ground_elevation_m = 0.0;  // height above this sets the Dryden scales
  std::vector<GustEvent> gusts;   // scheduled gusts
  double random_gusts_per_min = 0.0;  // plus Poisson-distributed random gusts
  double random_gust_peak_mps = 3.0;
  double random_gust_duration_s = 2.0;
};

struct TreeConfig {
  geometry::Vec3 base_m = geometry::Vec3::Zero();  // centre of the trunk foot
  double height_m = 12.0;
  double trunk_radius_m = 0.3;
  double crown_radius_m = 3.0;
  double crown_height_m = 6.0;  // the crown occupies the top of the tree
};

struct BoxConfig {
  geometry::Vec3 min_m = geometry::Vec3::Zero();
  geometry::Vec3 max_m = geometry::Vec3::Ones();
};

// Things in the world that are not the bridge: trees and second structures (boxes), plus
// randomly placed trees in a region.
struct ClutterConfig {
  std::vector<TreeConfig> trees;
  std::vector<BoxConfig> structures;
  int random_trees = 0;
  geometry::Vec3 random_region_min_m = geometry::Vec3::Zero();  // tree bases: x, y in the
  geometry::Vec3 random_region_max_m = geometry::Vec3::Zero();  // region, z = region min z
  std::uint64_t random_seed = 7;
};

struct SimConfig {
  double physics_rate_hz = 500.0;  // fixed step of the vehicle, wind and IMU (≥ 250)
  std::uint64_t seed = 1;          // every random process derives its stream from this
};

struct SimulatorConfig {
  VehicleConfig vehicle;
  LidarConfig horizontal = horizontalLidarDefaults();
  LidarConfig vertical = verticalLidarDefaults();
  CameraConfig camera;
  WindConfig wind;
  SimConfig sim;
  std::vector<FaultConfig> faults;  // injected faults (sim/faults.hpp); none by default
};

// Each throws InputError("<where>: <section>.<field> ...") naming the field and its range.
void validate(const VehicleConfig& config, const SourceLocation& where = {});
void validate(const LidarConfig& config, const SourceLocation& where = {});
void validate(const CameraConfig& config, const SourceLocation& where = {});
void validate(const WindConfig& config, const SourceLocation& where = {});
void validate(const ClutterConfig& config, const SourceLocation& where = {});
void validate(const SimConfig& config, const SourceLocation& where = {});
void validate(const SimulatorConfig& config, const SourceLocation& where = {});

}  // namespace bi::sim
