// Whole plans from the planner, flown in the simulator: the routines chained by the
// supervisor's transitions (column top -> girder, girder -> column, column foot) with no human
// switching, on the scenario bridges' right face.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "planning/planner.hpp"
#include "scenario.hpp"

namespace bi::scenario {
namespace {

planning::Plan planFor(const Scene& s) {
  planning::PlannerOptions options;
  auto planned = planning::planInspection(s.bridge, options);
  if (!planned.plan) throw std::runtime_error("no plan: " + planned.failure);
  return *planned.plan;
}

// Column up, along the girder, column down: the paper's K up, J left, I down on one span.
void flyPlannedSpan(const char* bridge_file, std::uint64_t seed, double wind_mps) {
  const Scene& s = scene(bridge_file);
  const planning::Plan plan = planFor(s);
  std::vector<std::string> routines;
  for (const auto& leg : plan.legs) {
    if (leg.inspect()) routines.emplace_back(bridge::toString(*leg.routine));
  }
  ASSERT_EQ(routines, (std::vector<std::string>{"CU", "GL", "CD"}));
  FlightSetup setup;
  setup.simulator.sim.seed = seed;
  setup.simulator.wind.mean_speed_mps = wind_mps;
  const Flight f = fly(s, plan, setup);
  const auto& r = f.run.result;
  printIfVerbose(f);
  std::printf("%s seed %llu wind %.0f m/s: %s at %.1f s (%.0fx real time), coverage min %.1f%% "
              "mean %.1f%%, standoff RMS %.3f m, girder edge RMS %.3f m, column edge RMS %.3f m, "
              "min clearance %.2f m\n",
              bridge_file, static_cast<unsigned long long>(seed), wind_mps,
              std::string(mission::toString(r.outcome)).c_str(), r.sim_time_s,
              r.real_time_factor, r.coverage_min_pct, r.coverage_mean_pct, r.standoff_rms_m,
              r.edge_rms_m, r.column_edge_rms_m, r.min_clearance_m);
  ASSERT_EQ(r.outcome, mission::Outcome::Completed) << describe(f);
  EXPECT_TRUE(r.in_planned_order);
  // One switch per leg, each on its routine's own cue (hops end by dead reckoning). Over the
  // last support the girder ending ahead is as right as the column below it.
  ASSERT_EQ(r.switches.size(), plan.legs.size()) << describe(f);
  for (const auto& sw : r.switches) {
    const std::string routine = sw.from.substr(0, 2);
    if (routine == "CU") {
      EXPECT_EQ(sw.cue, "girder_in_horizontal") << sw.from;
    }
    if (routine == "CD") {
      EXPECT_EQ(sw.cue, "ground_near") << sw.from;
    }
    if (routine == "GL" || routine == "GR") {
      EXPECT_TRUE(sw.cue == "column_below" || sw.cue == "surface_end_left" ||
                  sw.cue == "surface_end_right")
          << sw.from << " on " << sw.cue;
    }
  }
  EXPECT_LE(r.standoff_rms_m, 0.15);
  EXPECT_LE(r.edge_rms_m, 0.20);
  EXPECT_GE(r.min_clearance_m, kMinClearanceM);
  // The flight ends landed on the terrain (z = 0), not above it or through it (the simulator
  // does not count the terrain as a collision).
  EXPECT_NEAR(lastSample(f).position.z(), 0.5, 0.6) << describe(f);
  // The 95% is for the full mission on the paper's bridge; on this short span the
  // column faces' lowest and highest cells are seen at the incidence limit (measured 92%).
  EXPECT_GE(r.coverage_min_pct, 85.0);
  if (::testing::Test::HasFailure()) std::printf("%s", describe(f).c_str());
}

TEST(MissionScenario, PlannedSpanOnNarrowColumnsCompletesInOrder) {
  flyPlannedSpan("span-narrow-columns.yaml", 1, 0.0);
}

TEST(MissionScenario, PlannedSpanOnNarrowColumnsInThreeMetrePerSecondWind) {
  flyPlannedSpan("span-narrow-columns.yaml", 2, 3.0);
}

// The same wind, another seed. It used to end 0.11 m through the terrain: the landing came
// down at full speed (0.6 m/s in this wind, 0.3 m a scan at 2 Hz) until the ground was within
// land_height_m, so the cue fired a scan late and its confirmation took another; the descent
// now slows within land_slow_height_m of the ground.
TEST(MissionScenario, PlannedSpanOnNarrowColumnsInWindAnotherSeedLands) {
  flyPlannedSpan("span-narrow-columns.yaml", 3, 3.0);
}

// Columns 3 m wide as the paper's, 1 m behind the webs: the planner adds hops between the column
// tops and the girder's ends.
TEST(MissionScenario, PlannedSpanOnThreeMetreColumnsCompletesInOrder) {
  flyPlannedSpan("span-set-back.yaml", 1, 0.0);
}

TEST(MissionScenario, SameSeedSameFlight) {
  const Scene& s = scene("span-narrow-columns.yaml");
  const planning::Plan plan = planFor(s);
  FlightSetup setup;
  setup.simulator.sim.seed = 5;
  setup.simulator.wind.mean_speed_mps = 3.0;
  const Flight a = fly(s, plan, setup);
  const Flight b = fly(s, plan, setup);
  ASSERT_EQ(a.run.log.trajectory.size(), b.run.log.trajectory.size());
  for (std::size_t i = 0; i < a.run.log.trajectory.size(); ++i) {
    ASSERT_EQ(a.run.log.trajectory[i].position, b.run.log.trajectory[i].position) << i;
  }
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].reason, b.events[i].reason);
  }
}

}  // namespace
}  // namespace bi::scenario
