// One localization step against the perception step, on the same ray-cast frames of the paper
// bridge: beside a girder web (long, degenerate along it), beside a column (edges in view) and
// at the launch point on the ground. Each iteration is a full step on a converged filter:
// predict, then the iterated update of both scans.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "bridge/load.hpp"
#include "localization/localizer.hpp"
#include "perception/perception.hpp"
#include "sim/lidar.hpp"
#include "sim/world.hpp"

namespace {

using bi::geometry::Vec3;

struct Scene {
  const char* name;
  Vec3 position;
  double yaw;
};

const Scene kScenes[] = {{"web", Vec3(60.0, -7.5, 17.5), bi::geometry::kPi / 2},
                         {"column", Vec3(90.0, -7.5, 8.0), bi::geometry::kPi / 2},
                         {"launch", Vec3(225.0, -7.5, 0.3), bi::geometry::kPi / 2}};

struct Fixture {
  Fixture() {
    const auto bridge = bi::bridge::loadBridge("examples/paper-five-span.yaml");
    map = std::make_shared<bi::localization::StructureMap>(
        bi::localization::StructureMap::fromSolids(*bridge.solids));
    world = std::make_unique<bi::sim::World>(*bridge.solids);
  }
  std::vector<bi::msg::SensorFrame> frames(const Scene& scene, int count) const {
    bi::sim::Lidar horizontal(bi::sim::horizontalLidarDefaults(), 1);
    bi::sim::Lidar vertical(bi::sim::verticalLidarDefaults(), 2);
    const auto pose = bi::geometry::poseFromYaw(scene.position, scene.yaw);
    auto at = [&](double) { return pose; };
    std::vector<bi::msg::SensorFrame> out;
    for (int k = 0; k < count; ++k) {
      bi::msg::SensorFrame f;
      const double t = 0.5 * k;
      f.stamp_s = t + 0.5;
      f.horizontal = horizontal.scanOnce(*world, t, at);
      f.vertical = vertical.scanOnce(*world, t, at);
      f.horizontal_fresh = f.vertical_fresh = true;
      f.imu.yaw_integrated = scene.yaw;
      f.velocity.valid = true;
      out.push_back(f);
    }
    return out;
  }
  std::shared_ptr<bi::localization::StructureMap> map;
  std::unique_ptr<bi::sim::World> world;
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_LocalizationStep(benchmark::State& state) {
  const Scene& scene = kScenes[state.range(0)];
  const auto frames = fixture().frames(scene, 8);
  bi::localization::Localizer loc(fixture().map, bi::localization::LocalizationConfig{},
                                  bi::perception::MountPose::horizontal(),
                                  bi::perception::MountPose::vertical(Vec3(0.1, 0.0, 0.0)));
  loc.reset(scene.position, scene.yaw, 0.0);
  for (const auto& f : frames) loc.step(f);  // converged before timing
  double t = frames.back().stamp_s;
  std::size_t i = 0;
  for (auto _ : state) {
    bi::msg::SensorFrame f = frames[i++ % frames.size()];
    t += 0.5;
    const double shift = t - f.stamp_s;
    f.stamp_s = t;
    f.horizontal.stamp_s += shift;
    f.vertical.stamp_s += shift;
    loc.step(f);
    benchmark::DoNotOptimize(loc.estimate().position);
  }
  state.SetLabel(std::string(scene.name) + " matched " + std::to_string(loc.estimate().matched) +
                 " sigma_m " + std::to_string(loc.estimate().worst_sigma_m));
}
BENCHMARK(BM_LocalizationStep)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

void BM_PerceptionStep(benchmark::State& state) {
  const Scene& scene = kScenes[state.range(0)];
  const auto frames = fixture().frames(scene, 8);
  bi::perception::Perception perception;
  const auto kind = state.range(0) == 0 ? bi::perception::SurfaceKind::kGirder
                                        : bi::perception::SurfaceKind::kColumn;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& f = frames[i++ % frames.size()];
    benchmark::DoNotOptimize(&perception.process(f.horizontal, f.vertical, kind));
  }
  state.SetLabel(scene.name);
}
BENCHMARK(BM_PerceptionStep)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
