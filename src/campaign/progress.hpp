#pragma once
// The campaign's progress on stderr: on a terminal one bar redrawn in place (runs done of the
// total, completed so far, running, elapsed, ETA); elsewhere (a log file, a CI job) one line
// per finished run; nothing with --quiet.

#include <cstddef>
#include <cstdio>
#include <string>

#include "campaign/run_result.hpp"

namespace bi::campaign {

struct ProgressState {
  std::size_t done = 0;
  std::size_t total = 0;
  std::size_t completed = 0;
  std::size_t running = 0;
  double elapsed_s = 0.0;
};

// "[=======>        ] 12/40 runs, 11 completed, 2 running, 1m05s elapsed, ETA 3m20s":
// the ETA assumes the runs left take as long on average as those done (none before the first).
std::string formatBar(const ProgressState& state, int width = 24);
// "campaign: [12/40] gen-7-s2 completed: coverage min 97.1 %, closest 2.61 m, 45.2 s".
std::string formatFinishedLine(const RunResult& run, const ProgressState& state);
std::string formatDuration(double seconds);  // "45s", "3m20s", "2h05m"

class ProgressReporter {
 public:
  enum class Mode { Quiet, Lines, Bar };
  ProgressReporter(Mode mode, std::FILE* out) : mode_(mode), out_(out) {}
  // Bar when `out` is a terminal, lines otherwise; Quiet when asked.
  static Mode modeFor(std::FILE* out, bool quiet);

  void finished(const RunResult& run, const ProgressState& state);
  void tick(const ProgressState& state);  // redraws the bar (at most a few times a second)
  void done(const ProgressState& state);  // ends the bar's line

 private:
  void draw(const ProgressState& state);
  Mode mode_;
  std::FILE* out_;
  double last_draw_s_ = -1.0;
  std::size_t last_length_ = 0;
};

}  // namespace bi::campaign
