#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "mission/settings.hpp"
#include "settings_error.hpp"

namespace bi::mission {
namespace {

MissionSettings parse(const std::string& text) { return parseMissionSettings(text, "m.yaml"); }

std::string errorOf(const std::string& text) { return test::settingsErrorOf(text); }

TEST(MissionSettings, DefaultsAreThePapers) {
  const MissionSettings s = parse("mission: {}\n");
  EXPECT_DOUBLE_EQ(s.loop.control_rate_hz, 2.0);
  EXPECT_EQ(s.simulator.vehicle.preset, "s900");
  EXPECT_DOUBLE_EQ(s.simulator.horizontal.rotation_rate_hz, 2.0);
  EXPECT_DOUBLE_EQ(s.simulator.vertical.mount_roll_deg, 90.0);
  EXPECT_DOUBLE_EQ(s.simulator.wind.mean_speed_mps, 0.0);
}

TEST(MissionSettings, ReadsEverySection) {
  const MissionSettings s = parse(R"(
mission: {control_rate_hz: 5, log_rate_hz: 2, time_limit_factor: 1.5, progress_interval_s: 0}
vehicle: {preset: iris, mass_kg: 1.7, velocity_d_lowpass_hz: 10}
lidars:
  horizontal: {rotation_rate_hz: 5, sample_rate_hz: 1000, mount_position_m: [0, 0, 0.2]}
  vertical: {noise_sigma_m: 0.02}
camera: {gimbal: up, width_px: 1920, height_px: 1080, cell_size_m: 0.25}
wind:
  mean_speed_mps: 3
  toward_deg: 90
  gusts: [{start_s: 100, duration_s: 2, peak_mps: 8, toward_deg: 90}]
clutter:
  trees: [{base_m: [10, -20, 0], height_m: 12}]
  structures: [{min_m: [0, 0, 0], max_m: [1, 1, 1]}]
sim: {physics_rate_hz: 400, seed: 9}
planning: {nominal_speed_mps: 0.5, solver: exact}
)");
  EXPECT_DOUBLE_EQ(s.loop.control_rate_hz, 5.0);
  EXPECT_DOUBLE_EQ(s.loop.time_limit_factor, 1.5);
  EXPECT_EQ(s.simulator.vehicle.preset, "iris");
  EXPECT_DOUBLE_EQ(s.simulator.vehicle.mass_kg, 1.7);
  EXPECT_DOUBLE_EQ(s.simulator.vehicle.radius_m, 0.35);  // from the preset
  EXPECT_DOUBLE_EQ(s.simulator.vehicle.velocity_d_lowpass_hz, 10.0);
  EXPECT_DOUBLE_EQ(s.simulator.horizontal.rotation_rate_hz, 5.0);
  EXPECT_DOUBLE_EQ(s.simulator.horizontal.mount_position_m.z(), 0.2);
  EXPECT_DOUBLE_EQ(s.simulator.vertical.noise_sigma_m, 0.02);
  EXPECT_DOUBLE_EQ(s.simulator.vertical.mount_roll_deg, 90.0);  // untouched default
  EXPECT_EQ(s.simulator.camera.gimbal, sim::GimbalMode::Up);
  EXPECT_EQ(s.simulator.camera.width_px, 1920);
  ASSERT_EQ(s.simulator.wind.gusts.size(), 1u);
  EXPECT_DOUBLE_EQ(s.simulator.wind.gusts[0].peak_mps, 8.0);
  ASSERT_EQ(s.clutter.trees.size(), 1u);
  EXPECT_DOUBLE_EQ(s.clutter.trees[0].base_m.y(), -20.0);
  ASSERT_EQ(s.clutter.structures.size(), 1u);
  EXPECT_DOUBLE_EQ(s.simulator.sim.physics_rate_hz, 400.0);
  EXPECT_EQ(s.simulator.sim.seed, 9u);
}

TEST(MissionSettings, ErrorsPointAtTheLineAndField) {
  EXPECT_EQ(errorOf("mission:\n  control_rate: 5\n").rfind("m.yaml:2:3: ", 0), 0u)
      << errorOf("mission:\n  control_rate: 5\n");
  EXPECT_NE(errorOf("mission:\n  control_rate: 5\n").find("control_rate_hz"), std::string::npos);
  EXPECT_NE(errorOf("vehicel: {}\n").find("vehicle"), std::string::npos);  // did you mean
  const std::string range = errorOf("wind:\n  mean_speed_mps: 400\n");
  EXPECT_EQ(range.rfind("m.yaml:2:", 0), 0u) << range;
  EXPECT_NE(range.find("mean_speed_mps"), std::string::npos);
  EXPECT_NE(errorOf("sim: {physics_rate_hz: .nan}\n").find("physics_rate_hz"), std::string::npos);
  EXPECT_NE(errorOf("vehicle: {preset: cessna}\n").find("s900"), std::string::npos);
  EXPECT_NE(errorOf("lidars:\n  horizontal: {range_min_m: 5, range_max_m: 1}\n")
                .find("range_max_m"),
            std::string::npos);
  EXPECT_NE(errorOf("lidars: {horizontal: {mount_position_m: [0, 0]}}\n")
                .find("mount_position_m"),
            std::string::npos);
  EXPECT_NE(errorOf("wind: [1, 2]\n"), "");
  EXPECT_NE(errorOf("clutter: {trees: [{height_m: 5, crown_height_m: 9}]}\n")
                .find("crown_height_m"),
            std::string::npos);
  EXPECT_NE(errorOf("mission: {control_rate_hz: fast}\n").find("control_rate_hz"),
            std::string::npos);
  EXPECT_NE(errorOf("planning: {solver: magic}\n").find("solver"), std::string::npos);
  EXPECT_NE(errorOf("control: {standoff_m: 30}\n").find("m.yaml:1:23: control.standoff_m"),
            std::string::npos)
      << errorOf("control: {standoff_m: 30}\n");
  EXPECT_NE(errorOf("mission: {a: [\n"), "");  // syntax
  EXPECT_NE(errorOf("# nothing\n"), "");        // empty
}

TEST(MissionSettings, MissingOrHugeFilesAreErrors) {
  EXPECT_THROW(loadMissionSettings("/nonexistent/mission.yaml"), InputError);
  EXPECT_THROW(loadMissionSettings(BI_SOURCE_DIR), InputError);  // a directory
}

TEST(MissionSettings, TheExampleMissionFilesLoad) {
  const std::filesystem::path dir = std::filesystem::path(BI_SOURCE_DIR) / "examples/missions";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    EXPECT_NO_THROW(loadMissionSettings(entry.path().string())) << entry.path();
  }
  EXPECT_GE(files, 2);
}

}  // namespace
}  // namespace bi::mission
