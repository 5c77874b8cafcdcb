#include "campaign/run_campaign.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <system_error>
#include <thread>

namespace bi::campaign {
namespace {

namespace fs = std::filesystem;

struct Running {
  std::size_t position;  // into `runs`
  std::string directory;
  ChildProcess child;
};

}  // namespace

std::vector<RunResult> runRuns(const std::vector<RunSpec>& runs, const RunnerOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  std::vector<std::optional<RunResult>> results(runs.size());
  std::vector<std::unique_ptr<Running>> running;
  const std::size_t jobs = std::max<std::size_t>(options.jobs, 1);
  std::size_t next = 0;
  ProgressState state;
  state.total = runs.size();

  const auto finish = [&](std::size_t position, RunResult result) {
    ++state.done;
    if (result.completed) ++state.completed;
    results[position] = std::move(result);
    state.running = running.size();
    state.elapsed_s = elapsed();
    if (options.progress) options.progress->finished(*results[position], state);
  };

  while (next < runs.size() || !running.empty()) {
    if (options.interrupted && options.interrupted()) break;  // the destructors kill the rest
    while (next < runs.size() && running.size() < jobs) {
      const std::size_t position = next++;
      const RunSpec& run = runs[position];
      const fs::path directory = fs::path(options.directory) / "runs" / run.directoryName();
      std::error_code error;
      // A fresh directory: results left by an earlier campaign must not be read as this run's.
      fs::remove_all(directory, error);
      fs::create_directories(directory, error);
      if (error) {
        finish(position, unstartedRun(run, "cannot create " + directory.string() + ": " +
                                               error.message()));
        continue;
      }
      try {
        auto child = std::make_unique<Running>(Running{
            position, directory.string(),
            ChildProcess(simulateArguments(options.simulate, run, directory.string()),
                         (directory / kChildStdout).string(),
                         (directory / kChildStderr).string())});
        running.push_back(std::move(child));
      } catch (const std::exception& failure) {
        finish(position, unstartedRun(run, failure.what()));
      }
    }
    bool any_ended = false;
    for (auto it = running.begin(); it != running.end();) {
      Running& r = **it;
      std::optional<ChildExit> exit = r.child.poll();
      if (!exit && r.child.elapsedSeconds() > options.run_timeout_s) exit = r.child.kill();
      if (!exit) {
        ++it;
        continue;
      }
      RunResult result = readRunResult(runs[r.position], *exit, options.directory, r.directory,
                                       options.run_timeout_s);
      const std::size_t position = r.position;
      it = running.erase(it);
      finish(position, std::move(result));
      any_ended = true;
    }
    if (!any_ended && !running.empty()) {
      state.running = running.size();
      state.elapsed_s = elapsed();
      if (options.progress) options.progress->tick(state);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  running.clear();
  state.running = 0;
  state.elapsed_s = elapsed();
  if (options.progress) options.progress->done(state);
  std::vector<RunResult> out;
  for (auto& result : results) {
    if (result) out.push_back(std::move(*result));
  }
  return out;
}

}  // namespace bi::campaign
