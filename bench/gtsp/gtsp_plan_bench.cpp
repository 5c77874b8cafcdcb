// The GTSP that `bridgeinspect plan examples/paper-five-span.yaml` solves, built by the planner
// exactly as the command builds it (the file's launch point, the default mission's settings),
// and solved as the planner solves it (its own SolveOptions: solver auto -> the exact subset
// DP). The figure is the solve only, what the plan's `solve_time_s` reports; building the
// problem (pruning, reference graph) is timed separately by planning_bench.
//
//   gtsp_plan_bench [--benchmark_repetitions=10] [--benchmark_filter=PaperPlan]

#include <benchmark/benchmark.h>

#include <string>

#include "bridge/load.hpp"
#include "gtsp/exact.hpp"
#include "gtsp/solve.hpp"
#include "geometry/types.hpp"
#include "planning/sweep_placement.hpp"
#include "sim/config.hpp"
#include "planning/coverage_problem.hpp"

namespace {

// DoNotOptimize through a const reference (the non-const overload's "+r,m" constraint has
// corrupted doubles with this g++ and Debian's Google Benchmark).
void keep(const double& value) { benchmark::DoNotOptimize(value); }

// What `plan` tells the planner without --mission (mission::plannerOptions with the default
// settings: the file's launch point, the default camera's resolution-limited standoff), written
// out here so that this benchmark links the planner and the simulator's config only.
bi::planning::PlannerOptions plannerOptionsOf(const bi::bridge::LoadedBridge& bridge) {
  bi::planning::PlannerOptions planner;
  planner.launch = bridge.launch;
  const bi::sim::CameraConfig camera;
  planner.sweeps.max_standoff_m = bi::planning::resolutionLimitedStandoff(
      camera.width_px, bi::geometry::degToRad(camera.horizontal_fov_deg), camera.max_gsd_mm / 1000.0);
  return planner;
}

const bi::planning::CoverageProblem& paperProblem() {
  static const bi::bridge::LoadedBridge bridge =
      bi::bridge::loadBridge(std::string(BI_SOURCE_DIR) + "/examples/paper-five-span.yaml");
  static const bi::planning::CoverageProblem problem(
      bridge.surfaces, bridge.solids ? &*bridge.solids : nullptr, plannerOptionsOf(bridge),
      bridge.source_path);
  return problem;
}

void label(benchmark::State& state, const bi::gtsp::Instance& instance,
           const bi::gtsp::SolveOptions& options, const bi::gtsp::SolveResult& result) {
  const bi::gtsp::ExactEstimate estimate = bi::gtsp::estimateExact(instance, options);
  state.SetLabel(std::string(bi::gtsp::toString(result.status)) + " " +
                 std::string(bi::gtsp::toString(result.solver)) + ", cost " +
                 std::to_string(result.cost) + ", " + std::to_string(instance.clusterCount()) +
                 " clusters, " + std::to_string(instance.nodeCount()) + " nodes, " +
                 std::to_string(estimate.dp_clusters) + " in the DP");
  state.counters["relaxations"] = static_cast<double>(result.iterations);
  int allowed = 0;
  for (int u = 0; u < instance.nodeCount(); ++u)
    for (int v = 0; v < instance.nodeCount(); ++v)
      if (instance.clusterOf(u) != instance.clusterOf(v) && instance.cost(u, v) < bi::gtsp::kForbidden) ++allowed;
  state.counters["allowed_edges"] = allowed;
}

// What the plan's solve_time_s measures: gtsp::solve with the planner's options.
void BM_PaperPlanSolve(benchmark::State& state) {
  const auto& problem = paperProblem();
  const auto options = problem.solveOptions();
  bi::gtsp::SolveResult result;
  for (auto _ : state) {
    result = bi::gtsp::solve(problem.instance(), options);
    keep(result.cost);
  }
  if (result.status != bi::gtsp::SolveStatus::kOptimal) state.SkipWithError("not optimal");
  label(state, problem.instance(), options, result);
}
BENCHMARK(BM_PaperPlanSolve)->Unit(benchmark::kMicrosecond);

// The same DP without its bounds (ExactLimits::bounded = false): every reachable state, as the
// DP of earlier releases enumerated them; where the bounded run's time goes by comparison.
void BM_PaperPlanSolvePlainDp(benchmark::State& state) {
  const auto& problem = paperProblem();
  auto options = problem.solveOptions();
  options.exact.bounded = false;
  bi::gtsp::SolveResult result;
  for (auto _ : state) {
    result = bi::gtsp::solve(problem.instance(), options);
    keep(result.cost);
  }
  if (result.status != bi::gtsp::SolveStatus::kOptimal) state.SkipWithError("not optimal");
  label(state, problem.instance(), options, result);
}
BENCHMARK(BM_PaperPlanSolvePlainDp)->Unit(benchmark::kMicrosecond);

// The solver's own clock (result.time_s) as the plan reports it, as a counter beside the
// benchmark's: the mean of the iterations' time_s.
void BM_PaperPlanReportedTime(benchmark::State& state) {
  const auto& problem = paperProblem();
  const auto options = problem.solveOptions();
  double sum = 0.0;
  std::int64_t runs = 0;
  for (auto _ : state) {
    const auto result = bi::gtsp::solve(problem.instance(), options);
    sum += result.time_s;
    ++runs;
    keep(result.cost);
  }
  state.counters["solve_time_us"] = runs > 0 ? 1e6 * sum / static_cast<double>(runs) : 0.0;
}
BENCHMARK(BM_PaperPlanReportedTime)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
