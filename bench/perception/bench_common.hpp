#pragma once
// Shared by the perception benchmarks: seeded girder frames (both scans, known truth), a line
// method interface so ours and the peers run through the same filter → extract → classify
// harness, and the accuracy of a method on the frames.

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "perception/classifier.hpp"
#include "perception/config.hpp"
#include "perception/hough.hpp"
#include "perception/line_fit.hpp"
#include "perception/scan_points.hpp"
#include "scenes.hpp"

namespace bi::bench {

struct Frame {
  msg::LaserScan horizontal;
  msg::LaserScan vertical;
  test::GirderTruth truth;
};

// Girder frames with ground and a column below the web, σ = 1 cm, 1 cm quantisation.
inline std::vector<Frame> girderFrames(int rays, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> standoff(3.0, 8.0);
  std::uniform_real_distribution<double> heading(geometry::degToRad(-10.0), geometry::degToRad(10.0));
  std::uniform_real_distribution<double> top(1.0, 2.5);
  std::uniform_real_distribution<double> depth(3.3, 4.7);
  std::vector<Frame> frames;
  for (int i = 0; i < count; ++i) {
    Frame f;
    f.truth.standoff_m = standoff(rng);
    f.truth.heading_rad = heading(rng);
    f.truth.top_m = top(rng);
    f.truth.bottom_m = f.truth.top_m - depth(rng);
    test::Clutter clutter;
    clutter.ground = true;
    clutter.ground_depth_m = 9.0;
    clutter.column_behind = true;
    const auto scene = test::makeGirderScene(f.truth, clutter, rng);
    test::ScanSpec spec;
    spec.rays = rays;
    f.horizontal = test::renderScan(scene.horizontal, spec, rng);
    f.vertical = test::renderScan(scene.vertical, spec, rng);
    frames.push_back(std::move(f));
  }
  return frames;
}

// A line extraction method: the returns of one scan (already filtered) → segments.
class LineMethod {
 public:
  virtual ~LineMethod() = default;
  virtual void extract(const perception::ScanPoints& points, perception::LineSet& out) = 0;
};

using MethodFactory = std::unique_ptr<LineMethod> (*)(const perception::LineSearch& search);

// filter → extract → classify for both scans of a frame, with one method.
class Harness {
 public:
  explicit Harness(MethodFactory factory)
      : config_(perception::defaultPerceptionConfig()),
        expectation_(config_.expectation(perception::SurfaceKind::kGirder)),
        horizontal_converter_(perception::ScanRole::kHorizontal, config_.horizontal_mount),
        vertical_converter_(perception::ScanRole::kVertical, config_.vertical_mount),
        horizontal_method_(factory(expectation_.secondary_search)),
        vertical_method_(factory(expectation_.primary_search)) {}

  const perception::SurfaceFix& run(const Frame& frame) {
    horizontal_converter_.convert(frame.horizontal, expectation_.secondary_search.roi, horizontal_);
    vertical_converter_.convert(frame.vertical, expectation_.primary_search.roi, vertical_);
    horizontal_method_->extract(horizontal_, horizontal_lines_);
    vertical_method_->extract(vertical_, vertical_lines_);
    perception::FixStatus status = perception::FixStatus::kNoSurface;
    const int chosen = perception::choosePrimary(vertical_lines_, expectation_, status);
    fix_ = perception::SurfaceFix{};
    fix_.status = status;
    if (chosen >= 0) {
      const auto& web = vertical_lines_.lines[static_cast<std::size_t>(chosen)];
      const int second = perception::chooseSecondary(horizontal_lines_, expectation_, web);
      fix_ = perception::makeFix(perception::SurfaceKind::kGirder, expectation_, web,
                                 second >= 0 ? &horizontal_lines_.lines[static_cast<std::size_t>(second)]
                                             : nullptr);
    }
    return fix_;
  }

 private:
  perception::PerceptionConfig config_;
  perception::SurfaceExpectation expectation_;
  perception::ScanConverter horizontal_converter_;
  perception::ScanConverter vertical_converter_;
  std::unique_ptr<LineMethod> horizontal_method_;
  std::unique_ptr<LineMethod> vertical_method_;
  perception::ScanPoints horizontal_;
  perception::ScanPoints vertical_;
  perception::LineSet horizontal_lines_;
  perception::LineSet vertical_lines_;
  perception::SurfaceFix fix_;
};

struct Accuracy {
  int frames = 0;
  int valid = 0;
  int wrong = 0;  // standoff off by > 0.15 m, heading by > 2°, or the top edge by > 0.5 m
  double standoff_rms_m = 0.0;
  double heading_rms_rad = 0.0;
  double top_rms_m = 0.0;
  int heading_n = 0;
  int top_n = 0;
};

template <typename Run>
Accuracy score(const std::vector<Frame>& frames, Run run) {
  Accuracy a;
  double s2 = 0.0, h2 = 0.0, t2 = 0.0;
  for (const Frame& f : frames) {
    ++a.frames;
    const perception::SurfaceFix& fix = run(f);
    if (!fix.valid) continue;
    ++a.valid;
    const double ds = fix.standoff_m - f.truth.standoff_m;
    s2 += ds * ds;
    bool wrong = std::abs(ds) > 0.15;
    if (fix.heading_valid) {
      const double dh = fix.heading_error_rad - f.truth.heading_rad;
      h2 += dh * dh;
      ++a.heading_n;
      wrong |= std::abs(dh) > geometry::degToRad(2.0);
    }
    if (fix.top.valid) {
      const double dt = fix.top.offset_m - f.truth.top_m;
      t2 += dt * dt;
      ++a.top_n;
      wrong |= std::abs(dt) > 0.5;
    }
    a.wrong += wrong ? 1 : 0;
  }
  a.standoff_rms_m = a.valid > 0 ? std::sqrt(s2 / a.valid) : perception::kNaN;
  a.heading_rms_rad = a.heading_n > 0 ? std::sqrt(h2 / a.heading_n) : perception::kNaN;
  a.top_rms_m = a.top_n > 0 ? std::sqrt(t2 / a.top_n) : perception::kNaN;
  return a;
}

// Every method hands its inlier sets to these, so segments, edges and refits are scored alike:
// a TLS refit on the inliers, then the segment description (extents, edges).
inline void addRefitSegment(const perception::ScanPoints& points, const int* members, int count,
                            double hint_theta, const perception::LineSearch& search,
                            perception::LineSet& out) {
  if (count < search.min_support || out.full()) return;
  const auto fit = perception::fitLineTls(points.plane.data(), members, count, hint_theta);
  if (!fit) return;
  perception::LineSegment& segment = out.lines[static_cast<std::size_t>(out.count)];
  segment = perception::LineSegment{};
  perception::describeSegment(points, fit->line, members, count, search.inlier_band_m,
                              search.corner_distance_m, segment);
  segment.rms_m = fit->rms_m;
  ++out.count;
}

// Splits the inliers of an infinite line at gaps (wider than min_gap_m and 2.5 ray spacings),
// then refits each piece. `scratch` avoids allocating per scan.
inline void splitAndAdd(const perception::ScanPoints& points, const geometry::Line2& line,
                        std::vector<int>& members, const perception::LineSearch& search,
                        std::vector<int>& scratch, perception::LineSet& out) {
  const geometry::Vec2 dir = perception::offsetDirection(line);
  std::sort(members.begin(), members.end(), [&](int a, int b) {
    return dir.dot(points.plane[static_cast<std::size_t>(a)]) <
           dir.dot(points.plane[static_cast<std::size_t>(b)]);
  });
  scratch.clear();
  for (std::size_t k = 0; k < members.size(); ++k) {
    if (!scratch.empty()) {
      const auto& p = points.plane[static_cast<std::size_t>(members[k - 1])];
      const auto& q = points.plane[static_cast<std::size_t>(members[k])];
      const double spacing = (p - points.origin).norm() * points.angle_increment;
      if (dir.dot(q - p) > std::max(search.min_gap_m, 2.5 * spacing)) {
        addRefitSegment(points, scratch.data(), static_cast<int>(scratch.size()), line.theta,
                        search, out);
        scratch.clear();
      }
    }
    scratch.push_back(members[k]);
  }
  addRefitSegment(points, scratch.data(), static_cast<int>(scratch.size()), line.theta, search, out);
}

}  // namespace bi::bench
