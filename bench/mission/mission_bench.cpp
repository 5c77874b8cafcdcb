// The whole simulated mission on the paper's five-span bridge: plan, then fly it in closed
// loop with the Supervisor (two LiDARs, the vehicle at 500 Hz, camera coverage), timed end to
// end. The figure that matters is the real-time factor (target >= 200x). Results and the
// command: docs/benchmarks.md, "Missions".

#include <benchmark/benchmark.h>

#include <string>

#include "mission/fly_bridge.hpp"

namespace {

// Args: seed, mean wind (m/s).
void BM_PaperFiveSpanMission(benchmark::State& state) {
  const std::string bridge = std::string(BI_SOURCE_DIR) + "/examples/paper-five-span.yaml";
  bi::mission::FlyOptions options;
  options.seed = static_cast<std::uint64_t>(state.range(0));
  options.wind_mps = static_cast<double>(state.range(1));
  double sim_time = 0.0, wall_time = 0.0;
  bi::mission::FlownBridge flown;
  for (auto _ : state) {
    flown = bi::mission::flyBridge(bridge, options);
    if (!flown.plan) {
      state.SkipWithError(("no plan: " + flown.plan_failure).c_str());
      return;
    }
    sim_time += flown.run.result.sim_time_s;
    wall_time += flown.run.result.wall_time_s;
  }
  const auto& r = flown.run.result;
  state.counters["real_time_factor"] = wall_time > 0.0 ? sim_time / wall_time : 0.0;
  state.counters["sim_time_s"] = r.sim_time_s;
  state.counters["completed"] = r.completed ? 1.0 : 0.0;
  state.counters["coverage_min_pct"] = r.coverage_min_pct;
  state.counters["min_clearance_m"] = r.min_clearance_m;
  state.counters["standoff_rms_m"] = r.standoff_rms_m;
  state.counters["edge_rms_m"] = r.edge_rms_m;
  state.counters["legs"] = static_cast<double>(r.legs.size());
}
BENCHMARK(BM_PaperFiveSpanMission)
    ->Args({1, 0})
    ->Args({1, 3})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
