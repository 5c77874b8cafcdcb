// `bridgeinspect campaign` end to end on the short one-span bridge: the help, bad input (exit
// 2 with one clear line), a campaign's outputs and exit code, shards merged into the whole,
// and a bridge the planner refuses.

#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "../cli/run_command.hpp"
#include "test_support.hpp"

namespace bi::campaign {
namespace {

using bi::test::runCli;
using test::freshDirectory;
using test::kOneSpan;
using test::readFile;

nlohmann::json readJson(const std::string& path) { return nlohmann::json::parse(readFile(path)); }

TEST(CampaignCommand, HelpExplainsEveryOptionWithUnits) {
  const auto result = runCli("campaign --help");
  EXPECT_EQ(result.exit_code, 0);
  for (const char* piece :
       {"--generate", "--first-seed", "--seeds", "--wind", "m/s", "--mission", "--out", "--jobs",
        "--shard", "K/N", "--run-timeout", "wall seconds", "--merge", "--json", "--quiet",
        "campaign.json", "campaign.html", "coverage_min_pct (%)", "min_clearance_m (m)",
        "Exit codes", "Slurm"}) {
    EXPECT_NE(result.out.find(piece), std::string::npos) << piece;
  }
}

// One clear line on stderr and exit 2 for each; nothing flown.
TEST(CampaignCommand, BadInputExitsTwoWithOneLineNamingWhat) {
  const std::string dir = freshDirectory();
  const std::string out = " --out " + dir + "/o";
  const std::string photo = std::string(BI_SOURCE_DIR) + "/examples/paper-five-span-photo.yaml";
  test::writeFile(dir + "/bad-mission.yaml", "wind:\n  mean_speed_mps: 3\n  turbulance_scale: 1\n");
  std::filesystem::create_directories(dir + "/empty");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"campaign" + out, "no bridges"},
      {"campaign " + kOneSpan, "--out"},
      {"campaign /nonexistent/b.yaml" + out, "/nonexistent/b.yaml: no such bridge file"},
      {"campaign " + photo + out, "model form"},
      {"campaign " + kOneSpan + " --seeds 5-2" + out, "--seeds"},
      {"campaign " + kOneSpan + " --seeds x" + out, "is not a seed range"},
      {"campaign " + kOneSpan + " --shard 3/2" + out, "is not a shard"},
      {"campaign " + kOneSpan + " --shard 1" + out, "is not a shard"},
      {"campaign " + kOneSpan + " --wind 99" + out, "--wind"},
      {"campaign " + kOneSpan + " --jobs 0" + out, "--jobs"},
      {"campaign " + kOneSpan + " " + kOneSpan + out, "two bridges are named 'one-span'"},
      {"campaign " + kOneSpan + " --mission /nonexistent/m.yaml" + out, "no such mission file"},
      {"campaign " + kOneSpan + " --mission " + dir + "/bad-mission.yaml" + out,
       "turbulence_scale"},
      {"campaign --merge " + dir + "/empty" + out, "no campaign.json"},
      {"campaign --merge " + dir + "/empty --seeds 1-2" + out, "--merge joins finished shards"},
      {"campaign --merge " + dir + "/empty --jobs 2" + out, "--merge joins finished shards"},
  };
  for (const auto& [arguments, expected] : cases) {
    const auto result = runCli(arguments);
    EXPECT_EQ(result.exit_code, 2) << arguments << "\n" << result.err;
    EXPECT_NE(result.err.find(expected), std::string::npos) << arguments << "\n" << result.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/o/campaign.json")) << arguments;
  }
}

TEST(CampaignCommand, FliesEveryRunAndWritesTheJsonAndThePage) {
  const std::string dir = freshDirectory();
  const auto result =
      runCli("campaign " + kOneSpan + " --seeds 1-2 --wind 3 --jobs 2 --json --out " + dir);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto printed = nlohmann::json::parse(result.out);
  const auto json = readJson(dir + "/campaign.json");
  EXPECT_EQ(printed, json);
  ASSERT_EQ(json["runs"].size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& run = json["runs"][i];
    EXPECT_EQ(run["index"], i);
    EXPECT_EQ(run["bridge"], "one-span");
    EXPECT_TRUE(run["bridge_seed"].is_null());
    EXPECT_EQ(run["sim_seed"], i + 1);
    EXPECT_EQ(run["planned"], true);
    EXPECT_EQ(run["outcome"], "completed");
    EXPECT_EQ(run["completed"], true);
    EXPECT_TRUE(run["failure"].is_null());
    // The figures are the run's own mission.json's.
    const auto mission = readJson(
        std::string(dir).append("/runs/one-span-s").append(std::to_string(i + 1)).append("/mission.json"));
    EXPECT_EQ(run["coverage_min_pct"], mission["coverage_min_pct"]);
    EXPECT_EQ(run["min_clearance_m"], mission["min_clearance_m"]);
    EXPECT_EQ(run["sim_time_s"], mission["sim_time_s"]);
    EXPECT_EQ(mission["seed"], i + 1);
    EXPECT_EQ(mission["wind_mean_mps"], 3.0);
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + run["report"].get<std::string>()));
    EXPECT_GT(run["wall_time_s"].get<double>(), 0.0);
  }
  EXPECT_EQ(json["summary"]["runs"], 2);
  EXPECT_EQ(json["summary"]["completed"], 2);
  EXPECT_EQ(json["summary"]["completed_pct"], 100.0);
  EXPECT_EQ(json["summary"]["min_clearance_m"],
            std::min(json["runs"][0]["min_clearance_m"].get<double>(),
                     json["runs"][1]["min_clearance_m"].get<double>()));
  EXPECT_EQ(json["campaign"]["wind_mps"], 3.0);
  const std::string html = readFile(dir + "/campaign.html");
  EXPECT_NE(html.find("id=\"run-0\""), std::string::npos);
  EXPECT_NE(html.find("runs/one-span-s2/report.html"), std::string::npos);
  // Not a terminal: one line per finished run on stderr.
  EXPECT_NE(result.err.find("campaign: [1/2]"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("campaign: [2/2]"), std::string::npos) << result.err;
  EXPECT_EQ(runCli("campaign " + kOneSpan + " --quiet --out " + dir).err, "");
}

// Shards 1/2 and 2/2 of a three-run campaign, merged, are the unsharded campaign run for run.
TEST(CampaignCommand, TheMergedShardsAreTheWholeCampaign) {
  const std::string dir = freshDirectory();
  const std::string common = "campaign " + kOneSpan + " --seeds 1-3 --quiet --jobs 2";
  ASSERT_EQ(runCli(common + " --out " + dir + "/whole").exit_code, 0);
  ASSERT_EQ(runCli(common + " --shard 1/2 --out " + dir + "/s1").exit_code, 0);
  ASSERT_EQ(runCli(common + " --shard 2/2 --out " + dir + "/s2").exit_code, 0);
  const auto s1 = readJson(dir + "/s1/campaign.json");
  EXPECT_EQ(s1["runs"].size(), 2u);  // runs 0 and 2
  EXPECT_EQ(s1["campaign"]["shard"], "1/2");
  EXPECT_EQ(s1["campaign"]["total_runs"], 3);
  const auto merged = runCli("campaign --merge " + dir + "/s2 " + dir + "/s1 --out " + dir + "/m");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  const auto whole = readJson(dir + "/whole/campaign.json");
  const auto joined = readJson(dir + "/m/campaign.json");
  ASSERT_EQ(joined["runs"].size(), whole["runs"].size());
  for (std::size_t i = 0; i < whole["runs"].size(); ++i) {
    for (const char* key : {"index", "bridge", "sim_seed", "outcome", "completed",
                            "coverage_min_pct", "coverage_mean_pct", "min_clearance_m",
                            "sim_time_s"}) {
      EXPECT_EQ(joined["runs"][i][key], whole["runs"][i][key]) << i << " " << key;
    }
    // The merged page links each shard's report where it is.
    EXPECT_TRUE(std::filesystem::exists(dir + "/m/" + joined["runs"][i]["report"].get<std::string>()));
  }
  EXPECT_EQ(joined["summary"], whole["summary"]);
  EXPECT_TRUE(std::filesystem::exists(dir + "/m/campaign.html"));

  // One shard alone is not the whole campaign: exit 1 and a warning naming the missing runs.
  const auto half = runCli("campaign --merge " + dir + "/s1 --out " + dir + "/half");
  EXPECT_EQ(half.exit_code, 1);
  EXPECT_NE(half.err.find("1 of the campaign's 3 runs"), std::string::npos) << half.err;
  // A shard given twice is bad input.
  EXPECT_EQ(runCli("campaign --merge " + dir + "/s1 " + dir + "/s1 --out " + dir + "/twice")
                .exit_code,
            2);
}

// A mission whose LiDARs reach 2 m cannot leave the launch point (4.5 m from the column): the
// planner refuses, the run is not planned, with the planner's reason, and the campaign exits 1.
// (Hops of at most 1 m no longer do it: the take-off climbs straight up beside the column to
// its foot node, which the horizontal scan holds, so max_hop_m does not count it.)
TEST(CampaignCommand, ABridgeThatDoesNotPlanIsARefusedRunAndExitOne) {
  const std::string dir = freshDirectory();
  test::writeFile(dir + "/short-range.yaml", "planning:\n  lidar_range_m: 2\n");
  const auto result = runCli("campaign " + kOneSpan + " --mission " + dir +
                             "/short-range.yaml --quiet --out " + dir + "/o");
  EXPECT_EQ(result.exit_code, 1) << result.err;
  const auto json = readJson(dir + "/o/campaign.json");
  ASSERT_EQ(json["runs"].size(), 1u);
  const auto& run = json["runs"][0];
  EXPECT_EQ(run["planned"], false);
  EXPECT_EQ(run["outcome"], "not_planned");
  EXPECT_EQ(run["completed"], false);
  ASSERT_TRUE(run["refusal"].is_string());
  // The planner's words: the surface or launch point it cannot reach.
  EXPECT_NE(run["refusal"].get<std::string>().find("reach"), std::string::npos)
      << run["refusal"];
  EXPECT_TRUE(run["report"].is_null());
  EXPECT_EQ(json["summary"]["planned"], 0);
  EXPECT_NE(readFile(dir + "/o/campaign.html").find("not planned"), std::string::npos);
}

}  // namespace
}  // namespace bi::campaign
