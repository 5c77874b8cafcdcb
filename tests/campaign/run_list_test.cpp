// The campaign's runs: seed ranges, shards, numbering, and that the shards of a campaign are
// the whole campaign, each run exactly once.

#include <gtest/gtest.h>

#include <set>

#include "campaign/run_list.hpp"
#include "core/input_error.hpp"

namespace bi::campaign {
namespace {

TEST(SeedRange, ParsesARangeOrOneSeed) {
  const auto range = parseSeedRange("3-7");
  EXPECT_EQ(range.first, 3u);
  EXPECT_EQ(range.last, 7u);
  EXPECT_EQ(range.count(), 5u);
  const auto one = parseSeedRange("12");
  EXPECT_EQ(one.first, 12u);
  EXPECT_EQ(one.count(), 1u);
  EXPECT_EQ(parseSeedRange("0-0").count(), 1u);
}

TEST(SeedRange, RefusesWhatIsNotARangeNamingTheOption) {
  for (const char* bad : {"", "-", "5-", "-5", "a-b", "1-2-3", "1.5", "9-3", " 1-3", "1 -3",
                          "99999999999999999999", "4611686018427387904"}) {
    try {
      (void)parseSeedRange(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& error) {
      EXPECT_EQ(error.field(), "--seeds") << bad;
      EXPECT_NE(std::string(error.what()).find(std::string("'") + bad + "'"), std::string::npos)
          << error.what();
    }
  }
  try {
    (void)parseSeedRange("9-3");
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("first seed is above its last"), std::string::npos);
  }
}

TEST(Shard, ParsesKOfN) {
  const auto shard = parseShard("2/5");
  EXPECT_EQ(shard.index, 2u);
  EXPECT_EQ(shard.count, 5u);
  EXPECT_EQ(shard.toString(), "2/5");
  EXPECT_TRUE(shard.contains(1));
  EXPECT_TRUE(shard.contains(6));
  EXPECT_FALSE(shard.contains(2));
  for (const char* bad : {"", "0/3", "4/3", "1/0", "1", "/3", "1/", "a/b", "1/3/4", "-1/3",
                          "1/100001"}) {
    EXPECT_THROW((void)parseShard(bad), InputError) << bad;
  }
}

std::vector<CampaignBridge> threeBridges() {
  return {fileBridge("examples/a.yaml"), fileBridge("/x/b.yaml"), generatedBridge(7, "out/bridges")};
}

TEST(CampaignRuns, EveryBridgeTimesEverySeedNumberedBridgeByBridge) {
  const auto runs = campaignRuns(threeBridges(), parseSeedRange("4-5"));
  ASSERT_EQ(runs.size(), 6u);
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].index, i);
  EXPECT_EQ(runs[0].bridge.name, "a");
  EXPECT_EQ(runs[0].sim_seed, 4u);
  EXPECT_EQ(runs[1].sim_seed, 5u);
  EXPECT_EQ(runs[2].bridge.name, "b");
  EXPECT_FALSE(runs[2].bridge.bridge_seed.has_value());
  EXPECT_EQ(runs[5].bridge.name, "gen-7");
  EXPECT_EQ(runs[5].bridge.bridge_seed, 7u);
  EXPECT_EQ(runs[5].bridge.path, "out/bridges/gen-7.yaml");
  EXPECT_EQ(runs[5].directoryName(), "gen-7-s5");
}

TEST(CampaignRuns, TwoBridgesWithOneNameAreRefused) {
  const std::vector<CampaignBridge> twins = {fileBridge("a/one.yaml"), fileBridge("b/one.yaml")};
  try {
    (void)campaignRuns(twins, parseSeedRange("1"));
    ADD_FAILURE() << "accepted two bridges named 'one'";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("a/one.yaml and b/one.yaml"), std::string::npos)
        << error.what();
  }
}

TEST(CampaignRuns, TooManyRunsAreRefused) {
  EXPECT_THROW((void)campaignRuns(threeBridges(), parseSeedRange("1-400000")), InputError);
}

// The union of shards 1/N..N/N is the whole campaign, each run in exactly one shard, each
// shard in campaign order — for shard counts below, at and above the number of runs.
TEST(ShardRuns, TheShardsTogetherAreTheWholeCampaignEachRunOnce) {
  const auto runs = campaignRuns(threeBridges(), parseSeedRange("1-7"));  // 21 runs
  for (const std::size_t n : {1u, 2u, 4u, 7u, 21u, 25u}) {
    std::multiset<std::size_t> seen;
    for (std::size_t k = 1; k <= n; ++k) {
      const auto mine = shardRuns(runs, {k, n});
      for (std::size_t i = 0; i < mine.size(); ++i) {
        EXPECT_EQ(mine[i].index % n, k - 1);
        if (i > 0) {
          EXPECT_LT(mine[i - 1].index, mine[i].index);
        }
        seen.insert(mine[i].index);
      }
      // Round-robin: shard sizes differ by at most one.
      EXPECT_LE(mine.size(), (runs.size() + n - 1) / n);
      EXPECT_GE(mine.size(), runs.size() / n);
    }
    ASSERT_EQ(seen.size(), runs.size()) << n;
    for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(seen.count(i), 1u) << n << " " << i;
  }
}

}  // namespace
}  // namespace bi::campaign
