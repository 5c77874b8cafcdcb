// A hop flown blind drifts with the velocity estimate's bias; the structure in view
// (autonomy/line_odometry.hpp) brings it back to where it was planned to end. Here a climb
// beside a column, as VTTI's hops from a column's foot up to the soffit: with a strong bias
// (4x the simulator's default spread, wandering 6x as fast), the drone arrives metres off by
// dead reckoning alone.

#include <gtest/gtest.h>

#include <cstdio>

#include "scenario.hpp"

namespace bi::scenario {
namespace {

// From 3 m above the ground in front of the first column's face (the right face, 4.5 m off)
// up 8 m and 3 m along the bridge, past the column's corner.
planning::Plan climbBesideTheColumn() {
  planning::Plan plan;
  plan.bridge = "scenario";
  planning::Leg hop;
  hop.kind = planning::LegKind::Hop;
  hop.surface = "A";
  hop.entry = {1, geometry::Vec3(0.0, -7.5, 3.0)};
  hop.exit = {2, geometry::Vec3(-3.0, -7.5, 11.0)};
  hop.length_m = (hop.exit.position - hop.entry.position).norm();
  hop.duration_s = hop.length_m / plan.nominal_speed_mps;
  plan.legs.push_back(hop);
  plan.length_m = hop.length_m;
  plan.duration_s = hop.duration_s;
  return plan;
}

// How far from its planned end the hop really ended.
double arrivalError(const Flight& f, const planning::Plan& plan) {
  const auto* done = findEvent(f, "leg_done", 0.0);
  if (done == nullptr) return std::numeric_limits<double>::infinity();
  for (const auto& s : f.run.log.trajectory) {
    if (s.t_s >= done->t_s) return (s.position - plan.legs[0].exit.position).norm();
  }
  return std::numeric_limits<double>::infinity();
}

double meanArrivalError(bool odometry) {
  const Scene& s = scene("span-narrow-columns.yaml");
  const planning::Plan plan = climbBesideTheColumn();
  double sum = 0.0;
  constexpr int kSeeds = 4;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    FlightSetup setup;
    setup.simulator.sim.seed = static_cast<std::uint64_t>(seed);
    setup.simulator.vehicle.velocity_bias_sigma_mps = 0.2;
    setup.simulator.vehicle.velocity_bias_time_constant_s = 10.0;
    setup.tune_supervisor = [odometry](autonomy::SupervisorConfig& c) {
      c.odometry.enabled = odometry;
      c.land_at_end = false;
    };
    const Flight f = fly(s, plan, setup);
    printIfVerbose(f);
    EXPECT_EQ(f.run.result.outcome, mission::Outcome::Completed) << describe(f);
    EXPECT_GE(f.run.result.min_clearance_m, kMinClearanceM);
    const double error = arrivalError(f, plan);
    std::printf("odometry %s seed %d: the hop ended %.2f m from its planned end\n",
                odometry ? "on" : "off", seed, error);
    sum += error;
  }
  return sum / kSeeds;
}

// Measured: 1.1 m with the odometry, 3.2 m without (4 seeds). What is left is mostly beside
// the line: within soft_clearance_m of the column the hop does not fly back onto it (the
// repulsion has the say there), and the bias pushes on.
TEST(HopScenario, AClimbBesideAColumnEndsNearerWhereItWasPlannedDespiteTheDrift) {
  const double with = meanArrivalError(true);
  const double without = meanArrivalError(false);
  std::printf("mean arrival error: %.2f m with the odometry, %.2f m without\n", with, without);
  EXPECT_LT(with, 1.5);
  EXPECT_LT(with, 0.5 * without);
}

}  // namespace
}  // namespace bi::scenario
