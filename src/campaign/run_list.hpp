#pragma once
// The runs of a campaign: every bridge × every simulator seed, numbered once for the whole
// campaign so that shards (--shard K/N) on different machines agree on which run is whose.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bi::campaign {

// One bridge of the campaign: a file the user gave, or one drawn by the bridge generator.
struct CampaignBridge {
  std::string name;  // the file's stem, or "gen-<seed>": names the run's directory
  std::string path;  // the YAML flown (a generated bridge's is written before the runs start)
  std::optional<std::uint64_t> bridge_seed;  // the generator's seed; none for a file
};

struct RunSpec {
  std::size_t index = 0;  // position in the whole campaign, before sharding (0-based)
  CampaignBridge bridge;
  std::uint64_t sim_seed = 1;
  // The run's directory under the campaign's runs/: "<bridge>-s<seed>".
  std::string directoryName() const;
};

// An inclusive range of simulator seeds, "A-B" or "A" on the command line.
struct SeedRange {
  std::uint64_t first = 1;
  std::uint64_t last = 1;
  std::uint64_t count() const { return last - first + 1; }
};
// Throws bi::InputError naming `option` for anything but A or A-B with 0 <= A <= B < 2^62.
SeedRange parseSeedRange(const std::string& text, const std::string& option = "--seeds");

// Shard K of N (1-based K): the runs whose index i has i % N == K - 1.
struct Shard {
  std::size_t index = 1;  // K
  std::size_t count = 1;  // N
  bool contains(std::size_t run_index) const { return run_index % count == index - 1; }
  std::string toString() const;
};
// Throws bi::InputError naming `option` unless the text is K/N with 1 <= K <= N <= 100000.
Shard parseShard(const std::string& text, const std::string& option = "--shard");

// Every bridge × every seed, bridge-major (a bridge's seeds are neighbours), numbered 0..n-1.
// Throws bi::InputError when two bridges share a name (their runs would share directories) or
// the campaign would exceed kMaxRuns.
inline constexpr std::size_t kMaxRuns = 1000000;
std::vector<RunSpec> campaignRuns(const std::vector<CampaignBridge>& bridges,
                                  const SeedRange& seeds);

// The runs of one shard, in campaign order.
std::vector<RunSpec> shardRuns(const std::vector<RunSpec>& runs, const Shard& shard);

// The bridge a file names: its stem.
CampaignBridge fileBridge(const std::string& path);
// The generated bridge of a seed, to be written at `directory`/gen-<seed>.yaml.
CampaignBridge generatedBridge(std::uint64_t seed, const std::string& directory);

}  // namespace bi::campaign
