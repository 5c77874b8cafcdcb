// campaign.json: its keys exactly, the summary's figures, reading it back, and merging shards.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "campaign/campaign_json.hpp"
#include "core/input_error.hpp"
#include "test_support.hpp"

namespace bi::campaign {
namespace {

using test::freshDirectory;

RunResult flown(std::size_t index, bool completed, double coverage, double clearance) {
  RunResult r;
  r.index = index;
  r.bridge = "one-span";
  r.sim_seed = index + 1;
  r.planned = true;
  r.outcome = completed ? "completed" : "aborted";
  r.completed = completed;
  r.coverage_min_pct = coverage;
  r.coverage_mean_pct = coverage + 1.0;
  r.min_clearance_m = clearance;
  r.sim_time_s = 100.0 + static_cast<double>(index);
  r.wall_time_s = 0.5;
  r.failure = completed ? "" : "aborted on leg 2 of 3";
  r.report = std::string("runs/one-span-s").append(std::to_string(index + 1)).append("/report.html");
  return r;
}

RunResult refused(std::size_t index) {
  RunResult r;
  r.index = index;
  r.bridge = "gen-5";
  r.bridge_seed = 5;
  r.sim_seed = 1;
  r.planned = false;
  r.outcome = kNotPlanned;
  r.refusal = "surface L-A cannot be reached";
  r.wall_time_s = 0.1;
  return r;
}

std::set<std::string> keys(const nlohmann::json& object) {
  std::set<std::string> out;
  for (const auto& item : object.items()) out.insert(item.key());
  return out;
}

TEST(CampaignJson, HasExactlyTheDocumentedKeys) {
  Campaign campaign;
  campaign.info.total_runs = 2;
  campaign.runs = {flown(0, true, 98.0, 3.0), refused(1)};
  const auto json = campaignJson(campaign);
  EXPECT_EQ(keys(json), (std::set<std::string>{"runs", "summary", "campaign"}));
  const std::set<std::string> run_keys = {
      "bridge", "bridge_seed", "sim_seed", "planned", "refusal", "outcome", "completed",
      "coverage_min_pct", "coverage_mean_pct", "min_clearance_m", "sim_time_s", "wall_time_s",
      "failure", "report", "index"};
  for (const auto& run : json["runs"]) EXPECT_EQ(keys(run), run_keys);
  EXPECT_EQ(keys(json["summary"]),
            (std::set<std::string>{"runs", "planned", "completed", "completed_pct",
                                   "min_clearance_m", "coverage_min_pct"}));
  EXPECT_EQ(keys(json["campaign"]),
            (std::set<std::string>{"total_runs", "shard", "wind_mps", "mission", "merged_from",
                                   "missing_runs"}));
  // Types: a file bridge's seed is null, a generated one's a number; unmeasured figures null.
  EXPECT_TRUE(json["runs"][0]["bridge_seed"].is_null());
  EXPECT_EQ(json["runs"][1]["bridge_seed"], 5);
  EXPECT_TRUE(json["runs"][1]["coverage_min_pct"].is_null());
  EXPECT_TRUE(json["runs"][1]["failure"].is_null());
  EXPECT_EQ(json["runs"][1]["refusal"], "surface L-A cannot be reached");
  EXPECT_EQ(json["runs"][1]["planned"], false);
  EXPECT_TRUE(json["runs"][0]["refusal"].is_null());
}

TEST(CampaignJson, TheSummaryCountsAndTakesTheWorstFigures) {
  const std::vector<RunResult> runs = {flown(0, true, 98.0, 3.1), flown(1, false, 40.0, 2.2),
                                       refused(2), flown(3, true, 99.5, 2.9)};
  const auto s = summarize(runs);
  EXPECT_EQ(s.runs, 4u);
  EXPECT_EQ(s.planned, 3u);
  EXPECT_EQ(s.completed, 2u);
  EXPECT_DOUBLE_EQ(s.completed_pct, 50.0);
  EXPECT_DOUBLE_EQ(s.min_clearance_m, 2.2);
  EXPECT_DOUBLE_EQ(s.coverage_min_pct, 40.0);
  const auto none = summarize({});
  EXPECT_TRUE(std::isnan(none.completed_pct));
  EXPECT_TRUE(std::isnan(none.min_clearance_m));
}

TEST(CampaignJson, ReadsBackWhatItWrote) {
  const std::string dir = freshDirectory();
  Campaign campaign;
  campaign.info.total_runs = 7;
  campaign.info.shard = "2/3";
  campaign.info.wind_mps = 3.0;
  campaign.info.mission = "windy.yaml";
  campaign.runs = {flown(1, false, 40.0, 2.2), refused(4)};
  campaign.runs[0].planned.reset();  // a crash: unknown
  writeCampaignJson(dir, campaign);
  const Campaign back = readCampaignJson(dir + "/campaign.json");
  EXPECT_EQ(campaignJson(back), campaignJson(campaign));
}

TEST(CampaignJson, ABadFileIsBadInputNamingTheField) {
  const std::string dir = freshDirectory();
  test::writeFile(dir + "/a.json", "not json");
  EXPECT_THROW((void)readCampaignJson(dir + "/a.json"), InputError);
  Campaign campaign;
  campaign.info.total_runs = 1;
  campaign.runs = {flown(0, true, 98.0, 3.0)};
  auto json = campaignJson(campaign);
  json["runs"][0]["sim_seed"] = "one";
  test::writeFile(dir + "/b.json", json.dump());
  try {
    (void)readCampaignJson(dir + "/b.json");
    ADD_FAILURE() << "accepted a text seed";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "runs[0].sim_seed");
    EXPECT_NE(std::string(error.what()).find(dir + "/b.json"), std::string::npos);
  }
  json = campaignJson(campaign);
  json["runs"][0]["index"] = 3;  // beyond total_runs
  test::writeFile(dir + "/c.json", json.dump());
  EXPECT_THROW((void)readCampaignJson(dir + "/c.json"), InputError);
}

// Two shards of a four-run campaign written as `campaign --shard K/2` would.
struct Shards {
  std::string a, b, out;
};
Shards writeShards(const std::string& root) {
  Shards s{root + "/shard1", root + "/shard2", root + "/merged"};
  std::filesystem::create_directories(s.a);
  std::filesystem::create_directories(s.b);
  Campaign one;
  one.info.total_runs = 4;
  one.info.shard = "1/2";
  one.runs = {flown(0, true, 98.0, 3.0), refused(2)};
  Campaign two = one;
  two.info.shard = "2/2";
  two.runs = {flown(1, true, 97.0, 2.8), flown(3, false, 30.0, 2.1)};
  writeCampaignJson(s.a, one);
  writeCampaignJson(s.b, two);
  return s;
}

TEST(MergeCampaigns, JoinsShardsInCampaignOrderWithWorkingReportLinks) {
  const Shards s = writeShards(freshDirectory());
  const Campaign merged = mergeCampaigns({s.b, s.a}, s.out);
  ASSERT_EQ(merged.runs.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(merged.runs[i].index, i);
  EXPECT_EQ(merged.info.missing_runs, 0u);
  EXPECT_TRUE(merged.info.shard.empty());
  EXPECT_EQ(merged.info.merged_from, (std::vector<std::string>{s.b, s.a}));
  // The links are relative to the merged page and lead to the shards' reports.
  EXPECT_EQ(merged.runs[0].report, "../shard1/runs/one-span-s1/report.html");
  EXPECT_EQ(merged.runs[1].report, "../shard2/runs/one-span-s2/report.html");
  EXPECT_TRUE(merged.runs[2].report.empty());
  EXPECT_FALSE(everyRunCompleted(merged));
  const auto summary = summarize(merged.runs);
  EXPECT_EQ(summary.completed, 2u);
  EXPECT_DOUBLE_EQ(summary.min_clearance_m, 2.1);
}

TEST(MergeCampaigns, CountsRunsNoShardHolds) {
  const Shards s = writeShards(freshDirectory());
  const Campaign merged = mergeCampaigns({s.a}, s.out);
  EXPECT_EQ(merged.runs.size(), 2u);
  EXPECT_EQ(merged.info.missing_runs, 2u);
  EXPECT_FALSE(everyRunCompleted(merged));
}

TEST(MergeCampaigns, RefusesADirectoryWithoutCampaignJsonARunTwiceAndOtherCampaigns) {
  const std::string root = freshDirectory();
  const Shards s = writeShards(root);
  try {
    (void)mergeCampaigns({s.a, root}, s.out);
    ADD_FAILURE() << "merged a directory without campaign.json";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("no campaign.json"), std::string::npos);
    EXPECT_EQ(error.where().file, root);
  }
  try {
    (void)mergeCampaigns({s.a, s.a}, s.out);
    ADD_FAILURE() << "merged a shard twice";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("run 0 (one-span seed 1) is in both"),
              std::string::npos)
        << error.what();
  }
  Campaign other = readCampaignJson(s.b + "/campaign.json");
  other.info.wind_mps = 5.0;
  writeCampaignJson(s.b, other);
  try {
    (void)mergeCampaigns({s.a, s.b}, s.out);
    ADD_FAILURE() << "merged shards flown in different winds";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "campaign.wind_mps");
  }
}

}  // namespace
}  // namespace bi::campaign
