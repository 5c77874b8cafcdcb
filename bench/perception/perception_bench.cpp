// Perception speed and accuracy, ours and the peers side by side on the same seeded scans in
// the same run (docs/benchmarks.md, "Perception"):
//   BM_PerceptionStep/N       the full step: both scans filtered, lines, classified, cues
//   BM_PerceptionStepInFlight/N  the same through step() with a flight's timing and IMU:
//                             also the deskew and the heading filter (still body)
//   BM_PerceptionStepInFlightTurning/N  the same with a turning body: every ray deskewed
//   BM_Lines/<method>/N       filter → lines → classify, both scans, for each line method
// Aggregates over the repetitions: mean, median, stddev, cv and min (the fastest one).
// Counters: the accuracy of the fix over the same frames (standoff, heading, top edge RMS;
// valid and wrong fixes in percent).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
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

void BM_PerceptionStep(benchmark::State& state) {
  const auto& f = frames(static_cast<int>(state.range(0)));
  bi::perception::Perception perception;
  for (const Frame& frame : f) perception.process(frame.horizontal, frame.vertical, bi::perception::SurfaceKind::kGirder);
  std::size_t i = 0;
  for (auto _ : state) {
    const Frame& frame = f[i++ % f.size()];
    benchmark::DoNotOptimize(
        perception.process(frame.horizontal, frame.vertical, bi::perception::SurfaceKind::kGirder));
  }
  setAccuracy(state, bi::bench::score(f, [&](const Frame& frame) -> const bi::perception::SurfaceFix& {
                return perception.process(frame.horizontal, frame.vertical,
                                          bi::perception::SurfaceKind::kGirder).fix;
              }));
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

void BM_Lines_Ours(benchmark::State& state) { runMethod(state, &makeOurs); }
void BM_Lines_SplitAndMerge(benchmark::State& state) { runMethod(state, &bi::bench::makeSplitAndMerge); }
#ifdef BI_HAVE_PEERS
void BM_Lines_OpenCvHoughPointSet(benchmark::State& state) { runMethod(state, &bi::bench::makeOpenCvHough); }
void BM_Lines_PclRansac(benchmark::State& state) { runMethod(state, &bi::bench::makePclRansac); }
#endif

// Besides the median, the fastest repetition: on a machine others load, the median of one
// method can swing by a third between runs a minute apart, the minimum much less.
double fastest(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

#define BI_SIZES                                                                         \
  Arg(360)->Arg(1000)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true) \
      ->ComputeStatistics("min", fastest)
BENCHMARK(BM_PerceptionStep)->BI_SIZES;
BENCHMARK(BM_PerceptionStepInFlight)->BI_SIZES;
BENCHMARK(BM_PerceptionStepInFlightTurning)->BI_SIZES;
BENCHMARK(BM_Lines_Ours)->BI_SIZES;
BENCHMARK(BM_Lines_SplitAndMerge)->BI_SIZES;
#ifdef BI_HAVE_PEERS
BENCHMARK(BM_Lines_OpenCvHoughPointSet)->BI_SIZES;
BENCHMARK(BM_Lines_PclRansac)->BI_SIZES;
#endif

}  // namespace

BENCHMARK_MAIN();
