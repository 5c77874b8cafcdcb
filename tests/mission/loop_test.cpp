#include <gtest/gtest.h>

#include <cmath>

#include "mission/loop.hpp"
#include "scripted.hpp"

namespace bi::mission {
namespace {

using test::WallFollower;

TEST(MissionLoop, FliesAScriptedSweepToCompletion) {
  const auto scene = test::wallScene();
  WallFollower pilot;
  const auto run = runMission(test::wallSetup(scene), pilot);
  const auto& r = run.result;
  EXPECT_TRUE(r.completed);
  EXPECT_EQ(r.outcome, Outcome::Completed);
  EXPECT_TRUE(r.in_planned_order);
  ASSERT_EQ(r.legs.size(), 2u);
  EXPECT_DOUBLE_EQ(r.legs[0].start_s, 0.0);
  EXPECT_NEAR(r.legs[0].end_s, 30.0, 0.6);
  EXPECT_NEAR(r.legs[1].start_s, r.legs[0].end_s, 1e-9);
  EXPECT_NEAR(r.legs[1].end_s, 34.0, 0.6);
  EXPECT_EQ(r.legs[0].routine, "GL");
  EXPECT_EQ(r.legs[1].kind, "hop");
  EXPECT_GT(r.legs[0].coverage_pct, 5.0);  // 15 m of a 60 m wall at least
  EXPECT_NEAR(r.sim_time_s, 34.0, 0.6);
  // A P loop on the range ahead holds the standoff closely; the vehicle never nears the wall.
  EXPECT_LT(r.standoff_rms_m, 0.3);
  // No altitude loop in the script: the estimator's drift shows, but stays bounded.
  EXPECT_LT(r.edge_rms_m, 1.5);
  EXPECT_GT(r.tracking_samples, 1000u);
  EXPECT_GT(r.min_clearance_m, 3.5);
  EXPECT_LT(r.min_clearance_m, 5.0);
  ASSERT_EQ(r.switches.size(), 2u);
  EXPECT_EQ(r.switches[1].to, "hop");
  EXPECT_EQ(run.log.events.size(), 2u);
  EXPECT_GT(r.real_time_factor, 0.0);
}

TEST(MissionLoop, TrackingErrorsAreTheOffsetsFromTheSweepLine) {
  const auto scene = test::wallScene();
  WallFollower pilot;
  const auto run = runMission(test::wallSetup(scene), pilot);
  int on_sweep = 0;
  for (const auto& s : run.log.trajectory) {
    if (s.leg != 0) {
      EXPECT_TRUE(std::isnan(s.standoff_error_m));  // a hop has no sweep line
      continue;
    }
    ++on_sweep;
    // The face looks along -x from x = 10; the sweep line is x = 5.5, z = 5.
    EXPECT_NEAR(s.standoff_error_m, 5.5 - s.position.x(), 1e-9);
    EXPECT_NEAR(s.edge_error_m, s.position.z() - 5.0, 1e-9);
    EXPECT_NEAR(s.clearance_m, 10.0 - s.position.x(), 0.05);
  }
  EXPECT_GT(on_sweep, 100);
}

TEST(MissionLoop, StepsTheAutopilotAtTheControlRateAndLogsAtTheLogRate) {
  const auto scene = test::wallScene();
  auto setup = test::wallSetup(scene);
  setup.loop.control_rate_hz = 5.0;
  setup.loop.log_rate_hz = 10.0;
  WallFollower pilot;
  const auto run = runMission(setup, pilot);
  const double t = run.result.sim_time_s;
  EXPECT_NEAR(pilot.steps, std::floor(t * 5.0) + 1, 1.0);
  EXPECT_NEAR(static_cast<double>(run.log.trajectory.size()), std::floor(t * 10.0) + 1, 2.0);
  for (std::size_t i = 1; i < run.log.trajectory.size(); ++i) {
    ASSERT_GT(run.log.trajectory[i].t_s, run.log.trajectory[i - 1].t_s);
  }
  // The command in the log is the one held since the last control step.
  const auto& late = run.log.trajectory[100];
  EXPECT_NEAR(late.command.linear_body.y(), 0.5, 1e-12);
  // Truth moved the drone along the wall by about the commanded speed.
  EXPECT_NEAR(run.log.trajectory.back().position.y(), -10.0 + 0.5 * 30.0, 2.5);
}

TEST(MissionLoop, WatchdogStopsAMissionThatNeverEnds) {
  const auto scene = test::wallScene();
  auto setup = test::wallSetup(scene);
  setup.loop.time_limit_factor = 1.0;
  setup.loop.time_limit_margin_s = 5.0;
  WallFollower pilot;
  pilot.never_finish = true;
  const auto run = runMission(setup, pilot);
  EXPECT_FALSE(run.result.completed);
  EXPECT_EQ(run.result.outcome, Outcome::Timeout);
  EXPECT_DOUBLE_EQ(run.result.time_limit_s, 50.0);
  EXPECT_NEAR(run.result.sim_time_s, 50.0, 0.01);
  EXPECT_TRUE(std::isnan(run.result.legs[1].start_s));  // never reached
  EXPECT_FALSE(run.result.in_planned_order == false);   // what it flew was in order
}

TEST(MissionLoop, StopsOnCollision) {
  const auto scene = test::wallScene();
  WallFollower pilot;
  pilot.ram = true;
  const auto run = runMission(test::wallSetup(scene), pilot);
  EXPECT_FALSE(run.result.completed);
  EXPECT_EQ(run.result.outcome, Outcome::Collision);
  EXPECT_LT(run.result.min_clearance_m, 0.6);
  EXPECT_LT(run.result.sim_time_s, 20.0);
}

TEST(MissionLoop, AGroundCrashIsNamedAsSuch) {
  const auto scene = test::wallScene(/*with_ground=*/true);
  WallFollower pilot;
  pilot.dive = true;
  const auto run = runMission(test::wallSetup(scene), pilot);
  EXPECT_FALSE(run.result.completed);
  EXPECT_EQ(run.result.outcome, Outcome::GroundCollision);
  EXPECT_EQ(toString(run.result.outcome), "ground_collision");
  EXPECT_GT(run.result.min_clearance_m, 3.0);  // clearance is to the structure only
  EXPECT_LT(run.result.sim_time_s, 20.0);
}

TEST(MissionLoop, StopsOnAbort) {
  const auto scene = test::wallScene();
  WallFollower pilot;
  pilot.abort_at_s = 3.0;
  const auto run = runMission(test::wallSetup(scene), pilot);
  EXPECT_EQ(run.result.outcome, Outcome::Aborted);
  EXPECT_FALSE(run.result.completed);
  EXPECT_NEAR(run.result.sim_time_s, 3.0, 0.51);
  ASSERT_FALSE(run.log.events.empty());
  EXPECT_EQ(run.log.events.back().decision, "abort");
}

TEST(MissionLoop, SameSeedSameFlightOtherSeedOtherFlight) {
  const auto scene = test::wallScene();
  auto setup = test::wallSetup(scene);
  setup.simulator.wind.mean_speed_mps = 3.0;
  setup.simulator.sim.seed = 4;
  WallFollower a, b, c;
  const auto run_a = runMission(setup, a);
  const auto run_b = runMission(setup, b);
  setup.simulator.sim.seed = 5;
  const auto run_c = runMission(setup, c);
  ASSERT_EQ(run_a.log.trajectory.size(), run_b.log.trajectory.size());
  for (std::size_t i = 0; i < run_a.log.trajectory.size(); ++i) {
    ASSERT_EQ(run_a.log.trajectory[i].position, run_b.log.trajectory[i].position) << i;
  }
  EXPECT_EQ(run_a.result.standoff_rms_m, run_b.result.standoff_rms_m);
  EXPECT_EQ(run_a.result.seed, 4u);
  EXPECT_NE(run_a.log.trajectory.back().position, run_c.log.trajectory.back().position);
}

TEST(MissionLoop, RefusesInvalidSetups) {
  const auto scene = test::wallScene();
  auto setup = test::wallSetup(scene);
  WallFollower pilot;
  setup.loop.control_rate_hz = 0.0;
  EXPECT_THROW(runMission(setup, pilot), InputError);
  setup = test::wallSetup(scene);
  setup.loop.log_rate_hz = std::nan("");
  EXPECT_THROW(runMission(setup, pilot), InputError);
  setup = test::wallSetup(scene);
  setup.plan = nullptr;
  EXPECT_THROW(runMission(setup, pilot), InputError);
  setup = test::wallSetup(scene);
  setup.simulator.sim.physics_rate_hz = 10.0;  // the simulator's own check
  EXPECT_THROW(runMission(setup, pilot), InputError);
}

TEST(MissionLoop, StartsAtTheLaunchFacingTheFirstSurface) {
  const auto scene = test::wallScene();
  const auto start = startState(scene.plan, scene.surfaces);
  EXPECT_EQ(start.position, geometry::Vec3(5.5, -10.0, 5.0));
  EXPECT_NEAR(start.yaw, 0.0, 1e-12);  // the face looks along -x: the drone faces +x
  auto plan = scene.plan;
  plan.launch.reset();
  plan.legs.front().entry.position = {1.0, 2.0, 3.0};
  EXPECT_EQ(startState(plan, scene.surfaces).position, geometry::Vec3(1.0, 2.0, 3.0));
}

TEST(MissionLoop, ProgressLinesNameTheLegAndTheRate) {
  const auto scene = test::wallScene();
  auto setup = test::wallSetup(scene);
  setup.loop.progress_interval_s = 10.0;
  WallFollower pilot;
  std::vector<Progress> lines;
  runMission(setup, pilot, [&](const Progress& p) { lines.push_back(p); });
  ASSERT_EQ(lines.size(), 4u);  // 10, 20, 30 s and the end
  EXPECT_NEAR(lines[0].sim_time_s, 10.0, 0.01);
  EXPECT_EQ(lines[0].leg, 0);
  EXPECT_EQ(lines[0].legs, 2);
  EXPECT_EQ(lines[0].routine, "GL");
  const std::string text = formatProgress(lines[0]);
  EXPECT_NE(text.find("leg 1/2 GL follow"), std::string::npos) << text;
  EXPECT_NE(text.find("real time"), std::string::npos);
}

}  // namespace
}  // namespace bi::mission
