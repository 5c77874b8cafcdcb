#include "campaign/progress.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <unistd.h>

namespace bi::campaign {

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  const long long s = std::llround(seconds);
  if (s < 60) return fmt::format("{}s", s);
  if (s < 3600) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
}

std::string formatBar(const ProgressState& state, int width) {
  const double fraction =
      state.total == 0 ? 1.0 : static_cast<double>(state.done) / static_cast<double>(state.total);
  const int filled = static_cast<int>(std::floor(fraction * width));
  std::string bar(static_cast<std::size_t>(width), ' ');
  for (int i = 0; i < filled; ++i) bar[static_cast<std::size_t>(i)] = '=';
  if (filled < width) bar[static_cast<std::size_t>(filled)] = '>';
  std::string eta = "ETA ?";
  if (state.done >= state.total) {
    eta = "done";
  } else if (state.done > 0) {
    eta = "ETA " + formatDuration(state.elapsed_s / static_cast<double>(state.done) *
                                  static_cast<double>(state.total - state.done));
  }
  return fmt::format("[{}] {}/{} runs, {} completed, {} running, {} elapsed, {}", bar,
                     state.done, state.total, state.completed, state.running,
                     formatDuration(state.elapsed_s), eta);
}

std::string formatFinishedLine(const RunResult& run, const ProgressState& state) {
  std::string what;
  if (run.completed) {
    what = fmt::format("completed: coverage min {:.1f} %, closest {:.2f} m", run.coverage_min_pct,
                       run.min_clearance_m);
  } else if (run.outcome == kNotPlanned) {
    what = "NOT PLANNED: " + run.refusal;
  } else {
    what = "FAILED (" + run.outcome + "): " + run.failure;
  }
  RunSpec spec;
  spec.bridge.name = run.bridge;
  spec.sim_seed = run.sim_seed;
  return fmt::format("campaign: [{}/{}] {} {}, {:.1f} s", state.done, state.total,
                     spec.directoryName(), what, run.wall_time_s);
}

ProgressReporter::Mode ProgressReporter::modeFor(std::FILE* out, bool quiet) {
  if (quiet) return Mode::Quiet;
  return ::isatty(::fileno(out)) ? Mode::Bar : Mode::Lines;
}

void ProgressReporter::finished(const RunResult& run, const ProgressState& state) {
  if (mode_ == Mode::Lines) {
    fmt::print(out_, "{}\n", formatFinishedLine(run, state));
    std::fflush(out_);
  } else if (mode_ == Mode::Bar) {
    last_draw_s_ = -1.0;  // redraw now
    draw(state);
  }
}

void ProgressReporter::tick(const ProgressState& state) {
  if (mode_ != Mode::Bar) return;
  if (last_draw_s_ >= 0.0 && state.elapsed_s - last_draw_s_ < 0.5) return;
  draw(state);
}

void ProgressReporter::draw(const ProgressState& state) {
  const std::string line = formatBar(state);
  // Pads over a longer previous line: the bar is redrawn in place with a carriage return.
  const std::size_t pad = last_length_ > line.size() ? last_length_ - line.size() : 0;
  fmt::print(out_, "\r{}{}", line, std::string(pad, ' '));
  std::fflush(out_);
  last_length_ = line.size();
  last_draw_s_ = state.elapsed_s;
}

void ProgressReporter::done(const ProgressState& state) {
  if (mode_ != Mode::Bar) return;
  draw(state);
  fmt::print(out_, "\n");
  std::fflush(out_);
}

}  // namespace bi::campaign
