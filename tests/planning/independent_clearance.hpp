#pragma once
// The tests' own distance query, independent of the planner's (no StructureView, no
// hierarchy, no free-space grid): every triangle of the bridge's mesh near the points, by brute
// force, and the legs' paths rebuilt from the bridge model and the plan, not from the
// planner's curves. What the plans are checked against in sweep_placement_test.cpp and
// generated_plans_test.cpp.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "bridge/load.hpp"
#include "geometry/distance.hpp"
#include "planning/plan.hpp"

namespace bi::planning::independent {

using geometry::Vec3;

// The distance from each of `points` to the mesh: the least over every triangle within reach
// of the points' box (a triangle farther than that is farther than any limit asked about, so
// a figure beyond the reach only says "farther than the reach").
inline std::vector<double> meshDistances(const bridge::Solids& solids,
                                         const std::vector<Vec3>& points, double reach = 8.0) {
  std::vector<double> least(points.size(), std::numeric_limits<double>::infinity());
  if (points.empty()) return least;
  geometry::Aabb box;
  for (const auto& p : points) box.extend(p);
  const auto& mesh = solids.mesh;
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t.a];
    const Vec3& b = mesh.vertices[t.b];
    const Vec3& c = mesh.vertices[t.c];
    const Vec3 lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
    if ((lo.array() > box.max.array() + reach).any() || (hi.array() < box.min.array() - reach).any()) {
      continue;
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      least[i] = std::min(least[i], geometry::distanceToTriangle(points[i], a, b, c));
    }
  }
  return least;
}

inline double meshClearance(const bridge::Solids& solids, const std::vector<Vec3>& points) {
  const auto d = meshDistances(solids, points);
  return d.empty() ? std::numeric_limits<double>::infinity() : *std::min_element(d.begin(), d.end());
}

// Where the routine flies a sweep leg, from the bridge model: up a column in a straight line;
// along a girder face at the leg's altitude under the deck top, on the web's plane (off the
// face too: the plane's extension below the web); along a soffit or deck at the standoff from
// it. Every `step` metres.
inline std::vector<Vec3> flownSweep(const bridge::Model& m, const Leg& leg, double step = 0.25) {
  std::vector<Vec3> points;
  const Vec3& a = leg.entry.position;
  const Vec3& b = leg.exit.position;
  if (leg.routine == bridge::Routine::CU || leg.routine == bridge::Routine::CD) {
    const int n = std::max(1, static_cast<int>((b - a).norm() / step));
    for (int i = 0; i <= n; ++i) points.push_back(a + (b - a) * (static_cast<double>(i) / n));
    return points;
  }
  const int n = std::max(1, static_cast<int>(std::abs(b.x() - a.x()) / step));
  const bool girder = leg.routine == bridge::Routine::GR || leg.routine == bridge::Routine::GL;
  for (int i = 0; i <= n; ++i) {
    const double x = a.x() + (b.x() - a.x()) * (static_cast<double>(i) / n);
    if (girder) {
      // At a fixed depth under the deck top, so at a fixed distance out from the web.
      points.emplace_back(x, a.y(), m.deckTopZ(x) - *leg.below_top_m);
    } else {
      const bool bottom = leg.routine == bridge::Routine::BR || leg.routine == bridge::Routine::BL;
      const double z = bottom ? m.girderBottomZ(x) - leg.standoff_m : m.deckTopZ(x) + leg.standoff_m;
      points.emplace_back(x, a.y(), z);
    }
  }
  return points;
}

// The triangles of the mesh near a set of points (within `reach` of their box), and the least
// distance to them.
class MeshDistance {
 public:
  MeshDistance(const bridge::Solids& solids, const std::vector<Vec3>& points, double reach) {
    geometry::Aabb box;
    for (const auto& p : points) box.extend(p);
    const auto& mesh = solids.mesh;
    for (const auto& t : mesh.triangles) {
      const Vec3& a = mesh.vertices[t.a];
      const Vec3& b = mesh.vertices[t.b];
      const Vec3& c = mesh.vertices[t.c];
      const Vec3 lo = a.cwiseMin(b).cwiseMin(c);
      const Vec3 hi = a.cwiseMax(b).cwiseMax(c);
      if ((lo.array() > box.max.array() + reach).any() ||
          (hi.array() < box.min.array() - reach).any()) {
        continue;
      }
      near_.push_back({a, b, c});
    }
  }
  double at(const Vec3& p) const {
    double least = std::numeric_limits<double>::infinity();
    for (const auto& t : near_) least = std::min(least, geometry::distanceToTriangle(p, t[0], t[1], t[2]));
    return least;
  }

 private:
  std::vector<std::array<Vec3, 3>> near_;
};

// Where a leg flies (entry, corners, exit): the plan's path, or its ends and waypoints.
inline std::vector<Vec3> pathOf(const Leg& leg) {
  if (!leg.path.empty()) return leg.path;
  std::vector<Vec3> points;
  points.reserve(leg.waypoints.size() + 2);
  points.push_back(leg.entry.position);
  for (const Vec3& corner : leg.waypoints) points.push_back(corner);
  points.push_back(leg.exit.position);
  return points;
}

// The hop rule's samples: every 5 cm. The planner samples its check adaptively and may dip
// this much below the limit between two samples (docs/planning.md, "Clearance"); the test's
// own sampling adds half of its step.
constexpr double kHopSample_m = 0.05;
constexpr double kHopTolerance_m = 0.06 + 0.5 * kHopSample_m;

struct HopCheck {
  double worst_slack = std::numeric_limits<double>::infinity();  // least (distance - allowed)
  double closest = std::numeric_limits<double>::infinity();      // least distance on the path
  Vec3 where = Vec3::Zero();
};

// A hop against the clearance rule, by the mesh itself: at s metres along a path of length L
// whose ends are e_A and e_B from the nearest solid it keeps
// allowed(s) = min(C, e_A + 0.25 s, e_B + 0.25 (L - s)).
inline HopCheck checkHopPath(const bridge::Solids& solids, const std::vector<Vec3>& path,
                             double clearance) {
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) total += (path[i + 1] - path[i]).norm();
  const MeshDistance distance(solids, path, clearance + 30.0);
  const double e_a = distance.at(path.front());
  const double e_b = distance.at(path.back());
  HopCheck check;
  double flown = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec3 d = path[i + 1] - path[i];
    const double length = d.norm();
    const int n = std::max(1, static_cast<int>(std::ceil(length / kHopSample_m)));
    for (int k = 0; k <= n; ++k) {
      const double t = length * k / n;
      const Vec3 p = path[i] + d * (static_cast<double>(k) / n);
      const double s = flown + t;
      const double allowed = std::min({clearance, e_a + 0.25 * s, e_b + 0.25 * (total - s)});
      const double here = distance.at(p);
      if (here - allowed < check.worst_slack) {
        check.worst_slack = here - allowed;
        check.where = p;
      }
      check.closest = std::min(check.closest, here);
    }
    flown += length;
  }
  return check;
}

}  // namespace bi::planning::independent
