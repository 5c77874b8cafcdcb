// The autonomy's configuration for a mission: perception sized from the bridge, the ground cue
// and sweep height from the bridge, and the mission file's control/supervisor/perception
// sections on top, with line-accurate errors.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "bridge/load.hpp"
#include "mission/settings.hpp"
#include "settings_error.hpp"
#ifdef BI_HAVE_SUPERVISOR
#include "mission/autonomy_setup.hpp"

namespace bi::mission {
namespace {

using perception::SurfaceKind;

bridge::Model example(const std::string& name) {
  return *bridge::loadBridge(std::string(BI_SOURCE_DIR) + "/examples/" + name).model;
}

std::string errorOf(const std::string& text) { return test::settingsErrorOf(text); }

TEST(PerceptionSetup, ColumnsAndWebOfThePaperBridgeFitTheirExpectations) {
  const auto config = perceptionConfigFor(example("paper-five-span.yaml"));
  const auto& column = config.expectation(SurfaceKind::kColumn);
  // 3 m columns: perception's default 1.5–2.5 m would never recognise them.
  EXPECT_LT(column.min_extent_m, 3.0);
  EXPECT_GT(column.max_extent_m, 3.0);
  EXPECT_GT(column.min_extent_m, 2.0);
  EXPECT_LT(column.max_extent_m, 4.0);
  // The 4 m web, flush deck: web plus deck edge, 4 m.
  const auto& girder = config.expectation(SurfaceKind::kGirder);
  EXPECT_LT(girder.min_extent_m, 4.0);
  EXPECT_GT(girder.max_extent_m, 4.0);
  EXPECT_GT(girder.min_extent_m, 3.0);
  // A column top is told from the girder by a horizontal line longer than any column.
  EXPECT_GT(config.cues.girder_min_length_m, 2.0 * 3.0);
  EXPECT_TRUE(perception::checkConfig(config).empty()) << perception::checkConfig(config);
}

TEST(PerceptionSetup, HaunchedInclinedGirderSpansItsShallowestToDeepestWeb) {
  const auto model = example("vtti-smart-road.yaml");
  const auto config = perceptionConfigFor(model);
  const auto& girder = config.expectation(SurfaceKind::kGirder);
  // 3.5 m mid-span to 7.5 m over the columns, minus the deck slab (the deck overhangs), along
  // webs leaning 10°.
  const double slope = std::cos(model.girder.web_inclination_rad);
  EXPECT_LT(girder.min_extent_m, (3.5 - 0.3) / slope);
  EXPECT_GT(girder.max_extent_m, (7.5 - 0.3) / slope);
  EXPECT_LT(girder.max_extent_m, 7.5 / slope + 2.0 + PerceptionTolerance{}.girder_below_m);
  const auto& column = config.expectation(SurfaceKind::kColumn);
  EXPECT_LT(column.min_extent_m, 4.0);
  EXPECT_GT(column.max_extent_m, 4.0);
  EXPECT_GE(config.expectation(SurfaceKind::kTop).max_extent_m, 14.0);
  EXPECT_TRUE(perception::checkConfig(config).empty());
}

TEST(AutonomySetup, FollowsTheBridgeThenTheMissionFile) {
  const auto model = example("paper-five-span.yaml");
  const MissionSettings defaults = parseMissionSettings("mission: {}\n", "m.yaml");
  const AutonomySetup fromBridge = autonomySetup(defaults, &model);
  EXPECT_NEAR(fromBridge.supervisor.column_foot_height_m,
              model.inspection.column_foot_clearance_m, 0.5);
  EXPECT_GT(fromBridge.supervisor.column_foot_height_m,
            fromBridge.supervisor.min_clearance_m + fromBridge.supervisor.clearance_margin_m);
  EXPECT_DOUBLE_EQ(fromBridge.supervisor.control.girder_below_top_m,
                   model.inspection.sweep_below_top_m);
  EXPECT_TRUE(fromBridge.supervisor.land_at_end);

  const MissionSettings settings = parseMissionSettings(R"(
control:
  standoff: {kp: 0.8, derivative_tau_s: 0.2}
  nominal_speed_mps: 0.8
  max_yaw_rate_deg_s: 20
supervisor:
  lost_timeout_s: 15
  settle_steps: 4
  dead_reckoning: own_commands
  land_at_end: false
perception:
  extent_tolerance: 0.1
  extent_tolerance_min_m: 0.3
  column: {max_standoff_m: 9}
  cues: {girder_min_length_m: 9}
)",
                                                        "m.yaml");
  const AutonomySetup s = autonomySetup(settings, &model);
  EXPECT_DOUBLE_EQ(s.supervisor.control.standoff.kp, 0.8);
  EXPECT_DOUBLE_EQ(s.supervisor.control.standoff.derivative_tau_s, 0.2);
  EXPECT_DOUBLE_EQ(s.supervisor.control.standoff.ki, 0.05);  // untouched default
  EXPECT_DOUBLE_EQ(s.supervisor.control.nominal_speed_mps, 0.8);
  EXPECT_NEAR(s.supervisor.control.max_yaw_rate_rad_s, geometry::degToRad(20.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.supervisor.lost_timeout_s, 15.0);
  EXPECT_EQ(s.supervisor.settle_steps, 4);
  EXPECT_EQ(s.supervisor.dead_reckoning, autonomy::DeadReckoning::kOwnCommands);
  EXPECT_FALSE(s.supervisor.land_at_end);
  const auto& column = s.perception.expectation(SurfaceKind::kColumn);
  EXPECT_NEAR(column.min_extent_m, 3.0 - 0.3, 1e-9);  // 10 % of 3 m is below the 0.3 m floor
  EXPECT_NEAR(column.max_extent_m, 3.0 + 0.3, 1e-9);
  EXPECT_DOUBLE_EQ(column.max_standoff_m, 9.0);
  EXPECT_DOUBLE_EQ(s.perception.cues.girder_min_length_m, 9.0);
}

TEST(AutonomySetup, TheCameraAimIsSetInDegrees) {
  const MissionSettings settings = parseMissionSettings(
      "supervisor:\n  camera_vertical_fov_deg: 40\n  web_aim_margin_deg: 2\n"
      "  web_aim_dwell_s: 3\n  web_aim_max_tilt_deg: 35\n",
      "m.yaml");
  const AutonomySetup s = autonomySetup(settings, nullptr);
  EXPECT_NEAR(s.supervisor.web_aim.vertical_fov_rad, geometry::degToRad(40.0), 1e-12);
  EXPECT_NEAR(s.supervisor.web_aim.margin_rad, geometry::degToRad(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.supervisor.web_aim.dwell_s, 3.0);
  EXPECT_NEAR(s.supervisor.web_aim.max_tilt_rad, geometry::degToRad(35.0), 1e-12);
  // Untouched, the defaults stand exactly.
  const AutonomySetup plain = autonomySetup(parseMissionSettings("supervisor: {}\n", "m.yaml"),
                                            nullptr);
  EXPECT_EQ(plain.supervisor.web_aim.vertical_fov_rad, autonomy::WebAimConfig{}.vertical_fov_rad);
  // A margin that leaves no frame is refused at the section, naming the field.
  const std::string margin =
      errorOf("supervisor:\n  camera_vertical_fov_deg: 20\n  web_aim_margin_deg: 10\n");
  EXPECT_NE(margin.find("web_aim_margin_deg"), std::string::npos) << margin;
  EXPECT_NE(errorOf("supervisor: {camera_vertical_fov_deg: 200}\n").find("camera_vertical_fov_deg"),
            std::string::npos);
}

TEST(AutonomySetup, TheHopOdometryIsSetFromTheFile) {
  const MissionSettings settings = parseMissionSettings(
      "supervisor:\n  hop_odometry: false\n  odometry_gate_m: 0.5\n"
      "  odometry_gate_angle_deg: 5\n  odometry_min_support: 20\n  odometry_forget_s: 4\n",
      "m.yaml");
  const AutonomySetup s = autonomySetup(settings, nullptr);
  EXPECT_FALSE(s.supervisor.odometry.enabled);
  EXPECT_DOUBLE_EQ(s.supervisor.odometry.gate_m, 0.5);
  EXPECT_NEAR(s.supervisor.odometry.gate_angle_rad, geometry::degToRad(5.0), 1e-12);
  EXPECT_EQ(s.supervisor.odometry.min_support, 20);
  EXPECT_DOUBLE_EQ(s.supervisor.odometry.forget_s, 4.0);
  // On unless the file says otherwise.
  EXPECT_TRUE(autonomySetup(parseMissionSettings("supervisor: {}\n", "m.yaml"), nullptr)
                  .supervisor.odometry.enabled);
  EXPECT_NE(errorOf("supervisor: {odometry_gate_m: 0}\n").find("odometry_gate_m"),
            std::string::npos);
  EXPECT_NE(errorOf("supervisor: {odometry_min_support: 1}\n").find("odometry_min_support"),
            std::string::npos);
}

TEST(AutonomySetup, TheSafetyLayerGetsTheVehicleTheLoopAndItsSection) {
  // The autonomy cannot read sim::VehicleConfig: the mission copies the figures across.
  const MissionSettings settings = parseMissionSettings(
      "mission: {control_rate_hz: 4}\n"
      "vehicle: {preset: iris, max_speed_down_mps: 0.8, tilt_max_deg: 30, horizontal_p: 2.5,\n"
      "          attitude_time_constant_s: 0.1, max_yaw_rate_deg_s: 40}\n"
      "safety: {min_clearance_m: 2.5, max_sink_mps: 0.6}\n",
      "m.yaml");
  const AutonomySetup s = autonomySetup(settings, nullptr);
  const autonomy::SafetyConfig& safety = s.supervisor.safety;
  const sim::VehicleConfig& v = settings.simulator.vehicle;
  EXPECT_EQ(safety.vehicle.max_speed_horizontal_mps, v.max_speed_horizontal_mps);
  EXPECT_EQ(safety.vehicle.max_speed_up_mps, v.max_speed_up_mps);
  EXPECT_EQ(safety.vehicle.max_speed_down_mps, 0.8);
  EXPECT_NEAR(safety.vehicle.max_yaw_rate_rad_s, geometry::degToRad(40.0), 1e-12);
  EXPECT_NEAR(safety.vehicle.tilt_max_rad, geometry::degToRad(30.0), 1e-12);
  EXPECT_EQ(safety.vehicle.max_thrust_to_weight, v.max_thrust_to_weight);
  EXPECT_EQ(safety.vehicle.horizontal_velocity_gain, 2.5);
  EXPECT_EQ(safety.vehicle.attitude_time_constant_s, 0.1);
  EXPECT_EQ(safety.control_period_s, 0.25);
  EXPECT_EQ(safety.min_clearance_m, 2.5);
  EXPECT_EQ(safety.max_sink_mps, 0.6);
  // Without a file: the default vehicle (the S900) and loop.
  static const MissionSettings kNoFile;
  const AutonomySetup plain = autonomySetup(kNoFile, nullptr);
  EXPECT_EQ(plain.supervisor.safety.vehicle.max_speed_down_mps,
            sim::VehicleConfig{}.max_speed_down_mps);
  EXPECT_EQ(plain.supervisor.safety.control_period_s, 0.5);
  const std::string typo = errorOf("safety:\n  min_clearence_m: 2\n");
  EXPECT_EQ(typo.rfind("m.yaml:2:3: ", 0), 0u) << typo;
  EXPECT_NE(typo.find("min_clearance_m"), std::string::npos) << typo;
  EXPECT_NE(errorOf("safety: {brake_fraction: 0}\n").find("brake_fraction"), std::string::npos);
}

TEST(AutonomySetup, BadSectionsNameTheLineAndField) {
  const std::string typo = errorOf("supervisor:\n  lost_timout_s: 5\n");
  EXPECT_EQ(typo.rfind("m.yaml:2:3: ", 0), 0u) << typo;
  EXPECT_NE(typo.find("lost_timeout_s"), std::string::npos) << typo;  // did you mean
  const std::string gain = errorOf("control:\n  edge:\n    kp: -1\n");
  EXPECT_EQ(gain.rfind("m.yaml:3:9: ", 0), 0u) << gain;
  EXPECT_NE(gain.find("control.edge.kp"), std::string::npos) << gain;
  // Cross-field checks fail at the section.
  const std::string speeds = errorOf("control:\n  nominal_speed_mps: 2\n  max_speed_mps: 1\n");
  EXPECT_EQ(speeds.rfind("m.yaml:2:3: ", 0), 0u) << speeds;
  EXPECT_NE(speeds.find("max_speed_mps"), std::string::npos) << speeds;
  const std::string extents = errorOf("perception:\n  column: {min_extent_m: 5, max_extent_m: 2}\n");
  EXPECT_NE(extents.find("m.yaml:2:"), std::string::npos) << extents;
  EXPECT_NE(extents.find("extent"), std::string::npos) << extents;
  EXPECT_NE(errorOf("supervisor: {settle_steps: 0}\n").find("settle_steps"), std::string::npos);
  EXPECT_NE(errorOf("supervisor: {min_clearance_m: .nan}\n").find("min_clearance_m"),
            std::string::npos);
  EXPECT_NE(errorOf("supervisor: {dead_reckoning: gps}\n").find("own_commands"),
            std::string::npos);
  EXPECT_NE(errorOf("perception: {girder: {angle_tolerance_deg: 90}}\n").find("angle_tolerance_deg"),
            std::string::npos);
  EXPECT_EQ(errorOf("control: {}\nsupervisor: {}\nperception: {}\n"), "");
}

}  // namespace
}  // namespace bi::mission
#endif  // BI_HAVE_SUPERVISOR
