#include "perception/cues.hpp"

#include <algorithm>
#include <cmath>

#include "perception/line_fit.hpp"

namespace bi::perception {
namespace {

int measuredReturns(const ScanPoints& points) {
  return points.counts.returns + points.counts.beyond_region + points.counts.outside_window;
}

double longest(const LineSet& lines) {
  double best = 0.0;
  for (const LineSegment& s : lines) best = std::max(best, s.length());
  return best;
}

double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

}  // namespace

CueTracker::CueTracker(const CueConfig& config) : config_(config) {}

void CueTracker::reset() {
  mean_points_ = -1.0;
  mean_longest_ = -1.0;
}

// Only the rays around the cone when the bearings are evenly spaced; else every ray. The
// cone's centre is `ahead` steps after ray 0 going the scan's way round, or `ahead` minus a
// full turn of steps (before ray 0, for a scan short of a full circle).
void CueTracker::coneWindows(const ScanPoints& points, double bearing, double half_width,
                             ConeAxis& slot) {
  const long n_rays = static_cast<long>(points.state.size());
  auto& windows = slot.windows;
  windows[0][0] = 0;  // [first, last]; an empty second window
  windows[0][1] = n_rays - 1;
  windows[1][0] = 1;
  windows[1][1] = 0;
  slot.wrap = false;
  const double step = points.bearing_step;
  if (n_rays > 0 && std::isfinite(step) && std::isfinite(half_width) && std::isfinite(bearing)) {
    const long reach = static_cast<long>(std::ceil(half_width / std::abs(step))) + 1;
    double turn = geometry::wrapAngle(bearing - points.bearing[0]) / step;  // may be < 0
    const double per_turn = 2.0 * geometry::kPi / std::abs(step);
    if (turn < 0.0) turn += per_turn;
    const long ahead = std::lround(turn);
    const long behind = ahead - std::lround(per_turn);
    if (points.full_circle && 2 * reach + 1 < n_rays) {
      windows[0][0] = ahead - reach;
      windows[0][1] = ahead + reach;
      slot.wrap = true;
    } else if (!points.full_circle) {
      const long a0 = std::max(ahead - reach, 0L);
      const long a1 = std::min(ahead + reach, n_rays - 1);
      const long b0 = std::max(behind - reach, 0L);
      const long b1 = std::min(behind + reach, n_rays - 1);
      if (a0 > b1 || b0 > a1 || a0 > a1 || b0 > b1) {  // disjoint (or empty): no ray twice
        windows[0][0] = a0;
        windows[0][1] = a1;
        windows[1][0] = b0;
        windows[1][1] = b1;
      }
    }
  }
}

ConeStats CueTracker::cone(const ScanPoints& points, double bearing, double half_width) {
  ConeStats stats;
  ConeAxis* cached = nullptr;
  for (ConeAxis& a : axes_) {
    if (a.bearing == bearing && a.half_width == half_width) cached = &a;
  }
  if (cached == nullptr) {
    ConeAxis& slot = axes_[next_axis_];
    next_axis_ = (next_axis_ + 1) % axes_.size();
    slot.bearing = bearing;
    slot.half_width = half_width;
    slot.axis = geometry::Vec2(std::cos(bearing), std::sin(bearing));
    slot.cos_limit = std::cos(half_width);
    cached = &slot;
  }
  const geometry::Vec2 axis = cached->axis;
  const double cos_limit = cached->cos_limit;
  const std::size_t rays = points.state.size();
  if (points.ray_dir.size() < rays || points.bearing.size() < rays) return stats;
  const long n_rays = static_cast<long>(rays);
  const double step = points.bearing_step;
  // The rays to visit depend on the scan's geometry only: kept with the axis while it holds.
  ConeAxis& slot = *cached;
  if (!(slot.n_rays == n_rays && slot.full_circle == points.full_circle && slot.step == step &&
        rays > 0 && slot.bearing0 == points.bearing[0])) {
    slot.n_rays = n_rays;
    slot.full_circle = points.full_circle;
    slot.step = step;
    slot.bearing0 = rays > 0 ? points.bearing[0] : kNaN;
    coneWindows(points, bearing, half_width, slot);
  }
  const auto& windows = slot.windows;
  const bool wrap = slot.wrap;
  // The distances go to scratch_, which has room for every ray (at most one visit per ray:
  // the windows are disjoint, and a wrapped one is shorter than the scan).
  scratch_.resize(std::max(scratch_.capacity(), rays));
  double* distances = scratch_.data();
  std::size_t n = 0;
  for (const auto& window : windows) {
    if (window[0] > window[1]) continue;
    // The first ray wrapped once (no division per ray).
    long i = wrap ? ((window[0] % n_rays) + n_rays) % n_rays : window[0];
    for (long k = window[0]; k <= window[1]; ++k, ++i) {
      if (i == n_rays) i = 0;
      const geometry::Vec2& dir = points.ray_dir[static_cast<std::size_t>(i)];
      if (dir.dot(axis) < cos_limit) continue;
      ++stats.rays;
      const float r = points.range[static_cast<std::size_t>(i)];
      if (!std::isfinite(r)) continue;
      const geometry::Vec2 p = points.origin + static_cast<double>(r) * dir;
      distances[n++] = p.dot(axis);
    }
  }
  stats.count = static_cast<int>(n);
  if (n == 0) return stats;
  // Three order statistics: selections, not a sort; the quartiles are each searched for only
  // on their side of the median (a third of the work of three whole selections). Measured
  // faster than a branchless quickselect (twice now: the second, a three-way split into a
  // second buffer with the last 16 values ranked by counting, made the step at 1,000 rays
  // ≈ 1 µs slower although callgrind's branch model counted 20 % fewer mispredictions).
  double* v = distances;
  const std::size_t mid = n / 2;
  const std::size_t q1 = n / 4;
  const std::size_t q3 = (3 * n) / 4;
  std::nth_element(v, v + mid, v + n);
  stats.median_m = v[mid];
  if (q3 > mid) std::nth_element(v + mid + 1, v + q3, v + n);
  const double upper = v[q3];
  if (q1 < mid) std::nth_element(v, v + q1, v + mid);
  stats.spread_m = upper - v[q1];
  return stats;
}

void CueTracker::compute(const ScanPoints& horizontal, const LineSet& horizontal_lines,
                         const ScanPoints& vertical, const LineSet& vertical_lines,
                         const SurfaceFix& fix, SurfaceKind kind, Cues& out) {
  const std::size_t need = std::max(horizontal.state.size(), vertical.state.size());
  if (scratch_.capacity() < need) scratch_.reserve(need);

  out = Cues{};
  out.horizontal_points = measuredReturns(horizontal);
  out.vertical_points = measuredReturns(vertical);
  out.horizontal_longest_m = longest(horizontal_lines);
  out.vertical_longest_m = longest(vertical_lines);

  // The girder entering the horizontal plane: a line longer than any column is wide.
  {
    Cue& cue = out.girder_in_horizontal;
    cue.value = out.horizontal_longest_m;
    if (out.horizontal_longest_m >= config_.girder_min_length_m) {
      const bool points_jump =
          mean_points_ > 0.0 && out.horizontal_points >= config_.jump_ratio * mean_points_;
      const bool length_jump =
          mean_longest_ > 0.0 && out.horizontal_longest_m >= config_.jump_ratio * mean_longest_;
      cue.detected = true;
      cue.confidence = 0.5 + (points_jump ? 0.25 : 0.0) + (length_jump ? 0.25 : 0.0);
    }
  }
  const double w = std::clamp(config_.history_weight, 0.0, 1.0);
  mean_points_ = mean_points_ < 0.0 ? out.horizontal_points
                                    : (1.0 - w) * mean_points_ + w * out.horizontal_points;
  mean_longest_ = mean_longest_ < 0.0 ? out.horizontal_longest_m
                                      : (1.0 - w) * mean_longest_ + w * out.horizontal_longest_m;

  // A vertical surface below the girder web (or below the drone when the web is not fixed).
  {
    const bool web = fix.valid && kind == SurfaceKind::kGirder && fix.primary == ScanRole::kVertical;
    // Heights in the scan plane (its second axis), not offsets along each line: a web leaning
    // out has its foot of the perpendicular well above the scanner, a column's face does not.
    const auto low = [](const LineSegment& s) { return std::min(s.start.y(), s.end.y()); };
    const auto high = [](const LineSegment& s) { return std::max(s.start.y(), s.end.y()); };
    const double below = web ? low(fix.primary_line) : 0.0;
    Cue& cue = out.column_below;
    // A column flush with the web continues the web's line downwards.
    if (web && fix.continuation_below.seen) {
      cue.detected = true;
      cue.confidence = clamp01(fix.continuation_below.support / 20.0);
      cue.value = fix.continuation_below.rho_m;
    }
    for (const LineSegment& s : vertical_lines) {
      if (std::abs(wrapTurn(s.line.theta)) > geometry::degToRad(20.0)) continue;
      if (s.length() < config_.column_min_length_m) continue;
      if (high(s) > below + 0.3 || low(s) >= below) continue;
      if (web && std::abs(s.line.rho - fix.primary_line.line.rho) < 0.05 &&
          std::abs(s.start_offset_m - fix.primary_line.start_offset_m) < 0.05) {
        continue;  // the web itself
      }
      const double confidence = clamp01(s.support / 20.0);
      if (confidence > cue.confidence) {
        cue.detected = true;
        cue.confidence = confidence;
        cue.value = s.line.rho;
      }
    }
  }

  // The followed surface ends near the drone.
  const double d = config_.surface_end_distance_m;
  if (fix.valid) {
    auto set = [](Cue& cue, const EdgeFeature& edge, bool near) {
      cue.value = edge.offset_m;
      cue.detected = edge.valid && near;
      cue.confidence = cue.detected ? 1.0 : 0.0;
    };
    set(out.surface_end_left, fix.left, fix.left.valid && fix.left.offset_m < d);
    set(out.surface_end_right, fix.right, fix.right.valid && fix.right.offset_m > -d);
    set(out.surface_end_top, fix.top, fix.top.valid && fix.top.offset_m < d);
    set(out.surface_end_bottom, fix.bottom, fix.bottom.valid && fix.bottom.offset_m > -d);
  }

  // Straight below and straight above in the vertical scan.
  const double cone = config_.straight_cone_rad;
  const ConeStats down = this->cone(vertical, -0.5 * geometry::kPi, cone);
  if (down.count >= config_.cone_min_points) {
    const double confidence = down.rays > 0 ? clamp01(static_cast<double>(down.count) / down.rays) : 0.0;
    out.ground_near = {down.median_m < config_.ground_near_m, confidence, down.median_m};
    const bool flat = down.spread_m < 0.25 + 0.05 * down.median_m;
    out.deck_below = {flat && down.median_m <= config_.above_below_max_m, flat ? confidence : 0.0,
                      down.median_m};
  }
  const ConeStats up = this->cone(vertical, 0.5 * geometry::kPi, cone);
  if (up.count >= config_.cone_min_points) {
    const double confidence = up.rays > 0 ? clamp01(static_cast<double>(up.count) / up.rays) : 0.0;
    const bool flat = up.spread_m < 0.25 + 0.05 * up.median_m;
    out.soffit_above = {flat && up.median_m <= config_.above_below_max_m, flat ? confidence : 0.0,
                        up.median_m};
  }
}

}  // namespace bi::perception
