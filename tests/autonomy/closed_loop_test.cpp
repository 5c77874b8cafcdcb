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

}  // namespace
}  // namespace bi::autonomy
