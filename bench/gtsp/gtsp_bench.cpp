// Micro benchmarks of the gtsp module. The paper's bridge (11 surfaces, 22 nodes, open path from
// a fixed launch cluster) is reproduced with the planner's cost rule C(A1, B1) = D(A1, A2) +
// D(A2, B1) on a synthetic side view of 11 alternating columns and girders.

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>

#include "gtsp/gtsplib.hpp"
#include "gtsp/solve.hpp"

namespace {

bi::gtsp::Instance paperLikeInstance(int surfaces) {
  // Columns (vertical) and girders (horizontal) alternate along the bridge, as the paper's
  // A..K; each surface has two end points (entry/exit in either direction).
  std::vector<std::array<double, 2>> points;
  for (int s = 0; s < surfaces; ++s) {
    const double x = 10.0 * s;
    if (s % 2 == 0) {
      points.push_back({x, 0.0});
      points.push_back({x, 8.0});
    } else {
      points.push_back({x - 8.0, 9.0});
      points.push_back({x + 8.0, 9.0});
    }
  }
  auto d = [&](int a, int b) {
    return std::hypot(points[static_cast<std::size_t>(a)][0] - points[static_cast<std::size_t>(b)][0],
                      points[static_cast<std::size_t>(a)][1] - points[static_cast<std::size_t>(b)][1]);
  };
  std::vector<std::vector<int>> clusters;
  for (int s = 0; s < surfaces; ++s) clusters.push_back({2 * s, 2 * s + 1});
  return bi::gtsp::Instance::fromClusters(clusters, [&](int from, int to) {
    const int exit = from ^ 1;  // cover the surface from `from` to its other end, then fly
    if (std::abs(from / 2 - to / 2) > 3) return bi::gtsp::kForbidden;  // lose the structure
    return d(from, exit) + d(exit, to);
  });
}

// The planner's form of the same bridge: a launch cluster (one node) the path starts from and an
// end cluster (one node) it finishes in, as CoverageProblem builds it; solved as the planner
// does (solver auto).
bi::gtsp::Instance paperPlanInstance(int surfaces) {
  const bi::gtsp::Instance bridge = paperLikeInstance(surfaces);
  const int n = bridge.nodeCount();
  const int launch = n, end = n + 1;
  std::vector<std::vector<int>> clusters = bridge.clusters();
  clusters.push_back({launch});
  clusters.push_back({end});
  return bi::gtsp::Instance::fromClusters(clusters, [&](int from, int to) {
    if (from == launch) return to < n ? 5.0 + std::abs(10.0 * (to / 2) - 10.0 * (surfaces - 1)) : bi::gtsp::kForbidden;
    if (from == end || to == launch) return bi::gtsp::kForbidden;
    if (to == end) return bridge.cost(from, from ^ 1);  // the last sweep, then land
    return bridge.cost(from, to);
  });
}

void BM_AutoPaperPlan(benchmark::State& state) {
  const auto instance = paperPlanInstance(static_cast<int>(state.range(0)));
  bi::gtsp::SolveOptions options;
  options.shape = bi::gtsp::TourShape::kPath;
  options.start_cluster = instance.clusterCount() - 2;
  options.end_cluster = instance.clusterCount() - 1;
  for (auto _ : state) {
    const auto result = bi::gtsp::solve(instance, options);
    if (result.status != bi::gtsp::SolveStatus::kOptimal) state.SkipWithError("not optimal");
    benchmark::DoNotOptimize(result.cost);
  }
}
BENCHMARK(BM_AutoPaperPlan)->Arg(11)->Arg(16)->Unit(benchmark::kMicrosecond);

void BM_ExactPaperBridgeOpenPath(benchmark::State& state) {
  const auto instance = paperLikeInstance(static_cast<int>(state.range(0)));
  bi::gtsp::SolveOptions options;
  options.solver = bi::gtsp::Solver::kExact;
  options.shape = bi::gtsp::TourShape::kPath;
  options.start_cluster = instance.clusterCount() - 1;  // the paper starts at column K
  for (auto _ : state) {
    const auto result = bi::gtsp::solve(instance, options);
    if (result.status != bi::gtsp::SolveStatus::kOptimal) state.SkipWithError("not optimal");
    benchmark::DoNotOptimize(result.cost);
  }
}
BENCHMARK(BM_ExactPaperBridgeOpenPath)->Arg(11)->Arg(16)->Arg(20)->Unit(benchmark::kMicrosecond);

void BM_ExactPaperBridgeCycle(benchmark::State& state) {
  const auto instance = paperLikeInstance(static_cast<int>(state.range(0)));
  bi::gtsp::SolveOptions options;
  options.solver = bi::gtsp::Solver::kExact;
  for (auto _ : state) {
    const auto result = bi::gtsp::solve(instance, options);
    benchmark::DoNotOptimize(result.cost);
  }
}
BENCHMARK(BM_ExactPaperBridgeCycle)->Arg(11)->Arg(20)->Unit(benchmark::kMicrosecond);

void BM_LnsPaperBridgeOpenPath(benchmark::State& state) {
  const auto instance = paperLikeInstance(11);
  bi::gtsp::SolveOptions options;
  options.solver = bi::gtsp::Solver::kLns;
  options.shape = bi::gtsp::TourShape::kPath;
  options.start_cluster = 10;
  for (auto _ : state) {
    const auto result = bi::gtsp::solve(instance, options);
    benchmark::DoNotOptimize(result.cost);
  }
}
BENCHMARK(BM_LnsPaperBridgeOpenPath)->Unit(benchmark::kMillisecond);

void BM_ReadGtsplib(benchmark::State& state, const char* name) {
  const std::string path = std::string(BI_SHARED_DATA_DIR) + "/gtsplib/" + name + ".gtsp";
  try {
    (void)bi::gtsp::readGtsplib(path);
  } catch (const std::exception& error) {
    state.SkipWithError(error.what());
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(bi::gtsp::readGtsplib(path).nodeCount());
}
BENCHMARK_CAPTURE(BM_ReadGtsplib, 217vm1084, "217vm1084")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadGtsplib, 65rbg323, "65rbg323")->Unit(benchmark::kMillisecond);

void BM_LnsGtsplib(benchmark::State& state, const char* name) {
  const std::string path = std::string(BI_SHARED_DATA_DIR) + "/gtsplib/" + name + ".gtsp";
  bi::gtsp::Instance instance;
  try {
    instance = bi::gtsp::readGtsplib(path);
  } catch (const std::exception& error) {
    state.SkipWithError(error.what());
    return;
  }
  bi::gtsp::SolveOptions options;
  options.solver = bi::gtsp::Solver::kLns;
  for (auto _ : state) benchmark::DoNotOptimize(bi::gtsp::solve(instance, options).cost);
}
BENCHMARK_CAPTURE(BM_LnsGtsplib, 40kroa200, "40kroa200")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
