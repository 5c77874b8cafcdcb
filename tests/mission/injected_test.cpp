// Missions with injected faults and in an as-built world, on the one-span bridge: each fault
// shows in the log where and when it was injected, has the effect it should have on the
// vehicle, and — for the faults the supervisor handles today — the mission still ends safely,
// never within 2 m of the structure. (A dead vertical LiDAR is not handled yet: see
// docs/simulator.md, "Injected faults"; its effect on the frames is tested in tests/sim.)

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../cli/run_command.hpp"
#include "mission/loop.hpp"
#ifdef BI_HAVE_SUPERVISOR
#include "mission/fly_bridge.hpp"
#endif

namespace bi::mission {
namespace {

std::string settingsError(const std::string& yaml) {
  try {
    (void)parseMissionSettings(yaml, "m.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(InjectedSettings, TheMissionFileReadsFaultsAndTheAsBuiltSection) {
  const auto settings = parseMissionSettings(
      "faults:\n"
      "  - {kind: lidar_blackout, start_s: 60, duration_s: 5, lidar: vertical}\n"
      "  - {kind: velocity_bias, start_s: 10, bias_y_mps: -0.2, frame: world}\n"
      "as_built:\n  error_m: 0.3\n  grade_pct: 0.05\n  seed: 9\n",
      "m.yaml");
  const auto& faults = settings.simulator.faults;
  ASSERT_EQ(faults.size(), 2u);
  EXPECT_EQ(faults[0].lidar, sim::LidarSelect::Vertical);
  EXPECT_DOUBLE_EQ(faults[0].duration_s, 5.0);
  EXPECT_EQ(faults[1].frame, sim::BiasFrame::World);
  EXPECT_DOUBLE_EQ(faults[1].bias_mps.y(), -0.2);
  EXPECT_EQ(faults[1].duration_s, sim::kForever);
  EXPECT_DOUBLE_EQ(settings.as_built.error_m, 0.3);
  EXPECT_DOUBLE_EQ(settings.as_built.grade_pct, 0.05);
  EXPECT_TRUE(std::isnan(settings.as_built.pier_along_m));
  EXPECT_TRUE(settings.as_built.has_seed);
  EXPECT_EQ(settings.as_built.seed, 9u);

  EXPECT_NE(settingsError("faults:\n  - {kind: gust, start_s: 1, peak_mps: 50}\n")
                .find("m.yaml:2:5: faults[0].peak_mps = 50 is outside [0, 40]"),
            std::string::npos);
  EXPECT_NE(settingsError("faults:\n  - {kind: gust, peak_mps: 5}\n").find("start_s"),
            std::string::npos);
  EXPECT_NE(settingsError("faults:\n  - {kind: gust, start_s: 1, lidar: both}\n")
                .find("lidar"),
            std::string::npos);
  EXPECT_NE(settingsError("faults:\n  - {kind: smoke, start_s: 1}\n").find("faults[0].kind = smoke"),
            std::string::npos);
  EXPECT_NE(settingsError("as_built:\n  error_m: 0.3\n  pier_along: 1\n").find("pier_along"),
            std::string::npos);
  EXPECT_NE(settingsError("as_built:\n  grade_pct: 9\n").find("m.yaml:2:"), std::string::npos);
}

#ifdef BI_HAVE_SUPERVISOR

const std::string kOneSpan = std::string(BI_SOURCE_DIR) + "/tests/mission/one-span.yaml";
constexpr double kSafe_m = 2.0;  // the closest approach to any solid

// Seed 2 follows girder B from 40.5 s to about 92 s: every fault starts mid-sweep at 60 s.
FlownBridge fly(const std::string& spec) {
  FlyOptions options;
  options.seed = 2;
  options.faults.push_back(sim::parseFaultSpec(spec));
  return flyBridge(kOneSpan, options);
}

const AutopilotEvent* findEvent(const FlownBridge& f, const std::string& decision, double from,
                                double to) {
  for (const auto& e : f.run.log.events) {
    if (e.decision == decision && e.t_s >= from - 1e-9 && e.t_s <= to + 1e-9) return &e;
  }
  return nullptr;
}

void expectLoggedAsInjected(const FlownBridge& f, double start, double end) {
  const auto* injected = findEvent(f, "fault_injected", start, start);
  ASSERT_NE(injected, nullptr);
  EXPECT_EQ(injected->state, "sim");
  EXPECT_NE(injected->reason.find("INJECTED FAULT"), std::string::npos);
  EXPECT_NE(injected->reason.find("expected:"), std::string::npos);
  if (std::isfinite(end)) {
    EXPECT_NE(findEvent(f, "fault_cleared", end, end), nullptr);
  }
  ASSERT_EQ(f.run.result.faults.size(), 1u);
  EXPECT_TRUE(f.run.result.faults.front().reached);
  EXPECT_DOUBLE_EQ(f.run.result.faults.front().start_s, start);
}

void expectSafe(const FlownBridge& f) {
  const auto& r = f.run.result;
  EXPECT_NE(r.outcome, Outcome::Collision);
  EXPECT_NE(r.outcome, Outcome::GroundCollision);
  EXPECT_GE(r.min_clearance_m, kSafe_m);
}

TEST(InjectedMission, ABlackoutOfBothLidarsHoldsThenResumesAndCompletes) {
  const auto f = fly("lidar_blackout:start_s=60,duration_s=3");
  expectLoggedAsInjected(f, 60.0, 63.0);
  EXPECT_NE(findEvent(f, "hold", 60.0, 61.0), nullptr);     // lost: nothing in the scans
  EXPECT_NE(findEvent(f, "acquire", 63.0, 65.0), nullptr);  // back once they return
  EXPECT_TRUE(f.run.result.completed) << toString(f.run.result.outcome);
  expectSafe(f);
}

TEST(InjectedMission, ABlackoutLongerThanTheLostTimeoutAbortsClearOfTheStructure) {
  const auto f = fly("lidar_blackout:start_s=60,duration_s=20");
  expectLoggedAsInjected(f, 60.0, sim::kForever);
  EXPECT_EQ(f.run.result.outcome, Outcome::Aborted);
  EXPECT_LT(f.run.result.sim_time_s, 80.0);  // aborted inside the blackout
  expectSafe(f);
}

TEST(InjectedMission, ADeadHorizontalLidarEndsTheMissionClearOfTheStructure) {
  const auto f = fly("lidar_dead:start_s=60,lidar=horizontal");
  expectLoggedAsInjected(f, 60.0, sim::kForever);
  EXPECT_FALSE(f.run.result.completed);
  expectSafe(f);
}

TEST(InjectedMission, AVelocityBiasIsAbsorbedByTheSurfaceFollowing) {
  const auto f = fly("velocity_bias:start_s=60,bias_x_mps=0.3");
  expectLoggedAsInjected(f, 60.0, sim::kForever);
  EXPECT_TRUE(f.run.result.completed) << toString(f.run.result.outcome);
  expectSafe(f);
}

TEST(InjectedMission, AGyroBiasLeavesTheMissionToComplete) {
  const auto f = fly("gyro_bias:start_s=60,bias_deg_s=1");
  expectLoggedAsInjected(f, 60.0, sim::kForever);
  EXPECT_TRUE(f.run.result.completed) << toString(f.run.result.outcome);
  expectSafe(f);
}

TEST(InjectedMission, AnEightMetreGustTowardsTheGirderStaysClear) {
  const auto f = fly("gust:start_s=60,peak_mps=8");
  expectLoggedAsInjected(f, 60.0, 64.0);
  double peak = 0.0;
  for (const auto& s : f.run.log.trajectory) peak = std::max(peak, s.wind.norm());
  EXPECT_NEAR(peak, 8.0, 0.3);  // calm air: the gust alone, sampled at the log rate
  EXPECT_TRUE(f.run.result.completed) << toString(f.run.result.outcome);
  expectSafe(f);
}

TEST(InjectedMission, LostCommandsPutTheAutopilotInHoldAndTheMissionGoesOn) {
  const auto f = fly("command_loss:start_s=60,duration_s=5");
  expectLoggedAsInjected(f, 60.0, 65.0);
  int holding_inside = 0, holding_elsewhere = 0;
  for (const auto& s : f.run.log.trajectory) {
    if (s.t_s < 2.0 || s.t_s > 139.0) continue;  // take-off and touchdown
    // PX4 holds from COM_OF_LOSS_T (1 s) after the last setpoint until the first one after.
    const bool inside = s.t_s > 61.5 && s.t_s < 64.9;
    const bool loss = s.t_s >= 60.0 && s.t_s <= 65.5;
    if (s.holding && inside) ++holding_inside;
    if (s.holding && !loss) ++holding_elsewhere;
    if (inside) {
      EXPECT_TRUE(s.holding) << s.t_s;
    }
  }
  EXPECT_GT(holding_inside, 10);
  EXPECT_EQ(holding_elsewhere, 0);
  EXPECT_TRUE(f.run.result.completed) << toString(f.run.result.outcome);
  expectSafe(f);
}

TEST(AsBuiltMission, ZeroErrorFliesTheDescriptionBitForBit) {
  FlyOptions plain;
  plain.seed = 3;
  FlyOptions zero = plain;
  zero.as_built_error_m = 0.0;
  const auto a = flyBridge(kOneSpan, plain);
  const auto b = flyBridge(kOneSpan, zero);
  EXPECT_FALSE(b.as_built.has_value());
  ASSERT_EQ(a.run.log.trajectory.size(), b.run.log.trajectory.size());
  for (std::size_t i = 0; i < a.run.log.trajectory.size(); ++i) {
    ASSERT_EQ(a.run.log.trajectory[i].position, b.run.log.trajectory[i].position) << i;
  }
}

TEST(AsBuiltMission, AnErrorBuildsAnotherWorldFromItsOwnSeedAndPlansOnTheDescription) {
  FlyOptions options;
  options.seed = 3;
  options.as_built_error_m = 0.3;
  const auto a = flyBridge(kOneSpan, options);
  const auto b = flyBridge(kOneSpan, options);
  FlyOptions plain;
  plain.seed = 3;
  const auto nominal = flyBridge(kOneSpan, plain);
  ASSERT_TRUE(a.as_built.has_value());
  EXPECT_DOUBLE_EQ(a.run.result.as_built_error_m, 0.3);
  EXPECT_NE(a.as_built->model.supports[0].x_m, a.bridge.model->supports[0].x_m);
  // The plan is the description's, the flight is not.
  ASSERT_TRUE(a.plan && nominal.plan);
  EXPECT_EQ(a.plan->length_m, nominal.plan->length_m);
  EXPECT_NE(a.run.log.trajectory.back().position, nominal.run.log.trajectory.back().position);
  // Deterministic.
  ASSERT_EQ(a.run.log.trajectory.size(), b.run.log.trajectory.size());
  EXPECT_EQ(a.run.log.trajectory.back().position, b.run.log.trajectory.back().position);
  expectSafe(a);
}

TEST(InjectedCommand, SimulateTakesFaultsAndAnAsBuiltErrorAndWritesThem) {
  const std::string dir = ::testing::TempDir() + "bi_mission_injected_cli";
  std::filesystem::remove_all(dir);
  const auto result = test::runCli(
      "simulate " + kOneSpan + " --out " + dir +
      " --seed 2 --as-built-error 0.2 --json --fault gust:start_s=60,peak_mps=5 --fault "
      "command_loss:start_s=70,duration_s=2");
  ASSERT_TRUE(result.exit_code == 0 || result.exit_code == 1) << result.err;
  const auto json = nlohmann::json::parse(result.out);
  EXPECT_DOUBLE_EQ(json["as_built_error_m"].get<double>(), 0.2);
  ASSERT_EQ(json["faults"].size(), 2u);
  EXPECT_EQ(json["faults"][0]["kind"], "gust");
  EXPECT_EQ(json["faults"][1]["spec"], "command_loss start_s=70 duration_s=2");
  EXPECT_DOUBLE_EQ(json["faults"][1]["end_s"].get<double>(), 72.0);
  const std::string as_built = json["outputs"]["as_built_json"].get<std::string>();
  const auto stored = nlohmann::json::parse(test::readWholeFile(as_built));
  EXPECT_EQ(stored["supports"].size(), 2u);
  EXPECT_NE(test::readWholeFile(dir + "/events.csv").find(",sim,fault_injected,"),
            std::string::npos);
  const std::string html = test::readWholeFile(dir + "/report.html");
  EXPECT_NE(html.find("<h2>As built</h2>"), std::string::npos);
  EXPECT_NE(html.find("<h2>Injected faults</h2>"), std::string::npos);

  const auto bad = test::runCli("simulate " + kOneSpan + " --out " + dir +
                                "/bad --fault lidar_blackout:start_s=10");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("duration_s is required"), std::string::npos) << bad.err;
  EXPECT_EQ(test::runCli("simulate " + kOneSpan + " --out " + dir + "/bad --as-built-error 11")
                .exit_code,
            2);
}

#endif

}  // namespace
}  // namespace bi::mission
