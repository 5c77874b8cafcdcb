// The simulator's speed on the full-size VTTI Smart Road bridge: ray casts per second, and the
// whole simulator (two LiDARs, the vehicle at its fixed step, camera coverage) against real
// time. Results and the command: docs/benchmarks.md, "Simulator".

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "girder_pass.hpp"
#include "sim/simulator.hpp"

namespace {

using bi::bench::girderPassOrSkip;
using bi::bench::threadSeconds;
using bi::geometry::Vec3;

// Rays as the LiDARs cast them: from points at the standoff along the girder, in the
// horizontal and vertical scan planes, 40 m long.
void BM_RayCastLidarLike(benchmark::State& state) {
  const auto* pass = girderPassOrSkip(state);
  if (pass == nullptr) return;
  const bi::bridge::Surface* face = pass->face;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> along(0.0, 1.0);
  std::uniform_real_distribution<double> angle(-bi::geometry::kPi, bi::geometry::kPi);
  std::vector<bi::geometry::Ray> rays(4096);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Vec3 origin = face->nodes[0].position +
                        along(rng) * (face->nodes[1].position - face->nodes[0].position);
    const double a = angle(rng);
    const Vec3 n = face->outward_normal;
    // Horizontal plane, or the vertical plane through the face normal.
    const Vec3 direction = i % 2 == 0 ? Vec3(std::cos(a), std::sin(a), 0.0)
                                      : (std::cos(a) * Vec3(n.x(), n.y(), 0).normalized() +
                                         std::sin(a) * Vec3::UnitZ());
    rays[i] = {origin, direction};
  }
  std::size_t hits = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto hit = pass->world->castRay(rays[i], 40.0);
    hits += hit ? 1 : 0;
    benchmark::DoNotOptimize(hit);
    i = (i + 1) % rays.size();
  }
  state.counters["casts_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["hit_fraction"] =
      static_cast<double>(hits) / static_cast<double>(std::max<std::int64_t>(state.iterations(), 1));
  state.counters["triangles"] = static_cast<double>(pass->world->solids().mesh.size());
}
BENCHMARK(BM_RayCastLidarLike)->MeasureProcessCPUTime();

// One LiDAR at 10 Hz with 1,000 samples per rotation flying along the girder at 0.5 m/s and
// turning slowly, advanced in 4 ms steps as the simulator does: samples cast one at a time
// (Arg 1, the single-ray tree search) against the batched casts (Arg 0: the default batch).
// Both give the same ranges bit for bit (tests/sim/bvh_batch_test.cpp).
void BM_LidarSamples(benchmark::State& state) {
  const auto* pass = girderPassOrSkip(state);
  if (pass == nullptr) return;
  const bool vertical = state.range(1) != 0;
  bi::sim::LidarConfig config =
      vertical ? bi::sim::verticalLidarDefaults() : bi::sim::horizontalLidarDefaults();
  config.rotation_rate_hz = 10.0;
  config.sample_rate_hz = 10000.0;
  bi::sim::Lidar lidar(config, 1);
  if (state.range(0) > 0) lidar.setBatchSize(static_cast<int>(state.range(0)));
  const auto pose_at = [&](double t) {
    return bi::geometry::poseFromYawPitchRoll(pass->start + 0.5 * t * pass->along,
                                              pass->yaw + 0.02 * t, 0.01, 0.0);
  };
  double t = 0.0;
  for (auto _ : state) {
    t += 0.004;
    benchmark::DoNotOptimize(lidar.advanceTo(*pass->world, t, pose_at));
  }
  state.counters["samples_per_s"] = benchmark::Counter(
      static_cast<double>(lidar.samplesTaken()), benchmark::Counter::kIsRate);
  state.counters["batch"] = lidar.batchSize();
}
BENCHMARK(BM_LidarSamples)
    ->ArgNames({"batch", "vertical"})
    ->Args({1, 0})
    ->Args({0, 0})
    ->Args({1, 1})
    ->Args({0, 1})
    ->MeasureProcessCPUTime();

// The whole simulator flying GR along the first right girder span at 0.5 m/s, 4.5 m off,
// setpoints at 10 Hz. Args: LiDAR samples per scan at 10 Hz, physics rate in Hz.
void BM_SimulatorRealTimeFactor(benchmark::State& state) {
  const auto* pass = girderPassOrSkip(state);
  if (pass == nullptr) return;
  bi::sim::SimulatorConfig config;
  const double samples = static_cast<double>(state.range(0));
  for (auto* lidar : {&config.horizontal, &config.vertical}) {
    lidar->rotation_rate_hz = 10.0;
    lidar->sample_rate_hz = 10.0 * samples;
  }
  config.sim.physics_rate_hz = static_cast<double>(state.range(1));
  config.wind.mean_speed_mps = 5.0;
  config.camera.frame_rate_hz = 2.0;
  constexpr double kSimSeconds = 10.0;
  double sim_seconds = 0.0;
  double cpu_seconds = 0.0;
  std::uint64_t rays = 0;
  double coverage_cells = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    bi::sim::Simulator sim(pass->world, pass->surfaces, config, {pass->start, pass->yaw});
    state.ResumeTiming();
    const double start = threadSeconds();
    for (int k = 1; k <= static_cast<int>(kSimSeconds * 10); ++k) {
      bi::msg::VelocityCommand command;
      command.stamp_s = sim.time();
      command.linear_body = 0.5 * pass->body_along;
      sim.setCommand(command);
      sim.advanceTo(0.1 * k);
      benchmark::DoNotOptimize(sim.sensorFrame());
    }
    cpu_seconds += threadSeconds() - start;
    sim_seconds += sim.time();
    rays += sim.rayCasts();
    coverage_cells = static_cast<double>(sim.camera().totalCovered());
  }
  // Simulated seconds per CPU second of one core.
  state.counters["real_time_factor"] = sim_seconds / cpu_seconds;
  state.counters["rays_per_sim_s"] = static_cast<double>(rays) / sim_seconds;
  state.counters["rays_per_cpu_s"] = static_cast<double>(rays) / cpu_seconds;
  state.counters["cells_covered"] = coverage_cells;
}
BENCHMARK(BM_SimulatorRealTimeFactor)
    ->ArgNames({"samples_per_scan", "physics_hz"})
    ->Args({1000, 250})
    ->Args({1000, 500})
    ->Args({100, 500})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
