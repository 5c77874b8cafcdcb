// The mission file's `perception: heading_filter:` section: every field reaches the Perception
// the Supervisor builds (its one-argument constructor), out-of-range values and unknown keys
// fail at their line and column, and `simulate` exits 2 on them before anything flies.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "../cli/run_command.hpp"
#include "mission/settings.hpp"
#include "settings_error.hpp"
#ifdef BI_HAVE_SUPERVISOR
#include "mission/autonomy_setup.hpp"
#include "perception/perception.hpp"
#endif

namespace bi::mission {
namespace {

#ifdef BI_HAVE_SUPERVISOR
std::string errorOf(const std::string& text) { return test::settingsErrorOf(text); }

const char* const kEveryField = R"(perception:
  heading_filter:
    enabled: false
    range_sigma_m: 0.02
    min_measurement_sigma_deg: 0.01
    process_noise_deg_per_sqrt_s: 0.05
    gate_sigmas: 3
    gate_floor_deg: 0.5
    max_rejections: 4
    max_gap_s: 2.5
    standoff_jump_m: 0.5
    approach_speed_mps: 2
    max_scan_age_s: 0.5
)";

TEST(PerceptionSettings, EveryHeadingFilterFieldReachesPerception) {
  const AutonomySetup setup = autonomySetup(parseMissionSettings(kEveryField, "m.yaml"), nullptr);
  // The Supervisor builds its Perception from the configuration alone.
  const perception::Perception built(setup.perception);
  const perception::HeadingFilterConfig& h = built.headingFilter().config();
  EXPECT_FALSE(h.enabled);
  EXPECT_DOUBLE_EQ(h.range_sigma_m, 0.02);
  EXPECT_NEAR(h.min_measurement_sigma_rad, geometry::degToRad(0.01), 1e-15);
  EXPECT_NEAR(h.process_noise_rad_per_sqrt_s, geometry::degToRad(0.05), 1e-15);
  EXPECT_DOUBLE_EQ(h.gate_sigmas, 3.0);
  EXPECT_NEAR(h.gate_floor_rad, geometry::degToRad(0.5), 1e-15);
  EXPECT_EQ(h.max_rejections, 4);
  EXPECT_DOUBLE_EQ(h.max_gap_s, 2.5);
  EXPECT_DOUBLE_EQ(h.standoff_jump_m, 0.5);
  EXPECT_DOUBLE_EQ(h.approach_speed_mps, 2.0);
  EXPECT_DOUBLE_EQ(h.max_scan_age_s, 0.5);
  EXPECT_FALSE(built.config().heading_filter.enabled);
}

TEST(PerceptionSettings, WithoutTheSectionTheFilterKeepsItsDefaults) {
  const AutonomySetup setup =
      autonomySetup(parseMissionSettings("perception: {heading_filter: {gate_sigmas: 5}}\n", "m.yaml"),
                    nullptr);
  const perception::HeadingFilterConfig defaults;
  const perception::HeadingFilterConfig& h = setup.perception.heading_filter;
  EXPECT_DOUBLE_EQ(h.gate_sigmas, 5.0);
  EXPECT_EQ(h.enabled, defaults.enabled);
  EXPECT_DOUBLE_EQ(h.gate_floor_rad, defaults.gate_floor_rad);
  EXPECT_DOUBLE_EQ(h.max_gap_s, defaults.max_gap_s);
  EXPECT_EQ(h.max_rejections, defaults.max_rejections);
  const AutonomySetup none = autonomySetup(parseMissionSettings("mission: {}\n", "m.yaml"), nullptr);
  EXPECT_TRUE(none.perception.heading_filter.enabled);
  EXPECT_DOUBLE_EQ(none.perception.heading_filter.gate_sigmas, defaults.gate_sigmas);
}

// A frame of a wall 5 m ahead, square to the body, with the gyro's yaw.
msg::SensorFrame wallFrame(double t, double yaw) {
  msg::SensorFrame frame;
  frame.stamp_s = t;
  for (msg::LaserScan* scan : {&frame.horizontal, &frame.vertical}) {
    scan->stamp_s = t;
    scan->angle_min = -geometry::kPi;
    scan->angle_increment = 2.0 * geometry::kPi / 720.0;
    scan->range_min = 0.1;
    scan->range_max = 40.0;
    scan->ranges.assign(720, std::numeric_limits<float>::quiet_NaN());
  }
  for (int i = 0; i < 720; ++i) {
    const double angle = -geometry::kPi + i * 2.0 * geometry::kPi / 720.0;
    if (std::abs(angle) > geometry::degToRad(60.0)) continue;
    // A wall 5 m ahead, 20 m wide and 4 m tall (from 2 m below the scanner to 2 m above).
    const double along = 5.0 * std::tan(angle);
    if (std::abs(along) <= 10.0) {
      frame.horizontal.ranges[static_cast<std::size_t>(i)] = static_cast<float>(5.0 / std::cos(angle));
    }
    if (along >= -2.0 && along <= 2.0) {
      frame.vertical.ranges[static_cast<std::size_t>(i)] = static_cast<float>(5.0 / std::cos(angle));
    }
  }
  frame.horizontal_fresh = frame.vertical_fresh = true;
  frame.imu.stamp_s = t;
  frame.imu.yaw_integrated = yaw;
  return frame;
}

TEST(PerceptionSettings, DisablingTheFilterInTheFileLeavesTheScanHeading) {
  const auto filtered = [](const std::string& text) {
    const AutonomySetup setup = autonomySetup(parseMissionSettings(text, "m.yaml"), nullptr);
    perception::PerceptionConfig config = setup.perception;
    config.expectation(perception::SurfaceKind::kGirder).min_extent_m = 3.0;
    perception::Perception p(config);
    bool any = false;
    for (int k = 0; k < 4; ++k) {
      const auto& result = p.step(wallFrame(0.5 * k, 0.0), perception::SurfaceKind::kGirder);
      EXPECT_TRUE(result.fix.valid) << toString(result.fix.status);
      any = any || result.fix.heading_filtered;
    }
    return any;
  };
  EXPECT_TRUE(filtered("perception: {heading_filter: {enabled: true}}\n"));
  EXPECT_FALSE(filtered("perception: {heading_filter: {enabled: false}}\n"));
}

TEST(PerceptionSettings, BadValuesAndUnknownKeysNameTheLineAndField) {
  const std::string unknown = errorOf("perception:\n  heading_filter:\n    gate_sigma: 3\n");
  EXPECT_EQ(unknown.rfind("m.yaml:3:5: ", 0), 0u) << unknown;
  EXPECT_NE(unknown.find("gate_sigmas"), std::string::npos) << unknown;  // did you mean
  for (const char* field :
       {"range_sigma_m: 0", "range_sigma_m: 0.6", "min_measurement_sigma_deg: 2",
        "min_measurement_sigma_deg: -0.1", "process_noise_deg_per_sqrt_s: 1.5", "gate_sigmas: 1",
        "gate_sigmas: 11", "gate_floor_deg: 12", "max_rejections: 1", "max_rejections: 2.5",
        "max_gap_s: 0.01", "max_gap_s: .nan", "standoff_jump_m: 6", "approach_speed_mps: -1",
        "max_scan_age_s: .inf", "enabled: sometimes"}) {
    const std::string text = std::string("perception:\n  heading_filter:\n    ") + field + "\n";
    const std::string error = errorOf(text);
    const std::string key(field, std::string(field).find(':'));
    EXPECT_EQ(error.rfind("m.yaml:3:", 0), 0u) << field << ": " << error;
    EXPECT_NE(error.find(key), std::string::npos) << field << ": " << error;
  }
  EXPECT_NE(errorOf("perception:\n  heading_filter: 3\n").find("heading_filter"),
            std::string::npos);
  EXPECT_EQ(errorOf(kEveryField), "");
}

TEST(PerceptionSettings, SimulateRefusesABadHeadingFilterWithExitTwo) {
  const std::string dir = std::string(::testing::TempDir()) + "bi_perception_settings_" +
                          std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string mission = dir + "/bad.yaml";
  {
    std::ofstream out(mission);
    out << "perception:\n  heading_filter:\n    max_gap_s: 20\n";
  }
  const std::string bridge = std::string(BI_SOURCE_DIR) + "/tests/mission/one-span.yaml";
  const auto result = test::runCli("simulate " + bridge + " --out " + dir + "/o --mission " + mission);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find(mission + ":3:"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("max_gap_s"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/o/mission.json"));
  std::filesystem::remove_all(dir);
}
#endif  // BI_HAVE_SUPERVISOR

}  // namespace
}  // namespace bi::mission
