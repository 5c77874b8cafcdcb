#include "sim/config.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace bi::sim {
namespace {

std::string shortNumber(double value) {
  std::ostringstream out;
  out << value;  // 6 significant digits: "0.5", "100", "1e+06", "nan"
  return out.str();
}

// Throws unless lo <= value <= hi (and finite). `field` is the dotted path users see.
void requireRange(double value, double lo, double hi, const std::string& field,
                  const SourceLocation& where) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    throw InputError(where, field,
                     field + " = " + shortNumber(value) + " is outside [" + shortNumber(lo) +
                         ", " + shortNumber(hi) + "]");
  }
}

void requireFinite(const geometry::Vec3& value, const std::string& field,
                   const SourceLocation& where) {
  if (!value.allFinite() || value.cwiseAbs().maxCoeff() > 1e6) {
    throw InputError(where, field, field + " must be finite and within ±1e6 m");
  }
}

}  // namespace

VehicleConfig vehiclePreset(const std::string& name) {
  VehicleConfig config;
  if (name == "s900") return config;
  if (name == "iris") {
    // The SITL iris is lighter, stiffer and smaller than the S900.
    config.preset = "iris";
    config.mass_kg = 1.5;
    config.max_thrust_to_weight = 2.2;
    config.attitude_time_constant_s = 0.08;
    config.thrust_time_constant_s = 0.03;
    config.yaw_time_constant_s = 0.15;
    config.rotor_drag_per_s = 0.3;
    config.vertical_drag_per_s = 0.1;
    config.quadratic_drag_per_m = 0.03;
    config.radius_m = 0.35;
    return config;
  }
  throw InputError({}, "vehicle.preset",
                   "vehicle.preset '" + name + "' is unknown (use s900 or iris)");
}

LidarConfig horizontalLidarDefaults() { return LidarConfig{}; }

LidarConfig verticalLidarDefaults() {
  LidarConfig config;
  config.name = "vertical";
  config.mount_position_m = geometry::Vec3(0.1, 0.0, 0.0);
  config.mount_roll_deg = 90.0;  // sensor y onto body z: angles sweep from x towards +z
  return config;
}

void validate(const VehicleConfig& c, const SourceLocation& w) {
  requireRange(c.mass_kg, 0.1, 100.0, "vehicle.mass_kg", w);
  requireRange(c.max_thrust_to_weight, 1.05, 10.0, "vehicle.max_thrust_to_weight", w);
  requireRange(c.tilt_max_deg, 5.0, 80.0, "vehicle.tilt_max_deg", w);
  requireRange(c.max_speed_horizontal_mps, 0.1, 30.0, "vehicle.max_speed_horizontal_mps", w);
  requireRange(c.max_speed_up_mps, 0.1, 10.0, "vehicle.max_speed_up_mps", w);
  requireRange(c.max_speed_down_mps, 0.1, 10.0, "vehicle.max_speed_down_mps", w);
  requireRange(c.max_yaw_rate_deg_s, 1.0, 360.0, "vehicle.max_yaw_rate_deg_s", w);
  requireRange(c.horizontal_p, 0.0, 20.0, "vehicle.horizontal_p", w);
  requireRange(c.horizontal_i, 0.0, 20.0, "vehicle.horizontal_i", w);
  requireRange(c.horizontal_d, 0.0, 5.0, "vehicle.horizontal_d", w);
  requireRange(c.vertical_p, 0.0, 20.0, "vehicle.vertical_p", w);
  requireRange(c.vertical_i, 0.0, 20.0, "vehicle.vertical_i", w);
  requireRange(c.vertical_d, 0.0, 5.0, "vehicle.vertical_d", w);
  requireRange(c.velocity_d_lowpass_hz, 0.0, 50.0, "vehicle.velocity_d_lowpass_hz", w);
  requireRange(c.hold_position_p, 0.0, 10.0, "vehicle.hold_position_p", w);
  requireRange(c.attitude_time_constant_s, 0.0, 2.0, "vehicle.attitude_time_constant_s", w);
  requireRange(c.thrust_time_constant_s, 0.0, 1.0, "vehicle.thrust_time_constant_s", w);
  requireRange(c.yaw_time_constant_s, 0.0, 2.0, "vehicle.yaw_time_constant_s", w);
  requireRange(c.rotor_drag_per_s, 0.0, 5.0, "vehicle.rotor_drag_per_s", w);
  requireRange(c.vertical_drag_per_s, 0.0, 5.0, "vehicle.vertical_drag_per_s", w);
  requireRange(c.quadratic_drag_per_m, 0.0, 1.0, "vehicle.quadratic_drag_per_m", w);
  requireRange(c.radius_m, 0.0, 5.0, "vehicle.radius_m", w);
  requireRange(c.setpoint_timeout_s, 0.01, 60.0, "vehicle.setpoint_timeout_s", w);
  requireRange(c.velocity_noise_sigma_mps, 0.0, 5.0, "vehicle.velocity_noise_sigma_mps", w);
  requireRange(c.velocity_bias_sigma_mps, 0.0, 5.0, "vehicle.velocity_bias_sigma_mps", w);
  requireRange(c.velocity_bias_time_constant_s, 0.1, 1e5,
               "vehicle.velocity_bias_time_constant_s", w);
  requireRange(c.imu_attitude_noise_deg, 0.0, 10.0, "vehicle.imu_attitude_noise_deg", w);
  requireRange(c.imu_yaw_rate_noise_deg_s, 0.0, 20.0, "vehicle.imu_yaw_rate_noise_deg_s", w);
  requireRange(c.gyro_noise_density_deg_s_rthz, 0.0, 10.0, "vehicle.gyro_noise_density_deg_s_rthz", w);
  requireRange(c.gyro_bias_sigma_deg_h, 0.0, 36000.0, "vehicle.gyro_bias_sigma_deg_h", w);
  requireRange(c.gyro_bias_time_constant_s, 1.0, 1e6, "vehicle.gyro_bias_time_constant_s", w);
}

void validate(const LidarConfig& c, const SourceLocation& w) {
  const std::string p = "lidars." + c.name + ".";
  requireFinite(c.mount_position_m, p + "mount_position_m", w);
  requireRange(c.mount_roll_deg, -180.0, 180.0, p + "mount_roll_deg", w);
  requireRange(c.mount_pitch_deg, -90.0, 90.0, p + "mount_pitch_deg", w);
  requireRange(c.mount_yaw_deg, -180.0, 180.0, p + "mount_yaw_deg", w);
  requireRange(c.rotation_rate_hz, 0.5, 20.0, p + "rotation_rate_hz", w);
  requireRange(c.sample_rate_hz, 10.0, 100000.0, p + "sample_rate_hz", w);
  if (c.sample_rate_hz / c.rotation_rate_hz < 4.0) {
    throw InputError(w, p + "sample_rate_hz",
                     p + "sample_rate_hz gives fewer than 4 samples per rotation");
  }
  requireRange(c.angle_min_deg, -360.0, 360.0, p + "angle_min_deg", w);
  requireRange(c.range_min_m, 0.0, 10.0, p + "range_min_m", w);
  requireRange(c.range_max_m, 0.5, 1000.0, p + "range_max_m", w);
  if (c.range_max_m <= c.range_min_m) {
    throw InputError(w, p + "range_max_m", p + "range_max_m must exceed range_min_m");
  }
  requireRange(c.resolution_m, 0.0, 1.0, p + "resolution_m", w);
  requireRange(c.noise_sigma_m, 0.0, 1.0, p + "noise_sigma_m", w);
  requireRange(c.dropout_probability, 0.0, 1.0, p + "dropout_probability", w);
}

void validate(const CameraConfig& c, const SourceLocation& w) {
  requireRange(c.width_px, 16, 20000, "camera.width_px", w);
  requireRange(c.height_px, 16, 20000, "camera.height_px", w);
  requireRange(c.horizontal_fov_deg, 1.0, 170.0, "camera.horizontal_fov_deg", w);
  requireRange(c.frame_rate_hz, 0.01, 120.0, "camera.frame_rate_hz", w);
  requireFinite(c.mount_position_m, "camera.mount_position_m", w);
  requireRange(c.max_gsd_mm, 0.01, 1000.0, "camera.max_gsd_mm", w);
  requireRange(c.max_incidence_deg, 0.0, 89.0, "camera.max_incidence_deg", w);
  requireRange(c.cell_size_m, 0.05, 100.0, "camera.cell_size_m", w);
  requireRange(c.gimbal_pitch_min_deg, -90.0, 90.0, "camera.gimbal_pitch_min_deg", w);
  requireRange(c.gimbal_pitch_max_deg, -90.0, 90.0, "camera.gimbal_pitch_max_deg", w);
  if (c.gimbal_pitch_max_deg < c.gimbal_pitch_min_deg) {
    throw InputError(w, "camera.gimbal_pitch_max_deg",
                     "camera.gimbal_pitch_max_deg = " + shortNumber(c.gimbal_pitch_max_deg) +
                         " is below camera.gimbal_pitch_min_deg = " +
                         shortNumber(c.gimbal_pitch_min_deg));
  }
  requireRange(c.gimbal_yaw_max_deg, 0.0, 180.0, "camera.gimbal_yaw_max_deg", w);
  requireRange(c.gimbal_rate_deg_s, 1.0, 3600.0, "camera.gimbal_rate_deg_s", w);
}

void validate(const WindConfig& c, const SourceLocation& w) {
  requireRange(c.mean_speed_mps, 0.0, 40.0, "wind.mean_speed_mps", w);
  requireRange(c.toward_deg, -360.0, 360.0, "wind.toward_deg", w);
  requireRange(c.w20_mps, -1.0, 40.0, "wind.w20_mps", w);
  requireRange(c.turbulence_scale, 0.0, 5.0, "wind.turbulence_scale", w);
  requireRange(c.ground_elevation_m, -1e4, 1e4, "wind.ground_elevation_m", w);
  for (std::size_t i = 0; i < c.gusts.size(); ++i) {
    const std::string p = "wind.gusts[" + std::to_string(i) + "].";
    requireRange(c.gusts[i].start_s, 0.0, 1e7, p + "start_s", w);
    requireRange(c.gusts[i].duration_s, 0.05, 600.0, p + "duration_s", w);
    requireRange(c.gusts[i].peak_mps, 0.0, 40.0, p + "peak_mps", w);
    requireRange(c.gusts[i].toward_deg, -360.0, 360.0, p + "toward_deg", w);
  }
  requireRange(c.random_gusts_per_min, 0.0, 60.0, "wind.random_gusts_per_min", w);
  requireRange(c.random_gust_peak_mps, 0.0, 40.0, "wind.random_gust_peak_mps", w);
  requireRange(c.random_gust_duration_s, 0.05, 600.0, "wind.random_gust_duration_s", w);
}

void validate(const ClutterConfig& c, const SourceLocation& w) {
  for (std::size_t i = 0; i < c.trees.size(); ++i) {
    const std::string p = "clutter.trees[" + std::to_string(i) + "].";
    const TreeConfig& t = c.trees[i];
    requireFinite(t.base_m, p + "base_m", w);
    requireRange(t.height_m, 0.5, 200.0, p + "height_m", w);
    requireRange(t.trunk_radius_m, 0.01, 10.0, p + "trunk_radius_m", w);
    requireRange(t.crown_radius_m, 0.0, 50.0, p + "crown_radius_m", w);
    requireRange(t.crown_height_m, 0.0, t.height_m, p + "crown_height_m", w);
  }
  for (std::size_t i = 0; i < c.structures.size(); ++i) {
    const std::string p = "clutter.structures[" + std::to_string(i) + "].";
    requireFinite(c.structures[i].min_m, p + "min_m", w);
    requireFinite(c.structures[i].max_m, p + "max_m", w);
    if ((c.structures[i].max_m.array() <= c.structures[i].min_m.array()).any()) {
      throw InputError(w, p + "max_m", p + "max_m must exceed min_m on every axis");
    }
  }
  requireRange(c.random_trees, 0, 10000, "clutter.random_trees", w);
  if (c.random_trees > 0) {
    requireFinite(c.random_region_min_m, "clutter.random_region_min_m", w);
    requireFinite(c.random_region_max_m, "clutter.random_region_max_m", w);
    if ((c.random_region_max_m.head<2>().array() <= c.random_region_min_m.head<2>().array())
            .any()) {
      throw InputError(w, "clutter.random_region_max_m",
                       "clutter.random_region_max_m must exceed random_region_min_m in x and y");
    }
  }
}

void validate(const SimConfig& c, const SourceLocation& w) {
  requireRange(c.physics_rate_hz, 250.0, 10000.0, "sim.physics_rate_hz", w);
}

void validate(const SimulatorConfig& c, const SourceLocation& w) {
  validate(c.vehicle, w);
  validate(c.horizontal, w);
  validate(c.vertical, w);
  validate(c.camera, w);
  validate(c.wind, w);
  validate(c.sim, w);
  for (std::size_t i = 0; i < c.faults.size(); ++i) {
    std::string field = "faults[";
    field.append(std::to_string(i)).append("]");
    validate(c.faults[i], w, field);
  }
}

}  // namespace bi::sim
