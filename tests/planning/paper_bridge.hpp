#pragma once
// The paper's 11-surface side face (Fig. "Bridge used for full scale simulations"), built by
// hand so the planner's tests do not depend on the bridge loader: columns A C E G I K, girder
// spans B D F H J, the same dimensions as examples/paper-five-span.yaml. Node k (1..11) is the
// first end of surface k (column foot, girder's low-x end), node k + 11 the other end.

#include <algorithm>
#include <string>

#include "bridge/surfaces.hpp"
#include "geometry/mesh.hpp"

namespace bi::planning::test {

struct PaperBridge {
  static constexpr double kSpan = 45.0;
  static constexpr double kColumnWidth = 3.0;
  static constexpr double kHalfDepth = 3.0;  // girder and columns are 6 m across
  static constexpr double kSoffitZ = 16.0;
  static constexpr double kDeckZ = 20.0;
  static constexpr double kStandoff = 4.5;
  static constexpr double kSweepZ = kDeckZ - 2.5;
  static constexpr double kFootZ = 2.0;

  bridge::Surfaces surfaces;
  bridge::Solids solids;
};

inline bridge::Surface columnSurface(const std::string& id, int support, double side) {
  using geometry::Vec3;
  using P = PaperBridge;
  const double x = P::kSpan * support;
  const double y = side * P::kHalfDepth;
  bridge::Surface s;
  s.id = id;
  s.kind = bridge::SurfaceKind::Column;
  s.face = side < 0 ? bridge::Face::Right : bridge::Face::Left;
  s.outward_normal = Vec3(0, side, 0);
  s.polygon.vertices = {Vec3(x - 1.5, y, 0), Vec3(x + 1.5, y, 0), Vec3(x + 1.5, y, P::kSoffitZ),
                        Vec3(x - 1.5, y, P::kSoffitZ)};
  if (s.polygon.normal().dot(s.outward_normal) < 0) {
    std::reverse(s.polygon.vertices.begin(), s.polygon.vertices.end());
  }
  const double y_node = y + side * P::kStandoff;
  s.nodes = {bridge::Node{0, Vec3(x, y_node, P::kFootZ)},
             bridge::Node{0, Vec3(x, y_node, P::kSweepZ)}};
  s.routines = {bridge::Routine::CU, bridge::Routine::CD};
  s.index_along_bridge = support;
  return s;
}

inline bridge::Surface girderSurface(const std::string& id, int span, double side) {
  using geometry::Vec3;
  using P = PaperBridge;
  const double x0 = P::kSpan * span - (span == 0 ? 1.5 : 0.0);
  const double x1 = P::kSpan * (span + 1) + (span == 4 ? 1.5 : 0.0);
  const double y = side * P::kHalfDepth;
  bridge::Surface s;
  s.id = id;
  s.kind = bridge::SurfaceKind::Girder;
  s.face = side < 0 ? bridge::Face::Right : bridge::Face::Left;
  s.outward_normal = Vec3(0, side, 0);
  s.polygon.vertices = {Vec3(x0, y, P::kSoffitZ), Vec3(x1, y, P::kSoffitZ), Vec3(x1, y, P::kDeckZ),
                        Vec3(x0, y, P::kDeckZ)};
  if (s.polygon.normal().dot(s.outward_normal) < 0) {
    std::reverse(s.polygon.vertices.begin(), s.polygon.vertices.end());
  }
  const double y_node = y + side * P::kStandoff;
  s.nodes = {bridge::Node{0, Vec3(P::kSpan * span, y_node, P::kSweepZ)},
             bridge::Node{0, Vec3(P::kSpan * (span + 1), y_node, P::kSweepZ)}};
  s.routines = side < 0 ? std::array{bridge::Routine::GR, bridge::Routine::GL}
                        : std::array{bridge::Routine::GL, bridge::Routine::GR};
  s.index_along_bridge = span;
  return s;
}

inline void numberNodes(bridge::Surfaces& surfaces) {
  const int n = static_cast<int>(surfaces.surfaces.size());
  for (int i = 0; i < n; ++i) {
    surfaces.surfaces[static_cast<std::size_t>(i)].nodes[0].id = i + 1;
    surfaces.surfaces[static_cast<std::size_t>(i)].nodes[1].id = i + 1 + n;
  }
}

inline bridge::Solids paperSolids() {
  using geometry::Vec3;
  using P = PaperBridge;
  bridge::Solids solids;
  solids.parts.push_back({bridge::SolidKind::Girder, "girder"});
  solids.parts.push_back({bridge::SolidKind::Terrain, "terrain"});
  geometry::appendBox(solids.mesh, Vec3(-1.5, -P::kHalfDepth, P::kSoffitZ),
                      Vec3(226.5, P::kHalfDepth, P::kDeckZ), 0);
  geometry::appendBox(solids.mesh, Vec3(-50, -100, -5), Vec3(275, 100, 0), 1);
  for (int support = 0; support <= 5; ++support) {
    const std::uint32_t tag = static_cast<std::uint32_t>(solids.parts.size());
    solids.parts.push_back({bridge::SolidKind::Column, "column " + std::string(1, "ACEGIK"[support])});
    const double x = P::kSpan * support;
    geometry::appendBox(solids.mesh, Vec3(x - 1.5, -P::kHalfDepth, 0),
                        Vec3(x + 1.5, P::kHalfDepth, P::kSoffitZ), tag);
  }
  return solids;
}

// The right face alone: A (column at x = 0) .. K (column at x = 225).
inline PaperBridge paperSideFace() {
  PaperBridge bridge;
  for (int i = 0; i < 11; ++i) {
    const std::string id(1, static_cast<char>('A' + i));
    bridge.surfaces.surfaces.push_back(i % 2 == 0 ? columnSurface(id, i / 2, -1.0)
                                                  : girderSurface(id, i / 2, -1.0));
  }
  numberNodes(bridge.surfaces);
  bridge.solids = paperSolids();
  return bridge;
}

// The launch point of examples/paper-five-span.yaml: on the ground at the foot of column K.
inline geometry::Vec3 paperLaunch() { return {225.0, -7.5, 0.0}; }

}  // namespace bi::planning::test
