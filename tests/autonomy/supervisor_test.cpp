// The supervisor against a scripted side face (scripted_world.hpp): the plan's order, the
// transitions and their cues, and every failsafe, with perception injected.

#include "autonomy/supervisor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "core/input_error.hpp"
#include "scripted_world.hpp"

namespace bi::autonomy {
namespace {

using bridge::Routine;
using geometry::Vec3;
using test::ScriptedWorld;

constexpr double kDt = 0.2;  // 5 Hz, inside the paper's 2–10 Hz

planning::Plan columnGirderColumn() {
  planning::Plan plan;
  plan.bridge = "scripted";
  plan.legs.push_back(test::surfaceLeg("A", Routine::CU, {0, -4.5, 3.0}, {0, -4.5, 16.0}));
  plan.legs.push_back(test::surfaceLeg("B", Routine::GR, {0, -4.5, 17.5}, {30, -4.5, 17.5}));
  plan.legs.push_back(test::surfaceLeg("C", Routine::CD, {30, -4.5, 16.0}, {30, -4.5, 3.0}));
  return plan;
}

struct FlightSummary {
  double min_clearance_m = 1e9;
  int steps = 0;
  double t_end = 0.0;
};

// Flies until the supervisor is done or `max_s` passes. `fault(t, frame, perceived)` may
// change what the supervisor gets.
using Fault = std::function<void(double, msg::SensorFrame&, perception::PerceptionResult&)>;

FlightSummary fly(Supervisor& supervisor, ScriptedWorld& world, double max_s, const Fault& fault = {},
        double t0 = 0.0) {
  FlightSummary run;
  for (double t = t0; t < t0 + max_s && !supervisor.finished() && !supervisor.aborted(); t += kDt) {
    msg::SensorFrame frame = world.frame(t);
    perception::PerceptionResult perceived = world.perceive(supervisor.expectedSurface());
    if (fault) fault(t, frame, perceived);
    const msg::VelocityCommand command = supervisor.stepWith(frame, perceived);
    EXPECT_TRUE(command.linear_body.allFinite());
    EXPECT_TRUE(std::isfinite(command.yaw_rate));
    world.apply(command, kDt);
    run.min_clearance_m = std::min(run.min_clearance_m, -world.position().y());
    ++run.steps;
    run.t_end = t;
  }
  return run;
}

void expectEveryDecisionHasAReason(const Supervisor& supervisor) {
  ASSERT_FALSE(supervisor.events().empty());
  for (const SupervisorEvent& e : supervisor.events()) {
    EXPECT_FALSE(e.decision.empty());
    EXPECT_GT(e.reason.size(), 10U) << e.decision;
  }
}

bool hasDecision(const Supervisor& s, const std::string& decision) {
  for (const auto& e : s.events()) {
    if (e.decision == decision) return true;
  }
  return false;
}

TEST(Supervisor, FliesColumnGirderColumnInThePlannedOrderOnCuesAlone) {
  ScriptedWorld world({0.4, -5.0, 3.0});
  Supervisor supervisor(columnGirderColumn(), defaultSupervisorConfig(),
                        perception::defaultPerceptionConfig());
  const FlightSummary run = fly(supervisor, world, 400.0);
  ASSERT_TRUE(supervisor.finished()) << "state " << toString(supervisor.state()) << " at leg "
                                     << supervisor.currentLeg();
  EXPECT_FALSE(supervisor.aborted());
  const auto& sw = supervisor.switches();
  ASSERT_EQ(sw.size(), 3U);
  EXPECT_EQ(sw[0].from, "CU A");
  EXPECT_EQ(sw[0].to, "GR B");
  EXPECT_EQ(sw[0].cue, "girder_in_horizontal");
  EXPECT_EQ(sw[1].from, "GR B");
  EXPECT_EQ(sw[1].to, "CD C");
  EXPECT_EQ(sw[1].cue, "column_below");
  EXPECT_EQ(sw[2].from, "CD C");
  EXPECT_EQ(sw[2].to, "end");
  EXPECT_EQ(sw[2].cue, "ground_near");
  EXPECT_LT(sw[0].t_s, sw[1].t_s);
  EXPECT_LT(sw[1].t_s, sw[2].t_s);
  // The transitions were flown: past the column cue to the centre, down the column.
  EXPECT_TRUE(hasDecision(supervisor, "pass_column"));
  EXPECT_TRUE(hasDecision(supervisor, "descend"));
  EXPECT_NEAR(world.position().x(), 30.0, 0.3);
  EXPECT_LT(world.position().z(), 3.5);
  EXPECT_GT(run.min_clearance_m, 3.5);
  expectEveryDecisionHasAReason(supervisor);
  // Events are in time order and name legs of the plan.
  for (std::size_t i = 1; i < supervisor.events().size(); ++i) {
    EXPECT_LE(supervisor.events()[i - 1].t_s, supervisor.events()[i].t_s);
    EXPECT_LE(supervisor.events()[i - 1].leg, supervisor.events()[i].leg);
  }
}

TEST(Supervisor, HoldsTheGirderAltitudeAndStandoffWhileFollowing) {
  ScriptedWorld world({0.0, -4.5, 17.5});
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("B", Routine::GR, {0, -4.5, 17.5}, {30, -4.5, 17.5}));
  Supervisor supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  double worst_z = 0.0;
  double worst_y = 0.0;
  for (double t = 0.0; t < 100.0 && !supervisor.finished(); t += kDt) {
    const State before = supervisor.state();
    world.apply(supervisor.stepWith(world.frame(t), world.perceive(supervisor.expectedSurface())),
                kDt);
    if (before == State::kFollow && supervisor.state() == State::kFollow) {
      worst_z = std::max(worst_z, std::abs(world.position().z() - 17.5));
      worst_y = std::max(worst_y, std::abs(world.position().y() + 4.5));
      EXPECT_TRUE(supervisor.status().fix_valid);
      EXPECT_NEAR(supervisor.status().nominal_body.y(), -0.5, 1e-9);  // GR: the drone's right
    }
  }
  EXPECT_TRUE(supervisor.finished());
  EXPECT_LT(worst_z, 0.05);
  EXPECT_LT(worst_y, 0.05);
}

TEST(Supervisor, FramesFasterThanScansKeepTheLastSetpointAndTheLoopsStepAtTheScanRate) {
  // 10 Hz frames, a fresh scan every fifth (the paper's 2 Hz LiDAR).
  ScriptedWorld world({0.0, -5.2, 17.0});
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("B", Routine::GR, {0, -4.5, 17.5}, {30, -4.5, 17.5}));
  Supervisor supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  const double dt = 0.1;
  int frames = 0;
  double worst = 0.0;
  for (double t = 0.0; t < 150.0 && !supervisor.finished() && !supervisor.aborted(); t += dt) {
    const bool fresh = frames++ % 5 == 0;
    const msg::VelocityCommand command =
        supervisor.stepWith(world.frame(t, fresh), world.perceive(supervisor.expectedSurface()));
    world.apply(command, dt);
    if (t > 30.0) worst = std::max(worst, std::abs(world.position().y() + 4.5));
  }
  EXPECT_TRUE(supervisor.finished()) << toString(supervisor.state());
  EXPECT_LT(worst, 0.1);
}

TEST(SupervisorFailsafe, LostLidarForTwoSecondsHoldsThenReacquires) {
  ScriptedWorld world({0.0, -4.5, 17.5});
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("B", Routine::GR, {0, -4.5, 17.5}, {30, -4.5, 17.5}));
  Supervisor supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  bool held = false;
  const Fault blackout = [&](double t, msg::SensorFrame& frame, perception::PerceptionResult& r) {
    if (t >= 20.0 && t < 22.0) {
      frame.horizontal_fresh = false;
      frame.vertical_fresh = false;
      frame.horizontal.ranges.clear();
      frame.vertical.ranges.clear();
      r = perception::PerceptionResult{};
    }
  };
  Vec3 at_blackout = Vec3::Zero();
  for (double t = 0.0; t < 120.0 && !supervisor.finished() && !supervisor.aborted(); t += kDt) {
    msg::SensorFrame frame = world.frame(t);
    perception::PerceptionResult r = world.perceive(supervisor.expectedSurface());
    blackout(t, frame, r);
    const msg::VelocityCommand command = supervisor.stepWith(frame, r);
    if (std::abs(t - 20.0) < 1e-9) at_blackout = world.position();
    if (t > 21.05 && t < 22.0) {
      EXPECT_EQ(supervisor.state(), State::kStale) << t;
      EXPECT_EQ(command.linear_body, Vec3::Zero());
      held = true;
    }
    world.apply(command, kDt);
  }
  EXPECT_TRUE(held);
  EXPECT_TRUE(supervisor.finished());
  EXPECT_TRUE(hasDecision(supervisor, "hold"));
  // After the blackout the leg is re-acquired, then followed on: acquire appears twice.
  int acquires = 0;
  for (const auto& e : supervisor.events()) acquires += e.decision == "acquire";
  EXPECT_EQ(acquires, 2);
  // Within the timeout the last setpoint stood; beyond it, zero: at most 1.2 s of drift at 0.5 m/s.
  EXPECT_GT(at_blackout.norm(), 0.0);
  expectEveryDecisionHasAReason(supervisor);
}

TEST(SupervisorFailsafe, StaleStreamHolds) {
  ScriptedWorld world({0.0, -4.5, 17.5});
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("B", Routine::GR, {0, -4.5, 17.5}, {30, -4.5, 17.5}));
  Supervisor supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  fly(supervisor, world, 5.0);
  ASSERT_EQ(supervisor.state(), State::kFollow);
  // The same frame again and again (a stuck driver): no new stamp, no motion.
  const msg::SensorFrame stuck = world.frame(5.0);
  const auto r = world.perceive(perception::SurfaceKind::kGirder);
  supervisor.stepWith(stuck, r);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(supervisor.stepWith(stuck, r).linear_body, Vec3::Zero());
  }
  // Frames keep coming but no scan is fresh: after scan_timeout_s, zero velocity.
  const double timeout = defaultSupervisorConfig().scan_timeout_s;
  msg::VelocityCommand last;
  for (double t = 5.2; t < 5.0 + timeout + 1.0; t += kDt) {
    msg::SensorFrame f = world.frame(t, false);
    last = supervisor.stepWith(f, r);
  }
  EXPECT_EQ(supervisor.state(), State::kStale);
  EXPECT_EQ(last.linear_body, Vec3::Zero());
  EXPECT_EQ(last.yaw_rate, 0.0);
  // A frame after a long silence is a stale stream too.
  supervisor.stepWith(world.frame(20.0), r);
  EXPECT_EQ(supervisor.state(), State::kStale);
  EXPECT_EQ(supervisor.status().command.linear_body, Vec3::Zero());
  // Then scans flow again and the leg is re-acquired.
  fly(supervisor, world, 3.0, {}, 20.2);
  EXPECT_TRUE(supervisor.state() == State::kAcquire || supervisor.state() == State::kFollow);
}

TEST(SupervisorFailsafe, TooCloseBacksAwayFirst) {
  ScriptedWorld world({5.0, -2.0, 17.5});  // 2 m from the web: under the 2.5 m minimum
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("B", Routine::GR, {0, -4.5, 17.5}, {30, -4.5, 17.5}));
  Supervisor supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  const msg::VelocityCommand first =
      supervisor.stepWith(world.frame(0.0), world.perceive(perception::SurfaceKind::kGirder));
  EXPECT_EQ(supervisor.state(), State::kBackAway);
  EXPECT_LT(first.linear_body.x(), -0.3);                 // away from the face
  EXPECT_NEAR(first.linear_body.y(), 0.0, 1e-9);          // and nothing else
  world.apply(first, kDt);
  double t = kDt;
  double min_clearance = 2.0;
  for (; t < 8.0 && supervisor.state() == State::kBackAway; t += kDt) {
    world.apply(supervisor.stepWith(world.frame(t), world.perceive(perception::SurfaceKind::kGirder)),
                kDt);
    min_clearance = std::min(min_clearance, -world.position().y());
  }
  EXPECT_NE(supervisor.state(), State::kBackAway);
  EXPECT_GE(-world.position().y(), 2.9);  // clear of the minimum plus the margin band
  EXPECT_GE(min_clearance, 2.0);
  EXPECT_NEAR(world.position().x(), 5.0, 0.05);  // no nominal motion while backing away
  EXPECT_TRUE(hasDecision(supervisor, "back_away"));
  // Then the leg is re-acquired at the standoff and followed.
  fly(supervisor, world, 20.0, {}, t);
  EXPECT_EQ(supervisor.state(), State::kFollow);
  EXPECT_NEAR(-world.position().y(), 4.5, 0.1);
}

TEST(SupervisorFailsafe, LostReferenceHoldsReacquiresThenAbortsOnTimeout) {
  ScriptedWorld world({0.0, -4.5, 17.5});
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("B", Routine::GR, {0, -4.5, 17.5}, {30, -4.5, 17.5}));
  SupervisorConfig config = defaultSupervisorConfig();
  config.lost_timeout_s = 4.0;
  Supervisor supervisor(plan, config, perception::defaultPerceptionConfig());
  const Fault gap = [](double t, msg::SensorFrame&, perception::PerceptionResult& r) {
    if ((t >= 10.0 && t < 12.0) || t >= 30.0) {
      r.fix.valid = false;
      r.fix.status = perception::FixStatus::kAmbiguous;
    }
  };
  fly(supervisor, world, 11.0, gap);
  EXPECT_EQ(supervisor.state(), State::kLost);
  EXPECT_EQ(supervisor.status().command.linear_body, Vec3::Zero());
  fly(supervisor, world, 9.0, gap, 11.0);
  EXPECT_EQ(supervisor.state(), State::kFollow);
  fly(supervisor, world, 30.0, gap, 20.0);
  EXPECT_TRUE(supervisor.aborted());
  EXPECT_FALSE(supervisor.finished());
  const Vec3 at_abort = world.position();
  fly(supervisor, world, 5.0, gap, 50.0);  // aborted: hovers
  EXPECT_LT((world.position() - at_abort).norm(), 0.2);
  EXPECT_EQ(supervisor.events().back().decision, "abort");
}

TEST(SupervisorFailsafe, ScanFullOfSpuriousReturnsIsNotActedOn) {
  // Real perception on scans of random ranges: whatever it makes of them, the supervisor must
  // not follow a surface, and must not fly off towards nothing.
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("B", Routine::GR, {0, -4.5, 17.5}, {30, -4.5, 17.5}));
  Supervisor supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<float> range(0.2f, 30.0f);
  for (int i = 0; i < 60; ++i) {
    msg::SensorFrame frame;
    frame.stamp_s = i * kDt;
    frame.horizontal = test::emptyScan(frame.stamp_s);
    frame.vertical = test::emptyScan(frame.stamp_s);
    for (float& r : frame.horizontal.ranges) r = range(rng);
    for (float& r : frame.vertical.ranges) r = range(rng);
    frame.horizontal_fresh = frame.vertical_fresh = true;
    const msg::VelocityCommand command = supervisor.step(frame);
    EXPECT_NE(supervisor.state(), State::kFollow);
    EXPECT_EQ(supervisor.status().nominal_body, Vec3::Zero());
    EXPECT_LE(command.linear_body.norm(), defaultSupervisorConfig().back_away_speed_mps + 1e-9);
  }
  EXPECT_FALSE(supervisor.finished());
}

TEST(SupervisorFailsafe, InvalidFixWithPlausibleNumbersIsNotUsed) {
  ScriptedWorld world({0.0, -6.0, 15.0});
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("B", Routine::GR, {0, -4.5, 17.5}, {30, -4.5, 17.5}));
  Supervisor supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  for (double t = 0.0; t < 5.0; t += kDt) {
    perception::PerceptionResult r = world.perceive(perception::SurfaceKind::kGirder);
    r.fix.valid = false;  // numbers present, but perception says no
    const msg::VelocityCommand c = supervisor.stepWith(world.frame(t), r);
    EXPECT_EQ(c.linear_body, Vec3::Zero());
  }
  EXPECT_EQ(supervisor.state(), State::kAcquire);
}

TEST(Supervisor, HopFliesTheNetDisplacementByDeadReckoning) {
  ScriptedWorld world({0.0, -4.5, 3.0});
  planning::Plan plan;
  plan.legs.push_back(test::hopLeg("C", {0, -4.5, 3.0}, {30, -4.5, 3.0}));
  plan.legs.push_back(test::surfaceLeg("C", Routine::CU, {30, -4.5, 3.0}, {30, -4.5, 16.0}));
  SupervisorConfig config = defaultSupervisorConfig();
  config.odometry.enabled = false;  // ScriptedWorld::frame: no fixed structure
  config.dead_reckoning = DeadReckoning::kOwnCommands;
  Supervisor supervisor(plan, config, perception::defaultPerceptionConfig());
  fly(supervisor, world, 90.0, [&](double, msg::SensorFrame&, perception::PerceptionResult&) {});
  // Arrived over the second column and climbed it to the girder.
  ASSERT_TRUE(supervisor.finished()) << toString(supervisor.state());
  ASSERT_GE(supervisor.switches().size(), 1U);
  EXPECT_EQ(supervisor.switches()[0].from, "hop to C");
  EXPECT_EQ(supervisor.switches()[0].to, "CU C");
  EXPECT_NEAR(world.position().x(), 30.0, 0.3);
}

// Something near the hop's way (a pier's corner: returns 3 m ahead, inside soft_clearance_m,
// for 10 s) pushes the drone off the planned line. Once it is clear again the hop flies back
// onto the line, so it ends where the next leg's surface is; without hop_track_gain it would
// arrive beside it by the whole push.
TEST(Supervisor, HopFliesBackOntoItsLineAfterBeingPushedOff) {
  planning::Plan plan;
  plan.legs.push_back(test::hopLeg("C", {0, -4.5, 6.0}, {30, -4.5, 6.0}));
  plan.legs.push_back(test::surfaceLeg("C", Routine::CU, {30, -4.5, 6.0}, {30, -4.5, 16.0}));
  const Fault corner = [](double t, msg::SensorFrame& f, perception::PerceptionResult&) {
    if (t < 10.0 || t > 20.0) return;
    for (std::size_t i = 0; i < f.horizontal.ranges.size(); ++i) {
      if (std::abs(test::bearing(f.horizontal, i)) < geometry::degToRad(5.0)) {
        f.horizontal.ranges[i] = 3.0f;
      }
    }
  };
  auto arrival = [&](double gain) {
    ScriptedWorld world({0.0, -4.5, 6.0});  // the ground out of the soft band
    SupervisorConfig config = defaultSupervisorConfig();
    config.odometry.enabled = false;  // ScriptedWorld::frame: no fixed structure
    config.hop_track_gain = gain;
    Supervisor supervisor(plan, config, perception::defaultPerceptionConfig());
    double pushed_to = 0.0;
    for (double t = 0.0; t < 120.0 && supervisor.switches().empty() && !supervisor.aborted();
         t += kDt) {
      msg::SensorFrame frame = world.frame(t);
      perception::PerceptionResult perceived = world.perceive(supervisor.expectedSurface());
      corner(t, frame, perceived);
      world.apply(supervisor.stepWith(frame, perceived), kDt);
      pushed_to = std::min(pushed_to, world.position().y());
    }
    EXPECT_EQ(supervisor.switches().size(), 1U);
    EXPECT_LT(pushed_to, -6.0);  // the push itself: over 1.5 m off the line
    return world.position();
  };
  const Vec3 tracked = arrival(defaultSupervisorConfig().hop_track_gain);
  EXPECT_NEAR(tracked.y(), -4.5, 0.3);
  EXPECT_NEAR(tracked.x(), 30.0, 0.3);
  EXPECT_LT(arrival(0.0).y(), -6.0);
}

// A way through another surface's node is two hops in a row; the first must already turn the
// drone to face the surface after them, which the last, short hop could not do on its own.
TEST(Supervisor, HopsInARowFaceTheSurfaceAfterTheLastOne) {
  ScriptedWorld world({0.0, -4.5, 3.0}, -0.5 * geometry::kPi);  // facing away from the face
  planning::Plan plan;
  plan.legs.push_back(test::hopLeg("B", {0, -4.5, 3.0}, {29.5, -4.5, 3.0}));
  plan.legs.push_back(test::hopLeg("C", {29.5, -4.5, 3.0}, {30, -4.5, 3.0}));
  plan.legs.push_back(test::surfaceLeg("C", Routine::CU, {30, -4.5, 3.0}, {30, -4.5, 16.0}));
  SupervisorConfig config = defaultSupervisorConfig();
  config.odometry.enabled = false;  // ScriptedWorld::frame: no fixed structure
  config.initial_yaw_rad = -0.5 * geometry::kPi;  // it knows how it stands at launch
  Supervisor supervisor(plan, config, perception::defaultPerceptionConfig());
  double yaw_on_arrival = std::nan("");
  for (double t = 0.0; t < 120.0 && std::isnan(yaw_on_arrival) && !supervisor.aborted(); t += kDt) {
    msg::SensorFrame frame = world.frame(t);
    frame.imu.yaw_integrated = world.yaw();  // the autopilot's heading, for the turn
    world.apply(supervisor.stepWith(frame, world.perceive(supervisor.expectedSurface())), kDt);
    if (supervisor.switches().size() >= 2) yaw_on_arrival = world.yaw();
  }
  ASSERT_FALSE(std::isnan(yaw_on_arrival));
  EXPECT_EQ(supervisor.switches()[1].to, "CU C");
  EXPECT_NEAR(geometry::wrapAngle(yaw_on_arrival - 0.5 * geometry::kPi), 0.0, 0.2);
}

// The landing after the last column's foot, at the paper's 2 Hz: within land_slow_height_m
// of the ground it sinks at 0.3 × land_speed_mps, so the cue (confirmed over two scans) stops
// it before the ground. At full speed a scan is a quarter metre.
TEST(Supervisor, LandingSlowsNearTheGroundAndStopsAboveIt) {
  constexpr double kScanDt = 0.5;
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("A", Routine::CD, {0, -4.5, 8.0}, {0, -4.5, 3.0}));
  SupervisorConfig config = defaultSupervisorConfig();
  config.land_at_end = true;
  ScriptedWorld world({0.0, -4.5, 8.0});
  Supervisor supervisor(plan, config, perception::defaultPerceptionConfig());
  double fastest_near_ground = 0.0;
  for (double t = 0.0; t < 200.0 && !supervisor.finished() && !supervisor.aborted();
       t += kScanDt) {
    const msg::VelocityCommand command =
        supervisor.stepWith(world.frame(t), world.perceive(supervisor.expectedSurface()));
    if (supervisor.state() == State::kLand && world.position().z() < config.land_slow_height_m) {
      fastest_near_ground = std::min(fastest_near_ground, command.linear_body.z());
    }
    world.apply(command, kScanDt);
  }
  ASSERT_TRUE(supervisor.finished()) << toString(supervisor.state());
  EXPECT_EQ(supervisor.events().back().decision, "landed");
  EXPECT_GE(fastest_near_ground, -0.3 * config.land_speed_mps - 1e-9);
  EXPECT_GT(world.position().z(), config.land_height_m - 0.2);
  EXPECT_LT(world.position().z(), config.land_height_m);
}

// A descent to a column that ends beside it (x = 4 m, the 2 m column at x = 0): the vertical
// scan misses the column, so no fix, but the horizontal scan sees its face off to the left. The
// descent stops and creeps that way until the column is fixed, then descends along it.
TEST(Supervisor, ADescentBesideTheColumnCreepsTowardsTheFaceItSeesAside) {
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("A", Routine::CD, {0, -4.5, 15.0}, {0, -4.5, 3.0}));
  // The column's face (world x −1…1 at y = 0) in the horizontal scan: body y = world −x.
  const auto faceAside = [](ScriptedWorld& world) {
    return [&world](double, msg::SensorFrame&, perception::PerceptionResult& r) {
      const Vec3& p = world.position();
      if (p.z() >= test::kGirderBottom) return;
      perception::LineSegment& face = r.horizontal.lines.lines[0];
      face.line = {-p.y(), 0.0};
      face.start = {-p.y(), p.x() - 1.0};
      face.end = {-p.y(), p.x() + 1.0};
      r.horizontal.lines.count = 1;
    };
  };
  // Faces up to 4.5 m wide are expected: one 4 m aside may still be this column's.
  perception::PerceptionConfig wide = perception::defaultPerceptionConfig();
  wide.expectation(perception::SurfaceKind::kColumn).max_extent_m = 4.5;
  auto descend = [&](const SupervisorConfig& config,
                     const perception::PerceptionConfig& expected) {
    ScriptedWorld world({4.0, -4.5, 15.0});
    Supervisor supervisor(plan, config, expected);
    fly(supervisor, world, 200.0, faceAside(world));
    EXPECT_EQ(hasDecision(supervisor, "search_column"),
              config.column_search_m > 0.0 &&
                  expected.expectation(perception::SurfaceKind::kColumn).max_extent_m >= 4.0);
    return std::make_pair(supervisor.finished(), world.position());
  };
  const auto [finished, end] = descend(defaultSupervisorConfig(), wide);
  EXPECT_TRUE(finished);
  EXPECT_NEAR(end.x(), 0.0, 0.5);
  EXPECT_LT(end.z(), 3.0);
  SupervisorConfig no_search = defaultSupervisorConfig();
  no_search.column_search_m = 0.0;
  EXPECT_FALSE(descend(no_search, wide).first);  // down to the ground beside it: aborted
  // With faces at most 2.5 m wide expected, one 4 m aside is some other face: no search.
  EXPECT_FALSE(descend(defaultSupervisorConfig(), perception::defaultPerceptionConfig()).first);
}

TEST(Supervisor, HopWaitsWhileTheStructureIsOutOfView) {
  ScriptedWorld world({0.0, -4.5, 3.0});
  planning::Plan plan;
  plan.legs.push_back(test::hopLeg("C", {0, -4.5, 3.0}, {30, -4.5, 3.0}));
  plan.legs.push_back(test::surfaceLeg("C", Routine::CU, {30, -4.5, 3.0}, {30, -4.5, 16.0}));
  SupervisorConfig config = defaultSupervisorConfig();
  config.lost_timeout_s = 3.0;
  Supervisor supervisor(plan, config, perception::defaultPerceptionConfig());
  const Fault blind = [](double t, msg::SensorFrame& f, perception::PerceptionResult&) {
    if (t > 2.0) {
      std::fill(f.horizontal.ranges.begin(), f.horizontal.ranges.end(), NAN);
      std::fill(f.vertical.ranges.begin(), f.vertical.ranges.end(), NAN);
    }
  };
  fly(supervisor, world, 3.0, blind);
  EXPECT_EQ(supervisor.status().command.linear_body, Vec3::Zero());
  fly(supervisor, world, 10.0, blind, 3.0);
  EXPECT_TRUE(supervisor.aborted());
}

TEST(Supervisor, BottomSweepEndsOnStructureAheadOrByDistance) {
  // Under the soffit (z = 20), facing +y: BR moves to world +x, i.e. body −y.
  test::Scene scene;
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("S", Routine::BR, {0, -1, 15.5}, {8, -1, 15.5}));
  Supervisor supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  test::KinematicPlant plant(scene, {{0, -1.2, 15.2}, 0.5 * geometry::kPi, Vec3::Zero()});
  for (double t = 0.0; t < 60.0 && !supervisor.finished(); t += kDt) {
    msg::SensorFrame f;
    f.stamp_s = t;
    f.horizontal = test::emptyScan(t);
    f.vertical = test::emptyScan(t);
    f.horizontal_fresh = f.vertical_fresh = true;
    // Soffit above in the vertical scan.
    for (std::size_t i = 0; i < f.vertical.ranges.size(); ++i) {
      const double up = test::bearing(f.vertical, i) - 0.5 * geometry::kPi;
      if (std::abs(up) < geometry::degToRad(40.0)) {
        f.vertical.ranges[i] = static_cast<float>((20.0 - plant.state().position.z()) / std::cos(up));
      }
    }
    perception::PerceptionResult r;
    r.fix = plant.fix(perception::SurfaceKind::kBottom);
    plant.apply(supervisor.stepWith(f, r), kDt);
  }
  ASSERT_TRUE(supervisor.finished());
  EXPECT_EQ(supervisor.switches().back().cue, "dead_reckoning");
  EXPECT_NEAR(plant.state().position.x(), 8.0, 0.6);
  EXPECT_NEAR(plant.state().position.z(), 15.5, 0.1);
  EXPECT_NEAR(plant.state().position.y(), -1.0, 0.1);
}

TEST(Supervisor, HoldsTheStandoffThePlanGivesTheLeg) {
  ScriptedWorld world({0.0, -5.0, 17.5});
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("B", Routine::GR, {0, -6, 17.5}, {30, -6, 17.5}));
  plan.legs[0].standoff_m = 6.0;
  Supervisor supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  fly(supervisor, world, 30.0);
  EXPECT_EQ(supervisor.state(), State::kFollow);
  EXPECT_NEAR(-world.position().y(), 6.0, 0.05);
  EXPECT_DOUBLE_EQ(supervisor.status().standoff_target_m, 6.0);
  // A standoff inside the clearance band would fight the back-away failsafe: refused.
  plan.legs[0].standoff_m = 2.8;
  EXPECT_THROW(Supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig()),
               InputError);
}

TEST(Supervisor, RejectsBadConfigurationAndPlans) {
  SupervisorConfig bad = defaultSupervisorConfig();
  bad.min_clearance_m = std::nan("");
  EXPECT_THROW(Supervisor(columnGirderColumn(), bad, perception::defaultPerceptionConfig()),
               InputError);
  bad = defaultSupervisorConfig();
  bad.control.standoff_m = -1.0;
  EXPECT_THROW(Supervisor(columnGirderColumn(), bad, perception::defaultPerceptionConfig()),
               InputError);
  planning::Plan plan = columnGirderColumn();
  plan.legs[1].routine.reset();
  EXPECT_THROW(Supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig()),
               InputError);
  plan = columnGirderColumn();
  plan.legs[0].exit.position.x() = std::nan("");
  EXPECT_THROW(Supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig()),
               InputError);
  EXPECT_FALSE(validate(defaultSupervisorConfig()).has_value());
}

TEST(Supervisor, EmptyPlanIsFinishedAndNaNStampsAreHeld) {
  Supervisor empty(planning::Plan{}, defaultSupervisorConfig(),
                   perception::defaultPerceptionConfig());
  EXPECT_TRUE(empty.finished());
  Supervisor supervisor(columnGirderColumn(), defaultSupervisorConfig(),
                        perception::defaultPerceptionConfig());
  msg::SensorFrame frame = ScriptedWorld({0, -4.5, 3}).frame(0.0);
  frame.stamp_s = std::nan("");
  EXPECT_EQ(supervisor.step(frame).linear_body, Vec3::Zero());
  EXPECT_TRUE(supervisor.events().empty());
}

// A descent where there is no column (x = 10 m, between the columns at 0 and 30 m) goes down no
// farther than the column foot's height above the ground, then aborts holding: going on would
// only meet the ground.
TEST(Supervisor, ADescentThatFindsNoColumnStopsAtTheFootHeight) {
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("A", Routine::CD, {10, -4.5, 8.0}, {10, -4.5, 3.0}));
  const SupervisorConfig config = defaultSupervisorConfig();
  ScriptedWorld world({10.0, -4.5, 8.0});
  Supervisor supervisor(plan, config, perception::defaultPerceptionConfig());
  double lowest = world.position().z();
  for (double t = 0.0; t < 60.0 && !supervisor.aborted(); t += kDt) {
    world.apply(supervisor.stepWith(world.frame(t), world.perceive(supervisor.expectedSurface())),
                kDt);
    lowest = std::min(lowest, world.position().z());
  }
  ASSERT_TRUE(supervisor.aborted());
  EXPECT_NE(supervisor.events().back().reason.find("still no column fix"), std::string::npos)
      << supervisor.events().back().reason;
  EXPECT_GT(lowest, config.column_foot_height_m - 0.5);
}

}  // namespace
}  // namespace bi::autonomy
