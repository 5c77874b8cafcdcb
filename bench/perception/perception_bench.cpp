// Perception speed and accuracy, ours and the peers side by side on the same seeded scans in
// the same run (docs/benchmarks.md, "Perception"):
//   BM_Step/<method>/N        the full step, both scans: filter, that method's lines, the same
//                             classifier, the same cues. BM_Step/Ours is Perception::process();
//                             the peers run through Perception::processWith(), which is
//                             process() with their lines in place of ours
//   BM_PerceptionStepInFlight/N  process() as a flight calls it, through step() with the
//                             flight's timing and IMU: also the deskew and the heading filter
//                             (still body)
//   BM_PerceptionStepInFlightTurning/N  the same with a turning body: every ray deskewed
//   BM_Lines/<method>/N       filter → lines → classify (no cues), both scans, each method
// Aggregates over the repetitions: mean, median, stddev, cv and min (the fastest one).
// Counters: the accuracy of the fix over the same frames (standoff, heading, top edge RMS;
// valid and wrong fixes in percent); the BM_Step rows' label is a checksum of every line, fix
// and cue over the frames (an FNV-1a hash of their bits: a change of any output shows).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "perception/perception.hpp"
#include "split_merge.hpp"
#ifdef BI_HAVE_PEERS
#include "peers.hpp"
#endif

namespace {

using bi::bench::Frame;

constexpr int kFrames = 64;

const std::vector<Frame>& frames(int rays) {
  static const std::vector<Frame> f360 = bi::bench::girderFrames(360, kFrames, 360);
  static const std::vector<Frame> f1000 = bi::bench::girderFrames(1000, kFrames, 1000);
  return rays <= 360 ? f360 : f1000;
}

void setAccuracy(benchmark::State& state, const bi::bench::Accuracy& a) {
  state.counters["standoff_rms_mm"] = 1e3 * a.standoff_rms_m;
  state.counters["heading_rms_deg"] = bi::geometry::radToDeg(a.heading_rms_rad);
  state.counters["top_rms_mm"] = 1e3 * a.top_rms_m;
  state.counters["valid_pct"] = 100.0 * a.valid / a.frames;
  state.counters["wrong_pct"] = 100.0 * a.wrong / a.frames;
}

// FNV-1a over the bits of every output of a step: lines, fix, cues.
class Checksum {
 public:
  void add(double v) {
    std::uint64_t bits = 0;
    if (!std::isnan(v)) std::memcpy(&bits, &v, sizeof bits);  // one NaN for every NaN
    for (int b = 0; b < 8; ++b) mix(static_cast<std::uint8_t>(bits >> (8 * b)));
  }
  void add(int v) { add(static_cast<double>(v)); }
  void add(bool v) { mix(v ? 1U : 0U); }
  void add(const bi::geometry::Vec2& v) {
    add(v.x());
    add(v.y());
  }
  void add(const bi::perception::LineSegment& s) {
    add(s.line.rho);
    add(s.line.theta);
    add(s.direction);
    add(s.start);
    add(s.end);
    add(s.start_offset_m);
    add(s.end_offset_m);
    add(s.support);
    add(s.rms_m);
    add(s.start_edge_seen);
    add(s.end_edge_seen);
    add(s.start_edge_m);
    add(s.end_edge_m);
    add(s.start_ray);
    add(s.end_ray);
  }
  void add(const bi::perception::EdgeFeature& e) {
    add(e.valid);
    add(e.offset_m);
  }
  void add(const bi::perception::Cue& c) {
    add(c.detected);
    add(c.confidence);
    add(c.value);
  }
  void add(const bi::perception::PerceptionResult& r) {
    for (const auto* set : {&r.horizontal.lines, &r.vertical.lines}) {
      add(set->count);
      for (const auto& line : *set) add(line);
    }
    const bi::perception::SurfaceFix& f = r.fix;
    add(f.valid);
    add(static_cast<int>(f.status));
    add(f.standoff_m);
    add(f.heading_valid);
    add(f.heading_error_rad);
    add(f.heading_sigma_rad);
    for (const auto* e : {&f.top, &f.bottom, &f.left, &f.right, &f.centre}) add(*e);
    add(f.continuation_below.seen);
    add(f.continuation_below.length_m);
    add(f.continuation_below.support);
    add(f.continuation_below.rho_m);
    add(f.support);
    add(f.primary_line);
    add(f.secondary_seen);
    add(f.secondary_line);
    const bi::perception::Cues& c = r.cues;
    add(c.horizontal_points);
    add(c.vertical_points);
    add(c.horizontal_longest_m);
    add(c.vertical_longest_m);
    for (const auto* cue : {&c.girder_in_horizontal, &c.column_below, &c.surface_end_left,
                            &c.surface_end_right, &c.surface_end_top, &c.surface_end_bottom,
                            &c.ground_near, &c.soffit_above, &c.deck_below}) {
      add(*cue);
    }
  }
  std::string hex() const {
    char text[24];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash_));
    return text;
  }

 private:
  void mix(std::uint8_t byte) {
    hash_ ^= byte;
    hash_ *= 1099511628211ULL;
  }
  std::uint64_t hash_ = 14695981039346656037ULL;
};

// The full step with `method` (null: ours, process() itself), both scans of each frame.
void BM_Step(benchmark::State& state, bi::bench::MethodFactory factory) {
  const auto& f = frames(static_cast<int>(state.range(0)));
  bi::perception::Perception perception;
  const auto& girder = perception.config().expectation(bi::perception::SurfaceKind::kGirder);
  std::unique_ptr<bi::bench::LineMethod> methods[2];
  if (factory != nullptr) {
    // Each scan's method with that scan's search, as the Harness gives them.
    for (bi::perception::ScanRole role :
         {bi::perception::ScanRole::kHorizontal, bi::perception::ScanRole::kVertical}) {
      methods[static_cast<std::size_t>(role)] =
          factory(role == girder.primary ? girder.primary_search : girder.secondary_search);
    }
  }
  auto run = [&](const Frame& frame) -> const bi::perception::PerceptionResult& {
    if (factory == nullptr) {
      return perception.process(frame.horizontal, frame.vertical, bi::perception::SurfaceKind::kGirder);
    }
    return perception.processWith(
        frame.horizontal, frame.vertical, bi::perception::SurfaceKind::kGirder,
        [&](const bi::perception::ScanPoints& points, const bi::perception::LineSearch&,
            bi::perception::ScanRole role, bi::perception::LineSet& lines) {
          methods[static_cast<std::size_t>(role)]->extract(points, lines);
        });
  };
  for (const Frame& frame : f) run(frame);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(run(f[i++ % f.size()]));
  Checksum checksum;
  setAccuracy(state, bi::bench::score(f, [&](const Frame& frame) -> const bi::perception::SurfaceFix& {
                const auto& result = run(frame);
                checksum.add(result);
                return result.fix;
              }));
  state.SetLabel("checksum " + checksum.hex());
}

// The same frames as a flight delivers them through step(): stamped scans with their sample
// timing, the gyro's heading and the 50 Hz attitude stream, so the deskew and the heading
// filter run as in a mission. With `pitch_rate` 0 the stream holds still, as the body the
// frames were rendered from did, and the fixes stay comparable; otherwise the deskew turns
// every ray (timing only: the scans did not really turn). The frames are independent scenes,
// so the heading filter restarts on each.
std::vector<bi::msg::SensorFrame> flightFrames(const std::vector<Frame>& f, double pitch_rate = 0.0) {
  std::vector<bi::msg::SensorFrame> out;
  for (std::size_t k = 0; k < f.size(); ++k) {
    const double t = 0.5 * static_cast<double>(k + 1);
    bi::msg::SensorFrame frame;
    frame.stamp_s = t;
    frame.horizontal = f[k].horizontal;
    frame.vertical = f[k].vertical;
    for (bi::msg::LaserScan* scan : {&frame.horizontal, &frame.vertical}) {
      scan->stamp_s = t - 0.5;
      scan->time_increment = 0.5 / static_cast<double>(std::max<std::size_t>(1, scan->ranges.size()));
    }
    frame.horizontal_fresh = frame.vertical_fresh = true;
    frame.imu.stamp_s = t;
    frame.imu.yaw_integrated = 0.0;
    frame.attitude.count = 60;
    for (int i = 0; i < frame.attitude.count; ++i) {
      auto& sample = frame.attitude.samples[static_cast<std::size_t>(i)];
      sample.stamp_s = t - 1.18 + 0.02 * i;
      sample.pitch = pitch_rate * sample.stamp_s;
      sample.yaw = 0.5 * pitch_rate * sample.stamp_s;
    }
    out.push_back(frame);
  }
  return out;
}

// Warms `perception` up on the flight's frames, then times step() over them.
void timeSteps(benchmark::State& state, bi::perception::Perception& perception,
               const std::vector<bi::msg::SensorFrame>& flight) {
  for (const auto& frame : flight) perception.step(frame, bi::perception::SurfaceKind::kGirder);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        perception.step(flight[i++ % flight.size()], bi::perception::SurfaceKind::kGirder));
  }
}

void BM_PerceptionStepInFlight(benchmark::State& state) {
  const auto& f = frames(static_cast<int>(state.range(0)));
  const std::vector<bi::msg::SensorFrame> flight = flightFrames(f);
  bi::perception::Perception perception;
  timeSteps(state, perception, flight);
  std::size_t k = 0;
  setAccuracy(state, bi::bench::score(f, [&](const Frame&) -> const bi::perception::SurfaceFix& {
                return perception.step(flight[k++], bi::perception::SurfaceKind::kGirder).fix;
              }));
}

// The same with the body pitching at 0.1 rad/s and yawing at half that, as under the 2 Hz
// corrections: every ray of both scans is turned back. Timing only.
void BM_PerceptionStepInFlightTurning(benchmark::State& state) {
  const std::vector<bi::msg::SensorFrame> flight =
      flightFrames(frames(static_cast<int>(state.range(0))), 0.1);
  bi::perception::Perception perception;
  timeSteps(state, perception, flight);
}

class OursHough final : public bi::bench::LineMethod {
 public:
  explicit OursHough(const bi::perception::LineSearch& search) : extractor_(search) {}
  void extract(const bi::perception::ScanPoints& points, bi::perception::LineSet& out) override {
    extractor_.extract(points, out);
  }

 private:
  bi::perception::LineExtractor extractor_;
};

std::unique_ptr<bi::bench::LineMethod> makeOurs(const bi::perception::LineSearch& search) {
  return std::make_unique<OursHough>(search);
}

void runMethod(benchmark::State& state, bi::bench::MethodFactory factory) {
  const auto& f = frames(static_cast<int>(state.range(0)));
  bi::bench::Harness harness(factory);
  for (const Frame& frame : f) harness.run(frame);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(harness.run(f[i++ % f.size()]));
  setAccuracy(state, bi::bench::score(f, [&](const Frame& frame) -> const bi::perception::SurfaceFix& {
                return harness.run(frame);
              }));
}

void BM_Lines(benchmark::State& state, bi::bench::MethodFactory factory) { runMethod(state, factory); }

// Besides the median, the fastest repetition: on a machine others load, the median of one
// method can swing by a third between runs a minute apart, the minimum much less.
double fastest(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

#define BI_SIZES                                                                         \
  Arg(360)->Arg(1000)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true) \
      ->ComputeStatistics("min", fastest)
BENCHMARK_CAPTURE(BM_Step, Ours, nullptr)->BI_SIZES;
BENCHMARK_CAPTURE(BM_Step, SplitAndMerge, &bi::bench::makeSplitAndMerge)->BI_SIZES;
#ifdef BI_HAVE_PEERS
BENCHMARK_CAPTURE(BM_Step, OpenCvHoughPointSet, &bi::bench::makeOpenCvHough)->BI_SIZES;
BENCHMARK_CAPTURE(BM_Step, PclRansac, &bi::bench::makePclRansac)->BI_SIZES;
#endif
BENCHMARK(BM_PerceptionStepInFlight)->BI_SIZES;
BENCHMARK(BM_PerceptionStepInFlightTurning)->BI_SIZES;
BENCHMARK_CAPTURE(BM_Lines, Ours, &makeOurs)->BI_SIZES;
BENCHMARK_CAPTURE(BM_Lines, SplitAndMerge, &bi::bench::makeSplitAndMerge)->BI_SIZES;
#ifdef BI_HAVE_PEERS
BENCHMARK_CAPTURE(BM_Lines, OpenCvHoughPointSet, &bi::bench::makeOpenCvHough)->BI_SIZES;
BENCHMARK_CAPTURE(BM_Lines, PclRansac, &bi::bench::makePclRansac)->BI_SIZES;
#endif

}  // namespace

BENCHMARK_MAIN();
