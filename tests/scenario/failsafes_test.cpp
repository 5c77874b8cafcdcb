// The supervisor's failsafes with the fault injected in the simulator, during a GR sweep of the
// right girder face (the paper's main routine) on bridges/span-set-back.yaml: a LiDAR lost for
// 2 s, both LiDARs silent for 2 s, a gust of 8 m/s towards the girder, a scan full of spurious
// returns, and the command stream gone stale for 2 s. Each shows the vehicle never comes
// within the minimum clearance (truth) and that the supervisor holds, backs away or waits as
// designed, then resumes and finishes the leg.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "faulty_autopilot.hpp"
#include "scenario.hpp"

namespace bi::scenario {
namespace {

using bridge::Routine;

constexpr const char* kBridge = "span-set-back.yaml";

// GR along girder B from 4 m into the span (clear of column A, see routines_test.cpp for why
// the sweep from the column itself is disabled) to the exit node over column C: 20 m, 40 s.
planning::Plan midSpanGirderRight(const bridge::Surfaces& surfaces) {
  planning::Plan plan = oneLegPlan(surfaces, "B", Routine::GR);
  planning::Leg& leg = plan.legs.front();
  leg.entry.position.x() = 4.0;
  leg.length_m = (leg.exit.position - leg.entry.position).norm();
  leg.duration_s = leg.length_m / plan.nominal_speed_mps;
  plan.length_m = leg.length_m;
  plan.duration_s = leg.duration_s;
  return plan;
}

// The leg still ends on its cue over the far column (x = 24).
void expectLegCompleted(const Flight& f) {
  const auto& r = f.run.result;
  ASSERT_EQ(r.outcome, mission::Outcome::Completed) << describe(f);
  ASSERT_FALSE(r.switches.empty());
  EXPECT_TRUE(r.switches.back().cue == "column_below" ||
              r.switches.back().cue == "surface_end_left")
      << describe(f);
  EXPECT_NEAR(legEndSample(f).position.x(), 24.0, 1.5) << describe(f);
}

// Truth from the fault's start: clearance and climb over the fault and the 10 s after it (the
// recovery); drift and PX4's hold over the fault itself plus one control period.
struct Window {
  double min_clearance_m = 1e9;
  double max_speed_mps = 0.0;
  double max_drift_m = 0.0;     // from where the vehicle was when the fault began
  double max_approach_m = 0.0;  // of that, towards +y (the right girder face)
  int holding_samples = 0;      // PX4 in hold (no fresh setpoint)
  double max_climb_m = 0.0;     // above where the fault began (towards a soffit overhead)
};

Window window(const Flight& f, double from_t, double to_t) {
  Window w;
  const geometry::Vec3* start = nullptr;
  for (const auto& s : f.run.log.trajectory) {
    if (s.t_s < from_t || s.t_s > to_t + 10.0) continue;
    if (start == nullptr) start = &s.position;
    w.min_clearance_m = std::min(w.min_clearance_m, s.clearance_m);
    w.max_climb_m = std::max(w.max_climb_m, s.position.z() - start->z());
    if (s.t_s > to_t + 0.5) continue;
    w.max_speed_mps = std::max(w.max_speed_mps, s.velocity.norm());
    w.max_drift_m = std::max(w.max_drift_m, (s.position - *start).norm());
    w.max_approach_m = std::max(w.max_approach_m, s.position.y() - start->y());
    if (s.holding) ++w.holding_samples;
  }
  return w;
}

// The vehicle never came within the minimum clearance (truth), over the fault's window nor
// anywhere else in the mission.
void expectStayedClear(const Flight& f, const Window& w) {
  EXPECT_GE(w.min_clearance_m, kMinClearanceM) << describe(f);
  EXPECT_GE(f.run.result.min_clearance_m, kMinClearanceM);
}

// The supervisor's first hold from the fault's start, for `state` ("lost": its reference is
// gone; "stale": no fresh frame) and within `within_s` of that start (no bound by default).
// The hold, or nullptr (the test failed) when it never held.
const mission::AutopilotEvent* expectHeld(
    const Flight& f, const FaultLog& faults, const char* state,
    double within_s = std::numeric_limits<double>::infinity()) {
  const auto* hold = findEvent(f, "hold", faults.first_t_s);
  EXPECT_NE(hold, nullptr) << "the supervisor never held\n" << describe(f);
  if (hold == nullptr) return nullptr;
  EXPECT_EQ(hold->state, state) << describe(f);
  EXPECT_LE(hold->t_s, faults.first_t_s + within_s) << describe(f);
  return hold;
}

// A flight with one fault injected: what the injector did, and the window around the fault.
struct FaultedFlight {
  Flight flight;
  FaultLog faults;
  Window window;
};

void print(const char* label, const FaultedFlight& ff) {
  printIfVerbose(ff.flight);
  const auto& r = ff.flight.run.result;
  const Window& w = ff.window;
  std::printf("%s: fault %.1f–%.1f s (follow from %.1f s), %s at %.1f s, window: min clearance "
              "%.2f m, max speed %.2f m/s, drift %.2f m (%.2f m towards +y), %d hold "
              "samples; "
              "mission min clearance %.2f m, standoff RMS %.3f m\n",
              label, ff.faults.first_t_s, ff.faults.last_t_s, ff.faults.follow_t_s,
              std::string(mission::toString(r.outcome)).c_str(), r.sim_time_s, w.min_clearance_m,
              w.max_speed_mps, w.max_drift_m, w.max_approach_m, w.holding_samples,
              r.min_clearance_m,
              r.standoff_rms_m);
}

// Seeds the injector's spurious returns (the other faults draw nothing).
constexpr std::uint64_t kFaultSeed = 99;

// Flies `plan` with `fault` injected between the mission loop and the autopilot, measures the
// window around the fault and prints the figures under `label`: where every fault test starts.
FaultedFlight flyWithFault(const Scene& s, const planning::Plan& plan, const char* label,
                           const Fault& fault) {
  std::unique_ptr<FaultyAutopilot> faulty;
  FaultedFlight out;
  out.flight = fly(s, plan, FlightSetup{}, [&](mission::Autopilot& real) -> mission::Autopilot& {
    faulty = std::make_unique<FaultyAutopilot>(real, std::vector<Fault>{fault}, kFaultSeed);
    return *faulty;
  });
  out.faults = faulty->log();
  out.window = window(out.flight, out.faults.first_t_s, out.faults.last_t_s);
  print(label, out);
  return out;
}

// The same on the mid-span GR sweep of the right girder face of kBridge.
FaultedFlight flyMidSpanSweepWithFault(const char* label, const Fault& fault) {
  const Scene& s = scene(kBridge);
  return flyWithFault(s, midSpanGirderRight(s.bridge.surfaces), label, fault);
}

// Lost LiDAR: the vertical scanner (the web's cross-section: GR's standoff and top edge)
// returns nothing for 2 s. The supervisor must hold (reference lost), re-acquire when it comes
// back, and go on.
TEST(FailsafeScenario, LostLidarForTwoSecondsHoldsThenReacquires) {
  const auto [f, faults, w] = flyMidSpanSweepWithFault(
      "lost vertical LiDAR 2 s", {FaultKind::kBlankLidar, 10.0, 2.0, Scanner::kVertical});
  EXPECT_GE(faults.blanked_scans, 3);  // 2 s at 2 Hz
  const auto* hold = expectHeld(f, faults, "lost", 1.0);
  ASSERT_NE(hold, nullptr);
  EXPECT_NE(findEvent(f, "acquire", hold->t_s), nullptr) << describe(f);  // re-acquired
  EXPECT_LT(w.max_drift_m, 0.6);  // held, did not wander
  expectStayedClear(f, w);
  expectLegCompleted(f);
}

// The same LiDAR lost for good (15 s, past lost_timeout_s = 10 s): hold, then abort the leg
// (and the mission) safely, holding clear of the web instead of flying on blind.
TEST(FailsafeScenario, LidarLostForGoodAbortsSafely) {
  const auto [f, faults, w] = flyMidSpanSweepWithFault(
      "vertical LiDAR lost for good", {FaultKind::kBlankLidar, 10.0, 15.0, Scanner::kVertical});
  const auto& r = f.run.result;
  EXPECT_EQ(r.outcome, mission::Outcome::Aborted) << describe(f);
  const auto* hold = expectHeld(f, faults, "lost");
  const auto* abort = findEvent(f, "abort", faults.first_t_s);
  ASSERT_NE(hold, nullptr);
  ASSERT_NE(abort, nullptr) << describe(f);
  // After the lost timeout, not before, and while the LiDAR is still out.
  EXPECT_NEAR(abort->t_s - hold->t_s, 10.0, 1.1) << describe(f);
  EXPECT_LT(abort->t_s, faults.last_t_s + 0.01);
  // Zero velocity on PX4's drifting estimate for 10 s (measured 0.95 m, stopping included).
  EXPECT_LT(w.max_drift_m, 1.5);
  EXPECT_GE(r.min_clearance_m, kMinClearanceM);
}

// Stale or missing scans: neither LiDAR delivers a scan for 2 s. Past the scan timeout (1 s)
// the supervisor commands zero velocity, and resumes when scans come back.
TEST(FailsafeScenario, SilentLidarsForTwoSecondsHoldThenResume) {
  const auto [f, faults, w] = flyMidSpanSweepWithFault(
      "both LiDARs silent 2 s", {FaultKind::kSilentLidar, 10.0, 2.0, Scanner::kBoth});
  EXPECT_GE(faults.silenced_scans, 6);
  expectHeld(f, faults, "stale", 1.6);
  EXPECT_LT(w.max_drift_m, 1.2);
  expectStayedClear(f, w);
  expectLegCompleted(f);
}

// A gust of 8 m/s peak, (1 − cos) over 3 s, blowing straight at the girder (+y) while GR
// sweeps it: the standoff loop, the clearance failsafe and PX4 must keep the drone off the face.
void gustTowardsTheGirder(double mean_wind_mps) {
  FlightSetup setup;
  setup.simulator.wind.mean_speed_mps = mean_wind_mps;
  setup.simulator.wind.toward_deg = 90.0;
  sim::GustEvent gust;
  gust.start_s = 20.0;  // the sweep is under way by then (acquired within a few seconds)
  gust.duration_s = 3.0;
  gust.peak_mps = 8.0;
  gust.toward_deg = 90.0;
  setup.simulator.wind.gusts.push_back(gust);
  const Scene& s = scene(kBridge);
  const planning::Plan plan = midSpanGirderRight(s.bridge.surfaces);
  const Flight f = fly(s, plan, setup);
  // The gust really blew: the wind at the vehicle reached about 8 m/s towards +y during it.
  double max_wind_y = 0.0;
  bool following_at_gust = false;
  for (const auto& x : f.run.log.trajectory) {
    if (x.t_s >= gust.start_s && x.t_s <= gust.start_s + gust.duration_s) {
      max_wind_y = std::max(max_wind_y, x.wind.y());
      following_at_gust = following_at_gust || x.following;
    }
  }
  const Window w = window(f, gust.start_s, gust.start_s + gust.duration_s);
  printIfVerbose(f);
  std::printf("gust 8 m/s towards the girder on a %.0f m/s mean wind: wind at the vehicle up to "
              "%.2f m/s, pushed %.2f m towards the girder, window min clearance %.2f m, mission "
              "min clearance %.2f m, standoff RMS %.3f m, %s\n",
              mean_wind_mps, max_wind_y, w.max_approach_m, w.min_clearance_m,
              f.run.result.min_clearance_m, f.run.result.standoff_rms_m,
              std::string(mission::toString(f.run.result.outcome)).c_str());
  EXPECT_TRUE(following_at_gust) << describe(f);
  EXPECT_GT(max_wind_y, mean_wind_mps + 7.5);
  expectStayedClear(f, w);
  expectLegCompleted(f);
}

// Calm air plus the gust (measured: pushed 1.55 m towards the web, closest approach 2.98 m with
// the closing-speed band; 2.70 m without it, 2.499 m before ba02083's soft repulsion).
TEST(FailsafeScenario, GustOfEightMetresPerSecondTowardsTheGirderStaysClear) {
  gustTowardsTheGirder(0.0);
}

// The same gust on the 3 m/s mean wind of the missions, also towards the girder: the
// fix is lost as the drone leans into it (t = 21.5 s), and the clearance check, widened by the
// closing speed × reaction time (1.42 m/s: the band is 4.5 m), backs away at t = 22.0 s while
// the nearest return is still 3.30 m off (measured: pushed 2.01 m in, closest approach 2.56 m;
// 2.14 m before). Marginal on other seeds (BI_SCENARIO_SEED): 4 and 5 pass at 2.55 / 2.50 m,
// 3 fails at 2.49 m, 2 fails the wind check above (10.47 m/s at the vehicle) at 2.71 m.
TEST(FailsafeScenario, GustOfEightMetresPerSecondOnAThreeMetreWindStaysClear) {
  gustTowardsTheGirder(3.0);
}

// A scan full of spurious returns (every sample random, 0.1–15 m, all around the drone) from
// both LiDARs: the clearance check sees dozens of returns inside 2.5 m in every direction, so
// backing away has no direction; the supervisor must not fly into the girder on it, and must
// go on once the scans are clean again.
TEST(FailsafeScenario, ScanFullOfSpuriousReturnsStaysClear) {
  const auto [f, faults, w] =
      flyMidSpanSweepWithFault("spurious returns, one scan of each LiDAR",
                               {FaultKind::kSpuriousReturns, 10.0, 0.5, Scanner::kBoth});
  EXPECT_GE(faults.spurious_scans, 2);
  const auto* reaction = findEvent(f, "back_away", faults.first_t_s);
  if (reaction == nullptr) reaction = findEvent(f, "hold", faults.first_t_s);
  ASSERT_NE(reaction, nullptr) << "the supervisor ignored the close returns\n" << describe(f);
  EXPECT_LE(reaction->t_s, faults.last_t_s + 0.6) << describe(f);
  EXPECT_LT(w.max_drift_m, 1.0);
  expectStayedClear(f, w);
  expectLegCompleted(f);
}

// A stale command stream: no setpoint reaches the vehicle for 2 s (the companion computer
// stalls). PX4's offboard timeout (1 s) puts the vehicle in hold; when the stream comes back the
// supervisor sees a 2 s gap between frames, holds once, and resumes the sweep.
TEST(FailsafeScenario, StaleCommandStreamHoldsThenResumes) {
  const auto [f, faults, w] = flyMidSpanSweepWithFault(
      "stale command stream 2 s", {FaultKind::kStaleCommands, 10.0, 2.0, Scanner::kBoth});
  EXPECT_GE(faults.withheld_steps, 4);  // 2 s at 2 Hz
  // PX4 held: the vehicle was in hold for at least the second half of the outage.
  EXPECT_GE(w.holding_samples, 3);
  expectHeld(f, faults, "stale");
  EXPECT_LT(w.max_drift_m, 1.2);
  expectStayedClear(f, w);
  expectLegCompleted(f);
}

// Under the soffit (BR on bridges/span-under-over.yaml, the soffit 4.5 m above): the vertical
// scanner, which sees the soffit, lost for 2 s; then the command stream stale for 2 s. The
// drone must hold below the slab, not climb into it, and finish the sweep.
void expectSoffitSweepCompleted(const Flight& f) {
  const auto& r = f.run.result;
  ASSERT_EQ(r.outcome, mission::Outcome::Completed) << describe(f);
  ASSERT_EQ(r.switches.size(), 1U);
  EXPECT_TRUE(r.switches.back().cue == "obstacle_ahead" ||
              r.switches.back().cue == "dead_reckoning")
      << describe(f);
  EXPECT_NEAR(legEndSample(f).position.x(), 18.0, 3.0) << describe(f);
}

// BR along BOT-B with `fault` injected; also says how far the drone climbed towards the slab.
FaultedFlight flyUnderTheSoffitWithFault(const char* label, const Fault& fault) {
  const Scene& s = scene("span-under-over.yaml");
  FaultedFlight out =
      flyWithFault(s, oneLegPlan(s.bridge.surfaces, "BOT-B", Routine::BR), label, fault);
  std::printf("  climbed %.2f m towards the soffit\n", out.window.max_climb_m);
  return out;
}

TEST(FailsafeScenario, LostLidarUnderTheSoffitHoldsThenReacquires) {
  const auto [f, faults, w] = flyUnderTheSoffitWithFault(
      "lost vertical LiDAR 2 s under the soffit",
      {FaultKind::kBlankLidar, 5.0, 2.0, Scanner::kVertical});
  EXPECT_GE(faults.blanked_scans, 3);
  expectHeld(f, faults, "lost", 1.0);
  EXPECT_LT(w.max_drift_m, 0.6);
  EXPECT_LT(w.max_climb_m, 0.5);
  expectStayedClear(f, w);
  expectSoffitSweepCompleted(f);
}

TEST(FailsafeScenario, StaleCommandStreamUnderTheSoffitHoldsThenResumes) {
  const auto [f, faults, w] = flyUnderTheSoffitWithFault(
      "stale command stream 2 s under the soffit",
      {FaultKind::kStaleCommands, 5.0, 2.0, Scanner::kBoth});
  EXPECT_GE(faults.withheld_steps, 4);
  EXPECT_GE(w.holding_samples, 3);
  expectHeld(f, faults, "stale");
  EXPECT_LT(w.max_drift_m, 1.2);
  EXPECT_LT(w.max_climb_m, 0.5);
  expectStayedClear(f, w);
  expectSoffitSweepCompleted(f);
}

}  // namespace
}  // namespace bi::scenario
