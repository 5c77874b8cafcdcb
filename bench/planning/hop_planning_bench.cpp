// Hops through free space (planning::FreeSpace): the time to build the reference graph, in
// which every blocked hop is searched for through the free-space grid, and the whole plan, on
// the example bridges and on generated ones (bridge::generateBridge, by seed). Counters: the
// grid's cells, the pairs whose straight hop is blocked, those searched, those joined, the
// grid's and the searches' share of the time, and the hops' lengths.
// Figures and commands: docs/planning.md, "Hops through free space".

#include <benchmark/benchmark.h>

#include <string>

#if __has_include("bridge/generate.hpp")
#include "bridge/generate.hpp"
#define BI_HAVE_GENERATOR 1
#endif
#include "bridge/load.hpp"
#include "gtsp/solve.hpp"
#include "planning/coverage_problem.hpp"
#include "planning/free_space.hpp"
#include "planning/planner.hpp"

namespace {

using bi::planning::CoverageProblem;
using bi::planning::PlannerOptions;

bi::bridge::LoadedBridge exampleBridge(const std::string& name) {
  return bi::bridge::loadBridge(std::string(BI_SOURCE_DIR) + "/examples/" + name);
}

void report(benchmark::State& state, const CoverageProblem& problem) {
  const auto& stats = problem.graph().hopStats();
  state.counters["surfaces"] = static_cast<double>(problem.surfaces().surfaces.size());
  state.counters["cells"] = static_cast<double>(stats.cells);
  state.counters["cell_m"] = stats.cell_m;
  state.counters["blocked"] = stats.blocked;
  state.counters["searched"] = stats.planned;
  state.counters["joined"] = stats.found;
  state.counters["climbs"] = stats.climbs;
  state.counters["expanded"] = static_cast<double>(stats.expanded);
  state.counters["grid_s"] = stats.grid_s;
  state.counters["search_s"] = stats.search_s;
  double hop_m = 0.0;
  int turning = 0;
  for (const auto& edge : problem.graph().edges()) {
    if (edge.kind != bi::planning::EdgeKind::Hop || edge.corners.empty()) continue;
    hop_m += edge.length_m;
    ++turning;
  }
  state.counters["turning_hops"] = turning;
  state.counters["turning_hop_m"] = hop_m;
}

// Surfaces → the GTSP instance: the straight checks, the free-space searches, the graph.
void timeProblem(benchmark::State& state, const bi::bridge::LoadedBridge& bridge) {
  PlannerOptions options;
  options.launch = bridge.launch;
  for (auto _ : state) {
    const CoverageProblem problem(bridge.surfaces, bridge.solids ? &*bridge.solids : nullptr,
                                  options, bridge.source_path);
    benchmark::DoNotOptimize(problem.instance().clusterCount());
    state.PauseTiming();
    report(state, problem);
    state.ResumeTiming();
  }
}

void BM_ProblemPaper(benchmark::State& state) { timeProblem(state, exampleBridge("paper-five-span.yaml")); }
void BM_ProblemVtti(benchmark::State& state) { timeProblem(state, exampleBridge("vtti-smart-road.yaml")); }
void BM_ProblemTwoSpanCurve(benchmark::State& state) {
  timeProblem(state, exampleBridge("two-span-curve.yaml"));
}
BENCHMARK(BM_ProblemPaper)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ProblemVtti)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ProblemTwoSpanCurve)->Unit(benchmark::kMillisecond);

// The free-space grid alone (VTTI: its solids and every node).
void BM_FreeSpaceGridVtti(benchmark::State& state) {
  const auto bridge = exampleBridge("vtti-smart-road.yaml");
  const bi::planning::StructureView view(bridge.surfaces, &*bridge.solids, {});
  std::vector<bi::geometry::Vec3> points;
  for (const auto& surface : bridge.surfaces.surfaces) {
    for (const auto& node : surface.nodes) points.push_back(node.position);
  }
  for (auto _ : state) {
    const bi::planning::FreeSpace space(*bridge.solids, view, points);
    benchmark::DoNotOptimize(space.cellCount());
  }
  state.counters["triangles"] = static_cast<double>(bridge.solids->mesh.triangles.size());
}
BENCHMARK(BM_FreeSpaceGridVtti)->Unit(benchmark::kMillisecond);

#ifdef BI_HAVE_GENERATOR
// The whole plan of a generated bridge (seed = the argument), once: what `plan` does after
// loading, phase by phase (counters, wall seconds): the sweep placement, the straight hops and
// the take-off climbs, the free-space grid and its searches, the GTSP solve. Plans that are
// refused (bad input) are timed as far as the refusal.
void BM_GeneratedWholePlan(benchmark::State& state) {
  const auto generated = bi::bridge::generateBridge(static_cast<std::uint64_t>(state.range(0)));
  const auto bridge = bi::bridge::parseBridge(generated.yaml, generated.name + ".yaml");
  PlannerOptions options;
  options.launch = bridge.launch;
  bool planned = false;
  int refused = 0;
  double placement_s = 0.0, straight_s = 0.0, grid_s = 0.0, search_s = 0.0, solve_s = 0.0;
  for (auto _ : state) {
    try {
      const CoverageProblem problem(bridge.surfaces, &*bridge.solids, options, bridge.source_path);
      const auto solved = bi::gtsp::solve(problem.instance(), problem.solveOptions());
      const auto plan = problem.toPlan(solved);
      benchmark::DoNotOptimize(plan.legs.size());
      planned = true;
      refused = static_cast<int>(plan.refused.size());
      const auto& stats = problem.graph().hopStats();
      placement_s = problem.placedSweeps().seconds;
      straight_s = stats.straight_s;
      grid_s = stats.grid_s;
      search_s = stats.search_s;
      solve_s = solved.time_s;
    } catch (const std::exception&) {
      planned = false;
    }
  }
  state.counters["surfaces"] = static_cast<double>(bridge.surfaces.surfaces.size());
  state.counters["planned"] = planned ? 1 : 0;
  state.counters["refused"] = refused;
  state.counters["placement_s"] = placement_s;
  state.counters["straight_s"] = straight_s;
  state.counters["grid_s"] = grid_s;
  state.counters["search_s"] = search_s;
  state.counters["solve_s"] = solve_s;
}
BENCHMARK(BM_GeneratedWholePlan)->DenseRange(1, 40)->Iterations(1)->Unit(benchmark::kMillisecond);

// A few generated bridges timed properly (repeated): a small one (seed 1), the slowest of
// seeds 1-100 before this benchmark's figures (8: haunched 7.35 m girders under 4.4 m
// overhangs on six spans; 35 and 36, long bridges whose sides are joined under the girder by
// many searches) and the one whose GTSP solve is the largest of seeds 1-100 (44).
void BM_GeneratedPlan(benchmark::State& state) {
  const auto generated = bi::bridge::generateBridge(static_cast<std::uint64_t>(state.range(0)));
  const auto bridge = bi::bridge::parseBridge(generated.yaml, generated.name + ".yaml");
  PlannerOptions options;
  options.launch = bridge.launch;
  for (auto _ : state) {
    const auto result = bi::planning::planInspection(bridge, options);
    benchmark::DoNotOptimize(result.plan.has_value());
  }
  state.counters["surfaces"] = static_cast<double>(bridge.surfaces.surfaces.size());
}
BENCHMARK(BM_GeneratedPlan)->Arg(1)->Arg(8)->Arg(35)->Arg(36)->Arg(44)->Unit(benchmark::kMillisecond);
#endif

}  // namespace

BENCHMARK_MAIN();
