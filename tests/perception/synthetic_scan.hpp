#pragma once
// A small synthetic 2D scan generator for the perception tests and benchmarks: segments in a
// scan plane, ray cast from the origin, Gaussian range noise and range quantisation as a real
// scanner has. Independent of the simulator on purpose: perception is tested against geometry
// we state here, not against another module's model.

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/messages.hpp"
#include "geometry/types.hpp"

namespace bi::test {

using geometry::Vec2;

struct Wall {
  Vec2 a;
  Vec2 b;
};

struct ScanSpec {
  int rays = 360;
  double angle_min = -geometry::kPi;  // a full circle by default
  double fov = 2.0 * geometry::kPi;
  double range_min = 0.1;
  double range_max = 40.0;
  double sigma_m = 0.01;
  double quantum_m = 0.01;
  double dropout = 0.0;  // probability that a return is lost (NaN)
};

// Where the ray from the origin with direction `dir` meets the wall from `a` along `e` (its
// direction, b − a; `num_t` = a × e), when nearer than `best`; else `best`. Most walls
// (vegetation) lie off the ray: s = num_s / denom is then clearly outside [0, 1], told without
// dividing (with slack for the division's rounding and for a quotient that underflows to −0);
// the rest are solved as ever, so the hits are the same to the last bit.
inline double nearerHit(const Vec2& a, const Vec2& e, double num_t, const Vec2& dir,
                        double best) {
  const double denom = dir.x() * e.y() - dir.y() * e.x();
  if (std::abs(denom) < 1e-12) return best;
  // Solve t·dir = a + s·e.
  const double num_s = a.x() * dir.y() - a.y() * dir.x();
  const double limit = std::abs(denom);
  const bool opposite = (num_s < 0.0) != (denom < 0.0) && num_s != 0.0;
  if ((opposite && std::abs(num_s) > 1e-290 * limit) || std::abs(num_s) > limit * (1.0 + 1e-12)) {
    return best;
  }
  const double t = num_t / denom;
  const double s = num_s / denom;
  return t > 1e-9 && s >= 0.0 && s <= 1.0 && t < best ? t : best;
}

// The nearest hit of the ray from the origin with direction `dir`, or +inf.
inline double castRay(const std::vector<Wall>& walls, const Vec2& dir) {
  double best = std::numeric_limits<double>::infinity();
  for (const Wall& w : walls) {
    const Vec2 e = w.b - w.a;
    best = nearerHit(w.a, e, w.a.x() * e.y() - w.a.y() * e.x(), dir, best);
  }
  return best;
}

// castRay for many rays: each wall's direction and a × e computed once, not once per ray.
class RayCaster {
 public:
  explicit RayCaster(const std::vector<Wall>& walls) {
    walls_.reserve(walls.size());
    for (const Wall& w : walls) {
      const Vec2 e = w.b - w.a;
      walls_.push_back({w.a, e, w.a.x() * e.y() - w.a.y() * e.x()});
    }
  }

  double cast(const Vec2& dir) const {
    double best = std::numeric_limits<double>::infinity();
    for (const Prepared& w : walls_) best = nearerHit(w.a, w.e, w.num_t, dir, best);
    return best;
  }

 private:
  struct Prepared {
    Vec2 a;
    Vec2 e;
    double num_t;
  };
  std::vector<Prepared> walls_;
};

inline msg::LaserScan renderScan(const std::vector<Wall>& walls, const ScanSpec& spec,
                                 std::mt19937_64& rng) {
  msg::LaserScan scan;
  scan.angle_min = spec.angle_min;
  scan.angle_increment = spec.fov / spec.rays;
  scan.range_min = spec.range_min;
  scan.range_max = spec.range_max;
  scan.ranges.resize(static_cast<std::size_t>(spec.rays));
  std::normal_distribution<double> noise(0.0, spec.sigma_m);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const RayCaster caster(walls);
  for (int i = 0; i < spec.rays; ++i) {
    const double angle = spec.angle_min + i * scan.angle_increment;
    double r = caster.cast(Vec2(std::cos(angle), std::sin(angle)));
    float out = std::numeric_limits<float>::quiet_NaN();
    const bool dropped = spec.dropout > 0.0 && unit(rng) < spec.dropout;
    if (std::isfinite(r) && r <= spec.range_max && !dropped) {
      r += noise(rng);
      if (spec.quantum_m > 0.0) r = std::round(r / spec.quantum_m) * spec.quantum_m;
      out = static_cast<float>(r);
    } else if (!dropped) {
      out = std::numeric_limits<float>::infinity();
    }
    scan.ranges[static_cast<std::size_t>(i)] = out;
  }
  return scan;
}

// A full-circle scan of `walls` with `rays` rays and the default noise from its own seed (the
// hand-built scenes of the unit tests).
inline msg::LaserScan render(const std::vector<Wall>& walls, int rays, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  ScanSpec spec;
  spec.rays = rays;
  return renderScan(walls, spec, rng);
}

// Small randomly oriented bits (leaves, branches) filling a box: vegetation clutter.
inline void addVegetation(std::vector<Wall>& walls, const Vec2& lo, const Vec2& hi, int count,
                          std::mt19937_64& rng) {
  std::uniform_real_distribution<double> ux(lo.x(), hi.x());
  std::uniform_real_distribution<double> uy(lo.y(), hi.y());
  std::uniform_real_distribution<double> angle(0.0, 2.0 * geometry::kPi);
  std::uniform_real_distribution<double> size(0.03, 0.25);
  for (int i = 0; i < count; ++i) {
    const Vec2 c(ux(rng), uy(rng));
    const double a = angle(rng);
    const Vec2 d = size(rng) * Vec2(std::cos(a), std::sin(a));
    walls.push_back({c - d, c + d});
  }
}

// Closed axis-aligned box [x0, x1] × [y0, y1] as four walls.
inline void addBox(std::vector<Wall>& walls, double x0, double y0, double x1, double y1) {
  walls.push_back({{x0, y0}, {x1, y0}});
  walls.push_back({{x1, y0}, {x1, y1}});
  walls.push_back({{x1, y1}, {x0, y1}});
  walls.push_back({{x0, y1}, {x0, y0}});
}

// Rotates every wall by `angle` about the origin (the drone yawed or pitched by −angle).
inline std::vector<Wall> rotated(const std::vector<Wall>& walls, double angle) {
  const Eigen::Rotation2Dd rot(angle);
  std::vector<Wall> out;
  out.reserve(walls.size());
  for (const Wall& w : walls) out.push_back({rot * w.a, rot * w.b});
  return out;
}

}  // namespace bi::test
