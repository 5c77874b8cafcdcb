// Reading a finished child: a flown mission (completed or failed, with the reason), a bridge
// the planner refused (simulate's exit 1 "no plan" or exit 2), a crash, a hang, anything else.

#include <gtest/gtest.h>

#include <csignal>
#include <cmath>

#include "campaign/run_result.hpp"
#include "test_support.hpp"

namespace bi::campaign {
namespace {

using test::freshDirectory;
using test::writeFile;

RunSpec spec() {
  RunSpec run;
  run.index = 4;
  run.bridge = generatedBridge(9, "unused");
  run.sim_seed = 3;
  return run;
}

ChildExit exited(int code, double wall = 1.5) {
  ChildExit exit;
  exit.code = code;
  exit.wall_time_s = wall;
  return exit;
}

const char* kAbortedMission = R"({"completed": false, "outcome": "aborted",
  "legs": [{"kind": "hop", "surface": "C", "routine": null, "start_s": 0.0, "end_s": 7.5},
           {"kind": "inspect", "surface": "B", "routine": "GL", "start_s": 7.5, "end_s": null},
           {"kind": "inspect", "surface": "A", "routine": "CD", "start_s": null, "end_s": null}],
  "coverage_min_pct": 0.0, "coverage_mean_pct": 41.5, "min_clearance_m": 2.7,
  "sim_time_s": 96.0, "time_limit_s": 400.0})";

const char* kEvents =
    "t_s,leg,state,decision,reason\n"
    "7.500,1,acquire,acquire,\"hop to C done: acquire GL B (standoff 4.50 m, no motion)\"\n"
    "96.000,1,aborted,abort,\"reference of GL B lost for 10.50 s (timeout 10.00 s); holding "
    "position, mission aborted\"\n";

TEST(ReadRunResult, AFlownMissionThatAbortedSaysWhereAndWhy) {
  const std::string campaign = freshDirectory();
  const std::string dir = campaign + "/runs/gen-9-s3";
  writeFile(dir + "/mission.json", kAbortedMission);
  writeFile(dir + "/events.csv", kEvents);
  writeFile(dir + "/report.html", "<html></html>");
  const RunResult r = readRunResult(spec(), exited(1), campaign, dir, 60.0);
  EXPECT_EQ(r.index, 4u);
  EXPECT_EQ(r.bridge, "gen-9");
  EXPECT_EQ(r.bridge_seed, 9u);
  EXPECT_EQ(r.sim_seed, 3u);
  EXPECT_EQ(r.planned, true);
  EXPECT_EQ(r.outcome, "aborted");
  EXPECT_FALSE(r.completed);
  EXPECT_DOUBLE_EQ(r.coverage_mean_pct, 41.5);
  EXPECT_DOUBLE_EQ(r.min_clearance_m, 2.7);
  EXPECT_DOUBLE_EQ(r.sim_time_s, 96.0);
  EXPECT_DOUBLE_EQ(r.wall_time_s, 1.5);
  EXPECT_EQ(r.failure,
            "aborted on leg 2 of 3 (inspect GL B) at 96 s: reference of GL B lost for 10.50 s "
            "(timeout 10.00 s); holding position, mission aborted");
  EXPECT_EQ(r.report, "runs/gen-9-s3/report.html");
  EXPECT_TRUE(r.refusal.empty());
}

TEST(ReadRunResult, ACompletedMissionHasNoFailureAndPrefersTheChildsJson) {
  const std::string campaign = freshDirectory();
  const std::string dir = campaign + "/runs/gen-9-s3";
  // simulate --json's stdout is read first; a stale mission.json must not win over it.
  writeFile(dir + "/simulate.json",
            R"({"completed": true, "outcome": "completed", "coverage_min_pct": 97.5,
                "coverage_mean_pct": 99.0, "min_clearance_m": 3.1, "sim_time_s": 158.0})");
  writeFile(dir + "/mission.json", kAbortedMission);
  const RunResult r = readRunResult(spec(), exited(0), campaign, dir, 60.0);
  EXPECT_TRUE(r.completed);
  EXPECT_EQ(r.outcome, "completed");
  EXPECT_DOUBLE_EQ(r.coverage_min_pct, 97.5);
  EXPECT_TRUE(r.failure.empty());
  EXPECT_TRUE(r.report.empty());  // no report.html was written
}

TEST(ReadRunResult, TimeoutsAndCollisionsNameTheLeg) {
  nlohmann::json mission = nlohmann::json::parse(kAbortedMission);
  mission["outcome"] = "timeout";
  EXPECT_EQ(missionFailure(mission, ""),
            "the watchdog's limit of 400 s simulated passed on leg 2 of 3 (inspect GL B)");
  mission["outcome"] = "collision";
  EXPECT_EQ(missionFailure(mission, ""), "touched the structure on leg 2 of 3 (inspect GL B) at 96 s");
  mission["outcome"] = "ground_collision";
  EXPECT_EQ(missionFailure(mission, ""), "hit the terrain on leg 2 of 3 (inspect GL B) at 96 s");
  mission["completed"] = true;
  EXPECT_EQ(missionFailure(mission, ""), "");
}

TEST(ReadRunResult, NoPlanIsARefusalWithThePlannersReason) {
  const std::string campaign = freshDirectory();
  const std::string dir = campaign + "/runs/gen-9-s3";
  writeFile(dir + "/simulate.log",
            "error: b.yaml: no plan: no order of the surfaces keeps the structure in view\n");
  RunResult r = readRunResult(spec(), exited(1), campaign, dir, 60.0);
  EXPECT_EQ(r.planned, false);
  EXPECT_EQ(r.outcome, kNotPlanned);
  EXPECT_EQ(r.refusal, "no order of the surfaces keeps the structure in view");
  EXPECT_FALSE(r.completed);

  writeFile(dir + "/simulate.log",
            "warning: something\nerror: b.yaml: surface L-A cannot be reached while keeping the "
            "structure in view\n");
  r = readRunResult(spec(), exited(2), campaign, dir, 60.0);
  EXPECT_EQ(r.planned, false);
  EXPECT_EQ(r.outcome, kNotPlanned);
  EXPECT_EQ(r.refusal, "b.yaml: surface L-A cannot be reached while keeping the structure in view");
}

TEST(ReadRunResult, ACrashIsAFailedRunWithTheSignal) {
  const std::string campaign = freshDirectory();
  const std::string dir = campaign + "/runs/gen-9-s3";
  writeFile(dir + "/simulate.log", "==1==ERROR: AddressSanitizer: heap-use-after-free\nmore\n");
  ChildExit crash;
  crash.kind = ChildExit::Signalled;
  crash.signal = SIGSEGV;
  const RunResult r = readRunResult(spec(), crash, campaign, dir, 60.0);
  EXPECT_EQ(r.outcome, kCrashed);
  EXPECT_FALSE(r.planned.has_value());
  EXPECT_FALSE(r.completed);
  EXPECT_NE(r.failure.find("crashed: signal 11"), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("heap-use-after-free"), std::string::npos) << r.failure;
}

TEST(ReadRunResult, AHangNamesTheWatchdog) {
  const std::string campaign = freshDirectory();
  ChildExit hang;
  hang.kind = ChildExit::KilledByWatchdog;
  const RunResult r = readRunResult(spec(), hang, campaign, campaign + "/runs/none", 42.0);
  EXPECT_EQ(r.outcome, kHung);
  EXPECT_NE(r.failure.find("no result after 42 s"), std::string::npos) << r.failure;
}

TEST(ReadRunResult, AnyOtherEndIsAnErrorWithTheExit) {
  const std::string campaign = freshDirectory();
  const std::string dir = campaign + "/runs/x";
  writeFile(dir + "/simulate.log", "terminate called after throwing an instance of 'x'\n");
  const RunResult r = readRunResult(spec(), exited(1), campaign, dir, 60.0);
  EXPECT_EQ(r.outcome, kError);
  EXPECT_NE(r.failure.find("exit code 1 and left no mission.json"), std::string::npos);
  EXPECT_NE(r.failure.find("terminate called"), std::string::npos) << r.failure;
  EXPECT_EQ(readRunResult(spec(), exited(7), campaign, dir, 60.0).outcome, kError);
}

TEST(SimulateArguments, PassTheRunsSettingsOn) {
  SimulateCall call{"/bin/bi", "/m.yaml", 3.0};
  RunSpec run = spec();
  run.bridge.path = "/b.yaml";
  const auto argv = simulateArguments(call, run, "/out/runs/gen-9-s3");
  const std::vector<std::string> expected = {"/bin/bi", "simulate", "/b.yaml", "--out",
                                             "/out/runs/gen-9-s3", "--seed", "3", "--wind", "3",
                                             "--mission", "/m.yaml", "--json", "--quiet"};
  EXPECT_EQ(argv, expected);
  call.wind_mps.reset();
  call.mission_path.clear();
  EXPECT_EQ(simulateArguments(call, run, "d").size(), 9u);
}

}  // namespace
}  // namespace bi::campaign
