// `bridgeinspect campaign`: plans and flies every bridge x simulator seed as independent
// `simulate` processes and writes campaign.json and campaign.html; `campaign --merge` joins
// the results of shards run elsewhere (docs/campaign.md).

#include <fmt/core.h>
#include <sched.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "bridge/generate.hpp"
#include "bridge/load.hpp"
#include "campaign/campaign_html.hpp"
#include "campaign/campaign_json.hpp"
#include "campaign/run_campaign.hpp"
#include "campaign/run_list.hpp"
#include "command_registry.hpp"
#include "core/exit_codes.hpp"
#include "core/input_error.hpp"
#include "mission/settings.hpp"
#include "sim/faults.hpp"

namespace {

namespace fs = std::filesystem;
using namespace bi::campaign;

constexpr double kDefaultRunTimeoutS = 3600.0;

struct CampaignOptions {
  std::vector<std::string> bridges;
  long long generate = 0;
  long long first_seed = 1;
  std::string seeds = "1";
  std::optional<double> wind_mps;
  std::optional<double> as_built_error_m;
  std::vector<std::string> faults;
  std::string mission;
  std::string out;
  long long jobs = 0;  // 0: one per hardware thread
  std::string shard;
  double run_timeout_s = kDefaultRunTimeoutS;
  std::vector<std::string> merge;
  bool json = false;
  bool quiet = false;
};

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void onInterrupt(int) { g_interrupted = 1; }

// The CPUs this process may run on: what a Slurm allocation or `taskset` grants, not the
// machine's whole count that std::thread::hardware_concurrency() reports.
std::size_t usableCpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof(set), &set) == 0 && CPU_COUNT(&set) > 0) {
    return static_cast<std::size_t>(CPU_COUNT(&set));
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

[[noreturn]] void usage(const std::string& option, const std::string& message) {
  throw bi::InputError({option, 0, 0}, option, message);
}

void makeDirectory(const std::string& directory) {
  std::error_code error;
  fs::create_directories(directory, error);
  if (error || !fs::is_directory(directory)) {
    throw bi::InputError({directory, 0, 0}, "cannot create the output directory" +
                                                (error ? ": " + error.message() : std::string()));
  }
}

// The one-line summary (or the whole campaign.json with --json) and the exit code.
int finish(const Campaign& campaign, const std::string& directory, bool json) {
  const std::string json_path = writeCampaignJson(directory, campaign);
  const std::string html_path = writeCampaignHtml(directory, campaign);
  const CampaignSummary s = summarize(campaign.runs);
  if (json) {
    fmt::print("{}\n", campaignJson(campaign).dump());
  } else {
    fmt::print("campaign: {} of {} runs completed, {} planned{}; lowest coverage {}, closest "
               "approach {}\ncampaign.json: {}\ncampaign.html: {}\n",
               s.completed, s.runs, s.planned,
               campaign.info.missing_runs > 0
                   ? fmt::format(", {} runs missing", campaign.info.missing_runs)
                   : std::string(),
               std::isfinite(s.coverage_min_pct) ? fmt::format("{:.1f} %", s.coverage_min_pct)
                                                  : std::string("—"),
               std::isfinite(s.min_clearance_m) ? fmt::format("{:.2f} m", s.min_clearance_m)
                                                 : std::string("—"),
               json_path, html_path);
  }
  return everyRunCompleted(campaign) ? bi::kExitSuccess : bi::kExitFailure;
}

int runMerge(const CampaignOptions& options) {
  if (!options.bridges.empty() || options.generate > 0 || options.seeds != "1" ||
      options.wind_mps || options.as_built_error_m || !options.faults.empty() ||
      !options.mission.empty() || !options.shard.empty() ||
      options.jobs > 0 || options.run_timeout_s != kDefaultRunTimeoutS) {
    usage("--merge", "--merge joins finished shards: give only their directories, --out and "
                     "--json (no bridges, --generate, --seeds, --wind, --as-built-error, "
                     "--fault, --mission, --shard, --jobs or --run-timeout)");
  }
  makeDirectory(options.out);
  const Campaign merged = mergeCampaigns(options.merge, options.out);
  if (merged.info.missing_runs > 0) {
    fmt::print(stderr, "warning: {} of the campaign's {} runs are in none of the merged "
                       "directories (a shard not run or not given)\n",
               merged.info.missing_runs, merged.info.total_runs);
  }
  return finish(merged, options.out, options.json);
}

// Every bridge the campaign flies: the files (checked here, so that a typo stops the campaign
// before it starts), then the generated ones.
std::vector<CampaignBridge> campaignBridges(const CampaignOptions& options) {
  std::vector<CampaignBridge> bridges;
  for (const auto& path : options.bridges) {
    if (!fs::is_regular_file(path)) {
      throw bi::InputError({path, 0, 0}, "no such bridge file");
    }
    const auto loaded = bi::bridge::loadBridge(path);
    if (!loaded.solids) {
      throw bi::InputError({path, 0, 0}, "a campaign flies bridges in the model form (a photo "
                                         "description has no 3D solids to fly around)");
    }
    bridges.push_back(fileBridge(path));
  }
  const std::string generated = (fs::path(options.out) / "bridges").string();
  for (long long i = 0; i < options.generate; ++i) {
    bridges.push_back(
        generatedBridge(static_cast<std::uint64_t>(options.first_seed + i), generated));
  }
  return bridges;
}

void writeGeneratedBridges(const std::vector<RunSpec>& runs) {
  std::vector<std::string> written;
  for (const auto& run : runs) {
    if (!run.bridge.bridge_seed) continue;
    if (std::find(written.begin(), written.end(), run.bridge.path) != written.end()) continue;
    makeDirectory(fs::path(run.bridge.path).parent_path().string());
    std::ofstream out(run.bridge.path, std::ios::binary);
    out << bi::bridge::generateBridge(*run.bridge.bridge_seed).yaml;
    if (!out) throw bi::InputError({run.bridge.path, 0, 0}, "cannot write the generated bridge");
    written.push_back(run.bridge.path);
  }
}

int runCampaign(const CampaignOptions& options) {
  if (!options.merge.empty()) return runMerge(options);
  if (options.bridges.empty() && options.generate == 0) {
    usage("campaign", "no bridges: give BRIDGE.yaml files, --generate N, or both");
  }
  const SeedRange seeds = parseSeedRange(options.seeds);
  const Shard shard = options.shard.empty() ? Shard{} : parseShard(options.shard);
  if (!options.mission.empty()) {
    if (!fs::is_regular_file(options.mission)) {
      throw bi::InputError({options.mission, 0, 0}, "no such mission file");
    }
    (void)bi::mission::loadMissionSettings(options.mission);  // bad input stops it here
  }
  makeDirectory(options.out);
  const auto all = campaignRuns(campaignBridges(options), seeds);
  const auto mine = shardRuns(all, shard);
  writeGeneratedBridges(mine);

  RunnerOptions runner;
  // Every run is this same program's `simulate`, so a campaign flies exactly what a user
  // flies by hand. Absolute paths: the children write into their own directories.
  runner.simulate.executable = fs::read_symlink("/proc/self/exe").string();
  if (!options.mission.empty()) runner.simulate.mission_path = fs::absolute(options.mission);
  runner.simulate.wind_mps = options.wind_mps;
  runner.simulate.as_built_error_m = options.as_built_error_m;
  runner.simulate.faults = options.faults;
  // A bad fault spec stops the campaign before it starts, not in every run.
  for (const auto& spec : options.faults) (void)bi::sim::parseFaultSpec(spec);
  runner.directory = options.out;
  runner.jobs = options.jobs > 0 ? static_cast<std::size_t>(options.jobs) : usableCpus();
  runner.run_timeout_s = options.run_timeout_s;
  ProgressReporter progress(ProgressReporter::modeFor(stderr, options.quiet), stderr);
  runner.progress = &progress;
  g_interrupted = 0;
  runner.interrupted = [] { return g_interrupted != 0; };
  const auto previous_int = std::signal(SIGINT, onInterrupt);
  const auto previous_term = std::signal(SIGTERM, onInterrupt);

  Campaign campaign;
  campaign.info.total_runs = all.size();
  if (shard.count > 1) campaign.info.shard = shard.toString();
  campaign.info.wind_mps = options.wind_mps;
  campaign.info.mission = options.mission;
  campaign.runs = runRuns(mine, runner);
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);
  if (g_interrupted) {
    fmt::print(stderr, "campaign: interrupted after {} of {} runs; no campaign.json written\n",
               campaign.runs.size(), mine.size());
    return bi::kExitFailure;
  }
  return finish(campaign, options.out, options.json);
}

bi::cli::CommandRunner setupCampaign(CLI::App& parent) {
  auto options = std::make_shared<CampaignOptions>();
  CLI::App* command = parent.add_subcommand(
      "campaign",
      "Plan and fly every bridge x simulator seed in the simulator, as independent "
      "`simulate` processes, and report them all on one page: how a bridge is checked before "
      "it is flown (many seeds, a wind), and how the software is checked on bridges it has "
      "not seen (--generate).\n"
      "Runs: each BRIDGE file and each generated bridge (--generate N: seeds S..S+N-1 of "
      "`bridgeinspect generate`, written to DIR/bridges/gen-<seed>.yaml) is flown once per "
      "simulator seed of --seeds, numbered bridge by bridge; run i is flown by `simulate "
      "BRIDGE --seed S --json --quiet --out DIR/runs/<bridge>-s<seed>` (with --wind, "
      "--as-built-error, --fault and --mission passed on). A run whose process crashes, or outlives --run-timeout, is a "
      "failed run with the reason, never a failed campaign.\n"
      "Output: a progress bar on stderr on a terminal (runs done/total, completed, running, "
      "elapsed, ETA), one line per finished run otherwise, nothing with --quiet; a summary "
      "on stdout (with --json the whole campaign.json); in DIR: campaign.json ({\"runs\": "
      "[{bridge, bridge_seed, sim_seed, planned, refusal, outcome, completed, "
      "coverage_min_pct (%), coverage_mean_pct (%), min_clearance_m (m), sim_time_s (s, "
      "simulated), wall_time_s (s), failure, report, index}], \"summary\": {runs, planned, "
      "completed, completed_pct, min_clearance_m, coverage_min_pct}, \"campaign\": {...}}) "
      "and campaign.html (the runs worst first, each with why it failed and a link to its "
      "report.html). Every field in docs/campaign.md.\n"
      "Sharding: --shard K/N flies only the runs i with i % N == K-1, so N machines (a Slurm "
      "job array, GNU parallel) share a campaign; `campaign --merge DIR... --out DIR` joins "
      "their directories into one campaign.json and page.\n"
      "Exit codes: 0 every run completed; 1 a run failed, did not plan, crashed or hung (or "
      "a merged campaign misses runs); 2 bad input or usage (no bridges, a missing or invalid "
      "bridge or mission file, a bad --seeds or --shard, --merge of a directory without "
      "campaign.json or of shards of different campaigns).");
  command->add_option("BRIDGE", options->bridges,
                      "bridge descriptions (YAML, model form); a run directory is named after "
                      "the file's stem");
  command->add_option("--generate", options->generate,
                      "also fly N generated bridges (seeds --first-seed.. of `bridgeinspect "
                      "generate`)")
      ->check(CLI::Range(0LL, 100000LL));
  command->add_option("--first-seed", options->first_seed,
                      "the first generated bridge's seed (default 1)")
      ->check(CLI::Range(0LL, 1LL << 62));
  command->add_option("--seeds", options->seeds,
                      "simulator seeds to fly each bridge with: A-B (inclusive) or A (default 1)");
  command->add_option("--wind", options->wind_mps,
                      "mean wind speed for every run, m/s (0 to 40; default: the mission "
                      "file's, calm without one)")
      ->check(CLI::Range(0.0, 40.0));
  command->add_option("--as-built-error", options->as_built_error_m,
                      "fly every run in an as-built world: sigma of the positional error in m "
                      "(0 to 10; passed on to simulate, docs/simulator.md)")
      ->check(CLI::Range(0.0, 10.0));
  command->add_option("--fault", options->faults,
                      "inject this fault in every run, KIND:key=value,... (repeatable; passed "
                      "on to simulate, docs/simulator.md)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->allow_extra_args(false);
  command->add_option("--mission", options->mission,
                      "mission settings file (YAML) for every run (docs/missions.md)");
  command->add_option("--out", options->out,
                      "the campaign's directory (created if missing): campaign.json, "
                      "campaign.html, runs/, bridges/")
      ->required();
  command->add_option("--jobs", options->jobs,
                      "runs at once, each its own process (default: one per CPU this process may use)")
      ->check(CLI::Range(1LL, 1024LL));
  command->add_option("--shard", options->shard,
                      "fly only shard K of N: the runs i with i % N == K-1 (e.g. 2/8)");
  command->add_option("--run-timeout", options->run_timeout_s,
                      "wall seconds a run may take before it is killed and counted as hung "
                      "(default 3600; simulate's own watchdog works in simulated time)")
      ->check(CLI::Range(0.1, 1e7));
  command->add_option("--merge", options->merge,
                      "join the campaign.json of these shard directories into --out instead "
                      "of flying")
      ->expected(1, -1);
  command->add_flag("--json", options->json, "print campaign.json on stdout");
  command->add_flag("--quiet", options->quiet, "no progress on stderr");
  return [options]() { return runCampaign(*options); };
}

const bool registered = bi::cli::registerCommand({"campaign", 65, &setupCampaign});

}  // namespace
