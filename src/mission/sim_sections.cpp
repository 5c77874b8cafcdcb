#include "mission/sim_sections.hpp"

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace bi::mission {
namespace {

using yaml::MapReader;
using yaml::NumberField;
using yaml::Range;
using yaml::readNumbers;

struct VectorField {
  std::string_view key;
  geometry::Vec3* value;
};

constexpr double kMaxCoordinate = 1e6;  // m, as sim::validate allows

void readVectors(const MapReader& section, const std::vector<VectorField>& fields) {
  for (const auto& field : fields) {
    if (!section.has(field.key)) continue;
    const auto v = section.numbers(field.key, 3, 3, Range::magnitude(kMaxCoordinate));
    *field.value = geometry::Vec3(v[0], v[1], v[2]);
  }
}

std::vector<std::string_view> keysOf(const std::vector<NumberField>& numbers,
                                     const std::vector<VectorField>& vectors,
                                     std::initializer_list<std::string_view> others) {
  std::vector<std::string_view> keys;
  for (const auto& f : numbers) keys.push_back(f.key);
  for (const auto& f : vectors) keys.push_back(f.key);
  keys.insert(keys.end(), others.begin(), others.end());
  return keys;
}

// Cross-field checks (e.g. range_max above range_min) name the field, at the section's line.
template <typename Config>
void validateAt(const MapReader& section, const Config& config) {
  sim::validate(config, section.location());
}

}  // namespace

void readVehicle(const MapReader& section, sim::VehicleConfig& c) {
  if (section.has("preset")) {
    c = sim::vehiclePreset(section.choice("preset", {"s900", "iris"}));
  }
  const std::vector<NumberField> numbers = {
      {"mass_kg", &c.mass_kg, Range::between(0.1, 100.0)},
      {"max_thrust_to_weight", &c.max_thrust_to_weight, Range::between(1.05, 10.0)},
      {"tilt_max_deg", &c.tilt_max_deg, Range::between(5.0, 80.0)},
      {"max_speed_horizontal_mps", &c.max_speed_horizontal_mps, Range::between(0.1, 30.0)},
      {"max_speed_up_mps", &c.max_speed_up_mps, Range::between(0.1, 10.0)},
      {"max_speed_down_mps", &c.max_speed_down_mps, Range::between(0.1, 10.0)},
      {"max_yaw_rate_deg_s", &c.max_yaw_rate_deg_s, Range::between(1.0, 360.0)},
      {"horizontal_p", &c.horizontal_p, Range::between(0.0, 20.0)},
      {"horizontal_i", &c.horizontal_i, Range::between(0.0, 20.0)},
      {"horizontal_d", &c.horizontal_d, Range::between(0.0, 5.0)},
      {"vertical_p", &c.vertical_p, Range::between(0.0, 20.0)},
      {"vertical_i", &c.vertical_i, Range::between(0.0, 20.0)},
      {"vertical_d", &c.vertical_d, Range::between(0.0, 5.0)},
      {"velocity_d_lowpass_hz", &c.velocity_d_lowpass_hz, Range::between(0.0, 50.0)},
      {"hold_position_p", &c.hold_position_p, Range::between(0.0, 10.0)},
      {"attitude_time_constant_s", &c.attitude_time_constant_s, Range::between(0.0, 2.0)},
      {"thrust_time_constant_s", &c.thrust_time_constant_s, Range::between(0.0, 1.0)},
      {"yaw_time_constant_s", &c.yaw_time_constant_s, Range::between(0.0, 2.0)},
      {"rotor_drag_per_s", &c.rotor_drag_per_s, Range::between(0.0, 5.0)},
      {"vertical_drag_per_s", &c.vertical_drag_per_s, Range::between(0.0, 5.0)},
      {"quadratic_drag_per_m", &c.quadratic_drag_per_m, Range::between(0.0, 1.0)},
      {"radius_m", &c.radius_m, Range::between(0.0, 5.0)},
      {"setpoint_timeout_s", &c.setpoint_timeout_s, Range::between(0.01, 60.0)},
      {"velocity_noise_sigma_mps", &c.velocity_noise_sigma_mps, Range::between(0.0, 5.0)},
      {"velocity_bias_sigma_mps", &c.velocity_bias_sigma_mps, Range::between(0.0, 5.0)},
      {"velocity_bias_time_constant_s", &c.velocity_bias_time_constant_s,
       Range::between(0.1, 1e5)},
      {"imu_attitude_noise_deg", &c.imu_attitude_noise_deg, Range::between(0.0, 10.0)},
      {"imu_yaw_rate_noise_deg_s", &c.imu_yaw_rate_noise_deg_s, Range::between(0.0, 20.0)},
      {"gyro_noise_density_deg_s_rthz", &c.gyro_noise_density_deg_s_rthz, Range::between(0.0, 10.0)},
      {"gyro_bias_sigma_deg_h", &c.gyro_bias_sigma_deg_h, Range::between(0.0, 36000.0)},
      {"gyro_bias_time_constant_s", &c.gyro_bias_time_constant_s, Range::between(1.0, 1e6)},
  };
  section.allowKeys(keysOf(numbers, {}, {"preset"}));
  readNumbers(section, numbers);
  validateAt(section, c);
}

void readLidar(const MapReader& section, sim::LidarConfig& c) {
  const std::vector<NumberField> numbers = {
      {"mount_roll_deg", &c.mount_roll_deg, Range::between(-180.0, 180.0)},
      {"mount_pitch_deg", &c.mount_pitch_deg, Range::between(-90.0, 90.0)},
      {"mount_yaw_deg", &c.mount_yaw_deg, Range::between(-180.0, 180.0)},
      {"rotation_rate_hz", &c.rotation_rate_hz, Range::between(0.5, 20.0)},
      {"sample_rate_hz", &c.sample_rate_hz, Range::between(10.0, 100000.0)},
      {"angle_min_deg", &c.angle_min_deg, Range::between(-360.0, 360.0)},
      {"range_min_m", &c.range_min_m, Range::between(0.0, 10.0)},
      {"range_max_m", &c.range_max_m, Range::between(0.5, 1000.0)},
      {"resolution_m", &c.resolution_m, Range::between(0.0, 1.0)},
      {"noise_sigma_m", &c.noise_sigma_m, Range::between(0.0, 1.0)},
      {"dropout_probability", &c.dropout_probability, Range::between(0.0, 1.0)},
  };
  const std::vector<VectorField> vectors = {{"mount_position_m", &c.mount_position_m}};
  section.allowKeys(keysOf(numbers, vectors, {}));
  readNumbers(section, numbers);
  readVectors(section, vectors);
  validateAt(section, c);
}

void readCamera(const MapReader& section, sim::CameraConfig& c) {
  const std::vector<NumberField> numbers = {
      {"horizontal_fov_deg", &c.horizontal_fov_deg, Range::between(1.0, 170.0)},
      {"frame_rate_hz", &c.frame_rate_hz, Range::between(0.01, 120.0)},
      {"max_gsd_mm", &c.max_gsd_mm, Range::between(0.01, 1000.0)},
      {"max_incidence_deg", &c.max_incidence_deg, Range::between(0.0, 89.0)},
      {"cell_size_m", &c.cell_size_m, Range::between(0.05, 100.0)},
      {"gimbal_pitch_min_deg", &c.gimbal_pitch_min_deg, Range::between(-90.0, 90.0)},
      {"gimbal_pitch_max_deg", &c.gimbal_pitch_max_deg, Range::between(-90.0, 90.0)},
      {"gimbal_yaw_max_deg", &c.gimbal_yaw_max_deg, Range::between(0.0, 180.0)},
      {"gimbal_rate_deg_s", &c.gimbal_rate_deg_s, Range::between(1.0, 3600.0)},
  };
  const std::vector<VectorField> vectors = {{"mount_position_m", &c.mount_position_m}};
  section.allowKeys(keysOf(numbers, vectors, {"width_px", "height_px", "gimbal"}));
  readNumbers(section, numbers);
  readVectors(section, vectors);
  if (section.has("width_px")) c.width_px = static_cast<int>(section.integer("width_px", 16, 20000));
  if (section.has("height_px")) {
    c.height_px = static_cast<int>(section.integer("height_px", 16, 20000));
  }
  if (section.has("gimbal")) {
    const auto mode = section.choice("gimbal", {"commanded", "forward", "up", "down"});
    c.gimbal = mode == "up"        ? sim::GimbalMode::Up
               : mode == "down"    ? sim::GimbalMode::Down
               : mode == "forward" ? sim::GimbalMode::Forward
                                   : sim::GimbalMode::Commanded;
  }
  if (c.gimbal_pitch_max_deg < c.gimbal_pitch_min_deg) {
    // Crossed limits: point at the one set here (the defaults alone are consistent).
    const bool max_set = section.has("gimbal_pitch_max_deg");
    sim::validate(c, section.locationOf(max_set ? "gimbal_pitch_max_deg" : "gimbal_pitch_min_deg"));
  }
  validateAt(section, c);
}

void readWind(const MapReader& section, sim::WindConfig& c) {
  const std::vector<NumberField> numbers = {
      {"mean_speed_mps", &c.mean_speed_mps, Range::between(0.0, 40.0)},
      {"toward_deg", &c.toward_deg, Range::between(-360.0, 360.0)},
      {"w20_mps", &c.w20_mps, Range::between(-1.0, 40.0)},
      {"turbulence_scale", &c.turbulence_scale, Range::between(0.0, 5.0)},
      {"ground_elevation_m", &c.ground_elevation_m, Range::magnitude(1e4)},
      {"random_gusts_per_min", &c.random_gusts_per_min, Range::between(0.0, 60.0)},
      {"random_gust_peak_mps", &c.random_gust_peak_mps, Range::between(0.0, 40.0)},
      {"random_gust_duration_s", &c.random_gust_duration_s, Range::between(0.05, 600.0)},
  };
  section.allowKeys(keysOf(numbers, {}, {"gusts"}));
  readNumbers(section, numbers);
  if (const auto gusts = section.optionalSequence("gusts", 0, 1000)) {
    c.gusts.clear();
    for (std::size_t i = 0; i < gusts->size(); ++i) {
      const auto item = gusts->map(i);
      sim::GustEvent gust;
      const std::vector<NumberField> fields = {
          {"start_s", &gust.start_s, Range::between(0.0, 1e7)},
          {"duration_s", &gust.duration_s, Range::between(0.05, 600.0)},
          {"peak_mps", &gust.peak_mps, Range::between(0.0, 40.0)},
          {"toward_deg", &gust.toward_deg, Range::between(-360.0, 360.0)},
      };
      item.allowKeys(keysOf(fields, {}, {}));
      readNumbers(item, fields);
      c.gusts.push_back(gust);
    }
  }
  validateAt(section, c);
}

void readClutter(const MapReader& section, sim::ClutterConfig& c) {
  const std::vector<VectorField> vectors = {{"random_region_min_m", &c.random_region_min_m},
                                            {"random_region_max_m", &c.random_region_max_m}};
  section.allowKeys(
      keysOf({}, vectors, {"trees", "structures", "random_trees", "random_seed"}));
  readVectors(section, vectors);
  if (section.has("random_trees")) {
    c.random_trees = static_cast<int>(section.integer("random_trees", 0, 10000));
  }
  if (section.has("random_seed")) {
    c.random_seed = static_cast<std::uint64_t>(section.integer("random_seed", 0, 1LL << 62));
  }
  if (const auto trees = section.optionalSequence("trees", 0, 10000)) {
    c.trees.clear();
    for (std::size_t i = 0; i < trees->size(); ++i) {
      const auto item = trees->map(i);
      sim::TreeConfig tree;
      const std::vector<NumberField> numbers = {
          {"height_m", &tree.height_m, Range::between(0.5, 200.0)},
          {"trunk_radius_m", &tree.trunk_radius_m, Range::between(0.01, 10.0)},
          {"crown_radius_m", &tree.crown_radius_m, Range::between(0.0, 50.0)},
          {"crown_height_m", &tree.crown_height_m, Range::between(0.0, 200.0)},
      };
      const std::vector<VectorField> base = {{"base_m", &tree.base_m}};
      item.allowKeys(keysOf(numbers, base, {}));
      readNumbers(item, numbers);
      readVectors(item, base);
      if (tree.crown_height_m > tree.height_m) {
        item.fail("crown_height_m", "must not exceed height_m");
      }
      c.trees.push_back(tree);
    }
  }
  if (const auto boxes = section.optionalSequence("structures", 0, 10000)) {
    c.structures.clear();
    for (std::size_t i = 0; i < boxes->size(); ++i) {
      const auto item = boxes->map(i);
      sim::BoxConfig box;
      item.allowKeys({"min_m", "max_m"});
      if (!item.has("min_m")) item.failHere("missing required field min_m");
      if (!item.has("max_m")) item.failHere("missing required field max_m");
      readVectors(item, {{"min_m", &box.min_m}, {"max_m", &box.max_m}});
      if ((box.max_m.array() <= box.min_m.array()).any()) {
        item.fail("max_m", "must exceed min_m on every axis");
      }
      c.structures.push_back(box);
    }
  }
  validateAt(section, c);
}

void readSim(const MapReader& section, sim::SimConfig& c) {
  section.allowKeys({"physics_rate_hz", "seed"});
  if (section.has("physics_rate_hz")) {
    c.physics_rate_hz = section.number("physics_rate_hz", Range::between(250.0, 10000.0));
  }
  if (section.has("seed")) c.seed = static_cast<std::uint64_t>(section.integer("seed", 0, 1LL << 62));
  validateAt(section, c);
}

void readFaults(const yaml::SequenceReader& list, std::vector<sim::FaultConfig>& faults) {
  faults.clear();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto item = list.map(i);
    const std::string field = list.fieldPath(i);
    const std::string name = item.string("kind");
    sim::FaultConfig fault = sim::defaultFault(sim::faultKind(name, item.locationOf("kind"), field + ".kind"));
    auto keys = sim::faultKeys(fault.kind);
    keys.push_back("kind");
    item.allowKeys(keys);
    const Range any = Range::magnitude(1e7);  // validate() below checks each field's own range
    struct Number {
      const char* key;
      double* value;
    };
    for (const Number& n : {Number{"start_s", &fault.start_s}, Number{"duration_s", &fault.duration_s},
                            Number{"bias_x_mps", &fault.bias_mps.x()},
                            Number{"bias_y_mps", &fault.bias_mps.y()},
                            Number{"bias_z_mps", &fault.bias_mps.z()},
                            Number{"bias_deg_s", &fault.bias_deg_s}, Number{"peak_mps", &fault.peak_mps},
                            Number{"toward_deg", &fault.toward_deg}}) {
      if (item.has(n.key)) *n.value = item.number(n.key, any);
    }
    if (!item.has("start_s")) item.failHere("missing required field start_s");
    if (item.has("lidar")) {
      const auto lidar = item.choice("lidar", {"both", "horizontal", "vertical"});
      fault.lidar = lidar == "horizontal" ? sim::LidarSelect::Horizontal
                    : lidar == "vertical" ? sim::LidarSelect::Vertical
                                          : sim::LidarSelect::Both;
    }
    if (item.has("frame")) {
      fault.frame = item.choice("frame", {"body", "world"}) == "world" ? sim::BiasFrame::World
                                                                     : sim::BiasFrame::Body;
    }
    sim::validate(fault, item.location(), field);
    faults.push_back(fault);
  }
}

void readAsBuilt(const MapReader& section, sim::AsBuiltConfig& c) {
  section.allowKeys({"error_m", "pier_along_m", "pier_across_m", "size_m", "deck_elevation_m",
                     "grade_pct", "seed"});
  const Range metres = Range::between(0.0, 10.0);
  c.error_m = section.number("error_m", c.error_m, metres);
  for (auto [key, value] : {std::pair{"pier_along_m", &c.pier_along_m},
                            std::pair{"pier_across_m", &c.pier_across_m},
                            std::pair{"size_m", &c.size_m},
                            std::pair{"deck_elevation_m", &c.deck_elevation_m}}) {
    if (section.has(key)) *value = section.number(key, metres);
  }
  if (section.has("grade_pct")) c.grade_pct = section.number("grade_pct", Range::between(0.0, 5.0));
  if (section.has("seed")) {
    c.has_seed = true;
    c.seed = static_cast<std::uint64_t>(section.integer("seed", 0, 1LL << 62));
  }
  sim::validate(c, section.location());
}

}  // namespace bi::mission
