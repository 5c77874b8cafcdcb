#pragma once
// Runs a campaign's runs as independent child processes, at most `jobs` at once: each is
// `simulate` of one bridge at one seed into its own directory (runs/<bridge>-s<seed>). A child
// that crashes, fails or outlives the watchdog is a run that failed, with the reason; the
// campaign itself goes on.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "campaign/progress.hpp"
#include "campaign/run_result.hpp"

namespace bi::campaign {

struct RunnerOptions {
  SimulateCall simulate;       // the program and the settings every run shares
  std::string directory;       // the campaign's --out; runs go to its runs/
  std::size_t jobs = 1;        // child processes at once
  double run_timeout_s = 3600.0;  // wall seconds a run may take before it is killed
  ProgressReporter* progress = nullptr;  // none: silent
  // Checked between polls: when it returns true the running children are killed and the
  // campaign stops (a SIGINT or SIGTERM); the results so far are returned.
  std::function<bool()> interrupted;
};

// The results in the order of `runs`. A run interrupted before it ended is left out.
std::vector<RunResult> runRuns(const std::vector<RunSpec>& runs, const RunnerOptions& options);

}  // namespace bi::campaign
