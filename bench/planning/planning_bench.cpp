// Coverage planning benchmarks on the project's example bridges (examples/*.yaml):
//   * the paper's 11-surface instance (paper-five-span, one side face) exactly as the paper
//     poses it — 11 clusters, 22 nodes, a closed tour — solved to proven optimality (the paper
//     reports 1.92 s with GLNS);
//   * the same bridge as the planner flies it: open tour from the launch point (13 clusters);
//   * the whole pipeline surfaces → plan (pruning, reference graph, solve, expansion);
//   * the VTTI Smart Road bridge, all faces (33 surfaces: the 14 m deck in two lanes per
//     span), solver auto (LNS at that size).

#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "bridge/load.hpp"
#include "gtsp/solve.hpp"
#include "planning/coverage_problem.hpp"
#include "planning/planner.hpp"

namespace {

using bi::planning::CoverageProblem;
using bi::planning::PlannerOptions;

// DoNotOptimize through a const reference: the non-const overload's "+r,m" asm constraint
// corrupts doubles with this g++ and Debian's Google Benchmark (the value read back was 0).
void keep(const double& value) { benchmark::DoNotOptimize(value); }

const bi::bridge::LoadedBridge& exampleBridge(const std::string& name) {
  static std::map<std::string, bi::bridge::LoadedBridge> cache;
  auto found = cache.find(name);
  if (found == cache.end()) {
    found = cache.emplace(name, bi::bridge::loadBridge(std::string(BI_SOURCE_DIR) +
                                                       "/examples/" + name)).first;
  }
  return found->second;
}

CoverageProblem problemOf(const bi::bridge::LoadedBridge& bridge, const PlannerOptions& options) {
  return CoverageProblem(bridge.surfaces, bridge.solids ? &*bridge.solids : nullptr, options,
                         bridge.source_path);
}

PlannerOptions paperClosed() {
  PlannerOptions options;
  options.closed_tour = true;
  options.solver = bi::gtsp::Solver::kExact;
  return options;
}

PlannerOptions fromLaunch(const bi::bridge::LoadedBridge& bridge, bi::gtsp::Solver solver) {
  PlannerOptions options;
  options.launch = bridge.launch;
  options.solver = solver;
  return options;
}

void reportStatus(benchmark::State& state, const bi::gtsp::SolveResult& result, int clusters) {
  state.SetLabel(std::string(bi::gtsp::toString(result.status)) + ", cost " +
                 std::to_string(result.cost) + " m, " + std::to_string(clusters) + " clusters");
}

// Solve only: the problem is built once, outside the timed loop.
void timeSolve(benchmark::State& state, const CoverageProblem& problem) {
  const auto options = problem.solveOptions();
  bi::gtsp::SolveResult result;
  for (auto _ : state) {
    result = bi::gtsp::solve(problem.instance(), options);
    keep(result.cost);
  }
  reportStatus(state, result, problem.instance().clusterCount());
}

// The paper's instance, solve only: 11 clusters, closed tour, exact.
void BM_PaperInstanceExactSolve(benchmark::State& state) {
  timeSolve(state, problemOf(exampleBridge("paper-five-span.yaml"), paperClosed()));
}
BENCHMARK(BM_PaperInstanceExactSolve)->Unit(benchmark::kMicrosecond);

// The paper's bridge as flown: open tour from the launch at the foot of K, exact.
void BM_PaperFromLaunchExactSolve(benchmark::State& state) {
  const auto& bridge = exampleBridge("paper-five-span.yaml");
  timeSolve(state, problemOf(bridge, fromLaunch(bridge, bi::gtsp::Solver::kExact)));
}
BENCHMARK(BM_PaperFromLaunchExactSolve)->Unit(benchmark::kMicrosecond);

// Building the GTSP from the surfaces: pruning checks, reference graph, cost matrix.
void BM_PaperBuildProblem(benchmark::State& state) {
  const auto& bridge = exampleBridge("paper-five-span.yaml");
  const auto options = fromLaunch(bridge, bi::gtsp::Solver::kExact);
  for (auto _ : state) {
    const auto problem = problemOf(bridge, options);
    keep(problem.instance().cost(0, 2));
  }
}
BENCHMARK(BM_PaperBuildProblem)->Unit(benchmark::kMicrosecond);

// Surfaces → Plan, everything the `plan` command does after loading the file.
void BM_PaperWholePlan(benchmark::State& state) {
  const auto& bridge = exampleBridge("paper-five-span.yaml");
  const auto options = fromLaunch(bridge, bi::gtsp::Solver::kExact);
  for (auto _ : state) {
    const auto result = bi::planning::planInspection(bridge, options);
    keep(result.plan->cost);
  }
}
BENCHMARK(BM_PaperWholePlan)->Unit(benchmark::kMicrosecond);

// VTTI, all faces (33 surfaces), default solver (auto → LNS at this size), seed 1.
void BM_VttiAllFacesWholePlan(benchmark::State& state) {
  const auto& bridge = exampleBridge("vtti-smart-road.yaml");
  const auto options = fromLaunch(bridge, bi::gtsp::Solver::kAuto);
  std::string status;
  double cost = 0.0;
  double solve_s = 0.0;
  for (auto _ : state) {
    const auto result = bi::planning::planInspection(bridge, options);
    status = std::string(bi::planning::toString(result.plan->status));
    cost = result.plan->cost;
    solve_s = result.plan->solve_time_s;
    keep(cost);
  }
  state.SetLabel(status + ", cost " + std::to_string(cost) + " m, solve " +
                 std::to_string(solve_s) + " s");
}
BENCHMARK(BM_VttiAllFacesWholePlan)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
