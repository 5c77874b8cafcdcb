#include "perception/pieces.hpp"

#include <algorithm>
#include <cmath>

#include "perception/lanes.hpp"

namespace bi::perception {
namespace {

// The shallowest angle between a ray and a surface at which consecutive returns still count
// as one surface (Borges & Aldon's λ). Shallower, the returns are too far apart to be told
// from a jump to another surface; the line search still joins such pieces when they align.
constexpr double kBreakpointIncidence = 10.0 * geometry::kPi / 180.0;

}  // namespace

void PieceSplitter::split(const ScanPoints& points) {
  const int n = static_cast<int>(points.plane.size());
  if (pieces_.capacity() < static_cast<std::size_t>(n)) {
    pieces_.reserve(static_cast<std::size_t>(n));
    stack_.reserve(static_cast<std::size_t>(n) + 1);
  }
  pieces_.clear();
  if (n == 0) return;
  constexpr long kBudgetPerReturn = 64;
  budget_ = kBudgetPerReturn * n + 1024;
  // The largest step between two returns Δφ apart on a surface seen no shallower than λ is
  // r·sin Δφ / sin(λ − Δφ); the factors for 1..kCachedRays rays are kept per scan geometry,
  // the rest computed when met.
  auto stepFactor = [&](int rays) {
    const double dphi = static_cast<double>(rays) * points.angle_increment;
    const double s = std::sin(kBreakpointIncidence - dphi);
    return s > 1e-6 ? std::sin(dphi) / s : -1.0;  // negative: always a break
  };
  if (points.angle_increment != factor_increment_) {
    factor_increment_ = points.angle_increment;
    for (int r = 1; r <= kCachedRays; ++r) factor_[static_cast<std::size_t>(r)] = stepFactor(r);
  }
  const double* factor = factor_.data();
  // Locals: splitRun() writes memory, which would make the compiler reload every vector's
  // data pointer on each return.
  const geometry::Vec2* plane = points.plane.data();
  const int* index = points.index.data();
  const float* range = points.range.data();
  const double band = band_m_;
  // The next break at or after k (n when none): a loop with no call in it keeps its values in
  // registers.
  // Returns within the band of each other a few rays apart are never a break (the limit is
  // at least the band where the factor is not negative): most of a dense scan's, decided
  // without the range and the factor.
  int safe_rays = 0;  // factors 1..safe_rays are all ≥ 0
  while (safe_rays < kCachedRays && factor[safe_rays + 1] >= 0.0) ++safe_rays;
  const double band2 = band * band;
  auto nextBreak = [&](int k) {
    for (; k < n; ++k) {
      const int ray = index[k - 1];
      const int rays = index[k] - ray;
      const double step2 = (plane[k] - plane[k - 1]).squaredNorm();
      if (step2 <= band2 && rays <= safe_rays) continue;
      const double f = rays >= 1 && rays <= kCachedRays ? factor[rays] : stepFactor(rays);
      const double limit = static_cast<double>(range[ray]) * f + band;
      if (f < 0.0 || step2 > limit * limit) break;
    }
    return k;
  };
  int first = 0;
  while (first < n) {
    const int end = nextBreak(first + 1);
    splitRun(points, first, end - 1);
    first = end;
  }
}

void PieceSplitter::splitRun(const ScanPoints& points, int first, int last) {
  const geometry::Vec2* p = points.plane.data();
  stack_.clear();
  stack_.push_back({first, last});
  while (!stack_.empty()) {
    const Range r = stack_.back();
    stack_.pop_back();
    // The return farthest from the chord (from the first return when the chord is a point);
    // a piece of two returns is straight. The largest distance first (a reduction the
    // compiler vectorises), its position only when the range is split.
    int worst = -1;
    const bool affordable = budget_ > 0;
    if (r.last - r.first >= 2 && affordable) {
      budget_ -= r.last - r.first;
      const geometry::Vec2 a = p[r.first];
      const geometry::Vec2 chord = p[r.last] - a;
      const double length2 = chord.squaredNorm();
      const bool point = length2 <= 1e-18;
      // Unnormalised normal: distances compared squared against band²·|chord|².
      const double nx = -chord.y();
      const double ny = chord.x();
      auto distance2 = [&](int i) {
        const double dx = p[i].x() - a.x();
        const double dy = p[i].y() - a.y();
        const double d = nx * dx + ny * dy;
        return point ? dx * dx + dy * dy : d * d;
      };
      // Two running maxima: one alone waits on the last comparison each return (the maximum
      // is the same in any order). The case is decided once per range, not per return.
      double largest = 0.0;
      double largest_odd = 0.0;
      int j = r.first + 1;
      if (point) {
        for (; j + 1 < r.last; j += 2) {
          const double dx0 = p[j].x() - a.x();
          const double dy0 = p[j].y() - a.y();
          const double dx1 = p[j + 1].x() - a.x();
          const double dy1 = p[j + 1].y() - a.y();
          largest = std::max(largest, dx0 * dx0 + dy0 * dy0);
          largest_odd = std::max(largest_odd, dx1 * dx1 + dy1 * dy1);
        }
      } else {
        // Two returns at once in the two lanes of a register (the same operations, lane by lane).
        Lanes widest = {0.0, 0.0};
        for (; j + 1 < r.last; j += 2) {
          const Lanes xs = {p[j].x(), p[j + 1].x()};
          const Lanes ys = {p[j].y(), p[j + 1].y()};
          const Lanes d = nx * (xs - a.x()) + ny * (ys - a.y());
          widest = lanesMax(widest, d * d);
        }
        largest = widest[0];
        largest_odd = widest[1];
      }
      if (j < r.last) largest = std::max(largest, distance2(j));
      largest = std::max(largest, largest_odd);
      if (largest > band_m_ * band_m_ * (point ? 1.0 : length2)) {
        for (int i = r.first + 1; i < r.last && worst < 0; ++i) {
          if (distance2(i) >= largest * (1.0 - 1e-12)) worst = i;  // robust to reassociation
        }
      }
    }
    if (worst >= 0) {
      // The farther end first on the stack: pieces come out in scan order.
      stack_.push_back({worst + 1, r.last});
      stack_.push_back({r.first, worst});
      continue;
    }
    ScanPiece piece;
    piece.first = r.first;
    piece.last = r.last;
    piece.bounded = affordable || r.last - r.first < 2;
    piece.moments.origin = p[r.first];
    // Two interleaved sets of sums: one alone waits on its last addition each return. (The
    // order of the additions moves the sums by rounding only; a piece's line only seeds the
    // search, whose refits gather their own sums.)
    // Each set's (x, y) sums and squares in the two lanes: LineMoments::add's
    // operations, lane by lane.
    const Lanes o = {piece.moments.origin.x(), piece.moments.origin.y()};
    Lanes s_even = {0.0, 0.0};
    Lanes s_odd = {0.0, 0.0};
    Lanes sq_even = {0.0, 0.0};
    Lanes sq_odd = {0.0, 0.0};
    double sxy_even = 0.0;
    double sxy_odd = 0.0;
    int i = r.first;
    for (; i + 1 <= r.last; i += 2) {
      const Lanes d0 = Lanes{p[i].x(), p[i].y()} - o;
      const Lanes d1 = Lanes{p[i + 1].x(), p[i + 1].y()} - o;
      s_even += d0;
      s_odd += d1;
      sq_even += d0 * d0;
      sq_odd += d1 * d1;
      sxy_even += d0[0] * d0[1];
      sxy_odd += d1[0] * d1[1];
    }
    if (i <= r.last) {
      const Lanes d0 = Lanes{p[i].x(), p[i].y()} - o;
      s_even += d0;
      sq_even += d0 * d0;
      sxy_even += d0[0] * d0[1];
    }
    piece.moments.count = r.last - r.first + 1;
    piece.moments.sx = s_even[0] + s_odd[0];
    piece.moments.sy = s_even[1] + s_odd[1];
    piece.moments.sxx = sq_even[0] + sq_odd[0];
    piece.moments.syy = sq_even[1] + sq_odd[1];
    piece.moments.sxy = sxy_even + sxy_odd;
    pieces_.push_back(piece);
  }
}

}  // namespace bi::perception
