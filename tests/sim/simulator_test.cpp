#include "sim/simulator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "sim/clutter.hpp"
#include "test_world.hpp"

namespace bi::sim {
namespace {

using geometry::Vec3;

SimulatorConfig turbulentConfig(std::uint64_t seed) {
  SimulatorConfig config;
  config.sim.seed = seed;
  config.wind.mean_speed_mps = 4.0;
  config.wind.toward_deg = 30.0;
  config.wind.random_gusts_per_min = 2.0;
  return config;
}

// A flight along a wall with commands at 10 Hz; everything the simulator exposes, in one log.
std::vector<double> flightLog(const SimulatorConfig& config) {
  const auto world = test::makeWorld(test::wallSolids(5.0, -30, 30, 0, 20));
  Simulator sim(world, test::wallFace(5.0, -30, 30, 0, 20), config, {{0.5, -10, 10}, 0.0});
  std::vector<double> log;
  for (int k = 1; k <= 50; ++k) {
    msg::VelocityCommand command;
    command.stamp_s = sim.time();
    command.linear_body = Vec3(0.3, 1.0, 0.1);  // mostly along the wall
    command.yaw_rate = 0.05;
    sim.setCommand(command);
    sim.advanceTo(0.1 * k);
    const auto& frame = sim.sensorFrame();
    const auto& t = sim.truth();
    log.insert(log.end(), {t.position.x(), t.position.y(), t.position.z(), t.roll, t.pitch,
                           t.yaw, t.wind.x(), frame.imu.roll, frame.velocity.velocity_body.x()});
    for (const float r : frame.horizontal.ranges) log.push_back(r);
    for (const float r : frame.vertical.ranges) log.push_back(r);
  }
  for (const auto& c : sim.coverage()) log.push_back(c.coverage_pct);
  log.push_back(sim.minClearance());
  return log;
}

bool bitIdentical(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(Simulator, TheSameSeedGivesBitIdenticalLogsAndAnotherSeedDoesNot) {
  const auto a = flightLog(turbulentConfig(17));
  const auto b = flightLog(turbulentConfig(17));
  const auto c = flightLog(turbulentConfig(18));
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(bitIdentical(a, b));
  EXPECT_FALSE(bitIdentical(a, c));
}

TEST(Simulator, ScansArriveAtTheirRateAndAreMarkedFreshOnce) {
  const auto world = test::makeWorld(test::wallSolids(5.0, -30, 30, 0, 20));
  SimulatorConfig config;
  config.vertical.rotation_rate_hz = 5.0;
  Simulator sim(world, test::wallFace(5.0, -30, 30, 0, 20), config, {{0.5, 0, 10}, 0.0});
  EXPECT_EQ(sim.stepSize(), 1.0 / 500.0);
  sim.advanceTo(0.3);
  auto frame = sim.sensorFrame();
  EXPECT_FALSE(frame.horizontal_fresh);  // the first 2 Hz rotation ends at 0.5 s
  EXPECT_TRUE(frame.vertical_fresh);     // 5 Hz: one at 0.2 s
  EXPECT_DOUBLE_EQ(frame.vertical.stamp_s, 0.0);
  EXPECT_EQ(frame.vertical.ranges.size(), 200u);
  EXPECT_FALSE(sim.sensorFrame().vertical_fresh);  // already delivered
  sim.advanceTo(0.5);
  frame = sim.sensorFrame();
  EXPECT_TRUE(frame.horizontal_fresh);
  EXPECT_NEAR(frame.stamp_s, 0.5, 1e-12);
  EXPECT_NEAR(frame.vertical.stamp_s, 0.2, 1e-12);  // the 0.2–0.4 s rotation
  // The wall straight ahead of the horizontal scanner: 4.5 m less the body offset.
  EXPECT_NEAR(frame.horizontal.ranges[250], 4.5, 0.05);
  EXPECT_NEAR(frame.imu.roll, 0.0, 0.03);
  EXPECT_TRUE(frame.velocity.valid);
  // 500 samples from each LiDAR in 0.5 s, plus the camera's visibility rays.
  EXPECT_GT(sim.camera().rayCasts(), 0u);
  EXPECT_EQ(sim.rayCasts(), 1000u + sim.camera().rayCasts());
}

TEST(Simulator, TheAttitudeStreamIsEvenlySpacedAndFollowsTheTrueTurnsOverAScan) {
  const auto world = test::makeWorld(test::wallSolids(5.0, -30, 30, 0, 20));
  Simulator sim(world, test::wallFace(5.0, -30, 30, 0, 20), turbulentConfig(3), {{0.5, -10, 10}, 0.0});
  EXPECT_EQ(sim.sensorFrame().attitude.count, 1);  // the sample at power-on
  // Turning and tilting under a command that reverses every half second; the truth of every
  // physics step is kept to compare with the stream.
  struct Truth { double t, roll, pitch, yaw; };
  std::vector<Truth> truth;
  for (int k = 1; k <= 8; ++k) {
    msg::VelocityCommand command;
    command.stamp_s = sim.time();
    command.linear_body = Vec3(k % 2 == 0 ? 1.0 : -1.0, k % 2 == 0 ? -0.5 : 0.5, 0.0);
    command.yaw_rate = 0.3;
    sim.setCommand(command);
    for (int s = 0; s < 250; ++s) {
      sim.step();
      truth.push_back({sim.time(), sim.truth().roll, sim.truth().pitch, sim.truth().yaw});
    }
  }
  auto truthAt = [&](double t) {
    return *std::min_element(truth.begin(), truth.end(), [t](const Truth& a, const Truth& b) {
      return std::abs(a.t - t) < std::abs(b.t - t);
    });
  };
  const msg::AttitudeHistory& history = sim.sensorFrame().attitude;
  ASSERT_EQ(history.count, msg::AttitudeHistory::kCapacity);  // 4 s at 50 Hz fill the ring
  const auto& newest = history.samples[static_cast<std::size_t>(history.count - 1)];
  EXPECT_NEAR(newest.stamp_s, sim.time(), 0.02);
  for (int k = 1; k < history.count; ++k) {
    const auto& a = history.samples[static_cast<std::size_t>(k - 1)];
    const auto& b = history.samples[static_cast<std::size_t>(k)];
    ASSERT_NEAR(b.stamp_s - a.stamp_s, 0.02, 1e-9) << "sample " << k;
  }
  EXPECT_DOUBLE_EQ(newest.yaw, sim.sensorFrame().imu.yaw_integrated);
  // Over each half second (a scan at 2 Hz) the stream turns as the body did, to within the
  // gyro's noise (0.01°/s/√Hz: a few thousandths of a degree), far below Imu::roll and pitch's
  // 0.3° per sample; the reversing command makes those turns degrees.
  double largest_tilt_change = 0.0;
  for (int k = 25; k < history.count; k += 5) {
    const auto& a = history.samples[static_cast<std::size_t>(k - 25)];
    const auto& b = history.samples[static_cast<std::size_t>(k)];
    const Truth ta = truthAt(a.stamp_s);
    const Truth tb = truthAt(b.stamp_s);
    EXPECT_NEAR(b.pitch - a.pitch, tb.pitch - ta.pitch, geometry::degToRad(0.05)) << "at " << b.stamp_s;
    EXPECT_NEAR(b.roll - a.roll, tb.roll - ta.roll, geometry::degToRad(0.05)) << "at " << b.stamp_s;
    EXPECT_NEAR(geometry::wrapAngle(b.yaw - a.yaw), geometry::wrapAngle(tb.yaw - ta.yaw),
                geometry::degToRad(0.05));
    largest_tilt_change = std::max(largest_tilt_change, std::abs(tb.pitch - ta.pitch));
  }
  EXPECT_GT(largest_tilt_change, geometry::degToRad(1.0));
}

TEST(Simulator, ClearanceTracksTheClosestApproachToStructure) {
  bridge::Solids solids = test::wallSolids(5.0, -30, 30, 0, 20);
  solids.parts.push_back({bridge::SolidKind::Terrain, "ground"});
  geometry::appendBox(solids.mesh, {-50, -50, -1}, {50, 50, 0}, 1);
  const auto world = test::makeWorld(std::move(solids));
  SimulatorConfig config;
  config.vehicle = test::perfectEstimate(config.vehicle);
  Simulator sim(world, test::wallFace(5.0, -30, 30, 0, 20), config, {{0.0, 0, 3}, 0.0});
  EXPECT_NEAR(sim.minClearance(), 5.0, 1e-9);  // terrain 3 m below does not count
  // Towards the wall and back, with an unbounded query after every step as the reference: the
  // simulator bounds each query by the last distance plus the way flown, and skips the steps
  // that cannot bring a new minimum, yet must report the same distances bit for bit.
  double expected_min = sim.minClearance();
  for (int k = 0; k < 60; ++k) {
    msg::VelocityCommand command;
    command.linear_body = Vec3(k < 30 ? 1.0 : -1.0, 0, 0);
    sim.setCommand(command);
    while (sim.time() + 0.5 * sim.stepSize() < 0.1 * (k + 1)) {
      sim.step();
      const auto unbounded = world->structureDistance(sim.truth().position, 1000.0);
      ASSERT_TRUE(unbounded);
      expected_min = std::min(expected_min, *unbounded);
    }
    if (k % 7 == 0) {
      const auto unbounded = world->structureDistance(sim.truth().position, 1000.0);
      EXPECT_EQ(sim.currentClearance(), *unbounded) << k;
    }
  }
  EXPECT_EQ(sim.minClearance(), expected_min);
  EXPECT_LT(sim.minClearance(), sim.currentClearance());
  EXPECT_GT(5.0 - sim.minClearance(), 1.5);  // it flew 2 m+ towards the wall
  EXPECT_FALSE(sim.collided());
}

TEST(Simulator, FlyingIntoTheWallIsACollision) {
  const auto world = test::makeWorld(test::wallSolids(5.0, -30, 30, 0, 20));
  SimulatorConfig config;
  config.vehicle = test::perfectEstimate(config.vehicle);
  Simulator sim(world, test::wallFace(5.0, -30, 30, 0, 20), config, {{0.0, 0, 10}, 0.0});
  msg::VelocityCommand towards;
  towards.linear_body = Vec3(1.0, 0, 0);
  for (int k = 0; k < 30 && !sim.collided(); ++k) {
    sim.setCommand(towards);
    sim.advanceTo(0.1 * (k + 1));
  }
  EXPECT_FALSE(sim.collided());  // 3 s at up to 1 m/s: not yet within 0.55 m of x = 5
  for (int k = 30; k < 80 && !sim.collided(); ++k) {
    sim.setCommand(towards);
    sim.advanceTo(0.1 * (k + 1));
  }
  EXPECT_TRUE(sim.collided());
  EXPECT_LT(sim.minClearance(), config.vehicle.radius_m);
  // It crossed within the last 0.1 s command period, at no more than 1 m/s.
  EXPECT_GT(sim.minClearance(), config.vehicle.radius_m - 0.11);
}

TEST(Simulator, ClutterOccludesTheLidar) {
  bridge::Solids solids = test::wallSolids(5.0, -30, 30, 0, 20);
  ClutterConfig clutter;
  TreeConfig tree;
  tree.base_m = Vec3(2.5, 0, 0);
  tree.height_m = 20.0;
  tree.trunk_radius_m = 0.4;
  tree.crown_height_m = 0.0;
  clutter.trees.push_back(tree);
  clutter.structures.push_back({Vec3(-10, -1, 0), Vec3(-8, 1, 30)});
  appendClutter(solids, clutter);
  EXPECT_EQ(solids.parts.size(), 3u);
  EXPECT_EQ(solids.parts[1].kind, bridge::SolidKind::Clutter);
  const World world(std::move(solids));
  Lidar lidar(test::exactLidar(horizontalLidarDefaults()), 1);
  const auto pose = geometry::poseFromYaw({0, 0, 10}, 0.0);
  EXPECT_NEAR(lidar.measure(world, pose, 250), 2.5 - 0.4, 0.01);  // the trunk (octagon)
  EXPECT_NEAR(lidar.measure(world, pose, 0), 8.0, 1e-5);          // the second structure
  const auto hit = world.castRay({Vec3(0, 0, 10), Vec3::UnitX()}, 40.0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(world.kindOf(hit->part), bridge::SolidKind::Clutter);

  ClutterConfig forest;
  forest.random_trees = 20;
  forest.random_region_min_m = Vec3(-50, -50, 0);
  forest.random_region_max_m = Vec3(50, -20, 0);
  bridge::Solids a, b;
  appendClutter(a, forest);
  appendClutter(b, forest);
  EXPECT_EQ(a.mesh.vertices, b.mesh.vertices);  // seeded
  EXPECT_EQ(a.parts.size(), 20u);
  forest.random_region_max_m = Vec3(-60, -20, 0);
  EXPECT_THROW(appendClutter(a, forest), InputError);
}

TEST(Simulator, BadConfigurationIsRejectedWithTheField) {
  const auto world = test::makeWorld(test::wallSolids(5.0, -30, 30, 0, 20));
  SimulatorConfig config;
  config.sim.physics_rate_hz = 100.0;  // below the 250 Hz minimum
  try {
    Simulator sim(world, {}, config, {});
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "sim.physics_rate_hz");
  }
  const SimulatorConfig good;
  EXPECT_THROW(Simulator(world, {}, good, {{std::nan(""), 0, 0}, 0.0}), InputError);
}

}  // namespace
}  // namespace bi::sim
