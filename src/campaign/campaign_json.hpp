#pragma once
// campaign.json: every run's result and the campaign's summary (docs/campaign.md):
//
//   {"runs": [{"bridge", "bridge_seed", "sim_seed", "planned", "refusal", "outcome",
//              "completed", "coverage_min_pct", "coverage_mean_pct", "min_clearance_m",
//              "sim_time_s", "wall_time_s", "failure", "report", "index"}],
//    "summary": {"runs", "planned", "completed", "completed_pct", "min_clearance_m",
//                "coverage_min_pct"},
//    "campaign": {"total_runs", "shard", "wind_mps", "mission", "merged_from", "missing_runs"}}
//
// A figure never measured is null. "campaign" says which part of which campaign the file
// holds, so that --merge can check that its shards belong together.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "campaign/run_result.hpp"

namespace bi::campaign {

struct CampaignInfo {
  std::size_t total_runs = 0;      // in the whole campaign, every shard
  std::string shard;               // "K/N"; empty for a merged or unsharded campaign
  std::optional<double> wind_mps;  // --wind; none: the mission file's (or the default)
  std::string mission;             // --mission as given; empty: the defaults
  std::vector<std::string> merged_from;  // the shards' directories (merge only)
  std::size_t missing_runs = 0;    // runs of the campaign no merged shard holds
};

struct CampaignSummary {
  std::size_t runs = 0;
  std::size_t planned = 0;
  std::size_t completed = 0;
  double completed_pct = kUnknown;     // completed / runs; unknown for no runs
  double min_clearance_m = kUnknown;   // the closest approach over every flown run
  double coverage_min_pct = kUnknown;  // the lowest coverage_min_pct over every flown run
};
CampaignSummary summarize(const std::vector<RunResult>& runs);

struct Campaign {
  CampaignInfo info;
  std::vector<RunResult> runs;  // in campaign order (by index)
};

nlohmann::json runJson(const RunResult& run);
nlohmann::json campaignJson(const Campaign& campaign);

// Reads a campaign.json back; throws bi::InputError naming `path` and the field at fault.
Campaign readCampaignJson(const std::string& path);
// Writes directory/campaign.json (the directory must exist); throws bi::InputError on failure.
std::string writeCampaignJson(const std::string& directory, const Campaign& campaign);

// Joins the campaigns in these directories (each holding campaign.json) into one whose report
// links are relative to `out_directory`. Throws bi::InputError for a directory without
// campaign.json, shards of different campaigns (total runs, wind or mission differ) or a run in
// two shards. Runs no shard holds are counted in info.missing_runs.
Campaign mergeCampaigns(const std::vector<std::string>& directories,
                        const std::string& out_directory);

// Whether every run of the campaign completed (the command's exit 0): none failed or refused
// and none is missing.
bool everyRunCompleted(const Campaign& campaign);

}  // namespace bi::campaign
