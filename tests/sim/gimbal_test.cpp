// The commanded camera gimbal: its frames, its mechanics (limits, slew rate, bad commands) and
// what it lets the camera see; the fixed modes unchanged.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "sim/camera.hpp"
#include "sim/simulator.hpp"
#include "test_world.hpp"

namespace bi::sim {
namespace {

using geometry::degToRad;
using geometry::Vec3;

GimbalState pointing(double pitch_deg, double yaw_deg) {
  return {degToRad(pitch_deg), degToRad(yaw_deg)};
}

msg::GimbalCommand command(double pitch_deg, double yaw_deg) {
  msg::GimbalCommand c;
  c.pitch_rad = degToRad(pitch_deg);
  c.yaw_rad = degToRad(yaw_deg);
  return c;
}

bool sameBits(const Vec3& a, const Vec3& b) {
  return a.x() == b.x() && a.y() == b.y() && a.z() == b.z() &&
         std::signbit(a.x()) == std::signbit(b.x()) &&
         std::signbit(a.y()) == std::signbit(b.y()) && std::signbit(a.z()) == std::signbit(b.z());
}

bool sameFrame(const CameraFrame& a, const CameraFrame& b) {
  return sameBits(a.position, b.position) && sameBits(a.forward, b.forward) &&
         sameBits(a.right, b.right) && sameBits(a.down, b.down);
}

TEST(GimbalFrame, EveryPointingIsOrthonormalRightHandedAndLevel) {
  // Bodies rolled and pitched as in a gust: the gimbal holds the camera regardless.
  const std::vector<geometry::Isometry3> bodies = {
      geometry::poseFromYaw({1, 2, 3}, 0.0),
      geometry::poseFromYawPitchRoll({-4, 0, 10}, 2.5, 0.3, -0.2),
      geometry::poseFromYawPitchRoll({0, 7, 1}, -1.2, -0.4, 0.35),
  };
  int checked = 0;
  for (const auto& body : bodies) {
    const double body_yaw = std::atan2(body.linear()(1, 0), body.linear()(0, 0));
    for (const double pitch : {-90.0, -60.0, -20.0, 0.0, 15.0, 45.0, 89.0, 90.0}) {
      for (const double yaw : {-180.0, -90.0, -30.0, 0.0, 45.0, 90.0, 170.0, 180.0}) {
        const auto f = cameraFrame(CameraConfig{}, body, pointing(pitch, yaw));
        SCOPED_TRACE("pitch " + std::to_string(pitch) + " yaw " + std::to_string(yaw));
        EXPECT_NEAR(f.forward.norm(), 1.0, 1e-12);
        EXPECT_NEAR(f.right.norm(), 1.0, 1e-12);
        EXPECT_NEAR(f.down.norm(), 1.0, 1e-12);
        EXPECT_NEAR(f.forward.dot(f.right), 0.0, 1e-12);
        EXPECT_NEAR(f.forward.dot(f.down), 0.0, 1e-12);
        EXPECT_NEAR(f.right.dot(f.down), 0.0, 1e-12);
        // Image x, image y, optical axis: a right-handed camera frame.
        EXPECT_NEAR((f.right.cross(f.down) - f.forward).norm(), 0.0, 1e-12);
        EXPECT_EQ(f.right.z(), 0.0);  // level in roll
        EXPECT_NEAR(std::asin(f.forward.z()), degToRad(pitch), 1e-7);
        // The image's right axis is the heading h = body yaw + gimbal yaw turned 90° clockwise,
        // also straight up or down, where it alone says how the image lies.
        const double h = body_yaw + degToRad(yaw);
        EXPECT_NEAR((f.right - Vec3(std::sin(h), -std::cos(h), 0.0)).norm(), 0.0, 1e-12);
        if (std::abs(pitch) < 89.5) {
          EXPECT_NEAR(geometry::wrapAngle(std::atan2(f.forward.y(), f.forward.x()) - h), 0.0,
                      1e-12);
        }
        EXPECT_TRUE(sameBits(f.position, body * CameraConfig{}.mount_position_m));
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 3 * 8 * 8);
}

TEST(GimbalFrame, LookingUpWithYaw90TheWideImageAxisLiesAlongTheBody) {
  // The soffit routine: the drone faces across the bridge and the camera's 85.8° axis must
  // span the soffit's width, i.e. lie along the body's x axis.
  const auto body = geometry::poseFromYaw({0, 0, 10}, 0.7);
  const Vec3 body_x = body.linear().col(0);
  const auto f = cameraFrame(CameraConfig{}, body, pointing(90, 90));
  EXPECT_NEAR((f.right - body_x).norm(), 0.0, 1e-12);
  EXPECT_NEAR((f.forward - Vec3::UnitZ()).norm(), 0.0, 1e-12);
  const auto ahead = cameraFrame(CameraConfig{}, body, pointing(90, 0));
  EXPECT_NEAR(ahead.right.dot(body_x), 0.0, 1e-12);  // without the yaw: along the heading's normal
}

TEST(GimbalFrame, FixedModesAreBitIdenticalToTheirFormulaAndIgnoreTheGimbal) {
  // The frames before the gimbal was commanded, written out: heading from the body's yaw,
  // right its clockwise normal, down = forward × right.
  const auto expected = [](GimbalMode mode, const geometry::Isometry3& body) {
    const double yaw = std::atan2(body.linear()(1, 0), body.linear()(0, 0));
    CameraFrame f;
    f.position = body * CameraConfig{}.mount_position_m;
    f.right = Vec3(std::sin(yaw), -std::cos(yaw), 0.0);
    f.forward = mode == GimbalMode::Up     ? Vec3::UnitZ()
                : mode == GimbalMode::Down ? Vec3(-Vec3::UnitZ())
                                           : Vec3(std::cos(yaw), std::sin(yaw), 0.0);
    f.down = f.forward.cross(f.right);
    return f;
  };
  for (const GimbalMode mode : {GimbalMode::Forward, GimbalMode::Up, GimbalMode::Down}) {
    CameraConfig config;
    config.gimbal = mode;
    for (const double yaw : {-3.0, -1.0, 0.0, 0.4, 2.9}) {
      const auto body = geometry::poseFromYawPitchRoll({3, -1, 8}, yaw, 0.2, -0.1);
      EXPECT_TRUE(sameFrame(cameraFrame(config, body), expected(mode, body)));
      EXPECT_TRUE(sameFrame(cameraFrame(config, body, pointing(30, 60)), expected(mode, body)));
    }
  }
  // Commanded at rest is the forward camera to the bit: missions that never command it
  // cover exactly what they covered with the old fixed default.
  CameraConfig forward;
  forward.gimbal = GimbalMode::Forward;
  for (const double yaw : {-2.0, 0.0, 1.3}) {
    const auto body = geometry::poseFromYaw({0, 0, 5}, yaw);
    EXPECT_TRUE(sameFrame(cameraFrame(CameraConfig{}, body, GimbalState{}),
                          cameraFrame(forward, body)));
  }
}

TEST(GimbalCoverage, ASoffitOverheadNeedsTheCameraPitchedUp) {
  // Soffit 4 m above the camera (at z = 10).
  const World world(test::slabSolids(-2, 2, -2, 2, 14));
  const auto surfaces = test::soffitFace(-2, 2, -2, 2, 14);
  const auto body = geometry::poseFromYaw({-0.15, 0, 10.1}, 0.3);
  const auto covered = [&](const GimbalState& gimbal) {
    CameraCoverage camera(CameraConfig{}, surfaces);
    camera.capture(world, body, gimbal);
    return camera.coverage().at(0).coverage_pct;
  };
  EXPECT_EQ(covered(pointing(0, 0)), 0.0);
  EXPECT_EQ(covered(pointing(-90, 0)), 0.0);
  EXPECT_GT(covered(pointing(90, 0)), 90.0);
  EXPECT_GT(covered(pointing(80, 135)), 0.0);  // nearly up, turned: still sees it
  // A non-finite gimbal state (never produced by Gimbal) images nothing rather than garbage.
  EXPECT_EQ(covered({std::numeric_limits<double>::quiet_NaN(), 0.0}), 0.0);
}

TEST(GimbalCoverage, Yaw90SweepsTheSoffitsFullWidthUnderACrossBridgeHeading) {
  // A soffit 6 m wide across the bridge (x: 12 cell columns) and 24 m along it (y: 48 rows),
  // 2.98 m above the camera (to the lifted cell centres); the drone faces +x and takes frames
  // every 0.5 m from y = −10 to 10. Only the field of view limits here. Looking up with yaw 0
  // the narrow image axis (55.2°: ±1.56 m) lies across: 6 columns, and the wide one (85.8°:
  // ±2.77 m) along: all 48 rows. With yaw 90 the wide axis lies across: all 12 columns, and
  // rows to 11.56 m either side: 46.
  CameraConfig config;
  config.max_gsd_mm = 100.0;
  config.max_incidence_deg = 80.0;
  const World world(test::slabSolids(-3, 3, -12, 12, 13));
  const auto surfaces = test::soffitFace(-3, 3, -12, 12, 13);
  const auto sweep = [&](double yaw_deg) {
    CameraCoverage camera(config, surfaces);
    for (int k = -20; k <= 20; ++k) {
      camera.capture(world, geometry::poseFromYaw({-0.15, 0.5 * k, 10.1}, 0.0),
                     pointing(90, yaw_deg));
    }
    return camera.coverage().at(0).covered;
  };
  EXPECT_EQ(sweep(0), 48u * 6u);
  EXPECT_EQ(sweep(90), 46u * 12u);
  EXPECT_EQ(sweep(-90), 46u * 12u);
}

SimulatorConfig calmConfig() {
  SimulatorConfig config;
  config.vehicle = test::perfectEstimate(config.vehicle);
  return config;
}

// A hover under the soffit, camera 4 m below it.
Simulator soffitSim(const SimulatorConfig& config) {
  return Simulator(test::makeWorld(test::slabSolids(-2, 2, -2, 2, 14)),
                   test::soffitFace(-2, 2, -2, 2, 14), config, {{-0.15, 0, 10.1}, 0.0});
}

// The same, with a wall face 5 m ahead for the forward camera to see as well.
Simulator soffitAndWallSim(const SimulatorConfig& config) {
  auto solids = test::slabSolids(-2, 2, -2, 2, 14);
  solids.parts.push_back({bridge::SolidKind::Girder, "wall"});
  geometry::appendBox(solids.mesh, {5, -10, 5}, {6, 10, 15}, 1);
  auto surfaces = test::soffitFace(-2, 2, -2, 2, 14);
  surfaces.surfaces.push_back(test::wallFace(5, -10, 10, 5, 15).surfaces.at(0));
  return Simulator(test::makeWorld(std::move(solids)), surfaces, config,
                   {{-0.15, 0, 10.1}, 0.0});
}

TEST(GimbalMechanics, SlewsAtTheRateOnEachAxisAndSettlesOnTheSetPoint) {
  Simulator sim = soffitSim(calmConfig());
  EXPECT_EQ(sim.gimbalState().pitch_rad, 0.0);  // starts forward
  EXPECT_EQ(sim.gimbalState().yaw_rad, 0.0);
  sim.setGimbal(command(90, -45));
  const double rate = degToRad(90.0);
  double previous_pitch = 0.0;
  double previous_yaw = 0.0;
  for (int k = 1; k <= 600; ++k) {
    sim.step();
    const double t = sim.time();
    const GimbalState& g = sim.gimbalState();
    // Never faster than the rate, over the whole run or a single step.
    ASSERT_LE(std::abs(g.pitch_rad), rate * t * (1 + 1e-12));
    ASSERT_LE(std::abs(g.pitch_rad - previous_pitch), rate * sim.stepSize() * (1 + 1e-12));
    ASSERT_LE(std::abs(g.yaw_rad - previous_yaw), rate * sim.stepSize() * (1 + 1e-12));
    // ... and exactly at it while on the way (no lag model: a rate-limited servo).
    ASSERT_NEAR(g.pitch_rad, std::min(rate * t, degToRad(90.0)), 1e-12);
    ASSERT_NEAR(g.yaw_rad, -std::min(rate * t, degToRad(45.0)), 1e-12);
    previous_pitch = g.pitch_rad;
    previous_yaw = g.yaw_rad;
  }
  // 1.2 s at 90°/s: both axes there, exactly on the (clamped) set point.
  EXPECT_EQ(sim.gimbalState().pitch_rad, degToRad(90.0));
  EXPECT_EQ(sim.gimbalState().yaw_rad, degToRad(-45.0));

  SimulatorConfig slow = calmConfig();
  slow.camera.gimbal_rate_deg_s = 10.0;
  Simulator lazy = soffitSim(slow);
  lazy.setGimbal(command(-60, 0));
  lazy.advanceTo(2.0);
  EXPECT_NEAR(lazy.gimbalState().pitch_rad, degToRad(-20.0), 1e-9);
}

TEST(GimbalMechanics, CommandsAreClampedToTheLimitsAndYawIsWrappedFirst) {
  SimulatorConfig config = calmConfig();
  config.camera.gimbal_pitch_min_deg = -30.0;
  config.camera.gimbal_pitch_max_deg = 60.0;
  config.camera.gimbal_yaw_max_deg = 45.0;
  Gimbal gimbal(config.camera);
  const auto settle = [&](const msg::GimbalCommand& c) {
    gimbal.command(c);
    for (int k = 0; k < 400; ++k) gimbal.step(0.01);
    return gimbal.state();
  };
  GimbalState s = settle(command(90, 90));
  EXPECT_DOUBLE_EQ(s.pitch_rad, degToRad(60.0));
  EXPECT_DOUBLE_EQ(s.yaw_rad, degToRad(45.0));
  s = settle(command(-90, -170));
  EXPECT_DOUBLE_EQ(s.pitch_rad, degToRad(-30.0));
  EXPECT_DOUBLE_EQ(s.yaw_rad, degToRad(-45.0));
  s = settle(command(10, 350));  // 350° is 10° clockwise
  EXPECT_DOUBLE_EQ(s.pitch_rad, degToRad(10.0));
  EXPECT_NEAR(s.yaw_rad, degToRad(-10.0), 1e-12);
  s = settle(command(0, 3600 + 20));
  EXPECT_NEAR(s.yaw_rad, degToRad(20.0), 1e-9);
  EXPECT_NEAR(gimbal.setPoint().yaw_rad, degToRad(20.0), 1e-9);

  // Stops, not a slip ring: from +170° to −170° the yaw turns back through 0, the long way.
  Gimbal turning{CameraConfig{}};
  turning.command(command(0, 170));
  for (int k = 0; k < 200; ++k) turning.step(0.01);
  EXPECT_NEAR(turning.state().yaw_rad, degToRad(170.0), 1e-12);
  turning.command(command(0, -170));
  turning.step(0.5);
  EXPECT_NEAR(turning.state().yaw_rad, degToRad(125.0), 1e-12);
  turning.step(2.0);
  EXPECT_NEAR(turning.state().yaw_rad, degToRad(-55.0), 1e-12);

  // Limits that exclude forward: the gimbal rests at the nearest.
  CameraConfig up_only;
  up_only.gimbal_pitch_min_deg = 20.0;
  EXPECT_DOUBLE_EQ(Gimbal(up_only).state().pitch_rad, degToRad(20.0));
}

TEST(GimbalMechanics, NonFiniteCommandsAreIgnoredAndTheLastSetPointStands) {
  Gimbal gimbal{CameraConfig{}};
  gimbal.command(command(45, 30));
  gimbal.step(0.1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& [pitch, yaw] : std::vector<std::pair<double, double>>{
           {nan, 0.0}, {0.0, nan}, {inf, 0.0}, {0.0, -inf}, {nan, nan}}) {
    msg::GimbalCommand bad;
    bad.pitch_rad = pitch;
    bad.yaw_rad = yaw;
    gimbal.command(bad);
    EXPECT_DOUBLE_EQ(gimbal.setPoint().pitch_rad, degToRad(45.0));
    EXPECT_DOUBLE_EQ(gimbal.setPoint().yaw_rad, degToRad(30.0));
  }
  gimbal.step(nan);  // a bad step neither moves nor poisons it
  gimbal.step(-1.0);
  EXPECT_NEAR(gimbal.state().pitch_rad, degToRad(9.0), 1e-12);
  for (int k = 0; k < 100; ++k) gimbal.step(0.01);
  EXPECT_DOUBLE_EQ(gimbal.state().pitch_rad, degToRad(45.0));
  EXPECT_DOUBLE_EQ(gimbal.state().yaw_rad, degToRad(30.0));
  EXPECT_TRUE(std::isfinite(gimbal.state().pitch_rad) && std::isfinite(gimbal.state().yaw_rad));
}

TEST(GimbalMechanics, FixedModesHoldTheirAnglesAndIgnoreCommands) {
  for (const auto& [mode, pitch] : std::vector<std::pair<GimbalMode, double>>{
           {GimbalMode::Forward, 0.0}, {GimbalMode::Up, 90.0}, {GimbalMode::Down, -90.0}}) {
    SimulatorConfig config = calmConfig();
    config.camera.gimbal = mode;
    Simulator sim = soffitSim(config);
    sim.setGimbal(command(-45, 90));
    sim.advanceTo(2.0);
    EXPECT_NEAR(sim.gimbalState().pitch_rad, degToRad(pitch), 1e-15);
    EXPECT_EQ(sim.gimbalState().yaw_rad, 0.0);
  }
}

TEST(GimbalMechanics, TheSimulatorsCameraLooksWhereTheGimbalPoints) {
  // Hovering under the soffit: forward sees none of it; commanded up, it is covered once the
  // gimbal has come round (1 s at 90°/s).
  Simulator sim = soffitSim(calmConfig());
  sim.advanceTo(2.0);
  EXPECT_EQ(sim.coverage().at(0).covered, 0u);
  sim.setGimbal(command(90, 0));
  sim.advanceTo(2.5);  // half way: 45°, the soffit is still outside the 55° vertical view
  EXPECT_EQ(sim.coverage().at(0).covered, 0u);
  sim.advanceTo(4.0);
  EXPECT_GT(sim.coverage().at(0).coverage_pct, 90.0);
}

// Everything the simulator shows of the camera over a flight under the soffit and along it, in
// one log; with `point` the gimbal is commanded every 0.1 s.
std::vector<double> cameraLog(std::uint64_t seed, GimbalMode mode, bool point) {
  SimulatorConfig config;
  config.sim.seed = seed;
  config.wind.mean_speed_mps = 3.0;
  config.camera.gimbal = mode;
  Simulator sim = soffitAndWallSim(config);
  std::vector<double> log;
  for (int k = 1; k <= 40; ++k) {
    msg::VelocityCommand velocity;
    velocity.stamp_s = sim.time();
    velocity.linear_body = Vec3(0.0, 0.3, 0.0);
    velocity.yaw_rate = 0.1;
    sim.setCommand(velocity);
    if (point) sim.setGimbal(command(20.0 * std::sin(0.3 * k) + 60.0, 30.0 * std::cos(0.2 * k)));
    sim.advanceTo(0.1 * k);
    log.insert(log.end(), {sim.gimbalState().pitch_rad, sim.gimbalState().yaw_rad,
                           static_cast<double>(sim.camera().totalCovered()),
                           static_cast<double>(sim.camera().rayCasts()),
                           sim.truth().position.y()});
  }
  return log;
}

TEST(GimbalMechanics, TheSameSeedAndCommandsGiveTheSameGimbalAndCoverage) {
  const auto a = cameraLog(5, GimbalMode::Commanded, true);
  const auto b = cameraLog(5, GimbalMode::Commanded, true);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << i;
  EXPECT_GT(a[a.size() - 3], 0.0);  // it did see the soffit
}

TEST(GimbalMechanics, NeverCommandedItFliesTheFixedForwardCameraToTheBit) {
  // The default changed from forward to commanded: a mission that does not point the gimbal
  // must cover, cast and fly exactly as before.
  const auto before = cameraLog(9, GimbalMode::Forward, false);
  const auto now = cameraLog(9, GimbalMode::Commanded, false);
  ASSERT_EQ(before.size(), now.size());
  for (std::size_t i = 0; i < now.size(); ++i) {
    EXPECT_EQ(std::memcmp(&before[i], &now[i], sizeof(double)), 0) << i;
  }
  EXPECT_GT(now[now.size() - 2], 0.0);  // the camera did cast rays at something
  // ... and commanding it changes what it sees.
  EXPECT_NE(cameraLog(9, GimbalMode::Commanded, true)[now.size() - 3], now[now.size() - 3]);
}

TEST(GimbalConfig, LimitsAndRateAreValidatedWithTheFieldNamed) {
  const auto errorOf = [](const CameraConfig& config) -> std::string {
    try {
      validate(config);
    } catch (const InputError& e) {
      return e.field() + ": " + e.message();
    }
    return "";
  };
  EXPECT_EQ(errorOf(CameraConfig{}), "");
  CameraConfig c;
  c.gimbal_pitch_min_deg = -120.0;
  EXPECT_EQ(errorOf(c), "camera.gimbal_pitch_min_deg: camera.gimbal_pitch_min_deg = -120 is "
                        "outside [-90, 90]");
  c = {};
  c.gimbal_pitch_min_deg = 30.0;
  c.gimbal_pitch_max_deg = 10.0;
  EXPECT_EQ(errorOf(c), "camera.gimbal_pitch_max_deg: camera.gimbal_pitch_max_deg = 10 is below "
                        "camera.gimbal_pitch_min_deg = 30");
  c = {};
  c.gimbal_yaw_max_deg = 270.0;
  EXPECT_NE(errorOf(c).find("camera.gimbal_yaw_max_deg"), std::string::npos);
  c = {};
  c.gimbal_rate_deg_s = 0.0;
  EXPECT_NE(errorOf(c).find("camera.gimbal_rate_deg_s = 0 is outside [1, 3600]"),
            std::string::npos);
  c = {};
  c.gimbal_rate_deg_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(errorOf(c).find("camera.gimbal_rate_deg_s"), std::string::npos);
  c = {};
  c.gimbal_pitch_max_deg = std::numeric_limits<double>::infinity();
  EXPECT_NE(errorOf(c).find("camera.gimbal_pitch_max_deg"), std::string::npos);
  // The gimbal itself refuses a config its clamps could not honour.
  c = {};
  c.gimbal_pitch_min_deg = 30.0;
  c.gimbal_pitch_max_deg = 10.0;
  EXPECT_THROW(Gimbal{c}, InputError);
}

}  // namespace
}  // namespace bi::sim
