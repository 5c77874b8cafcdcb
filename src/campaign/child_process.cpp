#include "campaign/child_process.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>

extern char** environ;

namespace bi::campaign {

std::string ChildExit::describe() const {
  switch (kind) {
    case Exited: return "exit code " + std::to_string(code);
    case Signalled:
      return "signal " + std::to_string(signal) + " (" + ::strsignal(signal) + ")";
    case KilledByWatchdog: return "killed by the watchdog";
  }
  return "unknown";
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::string& stdout_path,
                           const std::string& stderr_path)
    : start_(std::chrono::steady_clock::now()) {
  if (argv.empty()) throw std::runtime_error("no program to start");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, stdout_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, stderr_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const auto& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  // The child stays in our process group: a Ctrl-C at the terminal stops the runs too.
  const int error = ::posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    pid_ = -1;
    throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(error));
  }
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(other.pid_), start_(other.start_) {
  other.pid_ = -1;
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0) kill();
}

double ChildProcess::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

ChildExit ChildProcess::exitFrom(int status) const {
  ChildExit exit;
  exit.wall_time_s = elapsedSeconds();
  if (WIFSIGNALED(status)) {
    exit.kind = ChildExit::Signalled;
    exit.signal = WTERMSIG(status);
  } else {
    exit.code = WEXITSTATUS(status);
  }
  return exit;
}

std::optional<ChildExit> ChildProcess::poll() {
  if (pid_ <= 0) return std::nullopt;
  int status = 0;
  pid_t done = 0;
  do {
    done = ::waitpid(pid_, &status, WNOHANG);
  } while (done < 0 && errno == EINTR);
  if (done == 0) return std::nullopt;
  pid_ = -1;
  if (done < 0) {  // not ours to reap any more (cannot happen unless someone else waited)
    ChildExit lost;
    lost.kind = ChildExit::Signalled;
    lost.wall_time_s = elapsedSeconds();
    return lost;
  }
  return exitFrom(status);
}

ChildExit ChildProcess::kill() {
  ChildExit exit;
  exit.kind = ChildExit::KilledByWatchdog;
  exit.signal = SIGKILL;
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  exit.wall_time_s = elapsedSeconds();
  return exit;
}

}  // namespace bi::campaign
