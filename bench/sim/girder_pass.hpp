#pragma once
// What every simulator benchmark flies: the full-size VTTI Smart Road bridge, loaded once, and
// a pass along its first right girder face (where the paper flew GR), facing the face.

#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <memory>
#include <string>

#include "bridge/load.hpp"
#include "sim/world.hpp"

namespace bi::bench {

// CPU time of this thread: the machine is shared, so wall time would measure the neighbours.
inline double threadSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

struct GirderPass {
  std::shared_ptr<const sim::World> world;
  bridge::Surfaces surfaces;
  const bridge::Surface* face = nullptr;  // into surfaces
  geometry::Vec3 start = geometry::Vec3::Zero();  // the face's first node
  geometry::Vec3 along = geometry::Vec3::UnitX();  // unit, world, first node to second
  double yaw = 0.0;                                // facing the surface
  geometry::Vec3 body_along = geometry::Vec3::UnitX();  // `along` in the yawed body frame
  std::string error;                                    // why there is no pass
};

inline const GirderPass& vttiGirderPass() {
  static const GirderPass pass = [] {
    GirderPass p;
    try {
      auto loaded =
          bridge::loadBridge(std::string(BI_SOURCE_DIR) + "/examples/vtti-smart-road.yaml");
      if (!loaded.solids) {
        p.error = "vtti-smart-road.yaml has no solids";
        return p;
      }
      p.world = std::make_shared<const sim::World>(std::move(*loaded.solids));
      p.surfaces = std::move(loaded.surfaces);
    } catch (const std::exception& e) {
      p.error = e.what();
      return p;
    }
    for (const auto& surface : p.surfaces.surfaces) {
      if (surface.kind == bridge::SurfaceKind::Girder && surface.face == bridge::Face::Right) {
        p.face = &surface;
        break;
      }
    }
    if (p.face == nullptr) {
      p.error = "no right girder face";
      return p;
    }
    const geometry::Vec3 n = p.face->outward_normal;
    p.yaw = std::atan2(-n.y(), -n.x());
    p.start = p.face->nodes[0].position;
    p.along = (p.face->nodes[1].position - p.start).normalized();
    p.body_along = {std::cos(p.yaw) * p.along.x() + std::sin(p.yaw) * p.along.y(),
                    -std::sin(p.yaw) * p.along.x() + std::cos(p.yaw) * p.along.y(), 0.0};
    return p;
  }();
  return pass;
}

// The pass, or null after marking the benchmark skipped with the reason.
inline const GirderPass* girderPassOrSkip(benchmark::State& state) {
  const GirderPass& pass = vttiGirderPass();
  if (!pass.error.empty()) {
    state.SkipWithError(pass.error.c_str());
    return nullptr;
  }
  return &pass;
}

}  // namespace bi::bench
