// campaign.html: worst first, every run listed with why and a link to its report, the summary
// on top, nothing fetched from the network.

#include <gtest/gtest.h>


#include "campaign/campaign_html.hpp"
#include "test_support.hpp"

namespace bi::campaign {
namespace {

RunResult run(std::size_t index, const std::string& outcome, bool completed, double coverage,
              double clearance) {
  RunResult r;
  r.index = index;
  r.bridge = std::string("b").append(std::to_string(index));
  r.sim_seed = 1;
  r.planned = outcome != kNotPlanned;
  r.outcome = outcome;
  r.completed = completed;
  r.coverage_min_pct = coverage;
  r.min_clearance_m = clearance;
  if (outcome == kNotPlanned) r.refusal = "refused <because> & so";
  if (!completed && outcome != kNotPlanned) r.failure = std::string("failure of run ").append(std::to_string(index));
  if (r.planned == true) r.report = std::string("runs/b").append(std::to_string(index)).append(" s1/report.html");
  return r;
}

std::vector<RunResult> mixed() {
  return {run(0, "completed", true, 99.0, 3.0),       run(1, "aborted", false, 60.0, 2.9),
          run(2, kNotPlanned, false, kUnknown, kUnknown), run(3, "completed", true, 91.0, 3.5),
          run(4, kCrashed, false, kUnknown, kUnknown), run(5, "completed", true, 91.0, 2.6),
          run(6, "timeout", false, 20.0, 3.1),        run(7, kNotPlanned, false, kUnknown, kUnknown)};
}

TEST(WorstFirst, NotPlannedThenFailedThenLowestCoverageThenClosest) {
  const auto order = worstFirst(mixed());
  // Not planned (2, 7 in campaign order); failed: crashed (unknown coverage counts lowest),
  // then 20 %, then 60 %; completed: 91 % at 2.6 m, 91 % at 3.5 m, then 99 %.
  EXPECT_EQ(order, (std::vector<std::size_t>{2, 7, 4, 6, 1, 5, 3, 0}));
  EXPECT_TRUE(worstFirst({}).empty());
}

TEST(CampaignHtml, ListsEveryRunWorstFirstWithWhyAndItsReport) {
  Campaign campaign;
  campaign.info.total_runs = 8;
  campaign.runs = mixed();
  const std::string html = campaignHtml(campaign);
  EXPECT_EQ(test::listedRuns(html), worstFirst(campaign.runs));
  EXPECT_NE(html.find("refused &lt;because&gt; &amp; so"), std::string::npos);
  EXPECT_NE(html.find("failure of run 6"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"runs/b1%20s1/report.html\">report</a>"), std::string::npos);
  EXPECT_NE(html.find("3 of 8 runs completed"), std::string::npos);
  // The summary comes before the runs.
  EXPECT_LT(html.find("class=\"summary\""), html.find("id=\"runs\""));
  EXPECT_NE(html.find("2.60 m"), std::string::npos);  // the closest approach of all
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find(" src="), std::string::npos);
}

TEST(CampaignHtml, SaysWhatAMergeMissesAndWhichShardItIs) {
  Campaign campaign;
  campaign.info.total_runs = 10;
  campaign.info.missing_runs = 2;
  campaign.info.merged_from = {"shard<1>"};
  campaign.runs = mixed();
  const std::string html = campaignHtml(campaign);
  EXPECT_NE(html.find("2 runs are in no merged shard"), std::string::npos);
  EXPECT_NE(html.find("shard&lt;1&gt;"), std::string::npos);
  EXPECT_NE(html.find("8 of the campaign's 10"), std::string::npos);
}

}  // namespace
}  // namespace bi::campaign
