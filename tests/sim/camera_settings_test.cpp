// The mission file's `camera:` section (mission's readCamera): the gimbal mode and its limits,
// with errors at their line. Here beside the gimbal it configures.

#include <gtest/gtest.h>

#include <string>

#include "core/yaml_reader.hpp"
#include "mission/sim_sections.hpp"

namespace bi::mission {
namespace {

// The camera settings the `camera:` section of a mission file `text` gives.
sim::CameraConfig readCameraText(const std::string& text) {
  const auto root = yaml::MapReader::root(yaml::parseText(text, "m.yaml"), "m.yaml");
  sim::CameraConfig config;
  readCamera(root.map("camera"), config);
  return config;
}

// `text` is refused with an InputError at `line` whose message contains `words`.
void expectRefusedAt(const std::string& text, int line, const std::string& words) {
  try {
    readCameraText(text);
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "m.yaml");
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(CameraSettings, TheGimbalIsCommandedByDefaultWithTheInspectionGimbalsLimits) {
  const auto camera = readCameraText("camera: {cell_size_m: 0.25}\n");
  EXPECT_EQ(camera.gimbal, sim::GimbalMode::Commanded);
  EXPECT_DOUBLE_EQ(camera.gimbal_pitch_min_deg, -90.0);
  EXPECT_DOUBLE_EQ(camera.gimbal_pitch_max_deg, 90.0);
  EXPECT_DOUBLE_EQ(camera.gimbal_yaw_max_deg, 180.0);
  EXPECT_DOUBLE_EQ(camera.gimbal_rate_deg_s, 90.0);
}

TEST(CameraSettings, ReadsTheModeAndEveryGimbalField) {
  const auto camera = readCameraText(R"(
camera:
  gimbal: commanded
  gimbal_pitch_min_deg: -45
  gimbal_pitch_max_deg: 30
  gimbal_yaw_max_deg: 90
  gimbal_rate_deg_s: 40
)");
  EXPECT_EQ(camera.gimbal, sim::GimbalMode::Commanded);
  EXPECT_DOUBLE_EQ(camera.gimbal_pitch_min_deg, -45.0);
  EXPECT_DOUBLE_EQ(camera.gimbal_pitch_max_deg, 30.0);
  EXPECT_DOUBLE_EQ(camera.gimbal_yaw_max_deg, 90.0);
  EXPECT_DOUBLE_EQ(camera.gimbal_rate_deg_s, 40.0);
  EXPECT_EQ(readCameraText("camera: {gimbal: forward}\n").gimbal, sim::GimbalMode::Forward);
  EXPECT_EQ(readCameraText("camera: {gimbal: up}\n").gimbal, sim::GimbalMode::Up);
  EXPECT_EQ(readCameraText("camera: {gimbal: down}\n").gimbal, sim::GimbalMode::Down);
}

TEST(CameraSettings, GimbalErrorsPointAtTheirLineAndField) {
  expectRefusedAt("camera:\n  cell_size_m: 0.5\n  gimbal: sideways\n", 3, "commanded");
  expectRefusedAt("camera:\n  gimbal_pitch_max_deg: 120\n", 2, "gimbal_pitch_max_deg");
  expectRefusedAt("camera:\n  gimbal: commanded\n  gimbal_rate_deg_s: .nan\n", 3,
                  "gimbal_rate_deg_s");
  expectRefusedAt("camera:\n  gimbal_yaw_max_deg: -5\n", 2, "gimbal_yaw_max_deg");
  expectRefusedAt("camera:\n  gimbal_rate_deg_s: 0.5\n", 2, "gimbal_rate_deg_s");
  // Crossed limits: at the maximum's line, both named.
  expectRefusedAt(
      "camera:\n  gimbal_pitch_min_deg: 30\n  width_px: 1920\n  gimbal_pitch_max_deg: 10\n", 4,
      "camera.gimbal_pitch_max_deg = 10 is below camera.gimbal_pitch_min_deg = 30");
  expectRefusedAt("camera:\n  gimbal_rate_deg: 40\n", 2, "gimbal_rate_deg_s");  // did you mean
}

}  // namespace
}  // namespace bi::mission
