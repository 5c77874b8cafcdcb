// Hitting the ground: the terrain query, the contact rule (docs/simulator.md) and that the
// steps skipping the query never miss a crash.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "sim/simulator.hpp"
#include "test_world.hpp"

namespace bi::sim {
namespace {

using geometry::Vec3;

constexpr double kRadius = 0.55;  // the default vehicle.radius_m

// Flat ground with its top at z = 0 and a wall far away (x = 40) as the structure.
bridge::Solids flatGround() {
  bridge::Solids solids = test::wallSolids(40.0, -5, 5, 0, 20);
  solids.parts.push_back({bridge::SolidKind::Terrain, "ground"});
  geometry::appendBox(solids.mesh, {-50, -50, -5}, {50, 50, 0}, 1);
  return solids;
}

// A valley like the bridge's terrain slab: down at grade 0.5 to x = 0, up at grade 0.25 beyond.
double valleyZ(double x) { return x < 0.0 ? -0.5 * x : 0.25 * x; }

bridge::Solids valley() {
  bridge::Solids solids = test::wallSolids(45.0, -5, 5, 0, 40);
  solids.parts.push_back({bridge::SolidKind::Terrain, "valley"});
  auto section = [](double x) {
    return std::vector<Vec3>{{x, -50, -20}, {x, 50, -20}, {x, 50, valleyZ(x)},
                             {x, -50, valleyZ(x)}};
  };
  geometry::appendLoft(solids.mesh, section(-50), section(0), 1);
  geometry::appendLoft(solids.mesh, section(0), section(50), 1);
  return solids;
}

SimulatorConfig exactConfig() {
  SimulatorConfig config;
  config.vehicle = test::perfectEstimate(config.vehicle);
  return config;
}

// Flies `body_velocity` for up to `duration` s in 0.1 s command periods; stops at a collision.
void fly(Simulator& sim, const Vec3& body_velocity, double duration) {
  msg::VelocityCommand command;
  command.linear_body = body_velocity;
  const double end = sim.time() + duration;
  while (!sim.collided() && sim.time() + 0.5 * sim.stepSize() < end) {
    sim.setCommand(command);
    sim.advanceTo(std::min(end, sim.time() + 0.1));
  }
}

TEST(TerrainAt, FindsTheSurfaceAboveAndBelowAndNothingOutsideTheFootprint) {
  const World world(valley());
  ASSERT_TRUE(world.hasTerrain());
  EXPECT_NEAR(world.maxTerrainGrade(), 0.5, 1e-12);
  for (const double x : {-40.0, -10.0, -0.5, 0.0, 3.0, 20.0, 49.0}) {
    const auto ground = world.terrainAt(x, 7.0);
    ASSERT_TRUE(ground) << x;
    EXPECT_NEAR(ground->elevation, valleyZ(x), 1e-9) << x;
    EXPECT_GT(ground->normal.z(), 0.0);
    EXPECT_NEAR(ground->normal.norm(), 1.0, 1e-12);
  }
  // The normal of the downhill side leans towards +x (the ground falls towards x = 0).
  EXPECT_NEAR(world.terrainAt(-10.0, 0.0)->normal.x(), 0.5 / std::sqrt(1.25), 1e-12);
  EXPECT_FALSE(world.terrainAt(60.0, 0.0));
  EXPECT_FALSE(world.terrainAt(0.0, -51.0));
  EXPECT_FALSE(world.terrainAt(std::nan(""), 0.0));
  EXPECT_FALSE(World(test::wallSolids(5, -1, 1, 0, 1)).terrainAt(0.0, 0.0));
  EXPECT_FALSE(World(test::wallSolids(5, -1, 1, 0, 1)).hasTerrain());
}

TEST(TerrainContact, DescendingFastOntoFlatGroundIsAGroundCollision) {
  Simulator sim(test::makeWorld(flatGround()), {}, exactConfig(), {{0, 0, 6}, 0.0});
  fly(sim, Vec3(0, 0, -1.0), 5.0);  // 5 m at up to 1 m/s: not there yet
  EXPECT_FALSE(sim.collided());
  fly(sim, Vec3(0, 0, -1.0), 5.0);
  ASSERT_TRUE(sim.collided());
  EXPECT_EQ(sim.collisionKind(), CollisionKind::Terrain);
  // It crossed within the last 0.1 s command period, at no more than 1 m/s.
  const double height = *sim.heightAboveTerrain();
  EXPECT_LT(height, kRadius);
  EXPECT_GT(height, kRadius - 0.11);
  EXPECT_GT(sim.minClearance(), 30.0);  // the wall did not count
}

TEST(TerrainContact, DescendingOntoASlopeIsAGroundCollision) {
  // Above the downhill side; closing at 1 m/s · n_z ≈ 0.89 m/s, faster than a touchdown.
  Simulator sim(test::makeWorld(valley()), {}, exactConfig(), {{-20, 0, 14}, 0.0});
  fly(sim, Vec3(0, 0, -1.0), 20.0);
  ASSERT_TRUE(sim.collided());
  EXPECT_EQ(sim.collisionKind(), CollisionKind::Terrain);
  const double height = *sim.heightAboveTerrain();
  const double normal_z = 1.0 / std::sqrt(1.25);
  EXPECT_LT(height * normal_z, kRadius);
  EXPECT_GT(height * normal_z, kRadius - 0.11);
}

TEST(TerrainContact, FlyingSidewaysIntoTheHillsideIsAGroundCollision) {
  // Level flight up the valley's far side at 2.5 m/s: closing at 2.5 · sin(14°) ≈ 0.61 m/s,
  // a touchdown speed, so it counts once sunk in.
  Simulator sim(test::makeWorld(valley()), {}, exactConfig(), {{0, 0, 2}, 0.0});
  fly(sim, Vec3(2.5, 0, 0), 20.0);
  ASSERT_TRUE(sim.collided());
  EXPECT_EQ(sim.collisionKind(), CollisionKind::Terrain);
  EXPECT_LT(*sim.heightAboveTerrain(), -0.3);
  EXPECT_GT(*sim.heightAboveTerrain(), -0.4);
}

TEST(TerrainContact, ASlowDescentTouchesDownAndCountsOnlyOnceSunkIn) {
  Simulator sim(test::makeWorld(flatGround()), {}, exactConfig(), {{0, 0, 2}, 0.0});
  // At the supervisor's default landing speed, down to about 0.4 m: in contact, landed.
  fly(sim, Vec3(0, 0, -0.5), 3.5);
  EXPECT_FALSE(sim.collided());
  EXPECT_LT(*sim.heightAboveTerrain(), kRadius);
  EXPECT_GT(*sim.heightAboveTerrain(), 0.0);
  fly(sim, Vec3(0, 0, -0.5), 10.0);
  ASSERT_TRUE(sim.collided());
  EXPECT_EQ(sim.collisionKind(), CollisionKind::Terrain);
  EXPECT_LT(*sim.heightAboveTerrain(), -0.3);
  EXPECT_GT(*sim.heightAboveTerrain(), -0.31);
}

TEST(TerrainContact, RestingAtTheLaunchTakingOffAndHoveringAreNot) {
  {
    Simulator sim(test::makeWorld(flatGround()), {}, exactConfig(), {{0, 0, 0}, 0.0});
    EXPECT_FALSE(sim.collided());
    fly(sim, Vec3::Zero(), 10.0);
    EXPECT_FALSE(sim.collided());
    fly(sim, Vec3(0, 0, 1.0), 3.0);  // take off
    EXPECT_FALSE(sim.collided());
    EXPECT_GT(*sim.heightAboveTerrain(), 2.0);
  }
  {
    Simulator sim(test::makeWorld(valley()), {}, exactConfig(), {{-10, 3, 1 + valleyZ(-10)}, 0.0});
    fly(sim, Vec3::Zero(), 10.0);
    EXPECT_FALSE(sim.collided());
    EXPECT_NEAR(*sim.heightAboveTerrain(), 1.0, 0.05);
  }
  // With the default sensor noise, the velocity bias makes the vehicle creep; a short wait on
  // the ground before take-off stays a landing.
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SimulatorConfig config;
    config.sim.seed = seed;
    Simulator sim(test::makeWorld(flatGround()), {}, config, {{0, 0, 0}, 0.0});
    fly(sim, Vec3::Zero(), 1.0);
    fly(sim, Vec3(0, 0, 1.5), 3.0);
    EXPECT_FALSE(sim.collided()) << seed;
  }
}

TEST(TerrainContact, StartingUnderTheGroundIsAGroundCollision) {
  Simulator sim(test::makeWorld(flatGround()), {}, exactConfig(), {{0, 0, -66}, 0.0});
  EXPECT_EQ(sim.collisionKind(), CollisionKind::Terrain);
  EXPECT_NEAR(*sim.heightAboveTerrain(), -66.0, 1e-12);
}

TEST(TerrainContact, OutsideTheFootprintThereIsNoGround) {
  Simulator sim(test::makeWorld(flatGround()), {}, exactConfig(), {{70, 0, -3}, 0.0});
  fly(sim, Vec3(0, 0, -1.0), 2.0);
  EXPECT_FALSE(sim.collided());
  EXPECT_FALSE(sim.heightAboveTerrain());
}

// The rule applied after every step, with no skipping: the reference for the simulator.
bool referenceContact(const World& world, const VehicleTruth& truth) {
  const auto ground = world.terrainAt(truth.position.x(), truth.position.y());
  if (!ground) return false;
  const double height = truth.position.z() - ground->elevation;
  if (height * ground->normal.z() >= kRadius) return false;
  return -truth.velocity.dot(ground->normal) > 0.75 || height < -0.3;
}

TEST(TerrainContact, SkippedQueriesNeverMissOrDelayACrash) {
  // Turbulent, noisy flights over the valley, weaving down towards the ground; the simulator
  // must flag the crash on exactly the step the per-step reference does.
  for (std::uint64_t seed = 11; seed <= 14; ++seed) {
    SimulatorConfig config;
    config.sim.seed = seed;
    config.wind.mean_speed_mps = 3.0;
    const auto world = test::makeWorld(valley());
    Simulator sim(world, {}, config, {{-30, 0, 25}, 0.0});
    std::optional<double> expected;
    for (int k = 0; k < 400 && !sim.collided(); ++k) {
      msg::VelocityCommand command;
      const double phase = 0.05 * k + static_cast<double>(seed);
      command.linear_body = Vec3(1.5 + std::sin(phase), 2.0 * std::cos(1.3 * phase),
                                 -0.4 - 0.8 * std::sin(0.7 * phase) * std::sin(0.7 * phase));
      command.yaw_rate = 0.3 * std::sin(phase);
      sim.setCommand(command);
      while (!expected && sim.time() + 0.5 * sim.stepSize() < 0.1 * (k + 1)) {
        sim.step();
        if (referenceContact(*world, sim.truth())) expected = sim.time();
        EXPECT_EQ(sim.collided(), expected.has_value()) << seed << " at " << sim.time();
      }
      if (expected) break;
    }
    ASSERT_TRUE(expected) << seed << " at " << sim.truth().position.transpose();
    EXPECT_EQ(sim.collisionKind(), CollisionKind::Terrain);
  }
}

TEST(TerrainContact, TheSameSeedCrashesOnTheSameStep) {
  auto crashTime = [](std::uint64_t seed) {
    SimulatorConfig config;
    config.sim.seed = seed;
    config.wind.mean_speed_mps = 5.0;
    config.wind.random_gusts_per_min = 3.0;
    Simulator sim(test::makeWorld(valley()), {}, config, {{-30, 0, 18}, 0.0});
    fly(sim, Vec3(1.0, 0, -0.9), 60.0);
    return sim.collided() ? sim.time() : -1.0;
  };
  const double first = crashTime(7);
  EXPECT_GT(first, 0.0);
  EXPECT_EQ(crashTime(7), first);
}

}  // namespace
}  // namespace bi::sim
