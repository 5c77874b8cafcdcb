// The scheduler, with stand-in children (shell scripts) that crash, hang or overlap, and with
// the real program: a crashing run is a failed run, never a failed campaign.

#include <gtest/gtest.h>

#include <algorithm>

#include "campaign/run_campaign.hpp"
#include "test_support.hpp"

namespace bi::campaign {
namespace {

using test::freshDirectory;
using test::kOneSpan;
using test::writeScript;

std::vector<RunSpec> oneSpanRuns(const std::string& seeds) {
  return campaignRuns({fileBridge(kOneSpan)}, parseSeedRange(seeds));
}

RunnerOptions options(const std::string& executable, const std::string& directory) {
  RunnerOptions o;
  o.simulate.executable = executable;
  o.directory = directory;
  o.jobs = 2;
  o.run_timeout_s = 60.0;
  return o;
}

// Seed 2's child dies of SIGSEGV; the others are the real `simulate`.
TEST(RunRuns, AChildThatCrashesIsAFailedRunAndTheOthersFly) {
  const std::string dir = freshDirectory();
  const std::string wrapper = writeScript(
      dir + "/crash-on-seed-2.sh",
      "if [ \"$6\" = 2 ]; then echo 'about to crash' >&2; kill -SEGV $$; fi\nexec " +
          std::string(BI_CLI_PATH) + " \"$@\"");
  const auto results = runRuns(oneSpanRuns("1-3"), options(wrapper, dir));
  ASSERT_EQ(results.size(), 3u);
  EXPECT_TRUE(results[0].completed) << results[0].failure;
  EXPECT_TRUE(results[2].completed) << results[2].failure;
  EXPECT_EQ(results[0].report, "runs/one-span-s1/report.html");
  EXPECT_TRUE(std::filesystem::exists(dir + "/" + results[2].report));
  EXPECT_EQ(results[1].outcome, kCrashed);
  EXPECT_FALSE(results[1].completed);
  EXPECT_NE(results[1].failure.find("signal 11"), std::string::npos) << results[1].failure;
  EXPECT_NE(results[1].failure.find("about to crash"), std::string::npos) << results[1].failure;
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(results[i].index, i);
}

TEST(RunRuns, AChildThatHangsIsKilledByTheWatchdog) {
  const std::string dir = freshDirectory();
  const std::string hang = writeScript(dir + "/hang.sh", "exec sleep 30");
  auto o = options(hang, dir);
  o.run_timeout_s = 0.5;
  const auto start = std::chrono::steady_clock::now();
  const auto results = runRuns(oneSpanRuns("1"), o);
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].outcome, kHung);
  EXPECT_LT(waited, 10.0);  // killed, not waited for
  EXPECT_GE(results[0].wall_time_s, 0.5);
}

TEST(RunRuns, NeverMoreChildrenAtOnceThanJobs) {
  const std::string dir = freshDirectory();
  const std::string log = dir + "/log.txt";
  // Each child notes its start and end in one shared log (appends of a line are atomic).
  const std::string overlap = writeScript(
      dir + "/overlap.sh", "echo start >> " + log + "\nsleep 0.3\necho end >> " + log);
  for (const std::size_t jobs : {1u, 2u}) {
    std::filesystem::remove(log);
    auto o = options(overlap, dir);
    o.jobs = jobs;
    const auto results = runRuns(oneSpanRuns("1-4"), o);
    ASSERT_EQ(results.size(), 4u);
    int at_once = 0, most = 0;
    std::istringstream in(test::readFile(log));
    for (std::string line; std::getline(in, line);) {
      at_once += line == "start" ? 1 : -1;
      most = std::max(most, at_once);
    }
    EXPECT_EQ(most, static_cast<int>(jobs));
    // The stand-in writes no mission: exit 0 without one is an error, not a completion.
    for (const auto& r : results) EXPECT_EQ(r.outcome, kError);
  }
}

TEST(RunRuns, AProgramThatCannotStartIsAFailedRun) {
  const std::string dir = freshDirectory();
  const auto results = runRuns(oneSpanRuns("1-2"), options(dir + "/no-such-program", dir));
  ASSERT_EQ(results.size(), 2u);
  for (const auto& r : results) {
    EXPECT_EQ(r.outcome, kError);
    EXPECT_NE(r.failure.find("cannot start"), std::string::npos) << r.failure;
  }
}

TEST(RunRuns, AnInterruptKillsTheChildrenAndStops) {
  const std::string dir = freshDirectory();
  const std::string hang = writeScript(dir + "/hang.sh", "exec sleep 30");
  auto o = options(hang, dir);
  const auto start = std::chrono::steady_clock::now();
  o.interrupted = [&start] {
    return std::chrono::steady_clock::now() - start > std::chrono::milliseconds(300);
  };
  const auto results = runRuns(oneSpanRuns("1-4"), o);
  EXPECT_TRUE(results.empty());
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
}

TEST(Progress, TheBarAndTheLines) {
  ProgressState state{3, 12, 2, 2, 90.0};
  EXPECT_EQ(formatBar(state, 8), "[==>     ] 3/12 runs, 2 completed, 2 running, 1m30s elapsed, "
                                 "ETA 4m30s");
  state.done = 0;
  EXPECT_NE(formatBar(state, 8).find("ETA ?"), std::string::npos);
  state.done = 12;
  EXPECT_NE(formatBar(state, 8).find("[========] 12/12"), std::string::npos);
  RunResult r;
  r.bridge = "gen-4";
  r.sim_seed = 2;
  r.outcome = kNotPlanned;
  r.refusal = "no way in";
  r.wall_time_s = 1.5;
  EXPECT_EQ(formatFinishedLine(r, {5, 9, 3, 1, 10.0}),
            "campaign: [5/9] gen-4-s2 NOT PLANNED: no way in, 1.5 s");
  EXPECT_EQ(formatDuration(7300), "2h01m");
}

}  // namespace
}  // namespace bi::campaign
