#pragma once
// One child process of the campaign: started with posix_spawn (no shell), its stdout and stderr
// written to files, watched without blocking so that a scheduler can run several at once and
// kill one that hangs. A child that crashes is an outcome here, never an exception.

#include <chrono>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace bi::campaign {

// How a child ended.
struct ChildExit {
  enum Kind { Exited, Signalled, KilledByWatchdog } kind = Exited;
  int code = 0;    // the exit code (Exited)
  int signal = 0;  // the signal that ended it (Signalled, KilledByWatchdog)
  double wall_time_s = 0.0;
  std::string describe() const;  // "exit code 1", "signal 11 (Segmentation fault)", ...
};

class ChildProcess {
 public:
  // Starts `argv[0]` with these arguments; stdout and stderr go to the two files (truncated),
  // stdin is /dev/null. Throws std::runtime_error when the process cannot be started.
  ChildProcess(const std::vector<std::string>& argv, const std::string& stdout_path,
               const std::string& stderr_path);
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&&) = delete;
  // Kills and reaps a child still running (e.g. the campaign was interrupted).
  ~ChildProcess();

  // The exit once the child has ended, without waiting; none while it runs.
  std::optional<ChildExit> poll();
  // Kills the child (SIGKILL) and reaps it: the exit is KilledByWatchdog.
  ChildExit kill();
  double elapsedSeconds() const;
  pid_t pid() const { return pid_; }

 private:
  ChildExit exitFrom(int status) const;
  pid_t pid_ = -1;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace bi::campaign
