// The supervisor with the real perception on ray-cast scans of a box-girder face: the paper's
// CU → GR → CD sequence with no injected results.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "../control/kinematic_plant.hpp"
#include "autonomy/supervisor.hpp"
#include "box_world.hpp"
#include "scripted_world.hpp"

namespace bi::autonomy {
namespace {

using bridge::Routine;
using geometry::Vec3;

constexpr double kDt = 0.2;

struct Flight {
  double min_clearance_m = 1e9;
  double girder_z_sq = 0.0;
  double standoff_sq = 0.0;
  int follow_steps = 0;
  double girderRms() const { return std::sqrt(girder_z_sq / std::max(1, follow_steps)); }
  double standoffRms() const { return std::sqrt(standoff_sq / std::max(1, follow_steps)); }
};

Flight flyBoxWorld(Supervisor& supervisor, test::KinematicPlant& plant, double max_s) {
  const auto world = test::boxGirderFace();
  Flight flight;
  for (double t = 0.0; t < max_s && !supervisor.finished() && !supervisor.aborted(); t += kDt) {
    msg::SensorFrame frame;
    frame.stamp_s = t;
    frame.horizontal = test::castScan(world, plant.state().position, plant.state().yaw, false, t);
    frame.vertical = test::castScan(world, plant.state().position, plant.state().yaw, true, t);
    frame.horizontal_fresh = frame.vertical_fresh = true;
    frame.imu.stamp_s = t;
    const msg::VelocityCommand command = supervisor.step(frame);
    plant.apply(command, kDt);
    const Vec3& p = plant.state().position;
    const double to_face = (p.z() > 16.0 ? 0.0 : 0.5) - p.y();
    flight.min_clearance_m = std::min(flight.min_clearance_m, to_face);
    if (supervisor.state() == State::kFollow && supervisor.status().routine == Routine::GR) {
      flight.girder_z_sq += (p.z() - 17.5) * (p.z() - 17.5);
      flight.standoff_sq += (-p.y() - 4.5) * (-p.y() - 4.5);
      ++flight.follow_steps;
    }
  }
  return flight;
}

std::string describe(const Supervisor& s) {
  std::string out = std::string(toString(s.state())) + " at leg " + std::to_string(s.currentLeg());
  for (const auto& e : s.events()) {
    out += "\n  " + std::to_string(e.t_s) + " " + e.decision + ": " + e.reason;
  }
  return out;
}

TEST(ClosedLoopRealPerception, GirderSweepHoldsStandoffAndAltitude) {
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("B", Routine::GR, {0, -4.5, 17.5}, {30, -4.5, 17.5}));
  plan.legs.push_back(test::surfaceLeg("C", Routine::CD, {30, -4.5, 16.0}, {30, -4.5, 3.0}));
  Supervisor supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  test::KinematicPlant plant({}, {{2.0, -4.8, 17.2}, 0.5 * geometry::kPi + 0.05, Vec3::Zero()});
  const Flight flight = flyBoxWorld(supervisor, plant, 300.0);
  ASSERT_TRUE(supervisor.finished()) << describe(supervisor);
  ASSERT_GE(supervisor.switches().size(), 2U);
  EXPECT_EQ(supervisor.switches()[0].cue, "column_below") << describe(supervisor);
  EXPECT_NEAR(plant.state().position.x(), 30.0, 0.6);
  EXPECT_GT(flight.min_clearance_m, 3.0);
  // The targets: standoff RMS ≤ 0.15 m, girder-edge altitude RMS ≤ 0.20 m.
  EXPECT_GT(flight.follow_steps, 200);
  EXPECT_LT(flight.standoffRms(), 0.15);
  EXPECT_LT(flight.girderRms(), 0.20);
  std::printf("GR sweep, real perception: standoff RMS %.3f m, altitude RMS %.3f m over %d steps\n",
              flight.standoffRms(), flight.girderRms(), flight.follow_steps);
}

TEST(ClosedLoopRealPerception, ColumnUpGirderRightColumnDown) {
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("A", Routine::CU, {0, -4.0, 3.0}, {0, -4.0, 16.0}));
  plan.legs.push_back(test::surfaceLeg("B", Routine::GR, {0, -4.5, 17.5}, {30, -4.5, 17.5}));
  plan.legs.push_back(test::surfaceLeg("C", Routine::CD, {30, -4.0, 16.0}, {30, -4.0, 3.0}));
  Supervisor supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  test::KinematicPlant plant({}, {{0.3, -4.2, 4.0}, 0.5 * geometry::kPi, Vec3::Zero()});
  const Flight flight = flyBoxWorld(supervisor, plant, 400.0);
  ASSERT_TRUE(supervisor.finished()) << describe(supervisor);
  const auto& sw = supervisor.switches();
  ASSERT_EQ(sw.size(), 3U) << describe(supervisor);
  EXPECT_EQ(sw[0].cue, "girder_in_horizontal");
  EXPECT_EQ(sw[1].cue, "column_below");
  EXPECT_EQ(sw[2].cue, "ground_near");
  EXPECT_NEAR(plant.state().position.x(), 30.0, 0.6);
  EXPECT_GT(flight.min_clearance_m, 2.5);
  if (HasFailure()) std::printf("%s\n", describe(supervisor).c_str());
}

TEST(ClosedLoopRealPerception, GirderLeftRunsTheOtherWay) {
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("B", Routine::GL, {28, -4.5, 17.5}, {0, -4.5, 17.5}));
  Supervisor supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  test::KinematicPlant plant({}, {{28.0, -4.3, 17.8}, 0.5 * geometry::kPi - 0.05, Vec3::Zero()});
  const Flight flight = flyBoxWorld(supervisor, plant, 300.0);
  ASSERT_TRUE(supervisor.finished()) << describe(supervisor);
  EXPECT_EQ(supervisor.switches().back().cue, "column_below");
  EXPECT_NEAR(plant.state().position.x(), 1.0, 0.6);  // the column's far side edge, seen first
  EXPECT_NEAR(plant.state().position.z(), 17.5, 0.15);
  EXPECT_GT(flight.min_clearance_m, 3.0);
}

// Under the soffit (the box's underside, z = 16, y 0…5) and over the deck (z = 20.25,
// y −1.2…6.2), facing +y: the sweep holds the standoff from the slab and the offset from its
// near edge, and runs to +x (BR, TR).
struct SlabCase {
  Routine routine;
  Vec3 start;
  Vec3 entry;
  Vec3 exit;
  double target_y;
  double target_z;
  const char* end_cue;
};

class ClosedLoopSlab : public ::testing::TestWithParam<SlabCase> {};

TEST_P(ClosedLoopSlab, SweepsAlongTheSlab) {
  const SlabCase& c = GetParam();
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("S", c.routine, c.entry, c.exit));
  Supervisor supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  test::KinematicPlant plant({}, {c.start, 0.5 * geometry::kPi, Vec3::Zero()});
  const auto world = test::boxGirderFace();
  double y_sq = 0.0;
  double z_sq = 0.0;
  int n = 0;
  for (double t = 0.0; t < 200.0 && !supervisor.finished() && !supervisor.aborted(); t += kDt) {
    msg::SensorFrame frame;
    frame.stamp_s = t;
    frame.horizontal = test::castScan(world, plant.state().position, plant.state().yaw, false, t);
    frame.vertical = test::castScan(world, plant.state().position, plant.state().yaw, true, t);
    frame.horizontal_fresh = frame.vertical_fresh = true;
    plant.apply(supervisor.step(frame), kDt);
    if (supervisor.state() == State::kFollow) {
      const Vec3& p = plant.state().position;
      y_sq += (p.y() - c.target_y) * (p.y() - c.target_y);
      z_sq += (p.z() - c.target_z) * (p.z() - c.target_z);
      ++n;
    }
  }
  ASSERT_TRUE(supervisor.finished()) << describe(supervisor);
  EXPECT_EQ(supervisor.switches().back().cue, c.end_cue) << describe(supervisor);
  ASSERT_GT(n, 50);
  EXPECT_LT(std::sqrt(z_sq / n), 0.15) << "standoff from the slab";
  EXPECT_LT(std::sqrt(y_sq / n), 0.2) << "offset from the slab's near edge";
  EXPECT_GT(plant.state().position.x() - c.start.x(), 10.0);  // BR/TR: towards +x
}

INSTANTIATE_TEST_SUITE_P(
    BottomAndTop, ClosedLoopSlab,
    ::testing::Values(
        // The column at x = 29 stands ahead under the soffit: the sweep ends on it.
        SlabCase{Routine::BR, {5.0, 2.3, 11.8}, {5, 2, 11.5}, {35, 2, 11.5}, 2.0, 11.5,
                 "obstacle_ahead"},
        // Nothing ahead over the deck: the planned length ends it.
        SlabCase{Routine::TR, {5.0, 0.6, 24.5}, {5, 0.8, 24.75}, {20, 0.8, 24.75}, 0.8, 24.75,
                 "dead_reckoning"}),
    [](const ::testing::TestParamInfo<SlabCase>& param_info) {
      return std::string(bridge::toString(param_info.param.routine));
    });

}  // namespace
}  // namespace bi::autonomy
