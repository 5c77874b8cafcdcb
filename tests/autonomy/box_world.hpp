#pragma once
// A box-girder side face as axis-aligned boxes, ray cast into LaserScans for closed-loop tests
// with the real perception (no simulator): girder web face at y = 0 (z 16–20, box behind it to
// y = 5, deck slab on top with a 1.2 m overhang), columns 2 m wide at x = 0 and x = 30 with
// faces 0.5 m behind the web's, and the ground at z = 0. The drone is the kinematic plant.

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "core/messages.hpp"
#include "geometry/types.hpp"

namespace bi::test {

struct Box {
  geometry::Vec3 min;
  geometry::Vec3 max;
};

inline std::vector<Box> boxGirderFace() {
  return {
      {{-5.0, 0.0, 16.0}, {35.0, 5.0, 20.0}},     // the box girder (web face at y = 0)
      {{-5.0, -1.2, 20.0}, {35.0, 6.2, 20.25}},   // the deck slab and its overhang
      {{-1.0, 0.5, 0.0}, {1.0, 2.5, 16.0}},       // column at x = 0
      {{29.0, 0.5, 0.0}, {31.0, 2.5, 16.0}},      // column at x = 30
      {{-60.0, -60.0, -1.0}, {90.0, 60.0, 0.0}},  // ground
  };
}

// Slab test; returns the entry distance or +inf.
inline double hit(const Box& box, const geometry::Vec3& origin, const geometry::Vec3& dir) {
  double t0 = 0.0;
  double t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(dir[a]) < 1e-12) {
      if (origin[a] < box.min[a] || origin[a] > box.max[a]) {
        return std::numeric_limits<double>::infinity();
      }
      continue;
    }
    double near = (box.min[a] - origin[a]) / dir[a];
    double far = (box.max[a] - origin[a]) / dir[a];
    if (near > far) std::swap(near, far);
    t0 = std::max(t0, near);
    t1 = std::min(t1, far);
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0 > 0.0 ? t0 : std::numeric_limits<double>::infinity();
}

// One scan: `vertical` scans the body x–z plane, else the x–y plane; 0.5° rays all round.
inline msg::LaserScan castScan(const std::vector<Box>& world, const geometry::Vec3& position,
                               double yaw, bool vertical, double stamp) {
  msg::LaserScan scan;
  scan.stamp_s = stamp;
  scan.angle_min = -geometry::kPi;
  scan.angle_increment = geometry::degToRad(0.5);
  scan.range_min = 0.1;
  scan.range_max = 40.0;
  scan.scan_time = 0.2;
  const int rays = 720;
  scan.ranges.resize(rays);
  const Eigen::AngleAxisd to_world(yaw, geometry::Vec3::UnitZ());
  for (int i = 0; i < rays; ++i) {
    const double b = scan.angle_min + i * scan.angle_increment;
    const geometry::Vec3 body = vertical ? geometry::Vec3(std::cos(b), 0.0, std::sin(b))
                                         : geometry::Vec3(std::cos(b), std::sin(b), 0.0);
    const geometry::Vec3 dir = to_world * body;
    double best = std::numeric_limits<double>::infinity();
    for (const Box& box : world) best = std::min(best, hit(box, position, dir));
    scan.ranges[static_cast<std::size_t>(i)] =
        best <= scan.range_max ? static_cast<float>(best) : std::numeric_limits<float>::infinity();
  }
  return scan;
}

}  // namespace bi::test
