// The safety layer (autonomy/safety_layer.hpp) on ray-cast scans of hand-made boxes
// (box_world.hpp) and hand-made map obstacles: braking clearance towards, along and away from
// a wall, a corner, the ground on take-off, specks and the airframe; the speed envelope as a
// property over random commands, scans and states, through the layer and through the
// Supervisor facade; the stale stream; the episode count and its log; the settings.

#include "autonomy/safety_layer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <random>
#include <string>
#include <vector>

#include "autonomy/clearance.hpp"
#include "autonomy/supervisor.hpp"
#include "box_world.hpp"
#include "core/input_error.hpp"
#include "core/yaml_reader.hpp"
#include "scripted_world.hpp"

namespace bi::autonomy {
namespace {

using geometry::Vec3;
using test::Box;

#ifdef BI_SANITIZED_BUILD
constexpr int kRandomCases = 300;
#else
constexpr int kRandomCases = 3000;
#endif

// A wall whose face is `d` m ahead of the drone at the origin (body = world, yaw 0).
Box wallAhead(double d) { return {{d, -50.0, -50.0}, {d + 1.0, 50.0, 50.0}}; }
Box wallLeft(double d) { return {{-50.0, d, -50.0}, {50.0, d + 1.0, 50.0}}; }

msg::SensorFrame frameIn(const std::vector<Box>& world, double t,
                         const Vec3& position = Vec3::Zero()) {
  msg::SensorFrame frame;
  frame.stamp_s = t;
  frame.horizontal = test::castScan(world, position, 0.0, false, t);
  frame.vertical = test::castScan(world, position, 0.0, true, t);
  frame.horizontal_fresh = frame.vertical_fresh = true;
  return frame;
}

msg::VelocityCommand command(const Vec3& v, double yaw_rate = 0.0) {
  msg::VelocityCommand c;
  c.linear_body = v;
  c.yaw_rate = yaw_rate;
  return c;
}

SafetyLayer layer(const SafetyConfig& config = SafetyConfig{}) {
  return SafetyLayer(perception::defaultPerceptionConfig(), config);
}

TEST(SafetyLayer, BrakingFiguresComeFromTheVehicle) {
  const SafetyLayer s = layer();
  // S900: 45° tilt (thrust-to-weight 2 would allow 60°), half of g·tan 45°; 0.5 s period,
  // 0.15 s attitude lag, then the 1 / 1.8 s velocity loop.
  EXPECT_NEAR(s.brakeAccelMps2(), 0.5 * 9.80665, 1e-9);
  EXPECT_EQ(s.holdS(), 0.5);
  EXPECT_NEAR(s.responseS(), 0.15 + 1.0 / 1.8, 1e-12);
  // A weak vehicle: thrust-to-weight 1.25 holds altitude only to acos(0.8) = 36.9°.
  SafetyConfig weak;
  weak.vehicle.max_thrust_to_weight = 1.25;
  EXPECT_NEAR(layer(weak).brakeAccelMps2(), 0.5 * 9.80665 * 0.75, 1e-9);
  for (const double now : {0.0, 0.4, 1.2}) {
    for (double d = 2.01 + now * s.responseS(); d < 8.0; d += 0.37) {
      const double v = s.allowedClosingSpeed(d, now);
      EXPECT_GT(v, 0.0);
      // Held for the period, the present speed carried through the response, the margin:
      // together they end exactly at min_clearance_m.
      EXPECT_NEAR(v * s.holdS() + v * v / (2.0 * s.brakeAccelMps2()) + now * s.responseS(),
                  d - 2.0, 1e-9);
      EXPECT_LT(v, s.allowedClosingSpeed(d + 0.1, now));
      if (now > 0.0) {
        EXPECT_LT(v, s.allowedClosingSpeed(d, now - 0.1));
      }
    }
  }
  EXPECT_EQ(s.allowedClosingSpeed(2.5, 1.0), 0.0);  // its momentum alone takes it inside
  EXPECT_EQ(s.allowedClosingSpeed(3.0, -1.0), s.allowedClosingSpeed(3.0, 0.0));
  EXPECT_EQ(s.allowedClosingSpeed(2.0, 0.0), 0.0);
  EXPECT_EQ(s.allowedClosingSpeed(1.0, 0.0), 0.0);
}

TEST(SafetyLayer, TowardsAWallIsLimitedByDistance) {
  const Vec3 towards(1.2, 0.0, 0.0);
  for (const double d : {1.5, 2.0, 2.3, 2.8, 3.5, 4.5}) {
    SafetyLayer s = layer();
    const auto out = s.apply(command(towards), frameIn({wallAhead(d)}, 1.0), false);
    const double expected = std::min(1.2, s.allowedClosingSpeed(d, 0.0));
    EXPECT_NEAR(out.linear_body.x(), expected, 1e-6) << "wall at " << d << " m";
    EXPECT_NEAR(out.linear_body.y(), 0.0, 1e-12);
    EXPECT_NEAR(out.linear_body.z(), 0.0, 1e-12);
  }
  // Far enough that 1.2 m/s can still brake: untouched and not an intervention.
  SafetyLayer far = layer();
  const auto out = far.apply(command(towards), frameIn({wallAhead(8.0)}, 1.0), false);
  EXPECT_EQ(out.linear_body, towards);
  EXPECT_EQ(far.interventions(), 0);
}

TEST(SafetyLayer, AlongAndAwayPassUntouched) {
  for (const double d : {1.6, 2.4, 3.0}) {
    SafetyLayer s = layer();
    // Towards the wall on the left (+y) and along it (+x, and up).
    const Vec3 v(0.9, 0.8, 0.3);
    const auto out = s.apply(command(v, 0.2), frameIn({wallLeft(d)}, 1.0), false);
    EXPECT_EQ(out.linear_body.x(), 0.9) << d;
    EXPECT_EQ(out.linear_body.z(), 0.3) << d;
    EXPECT_NEAR(out.linear_body.y(), std::min(0.8, s.allowedClosingSpeed(d, 0.0)), 1e-6) << d;
    EXPECT_EQ(out.yaw_rate, 0.2);
    // Away from it, even inside min_clearance_m.
    const Vec3 away(0.4, -0.5, 0.0);
    EXPECT_EQ(s.apply(command(away), frameIn({wallLeft(d)}, 1.5), false).linear_body, away);
  }
}

// A point mass whose velocity follows the command as the simulated S900's does: the attitude
// lag, then the velocity loop's first-order response. Commanded at full speed into a wall it
// is stopped short of min_clearance_m by the layer alone.
TEST(SafetyLayer, BrakesBeforeMinClearanceInClosedLoop) {
  SafetyLayer s = layer();
  const double gain = 1.8, lag = 0.15, dt = 0.005, period = 0.5;
  double x = 0.0, v = 1.5, nearest = 1e9;
  std::vector<double> pending;  // commanded velocities in the attitude lag
  const double wall = 5.0;
  double commanded = v;
  const int per_command = static_cast<int>(std::lround(period / dt));
  for (int k = 0; k < 4000; ++k) {
    const double t = k * dt;
    if (k % per_command == 0) {
      msg::SensorFrame frame = frameIn({wallAhead(wall)}, t, Vec3(x, 0.0, 0.0));
      frame.velocity.velocity_body = Vec3(v, 0.0, 0.0);
      frame.velocity.valid = true;
      commanded = s.apply(command(Vec3(1.5, 0.0, 0.0)), frame, false).linear_body.x();
    }
    pending.push_back(commanded);
    const auto lagged_steps = static_cast<std::size_t>(lag / dt);
    const double acting = pending.size() > lagged_steps ? pending[pending.size() - 1 - lagged_steps]
                                                        : v;
    v += gain * (acting - v) * dt;
    x += v * dt;
    nearest = std::min(nearest, wall - x);
  }
  EXPECT_GE(nearest, 2.0 - 1e-4) << std::setprecision(9) << nearest;  // float32 ranges
  EXPECT_LT(nearest, 2.4);  // and it let the drone close in: not a blanket stop
  EXPECT_EQ(s.interventions(), 1);
}

TEST(SafetyLayer, CornerLimitsBothWalls) {
  SafetyLayer s = layer();
  const Vec3 v(1.0, 1.0, 0.0);
  const auto out =
      s.apply(command(v), frameIn({wallAhead(2.6), wallLeft(3.2)}, 1.0), false).linear_body;
  EXPECT_LE(out.x(), s.allowedClosingSpeed(2.6, 0.0) + 1e-6);
  EXPECT_LE(out.y(), s.allowedClosingSpeed(3.2, 0.0) + 1e-6);
  EXPECT_GT(out.y(), 0.0);
  EXPECT_GE(s.last().obstacles, 2);
}

TEST(SafetyLayer, MapObstaclesLimitLikeScansAndBadOnesAreIgnored) {
  SafetyLayer s = layer();
  const msg::SensorFrame empty = frameIn({}, 1.0);  // fresh scans with nothing in range
  // A soffit 2.6 m above (the map says so) and a descent that is fine.
  std::vector<MapObstacle> map = {{Vec3(0.0, 0.0, 2.0), 2.6},
                                  {Vec3(NAN, 0.0, 0.0), 1.0},
                                  {Vec3::Zero(), 1.0},
                                  {Vec3::UnitX(), -1.0}};
  const auto out = s.apply(command(Vec3(0.2, 0.0, 1.4)), empty, false, map);
  EXPECT_EQ(out.linear_body.x(), 0.2);
  EXPECT_NEAR(out.linear_body.z(), s.allowedClosingSpeed(2.6, 0.0), 1e-9);
  EXPECT_EQ(s.last().ignored_map_obstacles, 3);
  ASSERT_TRUE(s.last().limiting.has_value());
  EXPECT_EQ(s.last().limiting->source, ObstacleSource::kMap);
  ASSERT_EQ(s.events().size(), 1U);
  EXPECT_NE(s.events()[0].reason.find("(map)"), std::string::npos) << s.events()[0].reason;
  // The mapped terrain below is where a landing goes; a mapped soffit above still counts.
  const std::vector<MapObstacle> terrain = {{-Vec3::UnitZ(), 1.0}, {Vec3::UnitZ(), 2.1}};
  const auto landing = s.apply(command(Vec3(0.0, 0.0, -0.5)), empty, true, terrain);
  EXPECT_EQ(landing.linear_body.z(), -0.5);
  EXPECT_EQ(s.apply(command(Vec3(0.0, 0.0, -0.5)), empty, false, terrain).linear_body.z(), 0.0);
  EXPECT_LT(s.apply(command(Vec3(0.0, 0.0, 0.5)), empty, true, terrain).linear_body.z(), 0.5);
  // Inside min_clearance_m of a mapped solid: nothing towards it.
  const auto inside = s.apply(command(Vec3(0.0, 0.0, 0.5)), empty, false,
                              {{Vec3::UnitZ(), 1.5}});
  EXPECT_EQ(inside.linear_body.z(), 0.0);
}

TEST(SafetyLayer, GroundBelowIsAnObstacleExceptOnTakeOffAndLanding) {
  const std::vector<Box> ground = {{{-60.0, -60.0, -1.0}, {60.0, 60.0, 0.0}}};
  const msg::SensorFrame frame = frameIn(ground, 1.0, Vec3(0.0, 0.0, 1.2));
  const Vec3 descend(0.0, 0.0, -0.5);
  SafetyLayer flying = layer();
  EXPECT_NEAR(flying.apply(command(descend), frame, false).linear_body.z(), 0.0, 1e-9);
  SafetyLayer landing = layer();
  EXPECT_EQ(landing.apply(command(descend), frame, true).linear_body, descend);
  EXPECT_EQ(landing.interventions(), 0);
}

TEST(SafetyLayer, SpecksAndTheAirframeAreNotObstacles) {
  msg::SensorFrame frame = frameIn({}, 1.0);
  frame.horizontal.ranges[360] = 1.0f;  // one return straight ahead
  frame.horizontal.ranges[370] = 0.2f;  // and a few on the airframe
  frame.horizontal.ranges[371] = 0.2f;
  frame.horizontal.ranges[372] = 0.2f;
  SafetyLayer s = layer();
  const Vec3 v(1.0, 0.0, 0.0);
  EXPECT_EQ(s.apply(command(v), frame, false).linear_body, v);
  // Three returns together are something.
  frame.horizontal.ranges[359] = 1.0f;
  frame.horizontal.ranges[361] = 1.0f;
  EXPECT_NEAR(s.apply(command(v), frame, false).linear_body.x(), 0.0, 1e-3);
}

TEST(SafetyLayer, StaleStreamHolds) {
  SafetyLayer s = layer();
  const Vec3 v(0.4, 0.2, 0.1);
  msg::SensorFrame frame = frameIn({}, 1.0);
  EXPECT_EQ(s.apply(command(v, 0.1), frame, false).linear_body, v);
  frame.horizontal_fresh = frame.vertical_fresh = false;
  for (const double t : {1.5, 2.0}) {  // within the timeout the last scans still count
    frame.stamp_s = t;
    EXPECT_EQ(s.apply(command(v, 0.1), frame, false).linear_body, v) << t;
  }
  frame.stamp_s = 2.1;
  const auto held = s.apply(command(v, 0.1), frame, false);
  EXPECT_EQ(held.linear_body, Vec3::Zero());
  EXPECT_EQ(held.yaw_rate, 0.0);
  EXPECT_EQ(s.interventions(), 1);
  EXPECT_EQ(s.events().back().rule, SafetyRule::kStale);
  frame.stamp_s = NAN;  // a broken clock is stale too
  EXPECT_EQ(s.apply(command(v), frame, false).linear_body, Vec3::Zero());
  frame.stamp_s = 2.6;
  frame.horizontal_fresh = true;
  EXPECT_EQ(s.apply(command(v, 0.1), frame, false).linear_body, v);
  EXPECT_EQ(s.interventions(), 1);  // one episode
}

TEST(SafetyLayer, AScannerThatStoppedNoLongerCounts) {
  // The ground 1.5 m below in the vertical scan; then only the horizontal scanner delivers.
  const std::vector<Box> ground = {{{-60.0, -60.0, -1.0}, {60.0, 60.0, 0.0}}};
  msg::SensorFrame frame = frameIn(ground, 1.0, Vec3(0.0, 0.0, 1.5));
  SafetyLayer s = layer();
  const Vec3 descend(0.0, 0.0, -0.3);
  EXPECT_NEAR(s.apply(command(descend), frame, false).linear_body.z(), 0.0, 1e-9);
  frame.vertical_fresh = false;
  frame.stamp_s = 2.6;
  EXPECT_EQ(s.apply(command(descend), frame, false).linear_body, descend);
}

TEST(SafetyLayer, CountsEpisodesOnceAndLogsThem) {
  SafetyLayer s = layer();
  const Vec3 v(1.0, 0.0, 0.0);
  double t = 0.0;
  for (int i = 0; i < 6; ++i, t += 0.5) s.apply(command(v), frameIn({wallAhead(2.4)}, t), false);
  EXPECT_EQ(s.interventions(), 1);
  ASSERT_EQ(s.events().size(), 1U);
  const SafetyEvent& begun = s.events()[0];
  EXPECT_EQ(begun.rule, SafetyRule::kClearance);
  EXPECT_EQ(begun.decision, "safety_limit");
  EXPECT_NEAR(begun.removed_mps, 1.0 - s.allowedClosingSpeed(2.4, 0.0), 1e-6);
  EXPECT_NE(begun.reason.find("2.40 m away"), std::string::npos) << begun.reason;
  EXPECT_NE(begun.reason.find(" scan)"), std::string::npos) << begun.reason;
  // Clear of the wall for release_s: the episode ends; the next limit is a new one.
  for (int i = 0; i < 3; ++i, t += 0.5) s.apply(command(v), frameIn({wallAhead(9.0)}, t), false);
  ASSERT_EQ(s.events().size(), 2U);
  EXPECT_EQ(s.events()[1].decision, "safety_release");
  s.apply(command(v), frameIn({wallAhead(2.4)}, t), false);
  EXPECT_EQ(s.interventions(), 2);
  // Too fast and too close at once: two rules, two episodes.
  s.apply(command(Vec3(3.0, 0.0, 0.0), 2.0), frameIn({wallAhead(2.4)}, t + 0.5), false);
  EXPECT_EQ(s.interventions(), 3);
  EXPECT_EQ(s.events().back().rule, SafetyRule::kEnvelope);
}

TEST(SafetyLayer, EnvelopeIsTheLowerOfVehicleAndAutonomy) {
  SafetyConfig c;
  c.vehicle.max_speed_horizontal_mps = 1.0;  // a slower vehicle than the autonomy's 1.5
  c.vehicle.max_speed_down_mps = 0.7;
  c.max_climb_mps = 0.8;                     // the autonomy's own, lower than the vehicle's 3
  c.vehicle.max_yaw_rate_rad_s = 0.3;
  SafetyLayer s = layer(c);
  EXPECT_EQ(s.envelope().horizontal_mps, 1.0);
  EXPECT_EQ(s.envelope().sink_mps, 0.7);
  EXPECT_EQ(s.envelope().climb_mps, 0.8);
  EXPECT_EQ(s.envelope().yaw_rate_rad_s, 0.3);
  const auto out = s.apply(command(Vec3(3.0, 4.0, -2.0), -1.0), frameIn({}, 1.0), false);
  EXPECT_NEAR(out.linear_body.x(), 0.6, 1e-12);  // direction kept
  EXPECT_NEAR(out.linear_body.y(), 0.8, 1e-12);
  EXPECT_EQ(out.linear_body.z(), -0.7);
  EXPECT_EQ(out.yaw_rate, -0.3);
  const int before = s.interventions();
  const auto bad = s.apply(command(Vec3(NAN, 0.0, 0.0)), frameIn({}, 5.0), false);
  EXPECT_EQ(bad.linear_body, Vec3::Zero());
  EXPECT_EQ(s.interventions(), before + 1);
  EXPECT_NE(s.events().back().reason.find("non-finite"), std::string::npos);
}

// Issue 21's property: no command leaving the autonomy exceeds a limit, and none closes on an
// obstacle faster than it can brake, over random commands, scans, attitudes and states.
struct RandomCase {
  std::vector<Box> world;
  msg::VelocityCommand command;
  Vec3 moving = Vec3::Zero();  // the velocity estimate
  std::vector<MapObstacle> map;
  bool ground_below_ok = false;
  double roll = 0.0;
};

RandomCase randomCase(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RandomCase c;
  const int boxes = static_cast<int>(rng() % 4);
  for (int b = 0; b < boxes; ++b) {
    const Vec3 centre(6.0 * u(rng), 6.0 * u(rng), 4.0 * u(rng));
    const Vec3 half(0.1 + 2.0 * std::abs(u(rng)), 0.1 + 2.0 * std::abs(u(rng)),
                    0.1 + 2.0 * std::abs(u(rng)));
    c.world.push_back({centre - half, centre + half});
  }
  const double scale = (rng() % 3 == 0) ? 20.0 : 2.0;  // some far beyond any limit
  c.command = command(Vec3(scale * u(rng), scale * u(rng), scale * u(rng)), 3.0 * u(rng));
  c.moving = 1.0 * Vec3(u(rng), u(rng), u(rng));
  const int mapped = static_cast<int>(rng() % 3);
  for (int m = 0; m < mapped; ++m) {
    c.map.push_back({Vec3(u(rng), u(rng), u(rng)), 1.0 + 3.0 * std::abs(u(rng))});
  }
  c.ground_below_ok = rng() % 2 == 0;
  c.roll = 0.2 * u(rng);
  return c;
}

// Where the vehicle goes from moving at `now` when `commanded` is held for `hold` s and then
// zero, as the simulated autopilot responds: the attitude lag at the present velocity, then a
// first-order velocity loop of `gain`. Samples of the path until it has (nearly) stopped.
std::vector<Vec3> brakingPath(const Vec3& commanded, const Vec3& now, double hold, double lag,
                              double gain) {
  std::vector<Vec3> path;
  Vec3 x = now * lag;
  path.push_back(x);
  const int steps = 20;
  const double dt = hold / steps;
  Vec3 v = now;
  for (int i = 0; i < steps; ++i) {  // exact per step for a constant command
    const double decay = std::exp(-gain * dt);
    x += commanded * dt + (v - commanded) * (1.0 - decay) / gain;
    v = commanded + (v - commanded) * decay;
    path.push_back(x);
  }
  for (int i = 0; i < 40; ++i) {
    const double decay = std::exp(-gain * 0.1);
    x += v * (1.0 - decay) / gain;
    v *= decay;
    path.push_back(x);
  }
  return path;
}

TEST(SafetyLayer, PropertyNoOutputExceedsAnyLimit) {
  std::mt19937_64 rng(16021);
  SafetyLayer s = layer();
  const SafetyLayer::Envelope& e = s.envelope();
  const VehicleLimits& vehicle = SafetyConfig{}.vehicle;
  double t = 0.0;
  int limited = 0, checked = 0;
  for (int i = 0; i < kRandomCases; ++i, t += 0.5) {
    const RandomCase c = randomCase(rng);
    msg::SensorFrame frame = frameIn(c.world, t);
    frame.imu.roll = c.roll;
    frame.velocity.velocity_body = c.moving;
    frame.velocity.valid = true;
    const msg::VelocityCommand out = s.apply(c.command, frame, c.ground_below_ok, c.map);
    const Vec3& v = out.linear_body;
    ASSERT_TRUE(v.allFinite());
    ASSERT_LE(std::hypot(v.x(), v.y()), e.horizontal_mps + 1e-9) << i;
    ASSERT_LE(v.z(), e.climb_mps + 1e-9) << i;
    ASSERT_GE(v.z(), -e.sink_mps - 1e-9) << i;
    ASSERT_LE(std::abs(out.yaw_rate), e.yaw_rate_rad_s + 1e-12) << i;
    for (const MapObstacle& m : c.map) {
      if (m.direction_body.norm() < 1e-9) continue;
      const Vec3 dir = m.direction_body.normalized();
      // Taking off or landing, mapped solids below the level plane are the ground.
      if (c.ground_below_ok && levelUp(frame.imu).dot(dir) * m.distance_m < -0.1) continue;
      ASSERT_LE(v.dot(dir), s.allowedClosingSpeed(m.distance_m, c.moving.dot(dir)) + 1e-9) << i;
    }
    if ((out.linear_body - c.command.linear_body).norm() > 1e-3) ++limited;
    // Flown as the autopilot responds, the output brings no measured return (off the
    // airframe; the ground is ignored on take-off and landing) nearer than min_clearance_m,
    // or than the nearest obstacle already is, up to the tangent-plane tolerance: whenever the
    // present speed alone does not already carry the drone inside.
    const double nearest = s.last().nearest_m;
    if (c.ground_below_ok || c.moving.norm() * s.responseS() >= nearest - 2.0) continue;
    ++checked;
    const std::vector<Vec3> path = brakingPath(v, c.moving, s.holdS(),
                                               vehicle.attitude_time_constant_s,
                                               vehicle.horizontal_velocity_gain);
    const double floor = std::min(2.0, nearest) - 0.05 - 1e-6;
    for (bool vertical : {false, true}) {
      const msg::LaserScan& scan = vertical ? frame.vertical : frame.horizontal;
      for (std::size_t k = 0; k < scan.ranges.size(); ++k) {
        const double r = scan.ranges[k];
        if (!std::isfinite(r) || r <= 0.3) continue;
        const double b = scan.angle_min + static_cast<double>(k) * scan.angle_increment;
        const Vec3 p = r * (vertical ? Vec3(std::cos(b), 0.0, std::sin(b))
                                     : Vec3(std::cos(b), std::sin(b), 0.0));
        for (const Vec3& x : path) {
          ASSERT_GE((p - x).norm(), floor)
              << i << " ray " << k << " at " << r << " m, out " << v.transpose();
        }
      }
    }
  }
  EXPECT_GT(limited, kRandomCases / 3);  // the cases did test the limits
  EXPECT_GT(checked, kRandomCases / 5);
}

// The same property through the Supervisor facade, issue 21's: over random plans (hops and
// every routine, a launch and a landing point or none), random scans (structure where the
// plan expects it or not, frames without fresh scans, gaps) and the states they drive the
// supervisor through, nothing leaves outside the envelope. The core is configured to ask for
// more than the envelope allows (a 3 m/s back-away and hops), so the layer has work to do;
// step() cannot bypass it.
planning::Plan randomPlan(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  planning::Plan plan;
  plan.bridge = "random";
  const int legs = 1 + static_cast<int>(rng() % 5);
  Vec3 at(10.0 * u(rng), 10.0 * u(rng), 5.0 + 5.0 * std::abs(u(rng)));
  if (rng() % 2 == 0) plan.launch = at;
  static const char* kNames[] = {"A", "B", "C", "D", "E"};
  for (int k = 0; k < legs; ++k) {
    const Vec3 next = at + Vec3(10.0 * u(rng), 10.0 * u(rng), 5.0 * u(rng));
    if (rng() % 3 == 0) {
      plan.legs.push_back(test::hopLeg(kNames[k], at, next));
    } else {
      const auto routine = static_cast<bridge::Routine>(rng() % 8);
      plan.legs.push_back(test::surfaceLeg(kNames[k], routine, at, next));
    }
    at = next;
  }
  if (rng() % 2 == 0) plan.landing = at;
  return plan;
}

TEST(SafetyLayer, PropertySupervisorOutputStaysInsideTheEnvelope) {
  std::mt19937_64 rng(21002);
  SupervisorConfig config = defaultSupervisorConfig();
  config.back_away_speed_mps = 3.0;  // the core may ask 4× this
  config.hop_speed_mps = 3.0;
  int steps = 0, limited = 0;
  for (int p = 0; p < 20; ++p) {
    Supervisor supervisor(randomPlan(rng), config, perception::defaultPerceptionConfig());
    const SafetyLayer::Envelope& e = supervisor.safety().envelope();
    double t = 0.0;
    for (int i = 0; i < kRandomCases / 20 && !supervisor.aborted() && !supervisor.finished();
         ++i) {
      t += (rng() % 20 == 0) ? 2.5 : 0.5;  // now and then a gap
      const RandomCase c = randomCase(rng);
      msg::SensorFrame frame = frameIn(c.world, t);
      frame.horizontal_fresh = rng() % 10 != 0;
      frame.vertical_fresh = rng() % 10 != 0;
      frame.imu.roll = c.roll;
      frame.imu.yaw_rate = 0.3 * c.roll;
      frame.velocity.velocity_body = c.moving;
      frame.velocity.valid = rng() % 4 != 0;
      const msg::VelocityCommand out = supervisor.step(frame);
      ++steps;
      ASSERT_TRUE(out.linear_body.allFinite());
      ASSERT_TRUE(std::isfinite(out.yaw_rate));
      ASSERT_LE(std::hypot(out.linear_body.x(), out.linear_body.y()), e.horizontal_mps + 1e-9);
      ASSERT_LE(out.linear_body.z(), e.climb_mps + 1e-9);
      ASSERT_GE(out.linear_body.z(), -e.sink_mps - 1e-9);
      ASSERT_LE(std::abs(out.yaw_rate), e.yaw_rate_rad_s + 1e-12);
      const SafetyStep& step = supervisor.safetyStep();
      ASSERT_EQ(out.linear_body, step.output.linear_body);
      if ((step.input.linear_body - out.linear_body).norm() > 1e-3) ++limited;
    }
    std::size_t begun = 0;
    for (const SafetyEvent& ev : supervisor.safetyEvents()) begun += ev.begins ? 1 : 0;
    EXPECT_EQ(static_cast<std::size_t>(supervisor.safetyInterventions()), begun);
  }
  EXPECT_GT(steps, kRandomCases / 4);
  EXPECT_GT(limited, 0);  // the core did ask for too much, and the layer cut it
}

TEST(SafetyConfigCheck, NamesTheFieldAndReadsTheSection) {
  SafetyConfig c;
  EXPECT_FALSE(validate(c).has_value());
  c.min_clearance_m = -1.0;
  ASSERT_TRUE(validate(c).has_value());
  EXPECT_NE(validate(c)->find("safety.min_clearance_m"), std::string::npos) << *validate(c);
  c = SafetyConfig{};
  c.vehicle.max_thrust_to_weight = 0.9;
  EXPECT_NE(validate(c).value_or("").find("max_thrust_to_weight"), std::string::npos);
  EXPECT_THROW(layer(c), InputError);

  const std::string text =
      "safety:\n  min_clearance_m: 2.5\n  max_yaw_rate_deg_s: 20\n  min_returns: 4\n";
  const auto root = yaml::MapReader::root(yaml::parseText(text, "m.yaml"), "m.yaml");
  SafetyConfig read;
  readSafetyConfig(*root.optionalMap("safety"), read);
  EXPECT_EQ(read.min_clearance_m, 2.5);
  EXPECT_NEAR(read.max_yaw_rate_rad_s, geometry::degToRad(20.0), 1e-12);
  EXPECT_EQ(read.min_returns, 4);
  for (const char* bad : {"safety:\n  min_clearance_m: 0\n", "safety:\n  brake_fraction: 2\n",
                          "safety:\n  min_clearence_m: 2\n"}) {
    const auto r = yaml::MapReader::root(yaml::parseText(bad, "m.yaml"), "m.yaml");
    SafetyConfig scratch;
    try {
      readSafetyConfig(*r.optionalMap("safety"), scratch);
      ADD_FAILURE() << bad;
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("m.yaml:2"), std::string::npos) << error.what();
    }
  }
}

}  // namespace
}  // namespace bi::autonomy
