// `bridgeinspect scan BRIDGE.yaml --pose X,Y,Z,YAW_DEG --lidar horizontal|vertical`: one
// simulated LiDAR rotation from a fixed pose, as LaserScan JSON that `lines` reads.

#include <fmt/core.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "bridge/load.hpp"
#include "command_registry.hpp"
#include "core/exit_codes.hpp"
#include "core/input_error.hpp"
#include "sim/config.hpp"
#include "sim/lidar.hpp"
#include "sim/world.hpp"

namespace {

struct ScanOptions {
  std::string bridge;
  std::string pose;
  std::string lidar = "horizontal";
  long long seed = 1;
  double rotation_hz = -1.0;  // < 0: the default (Scanse Sweep at 2 Hz)
  double sample_rate_hz = -1.0;
  bool exact = false;
  bool json = false;
  bool pretty = false;
};

// "X,Y,Z,YAW_DEG" → position (m) and yaw (rad).
std::pair<bi::geometry::Vec3, double> parsePose(const std::string& text) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    if (item.empty() || used != item.size() || !std::isfinite(value) || std::abs(value) > 1e6) {
      throw bi::InputError({"--pose", 0, 0}, "pose",
                           "'" + text + "': '" + item +
                               "' is not a finite number within ±1e6 (expected X,Y,Z,YAW_DEG)");
    }
    values.push_back(value);
  }
  if (values.size() != 4 || (!text.empty() && text.back() == ',')) {
    throw bi::InputError({"--pose", 0, 0}, "pose",
                         "'" + text + "' needs exactly four numbers: X,Y,Z,YAW_DEG");
  }
  return {{values[0], values[1], values[2]}, bi::geometry::degToRad(values[3])};
}

nlohmann::json scanJson(const bi::msg::LaserScan& scan, const std::string& lidar,
                        const bi::geometry::Vec3& position, double yaw) {
  nlohmann::json ranges = nlohmann::json::array();
  for (const float value : scan.ranges) {
    const double r = static_cast<double>(value);
    if (std::isfinite(r) && r >= scan.range_min && r <= scan.range_max) {
      ranges.push_back(r);
    } else {
      ranges.push_back(nullptr);  // no return: dropout, nothing in range, or too close
    }
  }
  return {{"lidar", lidar},
          {"pose", {{"x_m", position.x()}, {"y_m", position.y()}, {"z_m", position.z()},
                    {"yaw_deg", bi::geometry::radToDeg(yaw)}}},
          {"stamp_s", scan.stamp_s},
          {"angle_min", scan.angle_min},
          {"angle_increment", scan.angle_increment},
          {"time_increment", scan.time_increment},
          {"scan_time", scan.scan_time},
          {"range_min", scan.range_min},
          {"range_max", scan.range_max},
          {"ranges", ranges}};
}

int runScan(const ScanOptions& options) {
  const auto [position, yaw] = parsePose(options.pose);
  auto loaded = bi::bridge::loadBridge(options.bridge);
  if (!loaded.solids) {
    throw bi::InputError({options.bridge, 0, 0},
                         "scan needs a bridge in the model form (a photo description has no 3D "
                         "solids to scan)");
  }
  const bi::sim::World world(std::move(*loaded.solids));
  bi::sim::LidarConfig config = options.lidar == "vertical" ? bi::sim::verticalLidarDefaults()
                                                            : bi::sim::horizontalLidarDefaults();
  if (options.rotation_hz > 0.0) config.rotation_rate_hz = options.rotation_hz;
  if (options.sample_rate_hz > 0.0) config.sample_rate_hz = options.sample_rate_hz;
  if (options.exact) {
    config.noise_sigma_m = 0.0;
    config.resolution_m = 0.0;
    config.dropout_probability = 0.0;
  }
  bi::sim::validate(config, {"--rotation-hz/--sample-rate", 0, 0});
  bi::sim::Lidar lidar(config, static_cast<std::uint64_t>(options.seed));
  const auto pose = bi::geometry::poseFromYaw(position, yaw);
  const auto scan = lidar.scanOnce(world, 0.0, [&](double) { return pose; });

  if (options.json) {
    fmt::print("{}\n", scanJson(scan, options.lidar, position, yaw).dump(options.pretty ? 2 : -1));
    return bi::kExitSuccess;
  }
  std::size_t returns = 0;
  double nearest = std::numeric_limits<double>::infinity();
  double nearest_angle = 0.0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = static_cast<double>(scan.ranges[i]);
    if (!std::isfinite(r) || r < scan.range_min || r > scan.range_max) continue;
    ++returns;
    if (r < nearest) {
      nearest = r;
      nearest_angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    }
  }
  fmt::print("{} scan of {} from ({:.2f}, {:.2f}, {:.2f}) m, yaw {:.1f} deg: {} samples, {} returns",
             options.lidar, loaded.name, position.x(), position.y(), position.z(),
             bi::geometry::radToDeg(yaw), scan.ranges.size(), returns);
  if (returns > 0) {
    fmt::print(", nearest {:.2f} m at {:.1f} deg", nearest, bi::geometry::radToDeg(nearest_angle));
  }
  fmt::print("\n(--json prints the whole scan)\n");
  return bi::kExitSuccess;
}

bi::cli::CommandRunner setupScan(CLI::App& parent) {
  auto options = std::make_shared<ScanOptions>();
  CLI::App* command = parent.add_subcommand(
      "scan",
      "Simulate one rotation of a 2D LiDAR (Scanse Sweep model: 40 m range, 1 cm resolution, "
      "Gaussian noise sigma 1 cm clamped to the limits, 1 % dropouts) from a fixed pose next to "
      "a bridge.\n"
      "Inputs: BRIDGE.yaml, a bridge description in the model form (docs/bridge-format.md); "
      "--pose X,Y,Z,YAW_DEG, the drone's position in the world frame (x along the bridge, y "
      "to its left, z up; metres) and heading (degrees counter-clockwise from +x), level; "
      "--lidar horizontal (scans the body x-y plane, mounted 0.1 m above the body origin) or "
      "vertical (the body x-z plane, mounted 0.1 m ahead).\n"
      "Output: a summary line, or with --json one sensor_msgs/LaserScan-like object "
      "{\"angle_min\",\"angle_increment\",\"time_increment\",\"scan_time\",\"range_min\","
      "\"range_max\",\"ranges\":[...],\"stamp_s\",\"lidar\",\"pose\"}: angles in radians "
      "counter-clockwise from the sensor's x axis (for the vertical scanner from body x "
      "towards up), ranges in metres with null for no return. `bridgeinspect lines` reads it.\n"
      "The same --seed gives the same scan. See docs/simulator.md.\n"
      "Exit codes: 0 success, 2 bad input (unreadable bridge, photo form, malformed pose).");
  command->add_option("BRIDGE", options->bridge, "bridge description (YAML, model form)")
      ->required();
  command->add_option("--pose", options->pose, "X,Y,Z,YAW_DEG: metres, metres, metres, degrees")
      ->required();
  command->add_option("--lidar", options->lidar, "horizontal or vertical (default horizontal)")
      ->check(CLI::IsMember({"horizontal", "vertical"}));
  command->add_option("--seed", options->seed, "noise and dropout seed (default 1)")
      ->check(CLI::Range(0LL, 9'000'000'000'000'000'000LL));
  command->add_option("--rotation-hz", options->rotation_hz,
                      "rotation rate in Hz, 0.5-20 (default 2, the paper's)");
  command->add_option("--sample-rate", options->sample_rate_hz,
                      "samples per second, 10-100000 (default 1000; the Sweep does 500-1050)");
  command->add_flag("--exact", options->exact, "no noise, quantisation or dropouts");
  command->add_flag("--json", options->json, "print the scan as JSON");
  command->add_flag("--pretty", options->pretty, "indent the JSON output");
  return [options]() { return runScan(*options); };
}

const bool registered = bi::cli::registerCommand({"scan", 50, &setupScan});

}  // namespace
