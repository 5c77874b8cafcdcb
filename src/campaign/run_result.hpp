#pragma once
// What one run of a campaign came to: planned or refused, the mission's outcome and figures,
// and in words why it failed — read from what the `simulate` child left behind (its exit,
// mission.json, events.csv, stderr). docs/campaign.md lists every field and its unit.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "campaign/child_process.hpp"
#include "campaign/run_list.hpp"

namespace bi::campaign {

inline constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

// Outcomes besides mission.json's (completed, aborted, collision, ground_collision, timeout).
inline constexpr const char* kNotPlanned = "not_planned";  // the planner or loader refused it
inline constexpr const char* kCrashed = "crashed";          // the child died of a signal
inline constexpr const char* kHung = "hung";                // the campaign's watchdog killed it
inline constexpr const char* kError = "error";              // the child failed another way

struct RunResult {
  std::size_t index = 0;
  std::string bridge;
  std::optional<std::uint64_t> bridge_seed;
  std::uint64_t sim_seed = 0;
  std::optional<bool> planned;  // none: the child ended before it said (a crash, a hang)
  std::string refusal;          // why it did not plan; empty when it did
  std::string outcome;
  bool completed = false;
  double coverage_min_pct = kUnknown;   // %, over the planned surfaces
  double coverage_mean_pct = kUnknown;  // %
  double min_clearance_m = kUnknown;    // m, closest approach to any solid
  double sim_time_s = kUnknown;         // s, simulated
  double wall_time_s = kUnknown;        // s, the child's whole life (planning included)
  std::string failure;                  // why it did not complete; empty when it did
  std::string report;  // report.html relative to the campaign's directory; empty when none
};

// How the run's child is started: `executable simulate BRIDGE --out DIR --seed S [--wind M]
// [--as-built-error M] [--fault SPEC]... [--mission FILE] --json --quiet`.
struct SimulateCall {
  std::string executable;
  std::string mission_path;  // empty: the defaults
  std::optional<double> wind_mps;
  std::optional<double> as_built_error_m = std::nullopt;  // --as-built-error M
  std::vector<std::string> faults = {};  // --fault SPEC, each passed on as given
};
std::vector<std::string> simulateArguments(const SimulateCall& call, const RunSpec& run,
                                           const std::string& run_directory);

// The files a run's child writes besides simulate's own outputs.
inline constexpr const char* kChildStdout = "simulate.json";
inline constexpr const char* kChildStderr = "simulate.log";

// Reads what the child left in `run_directory` (campaign_directory/runs/<run>) after it
// ended as `exit`; `watchdog_s` names the limit when the watchdog killed it.
RunResult readRunResult(const RunSpec& run, const ChildExit& exit,
                        const std::string& campaign_directory, const std::string& run_directory,
                        double watchdog_s);

// A run that could not even be started (the executable is missing, the directory unwritable).
RunResult unstartedRun(const RunSpec& run, const std::string& why);

// The reason a flown mission failed, from its mission.json object and its events.csv text:
// "aborted on leg 3 of 7 (inspect GL B) at 812 s: <the supervisor's abort reason>".
std::string missionFailure(const nlohmann::json& mission, const std::string& events_csv);

}  // namespace bi::campaign
