#pragma once
// The seeded suites' shared setup and referee: random truths, clutter and scan specs, the
// rendered pair of scans of a case, what "plainly visible" means, and when a valid fix is
// wrong. One place, so that the accuracy, robustness and flush-column suites judge alike.

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>

#include "perception/types.hpp"
#include "scenes.hpp"

namespace bi::test {

struct Rms {
  double sum = 0.0;
  int n = 0;
  void add(double e) {
    sum += e * e;
    ++n;
  }
  double value() const { return n > 0 ? std::sqrt(sum / n) : std::nan(""); }
};

// Returns of a scan on the target segment (within 4 cm), and rays that point at it.
struct Visibility {
  int expected = 0;
  int returned = 0;
  bool first_seen = false;  // the extreme rays towards the target return from it: its ends
  bool last_seen = false;   // are in view, not hidden
  bool plain() const {
    return returned >= 6 && returned >= 0.8 * expected && first_seen && last_seen;
  }
};

inline Visibility visibility(const msg::LaserScan& scan, const Wall& target) {
  Visibility v;
  const Vec2 e = (target.b - target.a).normalized();
  const Vec2 n(-e.y(), e.x());
  auto onTarget = [&](const Vec2& p) {
    const double along = e.dot(p - target.a);
    return std::abs(n.dot(p - target.a)) < 0.04 && along >= -0.05 &&
           along <= (target.b - target.a).norm() + 0.05;
  };
  const std::vector<Wall> walls{target};  // once, not per ray
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const Vec2 dir(std::cos(angle), std::sin(angle));
    // Expected: every ray towards the target, occluded or not; an occluded surface is not
    // plainly visible.
    if (!std::isfinite(castRay(walls, dir))) continue;
    ++v.expected;
    const float r = scan.ranges[i];
    // A dropout at an end is not hiding it (the scanner simply lost that return).
    const bool on = std::isfinite(r) && onTarget(static_cast<double>(r) * dir);
    const bool unhidden = on || std::isnan(r);
    if (v.expected == 1) v.first_seen = unhidden;
    v.last_seen = unhidden;
    if (on) ++v.returned;
  }
  return v;
}

struct Tally {
  int scans = 0;
  int plain = 0;
  int plain_valid = 0;
  int valid = 0;
  int wrong = 0;
};

inline void report(const char* name, const Tally& t) {
  std::printf("%s: %d scans, %d valid, %d wrong; plainly visible %d, valid among them %d (%.1f%%)\n",
              name, t.scans, t.valid, t.wrong, t.plain, t.plain_valid,
              t.plain > 0 ? 100.0 * t.plain_valid / t.plain : 0.0);
}

inline ScanSpec randomSpec(std::mt19937_64& rng, int i) {
  ScanSpec spec;
  const int sizes[] = {50, 360, 500, 720, 1000};
  spec.rays = sizes[i % 5];
  std::uniform_real_distribution<double> dropout(0.0, 0.3);
  spec.dropout = i % 3 == 0 ? dropout(rng) : 0.0;
  return spec;
}

inline Clutter randomClutter(std::mt19937_64& rng) {
  std::bernoulli_distribution coin(0.5);
  Clutter clutter;
  clutter.ground = coin(rng);
  clutter.ground_depth_m = std::uniform_real_distribution<double>(3.0, 10.0)(rng);
  clutter.vegetation = coin(rng);
  clutter.second_girder = coin(rng);
  clutter.second_girder_setback_m = std::uniform_real_distribution<double>(1.0, 4.0)(rng);
  clutter.column_behind = coin(rng);
  clutter.column_setback_m = std::uniform_real_distribution<double>(0.3, 1.5)(rng);
  return clutter;
}

struct TruthRanges {
  double standoff_lo_m = 2.0;
  double standoff_hi_m = 9.0;
  double heading_deg = 10.0;  // ± about the expected normal
};

inline GirderTruth randomGirderTruth(std::mt19937_64& rng, const TruthRanges& ranges) {
  GirderTruth truth;
  truth.standoff_m = std::uniform_real_distribution<double>(ranges.standoff_lo_m, ranges.standoff_hi_m)(rng);
  truth.heading_rad = geometry::degToRad(
      std::uniform_real_distribution<double>(-ranges.heading_deg, ranges.heading_deg)(rng));
  truth.top_m = std::uniform_real_distribution<double>(0.8, 2.5)(rng);
  truth.bottom_m = truth.top_m - std::uniform_real_distribution<double>(3.3, 4.7)(rng);
  return truth;
}

inline ColumnTruth randomColumnTruth(std::mt19937_64& rng, const TruthRanges& ranges,
                                     double centre_m) {
  ColumnTruth truth;
  truth.standoff_m = std::uniform_real_distribution<double>(ranges.standoff_lo_m, ranges.standoff_hi_m)(rng);
  truth.heading_rad = geometry::degToRad(
      std::uniform_real_distribution<double>(-ranges.heading_deg, ranges.heading_deg)(rng));
  truth.centre_m = std::uniform_real_distribution<double>(-centre_m, centre_m)(rng);
  truth.width_m = std::uniform_real_distribution<double>(1.7, 2.3)(rng);
  return truth;
}

// One case of a suite: both scans rendered, and the followed surface as a segment of its
// primary scan plane (for visibility).
struct RenderedCase {
  msg::LaserScan horizontal;
  msg::LaserScan vertical;
  Wall target;
  ScanSpec spec;
};

inline RenderedCase renderGirderCase(const GirderTruth& truth, const Clutter& clutter,
                                     const ScanSpec& spec, std::mt19937_64& rng) {
  const GirderScene scene = makeGirderScene(truth, clutter, rng);
  RenderedCase out;
  out.spec = spec;
  out.horizontal = renderScan(scene.horizontal, spec, rng);
  out.vertical = renderScan(scene.vertical, spec, rng);
  const double dv = truth.standoff_m / std::cos(truth.heading_rad);
  out.target = {{dv, truth.bottom_m}, {dv, truth.top_m}};
  return out;
}

inline RenderedCase renderColumnCase(const ColumnTruth& truth, const Clutter& clutter,
                                     const ScanSpec& spec, std::mt19937_64& rng) {
  const ColumnScene scene = makeColumnScene(truth, clutter, rng);
  RenderedCase out;
  out.spec = spec;
  out.horizontal = renderScan(scene.horizontal, spec, rng);
  out.vertical = renderScan(scene.vertical, spec, rng);
  const Eigen::Rotation2Dd rot(truth.heading_rad);
  out.target = {rot * Vec2(truth.standoff_m, truth.centre_m - 0.5 * truth.width_m),
                rot * Vec2(truth.standoff_m, truth.centre_m + 0.5 * truth.width_m)};
  return out;
}

// How far a valid fix may be off before it is a wrong surface: standoff 0.15 m, heading 2°
// (girder) or 5° (column), an edge 0.1 m plus a run of three dropouts at 10 m.
inline double edgeTolerance(const ScanSpec& spec) { return 0.1 + 3.0 * 10.0 * spec.fov / spec.rays; }

// Empty when the girder fix is right, else what is wrong. `bottom_observable`: false when a
// column flush under the web hides its lower edge (a valid bottom edge is then wrong).
inline std::string girderFixError(const perception::SurfaceFix& fix, const GirderTruth& truth,
                                  const ScanSpec& spec, bool bottom_observable = true) {
  const double tol = edgeTolerance(spec);
  std::ostringstream why;
  if (std::abs(fix.standoff_m - truth.standoff_m) > 0.15) {
    why << "standoff " << fix.standoff_m << " vs " << truth.standoff_m << "; ";
  }
  if (fix.heading_valid && std::abs(fix.heading_error_rad - truth.heading_rad) > geometry::degToRad(2.0)) {
    why << "heading " << fix.heading_error_rad << " vs " << truth.heading_rad << "; ";
  }
  if (fix.top.valid && std::abs(fix.top.offset_m - truth.top_m) > tol) {
    why << "top " << fix.top.offset_m << " vs " << truth.top_m << "; ";
  }
  if (fix.bottom.valid &&
      (!bottom_observable || std::abs(fix.bottom.offset_m - truth.bottom_m) > tol)) {
    why << "bottom " << fix.bottom.offset_m << " vs " << truth.bottom_m
        << (bottom_observable ? "" : " (hidden by a flush column)") << "; ";
  }
  return why.str();
}

inline std::string columnFixError(const perception::SurfaceFix& fix, const ColumnTruth& truth,
                                  const ScanSpec& spec) {
  const double tol = edgeTolerance(spec);
  const double left = truth.centre_m + 0.5 * truth.width_m;
  const double right = truth.centre_m - 0.5 * truth.width_m;
  std::ostringstream why;
  if (std::abs(fix.standoff_m - truth.standoff_m) > 0.15) {
    why << "standoff " << fix.standoff_m << " vs " << truth.standoff_m << "; ";
  }
  if (std::abs(fix.heading_error_rad - truth.heading_rad) > geometry::degToRad(5.0)) {
    why << "heading " << fix.heading_error_rad << " vs " << truth.heading_rad << "; ";
  }
  if (fix.left.valid && std::abs(fix.left.offset_m - left) > tol) {
    why << "left " << fix.left.offset_m << " vs " << left << "; ";
  }
  if (fix.right.valid && std::abs(fix.right.offset_m - right) > tol) {
    why << "right " << fix.right.offset_m << " vs " << right << "; ";
  }
  return why.str();
}

}  // namespace bi::test

namespace bi::test {

// The autopilot's gyro-integrated yaw (msg::Imu::yaw_integrated) as the simulator models it
// (src/sim/vehicle.cpp), generated here from its own seed: true yaw + an arbitrary origin + a
// bias of ±`bias_deg_h` (a calibrated MEMS gyro: 10°/h) + the angle random walk of white rate
// noise of density `density_deg_s_rthz` (0.01°/s/√Hz), integrated at 200 Hz.
class GyroYaw {
 public:
  GyroYaw(std::uint64_t seed, double bias_deg_h = 10.0, double density_deg_s_rthz = 0.01)
      : rng_(seed), density_(geometry::degToRad(density_deg_s_rthz)) {
    std::uniform_real_distribution<double> origin(-geometry::kPi, geometry::kPi);
    offset_ = origin(rng_);
    bias_ = geometry::degToRad(bias_deg_h / 3600.0) * (std::bernoulli_distribution(0.5)(rng_) ? 1.0 : -1.0);
  }

  // yaw_integrated at time t (s, increasing from call to call) for the true yaw then.
  double at(double t, double true_yaw) {
    std::normal_distribution<double> unit(0.0, 1.0);
    constexpr double kStep = 1.0 / 200.0;
    while (t_ + kStep <= t) {
      walk_ += density_ * std::sqrt(kStep) * unit(rng_);
      t_ += kStep;
    }
    return geometry::wrapAngle(true_yaw + offset_ + bias_ * t + walk_);
  }

 private:
  std::mt19937_64 rng_;
  double density_;
  double offset_ = 0.0;
  double bias_ = 0.0;
  double walk_ = 0.0;
  double t_ = 0.0;
};

}  // namespace bi::test
