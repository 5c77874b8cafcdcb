#include "campaign/run_list.hpp"

#include <charconv>
#include <filesystem>
#include <map>
#include <system_error>

#include "core/input_error.hpp"

namespace bi::campaign {
namespace {

constexpr std::uint64_t kMaxSeed = std::uint64_t{1} << 62;

[[noreturn]] void bad(const std::string& option, const std::string& message) {
  throw InputError({option, 0, 0}, option, message);
}

// A whole unsigned decimal number, or nothing.
std::optional<std::uint64_t> parseUnsigned(std::string_view text) {
  if (text.empty()) return std::nullopt;
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace

std::string RunSpec::directoryName() const {
  return bridge.name + "-s" + std::to_string(sim_seed);
}

SeedRange parseSeedRange(const std::string& text, const std::string& option) {
  const std::string form = "'" + text + "' is not a seed range: give A-B (e.g. 1-20) or one seed A, "
                           "whole numbers 0 <= A <= B < 2^62";
  const auto dash = text.find('-');
  const auto first = parseUnsigned(std::string_view(text).substr(0, dash));
  const auto last =
      dash == std::string::npos ? first : parseUnsigned(std::string_view(text).substr(dash + 1));
  if (!first || !last || *first >= kMaxSeed || *last >= kMaxSeed) bad(option, form);
  if (*first > *last) {
    bad(option, "'" + text + "': the range's first seed is above its last (give A-B with A <= B)");
  }
  return {*first, *last};
}

std::string Shard::toString() const {
  return std::to_string(index) + "/" + std::to_string(count);
}

Shard parseShard(const std::string& text, const std::string& option) {
  const auto slash = text.find('/');
  const auto k = slash == std::string::npos ? std::nullopt
                                            : parseUnsigned(std::string_view(text).substr(0, slash));
  const auto n = slash == std::string::npos ? std::nullopt
                                            : parseUnsigned(std::string_view(text).substr(slash + 1));
  if (!k || !n || *n < 1 || *n > 100000 || *k < 1 || *k > *n) {
    bad(option, "'" + text + "' is not a shard: give K/N, shard K of N with 1 <= K <= N <= 100000 "
                "(e.g. 2/8)");
  }
  return {static_cast<std::size_t>(*k), static_cast<std::size_t>(*n)};
}

std::vector<RunSpec> campaignRuns(const std::vector<CampaignBridge>& bridges,
                                  const SeedRange& seeds) {
  std::map<std::string, std::string> paths_by_name;
  for (const auto& bridge : bridges) {
    const auto [found, inserted] = paths_by_name.emplace(bridge.name, bridge.path);
    if (!inserted) {
      throw InputError({bridge.path, 0, 0},
                       "two bridges are named '" + bridge.name + "' (" + found->second + " and " +
                           bridge.path + "): their runs would share directories; rename one");
    }
  }
  if (seeds.count() > kMaxRuns || bridges.size() * seeds.count() > kMaxRuns) {
    throw InputError({"--seeds", 0, 0}, "--seeds",
                     std::to_string(bridges.size()) + " bridges x " +
                         std::to_string(seeds.count()) + " seeds is more than " +
                         std::to_string(kMaxRuns) + " runs");
  }
  std::vector<RunSpec> runs;
  runs.reserve(bridges.size() * seeds.count());
  for (const auto& bridge : bridges) {
    for (std::uint64_t seed = seeds.first; seed <= seeds.last; ++seed) {
      runs.push_back({runs.size(), bridge, seed});
    }
  }
  return runs;
}

std::vector<RunSpec> shardRuns(const std::vector<RunSpec>& runs, const Shard& shard) {
  std::vector<RunSpec> mine;
  for (const auto& run : runs) {
    if (shard.contains(run.index)) mine.push_back(run);
  }
  return mine;
}

CampaignBridge fileBridge(const std::string& path) {
  return {std::filesystem::path(path).stem().string(), path, std::nullopt};
}

CampaignBridge generatedBridge(std::uint64_t seed, const std::string& directory) {
  const std::string name = "gen-" + std::to_string(seed);
  return {name, (std::filesystem::path(directory) / (name + ".yaml")).string(), seed};
}

}  // namespace bi::campaign
