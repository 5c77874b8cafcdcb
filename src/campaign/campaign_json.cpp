#include "campaign/campaign_json.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/input_error.hpp"

namespace bi::campaign {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }
json text(const std::string& value) { return value.empty() ? json(nullptr) : json(value); }

// Reading back, strictly: a wrong type is an error naming the field.
class Reader {
 public:
  Reader(const std::string& path, const json& object, std::string field)
      : path_(path), object_(object), field_(std::move(field)) {}

  const json& at(const char* key) const {
    if (!object_.is_object() || !object_.contains(key)) fail(key, "is missing");
    return object_.at(key);
  }
  double number(const char* key) const {
    const json& value = at(key);
    if (value.is_null()) return kUnknown;
    if (!value.is_number()) fail(key, "must be a number or null");
    return value.get<double>();
  }
  std::string text(const char* key) const {
    const json& value = at(key);
    if (value.is_null()) return {};
    if (!value.is_string()) fail(key, "must be a string or null");
    return value.get<std::string>();
  }
  std::uint64_t whole(const char* key) const {
    const json& value = at(key);
    if (!value.is_number_unsigned()) fail(key, "must be a whole number >= 0");
    return value.get<std::uint64_t>();
  }
  std::optional<bool> maybeBool(const char* key) const {
    const json& value = at(key);
    if (value.is_null()) return std::nullopt;
    if (!value.is_boolean()) fail(key, "must be true, false or null");
    return value.get<bool>();
  }
  [[noreturn]] void fail(const char* key, const std::string& what) const {
    const std::string name = field_.empty() ? std::string(key) : field_ + "." + key;
    throw InputError({path_, 0, 0}, name, "'" + name + "' " + what);
  }

 private:
  const std::string& path_;
  const json& object_;
  std::string field_;
};

RunResult readRun(const std::string& path, const json& object, std::size_t position) {
  const Reader read(path, object, "runs[" + std::to_string(position) + "]");
  RunResult run;
  run.index = read.whole("index");
  run.bridge = read.text("bridge");
  if (!read.at("bridge_seed").is_null()) run.bridge_seed = read.whole("bridge_seed");
  run.sim_seed = read.whole("sim_seed");
  run.planned = read.maybeBool("planned");
  run.refusal = read.text("refusal");
  run.outcome = read.text("outcome");
  const auto completed = read.maybeBool("completed");
  if (!completed) read.fail("completed", "must be true or false");
  run.completed = *completed;
  run.coverage_min_pct = read.number("coverage_min_pct");
  run.coverage_mean_pct = read.number("coverage_mean_pct");
  run.min_clearance_m = read.number("min_clearance_m");
  run.sim_time_s = read.number("sim_time_s");
  run.wall_time_s = read.number("wall_time_s");
  run.failure = read.text("failure");
  run.report = read.text("report");
  return run;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot read the file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace

CampaignSummary summarize(const std::vector<RunResult>& runs) {
  CampaignSummary summary;
  summary.runs = runs.size();
  for (const auto& run : runs) {
    if (run.planned.value_or(false)) ++summary.planned;
    if (run.completed) ++summary.completed;
    if (std::isfinite(run.min_clearance_m) &&
        !(run.min_clearance_m >= summary.min_clearance_m)) {
      summary.min_clearance_m = run.min_clearance_m;
    }
    if (std::isfinite(run.coverage_min_pct) &&
        !(run.coverage_min_pct >= summary.coverage_min_pct)) {
      summary.coverage_min_pct = run.coverage_min_pct;
    }
  }
  if (!runs.empty()) {
    summary.completed_pct = 100.0 * static_cast<double>(summary.completed) /
                            static_cast<double>(summary.runs);
  }
  return summary;
}

json runJson(const RunResult& run) {
  return {{"index", run.index},
          {"bridge", run.bridge},
          {"bridge_seed", run.bridge_seed ? json(*run.bridge_seed) : json(nullptr)},
          {"sim_seed", run.sim_seed},
          {"planned", run.planned ? json(*run.planned) : json(nullptr)},
          {"refusal", text(run.refusal)},
          {"outcome", text(run.outcome)},
          {"completed", run.completed},
          {"coverage_min_pct", number(run.coverage_min_pct)},
          {"coverage_mean_pct", number(run.coverage_mean_pct)},
          {"min_clearance_m", number(run.min_clearance_m)},
          {"sim_time_s", number(run.sim_time_s)},
          {"wall_time_s", number(run.wall_time_s)},
          {"failure", text(run.failure)},
          {"report", text(run.report)}};
}

json campaignJson(const Campaign& campaign) {
  json runs = json::array();
  for (const auto& run : campaign.runs) runs.push_back(runJson(run));
  const CampaignSummary s = summarize(campaign.runs);
  const CampaignInfo& info = campaign.info;
  return {{"runs", runs},
          {"summary",
           {{"runs", s.runs},
            {"planned", s.planned},
            {"completed", s.completed},
            {"completed_pct", number(s.completed_pct)},
            {"min_clearance_m", number(s.min_clearance_m)},
            {"coverage_min_pct", number(s.coverage_min_pct)}}},
          {"campaign",
           {{"total_runs", info.total_runs},
            {"shard", text(info.shard)},
            {"wind_mps", info.wind_mps ? json(*info.wind_mps) : json(nullptr)},
            {"mission", text(info.mission)},
            {"merged_from", info.merged_from},
            {"missing_runs", info.missing_runs}}}};
}

Campaign readCampaignJson(const std::string& path) {
  const json document = json::parse(readText(path), nullptr, false);
  if (document.is_discarded() || !document.is_object()) {
    throw InputError({path, 0, 0}, "not a campaign.json: the file is not a JSON object");
  }
  const Reader top(path, document, "");
  const json& runs = top.at("runs");
  if (!runs.is_array()) top.fail("runs", "must be an array");
  Campaign campaign;
  for (std::size_t i = 0; i < runs.size(); ++i) campaign.runs.push_back(readRun(path, runs[i], i));
  const Reader info(path, top.at("campaign"), "campaign");
  campaign.info.total_runs = info.whole("total_runs");
  campaign.info.shard = info.text("shard");
  const double wind = info.number("wind_mps");
  if (std::isfinite(wind)) campaign.info.wind_mps = wind;
  campaign.info.mission = info.text("mission");
  campaign.info.missing_runs = info.whole("missing_runs");
  for (const auto& run : campaign.runs) {
    if (run.index >= campaign.info.total_runs) {
      throw InputError({path, 0, 0}, "runs",
                       "run index " + std::to_string(run.index) + " is not below campaign.total_runs (" +
                           std::to_string(campaign.info.total_runs) + ")");
    }
  }
  return campaign;
}

std::string writeCampaignJson(const std::string& directory, const Campaign& campaign) {
  const std::string path = (fs::path(directory) / "campaign.json").string();
  std::ofstream out(path, std::ios::binary);
  out << campaignJson(campaign).dump(1) << "\n";
  if (!out) throw InputError({path, 0, 0}, "cannot write the file");
  return path;
}

Campaign mergeCampaigns(const std::vector<std::string>& directories,
                        const std::string& out_directory) {
  Campaign merged;
  std::map<std::size_t, std::string> owner;  // run index -> the directory that holds it
  for (std::size_t d = 0; d < directories.size(); ++d) {
    const std::string& directory = directories[d];
    const std::string path = (fs::path(directory) / "campaign.json").string();
    if (!fs::exists(path)) {
      throw InputError({directory, 0, 0},
                       "--merge: no campaign.json in this directory (give the --out directories of "
                       "finished campaign shards)");
    }
    Campaign shard = readCampaignJson(path);
    if (d == 0) {
      merged.info = shard.info;
      merged.info.shard.clear();
      merged.info.missing_runs = 0;
    } else {
      const auto differ = [&](const std::string& what) {
        throw InputError({path, 0, 0}, "campaign." + what,
                         "--merge: not a shard of the same campaign as " + directories[0] +
                             "/campaign.json (its " + what + " differs)");
      };
      if (shard.info.total_runs != merged.info.total_runs) differ("total_runs");
      if (shard.info.wind_mps != merged.info.wind_mps) differ("wind_mps");
      if (shard.info.mission != merged.info.mission) differ("mission");
    }
    merged.info.merged_from.push_back(directory);
    for (auto& run : shard.runs) {
      const auto [found, inserted] = owner.emplace(run.index, directory);
      if (!inserted) {
        throw InputError({path, 0, 0}, "runs",
                         "--merge: run " + std::to_string(run.index) + " (" + run.bridge + " seed " +
                             std::to_string(run.sim_seed) + ") is in both " + found->second +
                             " and " + directory);
      }
      if (!run.report.empty()) {
        // Keep the link working from the merged page: relative to where that page is written.
        run.report = fs::relative(fs::absolute(fs::path(directory) / run.report),
                                  fs::absolute(fs::path(out_directory)))
                         .generic_string();
      }
      merged.runs.push_back(std::move(run));
    }
  }
  std::sort(merged.runs.begin(), merged.runs.end(),
            [](const RunResult& a, const RunResult& b) { return a.index < b.index; });
  merged.info.missing_runs = merged.info.total_runs - merged.runs.size();
  return merged;
}

bool everyRunCompleted(const Campaign& campaign) {
  if (campaign.info.missing_runs > 0) return false;
  return std::all_of(campaign.runs.begin(), campaign.runs.end(),
                     [](const RunResult& run) { return run.completed; });
}

}  // namespace bi::campaign
