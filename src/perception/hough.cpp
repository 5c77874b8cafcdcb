#include "perception/hough.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "perception/lanes.hpp"
#include "perception/line_fit.hpp"

namespace bi::perception {
namespace {

constexpr int kMaxThetaBins = 1440;
// Up to this many consecutive silent rays on a surface are dropouts, not a gap or an end.
constexpr int kMaxDropoutRun = 8;
// tan 1°: how far a fitted line may drift off its surface per metre along it.
constexpr double kDriftSlope = 0.0175;
constexpr int kMaxRhoBins = 8192;
// Dense scans vote with a subsample of at most this many returns.
constexpr int kMaxVoters = 240;

// Where ray `ray` meets the line, as an offset along `dir`; false when it never does.
// A line with its normal computed once (the edge and gap tests evaluate it ray by ray).
struct FastLine {
  explicit FastLine(const geometry::Line2& l) : rho(l.rho), normal(l.normal()) {}
  FastLine(double r, const geometry::Vec2& n) : rho(r), normal(n) {}
  double rho;
  geometry::Vec2 normal;
  double signedDistance(const geometry::Vec2& p) const { return normal.dot(p) - rho; }
};

bool rayHit(const ScanPoints& points, int ray, const FastLine& line, const geometry::Vec2& dir,
            double& offset, double& range) {
  const geometry::Vec2& normal = line.normal;
  const double denom = normal.dot(points.ray_dir[ray]);
  if (denom <= 1e-6) return false;
  range = (line.rho - normal.dot(points.origin)) / denom;
  if (range <= 0.0) return false;
  offset = dir.dot(points.origin + range * points.ray_dir[ray]);
  return true;
}

int neighbourRay(const ScanPoints& points, int ray, int step) {
  const int rays = static_cast<int>(points.state.size());
  const int next = ray + step;
  if (next >= 0 && next < rays) return next;
  if (!points.full_circle) return -1;
  return (next + rays) % rays;
}

// The edge beyond the extreme inlier `ray` (offset `t`), looking outwards (`outward` = +1 for
// larger offsets). Seen when the next ray outwards misses the surface: it has no return,
// returns from behind the line, or meets another surface at a concave corner (the web under
// the deck overhang). Not seen when something in front hides it, when the scan ends, or when
// the silence is a dropout (a ray just beyond returns from the line again).
void findEdge(const ScanPoints& points, const FastLine& line, const geometry::Vec2& dir,
              int ray, double t, double outward, double band, double corner, bool& seen,
              double& edge) {
  seen = false;
  edge = kNaN;
  int chosen = -1;
  int chosen_step = 0;
  double chosen_offset = 0.0;
  double chosen_range = 0.0;
  bool chosen_hits = false;
  // Outwards is judged on where the rays meet the line, not on the noisy returns.
  double reference = t;
  {
    double offset = 0.0;
    double range = 0.0;
    if (rayHit(points, ray, line, dir, offset, range)) reference = offset;
  }
  for (int step : {-1, 1}) {
    const int j = neighbourRay(points, ray, step);
    if (j < 0) continue;
    double offset = 0.0;
    double range = 0.0;
    const bool hits = rayHit(points, j, line, dir, offset, range);
    if (hits && (offset - reference) * outward > 0.0 &&
        (!chosen_hits || (offset - chosen_offset) * outward > 0.0)) {
      chosen = j;
      chosen_step = step;
      chosen_offset = offset;
      chosen_range = range;
      chosen_hits = true;
    } else if (!hits && chosen < 0) {  // a ray that never meets the line lies beyond it
      chosen = j;
      chosen_step = step;
    }
  }
  if (chosen < 0) return;
  auto hitPoint = [&](int j) {
    return geometry::Vec2(points.origin + static_cast<double>(points.range[j]) * points.ray_dir[j]);
  };
  auto measured = [&](int j) {
    const RayState state = points.state[j];
    return state == RayState::kReturn || state == RayState::kBeyondRegion ||
           state == RayState::kOutsideWindow;
  };
  auto between = [&](double a, double lo, double hi) {
    return std::clamp(a, std::min(lo, hi), std::max(lo, hi));
  };
  // A corner must not be a small thing in front (a branch): if a ray just beyond it, meeting
  // the line within `kOccluderWindow` of it, returns from the line or from behind it, the
  // surface went on behind the thing and its edge is hidden. A real surface meeting this one
  // (the deck overhang) blocks those rays: it is at least its thickness deep.
  constexpr double kOccluderWindow = 0.25;
  auto occluded = [&](int from, double corner_offset) {
    int k = from;
    for (int n = 0; n < 64; ++n) {
      k = neighbourRay(points, k, chosen_step);
      if (k < 0 || k == ray) return false;
      double o = 0.0;
      double r = 0.0;
      if (!rayHit(points, k, line, dir, o, r)) return false;
      if ((o - corner_offset) * outward > kOccluderWindow) return false;
      if (!measured(k)) continue;
      if (line.signedDistance(hitPoint(k)) > -band) return true;
    }
    return false;
  };
  double last = t;  // offset of the last return on the surface
  int j = chosen;
  double offset = chosen_offset;
  double range = chosen_range;
  bool hits = chosen_hits;
  // Returns just past the last inlier that still lie on the line (a corner return, noise) are
  // walked over: the decision is made on the first ray that clearly leaves the surface.
  for (int walk = 0; walk < 3; ++walk) {
    switch (points.state[j]) {
      case RayState::kNoReturn: {
        // Silence proves a miss only where the scanner would have measured the surface, and
        // only if the surface does not come back a few rays later (dropouts), nor does
        // something in front of it end the silence (then the silence may be dropouts on a
        // surface that goes on behind that thing).
        bool miss = !hits || range <= points.max_range;
        // Silence alone proves the miss only if some silent ray went out free (not a failed
        // measurement, ScanPoints::nan_is_failure: a run of dropouts up to the walk's limit
        // says nothing) where the surface would have been in range.
        auto failed = [&points](int ray_index) {
          return points.nan_is_failure &&
                 std::isnan(points.range[static_cast<std::size_t>(ray_index)]);
        };
        bool proof = miss && !failed(j);
        bool ended = false;  // a measured ray ended the silence
        bool at_corner = false;
        double corner_edge = last;
        int k = j;
        for (int n = 0; miss && n < kMaxDropoutRun; ++n) {
          k = neighbourRay(points, k, chosen_step);
          if (k < 0 || k == ray) break;
          if (points.state[k] == RayState::kNoReturn) {
            if (!proof && !failed(k)) {
              double o = 0.0;
              double r = 0.0;
              proof = rayHit(points, k, line, dir, o, r) && r <= points.max_range;
            }
            continue;
          }
          ended = true;
          if (!measured(k)) {
            miss = false;
            break;
          }
          const geometry::Vec2 p = hitPoint(k);
          const double behind = line.signedDistance(p);
          // In front, close: a surface meeting this one (the overhang), unless it is small.
          if (behind < -band) {
            miss = -behind <= corner && !occluded(k, last);
            // The surface may go on through the silence (dropouts) up to the corner: the
            // corner, not the last return, bounds it. The meeting surface's return, moved
            // onto the line, is where it meets it (to within its slope over `behind`).
            double meet = 0.0;
            double meet_range = 0.0;
            const double projected = dir.dot(p);
            at_corner = miss;
            corner_edge = rayHit(points, k, line, dir, meet, meet_range)
                              ? between(projected, last, meet)
                              : ((projected - last) * outward > 0.0 ? projected : last);
          }
          if (std::abs(behind) <= band) miss = false;
          // Behind, far along the line past a long dropout run: the fitted line's tilt (a few
          // returns of a sparse scan) grows with the distance, so the surface coming back is
          // judged with a band widening by kDriftSlope (a flush column below the web, several
          // metres on, is still the same line).
          if (behind > band && behind <= band + kDriftSlope * std::abs(dir.dot(p) - last)) {
            miss = false;
          }
          break;
        }
        if (!miss || (!ended && !proof)) return;
        seen = true;
        edge = at_corner ? corner_edge : (hits ? 0.5 * (last + offset) : last);
        return;
      }
      case RayState::kTooNear: return;  // something at the airframe hides it
      case RayState::kReturn:
      case RayState::kBeyondRegion:
      case RayState::kOutsideWindow: break;
    }
    if (!hits) {  // the ray runs away from the line: the surface ended before it
      seen = true;
      edge = last;
      return;
    }
    const geometry::Vec2 hit = hitPoint(j);
    const double distance = line.signedDistance(hit);  // > 0: behind the surface
    if (std::abs(distance) <= band) {
      const double along = dir.dot(hit);
      if ((along - last) * outward > 0.0) last = along;
      const int next = neighbourRay(points, j, chosen_step);
      if (next < 0 || next == ray) return;
      j = next;
      hits = rayHit(points, j, line, dir, offset, range);
      continue;
    }
    if (distance > 0.0) {  // the ray got past the surface
      seen = true;
      edge = 0.5 * (last + offset);
      return;
    }
    // In front: a concave corner if the surface it hit, extended through the next return,
    // meets this line between the last return and this ray (the web under the deck overhang).
    // Where no surface is expected to meet this one (corner 0: a convex end), the surface
    // must be confirmed by a third return on it, so that a branch is not taken for it.
    const int next = neighbourRay(points, j, chosen_step);
    const int third = next >= 0 ? neighbourRay(points, next, chosen_step) : -1;
    const bool collinear = [&] {
      if (next < 0 || third < 0 || !measured(third) || !measured(next)) return false;
      const geometry::Vec2 e = hitPoint(third) - hit;
      const double length = e.norm();
      if (length < 1e-9) return false;
      const geometry::Vec2 n(-e.y() / length, e.x() / length);
      return std::abs(n.dot(hitPoint(next) - hit)) <= 0.5 * band;
    }();
    const bool confirmed = corner > 0.0;
    if (confirmed && next >= 0 && measured(next)) {
      const geometry::Vec2 other = hitPoint(next);
      // Over three returns when they agree: consecutive returns are close and noisy along
      // their rays, so two alone give a poor direction at grazing incidence.
      const geometry::Vec2 along = (collinear ? hitPoint(third) : other) - hit;
      const double denom = line.normal.dot(along);
      if (std::abs(denom) > 1e-9 && line.signedDistance(other) < band) {
        const double meet = dir.dot(hit + (-distance / denom) * along);
        const double slack = std::max(band, 0.25 * std::abs(offset - last));
        if ((meet - last) * outward >= -slack && (offset - meet) * outward >= -slack) {
          if (occluded(j, between(meet, last, offset))) return;
          seen = true;
          edge = between(meet, last, offset);
          return;
        }
      }
    }
    // In front, beyond the end, on a ray still heading outwards: a surface meeting this one
    // there (the deck overhang, up to `corner` in front). A ray heading back along the line
    // that hits something in front is looking at a surface before this one: occlusion.
    const double projected = dir.dot(hit);
    const double heading_out = dir.dot(points.ray_dir[j]) * outward;
    const bool near = -distance <= std::min(corner, 0.3);
    if ((near || (-distance <= corner && heading_out > 0.09)) &&
        (projected - last) * outward >= -band && !occluded(j, between(projected, last, offset))) {
      seen = true;
      edge = between(projected, last, offset);
    }
    return;  // farther in front: something hides the edge
  }
}

// Whether the rays strictly between rays a and b (the shorter way round a full circle) show a
// real gap in the surface: one of them got past it (a return from behind, or a long silence).
// Returns in front of the line are occlusion and a short silence is dropouts: the surface
// goes on behind them.
bool realGap(const ScanPoints& points, const FastLine& line, double band, int a, int b) {
  const int rays = static_cast<int>(points.state.size());
  const int lo = std::min(a, b);
  const int hi = std::max(a, b);
  int run = hi - lo - 1;
  bool wrap = false;
  if (points.full_circle && rays - run - 2 < run) {
    run = rays - run - 2;
    wrap = true;
  }
  if (run < 1) return false;
  int silence = 0;
  for (int k = 1; k <= run; ++k) {
    const int j = wrap ? (hi + k) % rays : lo + k;
    switch (points.state[j]) {
      case RayState::kNoReturn:
        if (++silence > kMaxDropoutRun) return true;
        break;
      case RayState::kTooNear: silence = 0; break;
      case RayState::kReturn:
      case RayState::kBeyondRegion:
      case RayState::kOutsideWindow: {
        silence = 0;
        const geometry::Vec2 hit =
            points.origin + static_cast<double>(points.range[j]) * points.ray_dir[j];
        if (line.signedDistance(hit) > band) return true;
        break;
      }
    }
  }
  return false;
}

// The offset axis of a line from its unit normal (see LineSegment::direction).
geometry::Vec2 offsetAxis(const geometry::Vec2& normal) {
  geometry::Vec2 dir(-normal.y(), normal.x());  // Line2::direction()
  if (std::abs(dir.y()) >= std::abs(dir.x())) {
    if (dir.y() < 0.0) dir = -dir;
  } else if (dir.x() < 0.0) {
    dir = -dir;
  }
  return dir;
}

}  // namespace

geometry::Vec2 offsetDirection(const geometry::Line2& line) { return offsetAxis(line.normal()); }

void describeSegment(const ScanPoints& points, const geometry::Line2& line, const int* members,
                     int count, double inlier_band_m, double corner_distance_m,
                     LineSegment& out) {
  describeSegment(points, line, members, count, inlier_band_m, corner_distance_m,
                  corner_distance_m, out);
}

namespace {

// A segment's description from its extreme returns along its offset axis `dir` (normal
// `normal`, both from one sine and cosine of the line's angle).
void describeExtent(const ScanPoints& points, const geometry::Line2& line,
                    const geometry::Vec2& normal, const geometry::Vec2& dir, int count, double lo,
                    double hi, int lo_member, int hi_member, double inlier_band_m,
                    double start_corner_distance_m, double end_corner_distance_m,
                    LineSegment& out) {
  out.line = line;
  out.direction = dir;
  out.support = count;
  const geometry::Vec2 foot = line.rho * normal;  // Line2::foot()
  out.start_offset_m = lo;
  out.end_offset_m = hi;
  out.start = foot + lo * out.direction;
  out.end = foot + hi * out.direction;
  out.start_ray = points.index[lo_member];
  out.end_ray = points.index[hi_member];
  const FastLine fast(line.rho, normal);
  findEdge(points, fast, out.direction, out.start_ray, lo, -1.0, inlier_band_m,
           start_corner_distance_m, out.start_edge_seen, out.start_edge_m);
  findEdge(points, fast, out.direction, out.end_ray, hi, 1.0, inlier_band_m,
           end_corner_distance_m, out.end_edge_seen, out.end_edge_m);
}

// The extreme offsets along `dir` of members[k] for k in [from, to), the first one on ties.
void extremes(const ScanPoints& points, const geometry::Vec2& dir, const int* members, int from,
              int to, double& lo, double& hi, int& lo_member, int& hi_member) {
  for (int k = from; k < to; ++k) {
    const double t = dir.dot(points.plane[members[k]]);
    if (t < lo) {
      lo = t;
      lo_member = members[k];
    }
    if (t > hi) {
      hi = t;
      hi_member = members[k];
    }
  }
}

}  // namespace

void describeSegment(const ScanPoints& points, const geometry::Line2& line, const int* members,
                     int count, double inlier_band_m, double start_corner_distance_m,
                     double end_corner_distance_m, LineSegment& out) {
  // One sine and cosine for the normal, the offset axis and the foot.
  const geometry::Vec2 normal = line.normal();
  const geometry::Vec2 dir = offsetAxis(normal);
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  int lo_member = members[0];
  int hi_member = members[0];
  extremes(points, dir, members, 0, count, lo, hi, lo_member, hi_member);
  describeExtent(points, line, normal, dir, count, lo, hi, lo_member, hi_member, inlier_band_m,
                 start_corner_distance_m, end_corner_distance_m, out);
}

LineExtractor::LineExtractor(const LineSearch& search)
    : search_(search),
      expected_normal_(std::cos(search.normal_rad), std::sin(search.normal_rad)),
      splitter_(search.inlier_band_m) {
  const double window = std::clamp(search_.window_rad, 0.0, geometry::kPi);
  const double step = std::clamp(search_.theta_step_rad, geometry::degToRad(0.05), 0.5);
  const bool full = window >= geometry::kPi - 1e-9;
  n_theta_ = full ? static_cast<int>(std::ceil(2.0 * geometry::kPi / step))
                  : static_cast<int>(std::floor(2.0 * window / step)) + 1;
  n_theta_ = std::clamp(n_theta_, 1, kMaxThetaBins);
  theta_lo_ = full ? -geometry::kPi : search_.normal_rad - window;
  const double actual_step = full ? 2.0 * geometry::kPi / n_theta_ : step;
  search_.theta_step_rad = actual_step;
  const double rho_step = std::clamp(search_.rho_step_m, 0.005, 5.0);
  search_.rho_step_m = rho_step;
  const double rho_max = std::max(search_.roi.max_range_m, 0.1) + 1.0;  // + mount offsets
  n_rho_ = std::clamp(static_cast<int>(std::ceil(rho_max / rho_step)) + 1, 1, kMaxRhoBins);
  inv_rho_step_ = static_cast<float>(1.0 / rho_step);
  search_.max_lines = std::clamp(search_.max_lines, 0, kMaxLinesPerScan);
  search_.min_support = std::max(search_.min_support, 2);
  cos_.resize(static_cast<std::size_t>(n_theta_));
  sin_.resize(static_cast<std::size_t>(n_theta_));
  for (int k = 0; k < n_theta_; ++k) {
    const double theta = theta_lo_ + k * actual_step;
    cos_[static_cast<std::size_t>(k)] = static_cast<float>(std::cos(theta));
    sin_[static_cast<std::size_t>(k)] = static_cast<float>(std::sin(theta));
  }
  // Each row has one more cell than bins: votes out of range land there (no branch in the
  // voting loop) and it is cleared before the peaks are read.
  row_ = n_rho_ + 1;
  acc_.assign(static_cast<std::size_t>(n_theta_) * static_cast<std::size_t>(row_), 0);
  candidates_.resize(acc_.size());
  // The sparse search touches at most kMaxVoters cells per row (and uses it only below a
  // quarter of the cells).
  touched_.resize(std::min(static_cast<std::size_t>(kMaxVoters) * static_cast<std::size_t>(n_theta_),
                           acc_.size() / 4 + 1));
  cell_mark_.assign(acc_.size(), std::uint16_t{0});
  pair_sums_.assign(acc_.size() + 2 * static_cast<std::size_t>(row_), 0);
  peak_mask_.assign(static_cast<std::size_t>(row_) + 8, 0);
  row_span_.assign(static_cast<std::size_t>(n_theta_), RowSpan{1, 0});
}

void LineExtractor::voteAll(int voters, int delta, bool record, bool spans) {
  // Row by row: the bins of a row are computed for all voters at once (vectorised), then
  // counted.
  std::int16_t* row = acc_.data();
  const float* vx = voter_x_.data();
  const float* vy = voter_y_.data();
  std::uint16_t* bins = voter_bin_.data();
  std::uint32_t* touched = touched_.data();
  const auto d = static_cast<std::int16_t>(delta);
  for (int k = 0; k < n_theta_; ++k, row += row_) {
    const float c = cos_[static_cast<std::size_t>(k)];
    const float s = sin_[static_cast<std::size_t>(k)];
    for (int v = 0; v < voters; ++v) bins[v] = rhoBin(vx[v] * c + vy[v] * s);
    for (int v = 0; v < voters; ++v) row[bins[v]] = static_cast<std::int16_t>(row[bins[v]] + d);
    if (spans) {
      // The row's voted bins (the dump cell aside): the dense pass reads only these.
      std::uint16_t lo = static_cast<std::uint16_t>(n_rho_);
      std::uint16_t hi = 0;
      for (int v = 0; v < voters; ++v) {
        const std::uint16_t b = bins[v];
        lo = b < lo ? b : lo;
        hi = b < n_rho_ && b > hi ? b : hi;
      }
      row_span_[static_cast<std::size_t>(k)] = {lo, hi};
    }
    if (record) {
      const auto base = static_cast<std::uint32_t>(k * row_);
      for (int v = 0; v < voters; ++v) touched[v] = base + bins[v];
      touched += voters;
    }
  }
}

LineMoments LineExtractor::moments(const ScanPoints& points, const geometry::Line2& line,
                                   const geometry::Vec2& normal, double band) const {
  LineMoments m;
  m.origin = line.rho * normal;  // line.foot()
  const double nx = normal.x();
  const double ny = normal.y();
  const double ox = m.origin.x();
  const double oy = m.origin.y();
  const geometry::Vec2* p = points.plane.data();
  const std::uint8_t* used = used_.data();
  // Branchless (the compiler vectorises it): a return outside the band weighs 0. As in
  // collect(), a piece whose ends both lie farther beyond the band than the splitter's band has
  // no return in it: skipped (it would only add zeros; the members are summed in the same order).
  const double rho = line.rho;
  const double slack = band + splitter_.band();
  double count = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (const ScanPiece& piece : splitter_.pieces()) {
    const double da = nx * p[piece.first].x() + ny * p[piece.first].y() - rho;
    const double db = nx * p[piece.last].x() + ny * p[piece.last].y() - rho;
    if (piece.bounded && (std::min(da, db) > slack || std::max(da, db) < -slack)) continue;
    const int last = piece.last;
    for (int i = piece.first; i <= last; ++i) {
      const double x = p[i].x() - ox;
      const double y = p[i].y() - oy;
      const double d = nx * x + ny * y;  // the foot lies on the line
      const double w = (used[i] == 0U && std::abs(d) <= band) ? 1.0 : 0.0;
      count += w;
      sx += w * x;
      sy += w * y;
      sxx += w * x * x;
      syy += w * y * y;
      sxy += w * x * y;
    }
  }
  m.count = static_cast<int>(count);
  m.sx = sx;
  m.sy = sy;
  m.sxx = sxx;
  m.syy = syy;
  m.sxy = sxy;
  return m;
}

int LineExtractor::collect(const ScanPoints& points, const geometry::Line2& line,
                           const geometry::Vec2& normal, double band, double near_band) {
  const double nx = normal.x();
  const double ny = normal.y();
  const double rho = line.rho;
  const geometry::Vec2* p = points.plane.data();
  const std::uint8_t* used = used_.data();
  // Both lists in one branchless pass (each return is written, and counted when it belongs):
  // they have room for every return, and every return lies in exactly one piece.
  int* near = near_.data();
  int* in = inliers_.data();
  int n_near = 0;
  int n_in = 0;
  const double wide = std::max(band, near_band);
  // A piece's returns lie within the splitter's band of its chord, so a piece whose ends are
  // both farther than that beyond the band on one side has none near the line.
  const double slack = wide + splitter_.band();
  visits_.clear();  // within the reserved capacity: one per piece at most
  const auto& pieces = splitter_.pieces();
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const ScanPiece& piece = pieces[k];
    const double da = nx * p[piece.first].x() + ny * p[piece.first].y() - rho;
    const double db = nx * p[piece.last].x() + ny * p[piece.last].y() - rho;
    if (piece.bounded && (std::min(da, db) > slack || std::max(da, db) < -slack)) continue;
    const int last = piece.last;  // a local: the stores below could alias the piece
    const int near_before = n_near;
    auto take = [&](int i, double d) {
      const bool free = used[i] == 0U;
      near[n_near] = i;
      n_near += free && d <= wide ? 1 : 0;
      in[n_in] = i;
      n_in += free && d <= band ? 1 : 0;
    };
    int i = piece.first;
    // The distances two returns at a time, in the two lanes (the same operations).
    for (; i + 1 <= last; i += 2) {
      const Lanes xs = {p[i].x(), p[i + 1].x()};
      const Lanes ys = {p[i].y(), p[i + 1].y()};
      const Lanes d = lanesAbs(nx * xs + ny * ys - rho);
      take(i, d[0]);
      take(i + 1, d[1]);
    }
    if (i <= last) take(i, std::abs(nx * p[i].x() + ny * p[i].y() - rho));
    if (n_near > near_before) visits_.push_back({static_cast<int>(k), n_near - near_before});
  }
  n_near_ = n_near;
  n_inliers_ = n_in;
  return n_in;
}

void LineExtractor::finishSegment(const ScanPoints& points, const int* members, int count,
                                  double hint_theta, LineSet& out, const LineMoments* moments,
                                  const Ordered* seed, const geometry::Vec2& seed_dir) const {
  if (count < search_.min_support || out.count >= search_.max_lines) return;
  const auto fit = moments != nullptr ? fitLineTls(*moments, hint_theta)
                                      : fitLineTls(points.plane.data(), members, count, hint_theta);
  if (!fit) return;
  LineSegment& segment = out.lines[static_cast<std::size_t>(out.count)];
  segment = LineSegment{};
  const double start_corner = search_.start_corner_distance_m < 0.0
                                  ? search_.corner_distance_m
                                  : search_.start_corner_distance_m;
  const geometry::Vec2 normal = fit->normal;
  const geometry::Vec2 dir = offsetAxis(normal);
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  int lo_member = members[0];
  int hi_member = members[0];
  // With the members' offsets along the seed line, monotone, only those near either end can
  // be extreme along the refitted line: u_fit = c·u_seed + s·n_seed, and the members lie within
  // the band of the seed line, so offsets along u_fit keep the seed's order except within
  // 2·band·|s|/|c| (and rounding) of each other.
  const double c = dir.dot(seed_dir);
  const double sine = std::abs(dir.x() * seed_dir.y() - dir.y() * seed_dir.x());
  if (seed != nullptr && std::abs(c) >= 0.5) {
    const double first = seed[0].offset;
    const double last = seed[count - 1].offset;
    const double margin = (2.0 * search_.inlier_band_m * sine +
                           1e-12 * (1.0 + std::abs(first) + std::abs(last))) / std::abs(c) + 1e-9;
    int head = 1;  // members [0, head) lie within the margin of the first one
    while (head < count && std::abs(seed[head].offset - first) <= margin) ++head;
    int tail = count - 1;  // and [tail, count) of the last one
    while (tail > head && std::abs(seed[tail - 1].offset - last) <= margin) --tail;
    extremes(points, dir, members, 0, head, lo, hi, lo_member, hi_member);
    extremes(points, dir, members, std::max(head, tail), count, lo, hi, lo_member, hi_member);
  } else {
    extremes(points, dir, members, 0, count, lo, hi, lo_member, hi_member);
  }
  describeExtent(points, fit->line, normal, dir, count, lo, hi, lo_member, hi_member,
                 search_.inlier_band_m, start_corner, search_.corner_distance_m, segment);
  segment.rms_m = fit->rms_m;
  // A near-duplicate of a line already found (the leftovers of its band) is not a new line.
  for (int i = 0; i < out.count; ++i) {
    const LineSegment& other = out.lines[static_cast<std::size_t>(i)];
    const bool parallel =
        std::abs(wrapTurn(other.line.theta - segment.line.theta)) < 2.0 * search_.theta_step_rad;
    const bool close = std::abs(other.line.rho - segment.line.rho) < 2.0 * search_.inlier_band_m;
    const double a = other.direction.dot(segment.direction) >= 0.0 ? 1.0 : -1.0;
    const double lo_other = std::min(a * other.start_offset_m, a * other.end_offset_m);
    const double hi_other = std::max(a * other.start_offset_m, a * other.end_offset_m);
    const bool overlaps = segment.end_offset_m >= lo_other && segment.start_offset_m <= hi_other;
    if (parallel && close && overlaps) return;
  }
  ++out.count;
}

void LineExtractor::addSegments(const ScanPoints& points, const geometry::Line2& line,
                                const geometry::Vec2& normal, LineSet& out) {
  const int count = n_inliers_;
  if (count == 0) return;
  const geometry::Vec2 dir = offsetAxis(normal);
  const geometry::Vec2* p = points.plane.data();
  const int* members = inliers_.data();
  Ordered* order = order_.data();  // room for every return
  // Returns on a line come in scan order, which runs along it one way or the other (a full
  // circle's seam aside): sort only when they are not already ordered, and split only when
  // some step along the line is wider than a gap can be (both seen in this pass). The sums
  // for the refit are gathered in the same pass: an unsplit line, the usual case, needs no
  // other. Two interleaved sets of sums and widest steps, so that the additions and
  // comparisons do not each wait on the last.
  //
  // The two sets are the two lanes of registers (the same operations, lane by lane): lane 0
  // takes members 0, 2, 4, ..., lane 1 members 1, 3, 5, ...
  const geometry::Vec2 origin = p[members[0]];
  const Lanes o = {origin.x(), origin.y()};
  double previous = dir.dot(origin);
  Lanes up = {0.0, 0.0};    // the largest step to a larger offset
  Lanes down = {0.0, 0.0};  // ... and to a smaller one
  Lanes s_even = {0.0, 0.0};
  Lanes s_odd = {0.0, 0.0};
  Lanes sq_even = {0.0, 0.0};
  Lanes sq_odd = {0.0, 0.0};
  double sxy_even = 0.0;
  double sxy_odd = 0.0;
  int k = 0;
  for (; k + 1 < count; k += 2) {
    const int m0 = members[k];
    const int m1 = members[k + 1];
    const geometry::Vec2& q0 = p[m0];
    const geometry::Vec2& q1 = p[m1];
    const double t0 = dir.dot(q0);
    const double t1 = dir.dot(q1);
    order[k] = {t0, m0};
    order[k + 1] = {t1, m1};
    const Lanes before = {previous, t0};
    const Lanes after = {t0, t1};
    up = lanesMax(up, after - before);
    down = lanesMax(down, before - after);
    previous = t1;
    const Lanes d0 = Lanes{q0.x(), q0.y()} - o;
    const Lanes d1 = Lanes{q1.x(), q1.y()} - o;
    s_even += d0;
    s_odd += d1;
    sq_even += d0 * d0;
    sq_odd += d1 * d1;
    sxy_even += d0[0] * d0[1];
    sxy_odd += d1[0] * d1[1];
  }
  if (k < count) {
    const int m0 = members[k];
    const geometry::Vec2& q0 = p[m0];
    const double t0 = dir.dot(q0);
    order[k] = {t0, m0};
    up[0] = std::max(up[0], t0 - previous);
    down[0] = std::max(down[0], previous - t0);
    const Lanes d0 = Lanes{q0.x(), q0.y()} - o;
    s_even += d0;
    sq_even += d0 * d0;
    sxy_even += d0[0] * d0[1];
  }
  const double widest_up = std::max(up[0], up[1]);
  const double widest_down = std::max(down[0], down[1]);
  // No step down (the differences of finite values are 0 only between equal ones): ascending.
  const bool ascending = !(widest_down > 0.0);
  const bool descending = !(widest_up > 0.0);
  LineMoments moments;
  moments.origin = origin;
  moments.count = count;
  moments.sx = s_even[0] + s_odd[0];
  moments.sy = s_even[1] + s_odd[1];
  moments.sxx = sq_even[0] + sq_odd[0];
  moments.syy = sq_even[1] + sq_odd[1];
  moments.sxy = sxy_even + sxy_odd;
  if ((ascending && widest_up <= search_.min_gap_m) ||
      (descending && widest_down <= search_.min_gap_m)) {
    finishSegment(points, members, count, line.theta, out, &moments, order, dir);
    return;
  }
  if (!ascending) {
    std::reverse(order, order + count);
    if (!descending) {
      std::sort(order, order + count,
                [](const Ordered& a, const Ordered& b) { return a.offset < b.offset; });
    }
  }
  // The pieces between gaps, in order: spans of piece_.
  int* piece = piece_.data();  // room for every return
  Span* spans = spans_.data();  // room for one per return
  int n_piece = 0;
  int n_spans = 0;
  int start = 0;
  for (k = 0; k < count; ++k) {
    if (n_piece > start) {
      const double step = order[k].offset - order[k - 1].offset;
      bool split = false;
      if (step > search_.min_gap_m) {
        // Far apart even for the sparser of the two rays' spacings on this line...
        double spacing = std::numeric_limits<double>::infinity();
        for (const int member : {order[k - 1].member, order[k].member}) {
          const geometry::Vec2 from_sensor = p[member] - points.origin;
          const double range = from_sensor.norm();
          const double cos_incidence =
              range > 1e-9 ? std::abs(normal.dot(from_sensor)) / range : 1.0;
          spacing = std::min(spacing, range * points.angle_increment / std::max(cos_incidence, 0.1));
        }
        split = step > search_.gap_spacings * spacing;
        // ...or the rays between got past the surface.
        split = split || realGap(points, FastLine(line.rho, normal), search_.inlier_band_m,
                                 points.index[static_cast<std::size_t>(order[k - 1].member)],
                                 points.index[static_cast<std::size_t>(order[k].member)]);
      }
      if (split) {
        spans[n_spans++] = {start, n_piece - start};
        start = n_piece;
      }
    }
    piece[n_piece++] = order[k].member;
  }
  spans[n_spans++] = {start, n_piece - start};
  // Often one piece has the support and the others are a stray return or two (where the
  // ground meets the line's extension): its sums are the first pass's less theirs.
  int supported = 0;
  int chosen = -1;
  for (int j = 0; j < n_spans; ++j) {
    if (spans[j].count >= search_.min_support) {
      ++supported;
      chosen = j;
    }
  }
  if (supported == 1) {
    for (int j = 0; j < n_spans; ++j) {
      if (j == chosen) continue;
      for (int m = spans[j].first; m < spans[j].first + spans[j].count; ++m) {
        const geometry::Vec2& q = p[piece[m]];
        const double x = q.x() - origin.x();
        const double y = q.y() - origin.y();
        --moments.count;
        moments.sx -= x;
        moments.sy -= y;
        moments.sxx -= x * x;
        moments.syy -= y * y;
        moments.sxy -= x * y;
      }
    }
    finishSegment(points, piece + spans[chosen].first, spans[chosen].count, line.theta, out,
                  &moments, order + spans[chosen].first, dir);
    return;
  }
  for (int j = 0; j < n_spans; ++j) {
    finishSegment(points, piece + spans[j].first, spans[j].count, line.theta, out);
  }
}

bool LineExtractor::tryLine(const ScanPoints& points, geometry::Line2 line,
                            geometry::Vec2 normal, double first_band, int passes, LineSet& out) {
  // Refits on the returns within a band of the previous line: the seed is only a start.
  double band = first_band;
  for (int r = 0; r < passes; ++r) {
    const LineMoments m = moments(points, line, normal, band);
    const auto fit = m.count >= search_.min_support ? fitLineTls(m, line.theta) : std::nullopt;
    if (!fit) return false;
    line = fit->line;
    normal = fit->normal;
    band = std::max(r == 0 && passes > 2 ? search_.coarse_band_m : search_.inlier_band_m,
                    search_.inlier_band_m);
  }
  // The inliers, and the returns within twice the band: explained once the line is taken, so
  // that no near-duplicate follows.
  if (collect(points, line, normal, search_.inlier_band_m, 2.0 * search_.inlier_band_m) <
      search_.min_support) {
    return false;
  }
  const int before = out.count;
  addSegments(points, line, normal, out);
  if (out.count == before) return false;
  for (int k = 0; k < n_near_; ++k) used_[static_cast<std::size_t>(near_[static_cast<std::size_t>(k)])] = 1;
  // near_ holds unexplained returns only: each is counted once.
  for (const Visit& v : visits_) piece_used_[static_cast<std::size_t>(v.piece)] += v.near;
  return true;
}

void LineExtractor::extract(const ScanPoints& points, LineSet& out) {
  out.count = 0;
  const int n = static_cast<int>(points.plane.size());
  if (n < search_.min_support || search_.max_lines == 0) return;
  if (used_.size() < static_cast<std::size_t>(n)) {
    used_.resize(static_cast<std::size_t>(n));
    voted_.resize(static_cast<std::size_t>(n));
    voter_x_.resize(static_cast<std::size_t>(n));
    voter_y_.resize(static_cast<std::size_t>(n));
    voter_bin_.resize(static_cast<std::size_t>(n));
    voters_.reserve(static_cast<std::size_t>(n));
    seeds_.reserve(static_cast<std::size_t>(n));
    outside_.reserve(static_cast<std::size_t>(n));
    inliers_.resize(static_cast<std::size_t>(n));
    near_.resize(static_cast<std::size_t>(n));
    order_.resize(static_cast<std::size_t>(n));
    piece_.resize(static_cast<std::size_t>(n));
    spans_.resize(static_cast<std::size_t>(n));
    piece_used_.reserve(static_cast<std::size_t>(n));
    visits_.reserve(static_cast<std::size_t>(n));
  }
  std::fill(used_.begin(), used_.begin() + n, std::uint8_t{0});

  // Seeds: the straight pieces of consecutive returns with enough support whose line lies in
  // the θ window (the Hough grid's reach: half a step beyond it), largest first. A piece must
  // be as straight as a surface's noise (a few returns of vegetation that happen to line up
  // within the band scatter across it); one that is not joins the Hough search instead.
  splitter_.split(points);
  const auto& pieces = splitter_.pieces();
  // How many of each piece's returns lines explain: a seed's and the Hough search's
  // unexplained counts then need no pass over the returns.
  piece_used_.assign(pieces.size(), 0);  // within the reserved capacity
  const bool full = search_.window_rad >= geometry::kPi - 1e-9;
  const double reach = search_.window_rad + 0.5 * search_.theta_step_rad;
  constexpr double kSeedRmsFraction = 0.25;
  const double max_rms = kSeedRmsFraction * search_.inlier_band_m;
  seeds_.clear();
  outside_.assign(pieces.size(), 0);  // within the reserved capacity
  // The decisions need the pieces' residuals and which side of the window their normals lie
  // on, not their lines: those come from square roots, and only the seeds that are tried pay
  // for an arctangent, a sine and a cosine. A normal within rounding of the window's edge is
  // decided by the line itself, as before.
  const bool never_outside = full || reach >= geometry::kPi;
  const double cos_reach = std::cos(reach);
  constexpr double kCloseCall = 1e-9;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const ScanPiece& piece = pieces[k];
    if (piece.count() < search_.min_support) continue;
    const CentredMoments c = centredMoments(piece.moments);
    if (!fittable(c)) continue;
    const bool straight = residualRms(c) <= max_rms;
    if (!straight) continue;  // neither a seed nor a straight piece outside the window
    bool outside = false;
    if (!never_outside) {
      const std::optional<double> cosine =
          normalCosine(c, piece.moments.origin, expected_normal_);
      if (cosine && std::abs(*cosine - cos_reach) > kCloseCall) {
        outside = *cosine < cos_reach;
      } else {
        const auto fit = fitLineTls(piece.moments, search_.normal_rad);
        outside = std::abs(wrapTurn(fit->line.theta - search_.normal_rad)) > reach;
      }
    }
    if (outside) {
      outside_[k] = 1;
      continue;
    }
    seeds_.push_back({piece.count(), static_cast<int>(k)});
  }
  std::sort(seeds_.begin(), seeds_.end(), [](const Seed& a, const Seed& b) {
    return a.support != b.support ? a.support > b.support : a.piece < b.piece;
  });
  const int attempts = 3 * search_.max_lines + 2;
  int attempt = 0;
  for (const Seed& seed : seeds_) {
    if (attempt >= attempts || out.count >= search_.max_lines) break;
    // A piece a line found before already explains is no new seed.
    const ScanPiece& piece = pieces[static_cast<std::size_t>(seed.piece)];
    if (piece.count() - piece_used_[static_cast<std::size_t>(seed.piece)] < search_.min_support) {
      continue;
    }
    ++attempt;
    // The piece's TLS line is as good as a Hough seed after its refits (its returns lie within
    // the inlier band of their chord): it collects the inliers directly. A coarser band would
    // only mix in a parallel surface a little behind it.
    const auto fit = fitLineTls(piece.moments, search_.normal_rad);  // fittable: a seed
    tryLine(points, fit->line, fit->normal, search_.inlier_band_m,
            std::max(search_.refinements - 3, 0), out);
  }

  // The Hough search for what the pieces could not seed: a surface whose returns clutter or
  // dropouts broke into pieces too small to count. Its voters are the unexplained returns of
  // every piece but the straight ones outside the window (each is a line of its own there).
  if (out.count >= search_.max_lines) return;
  int unexplained = 0;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    unexplained += outside_[k] != 0U ? 0 : pieces[k].count() - piece_used_[k];
  }
  if (unexplained < search_.min_support) return;  // usually: the pieces' lines explain nearly all
  voters_.resize(static_cast<std::size_t>(n));  // within the reserved capacity
  int* voter = voters_.data();
  const std::uint8_t* used = used_.data();
  int n_voters = 0;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (outside_[k] != 0U) continue;
    for (int i = pieces[k].first; i <= pieces[k].last; ++i) {
      voter[n_voters] = i;  // branchless: written, counted when unexplained
      n_voters += used[i] == 0U ? 1 : 0;
    }
  }
  voters_.resize(static_cast<std::size_t>(n_voters));
  if (static_cast<int>(voters_.size()) >= search_.min_support) houghSearch(points, out);
}

void LineExtractor::houghSearch(const ScanPoints& points, LineSet& out) {
  const int n = static_cast<int>(points.plane.size());
  std::fill(voted_.begin(), voted_.begin() + n, std::uint8_t{0});
  // The accumulator is all zeros here (cleared when the last search ended).
  // Many voters vote with a subsample (the refit uses every return, so accuracy holds), which
  // also keeps the 16-bit cells far from overflow.
  const int n_voters = static_cast<int>(voters_.size());
  const int stride = std::max(1, (n_voters + kMaxVoters - 1) / kMaxVoters);
  int voters = 0;
  for (int v = 0; v < n_voters; v += stride, ++voters) {
    const auto i = static_cast<std::size_t>(voters_[static_cast<std::size_t>(v)]);
    voted_[i] = 1;
    voter_x_[static_cast<std::size_t>(voters)] = static_cast<float>(points.plane[i].x());
    voter_y_[static_cast<std::size_t>(voters)] = static_cast<float>(points.plane[i].y());
  }
  // Few voters touch few cells: then the peaks are looked for, and the accumulator cleared,
  // only where they voted (the leftovers of a scan the pieces explained are often a handful of
  // returns), instead of over every cell. Both ways find the same candidates.
  const std::size_t rows = static_cast<std::size_t>(n_theta_);
  const std::size_t row = static_cast<std::size_t>(row_);
  const std::size_t bins = static_cast<std::size_t>(n_rho_);
  const bool sparse = 4 * static_cast<std::size_t>(voters) * rows < acc_.size();
  voteAll(voters, 1, sparse, !sparse);
  const std::size_t n_touched = sparse ? static_cast<std::size_t>(voters) * rows : 0;
  const int min_votes = std::max(3, search_.min_support / stride);
  std::int16_t* a = acc_.data();
  for (std::size_t k = 0; k < rows; ++k) a[k * row + bins] = 0;

  // Peaks are scored over two neighbouring ρ bins: a surface whose ρ falls on a bin boundary
  // splits its votes, and would otherwise lose to a worse line through clutter. Only local
  // maxima are candidates (a cell beside a higher one would only ever yield a near-duplicate);
  // each round takes the candidate with the highest current score (scores fall as lines
  // explain their returns).
  std::size_t n_candidates = 0;
  Candidate* candidates = candidates_.data();
  auto pair = [&](std::size_t i) { return a[i] + a[i + 1]; };  // the dump cell is 0
  const auto threshold = static_cast<std::int16_t>(min_votes);
  if (sparse) {
    // A pair sum over the threshold needs a vote in the cell or the next one: the candidates
    // are among the touched cells and their left neighbours. Out-of-grid neighbours count 0,
    // as the dense pass's zero frame does; each cell is looked at once (a generation mark).
    if (++mark_generation_ == 0) {  // wrapped: no cell may keep an old mark that matches
      std::fill(cell_mark_.begin(), cell_mark_.end(), std::uint16_t{0});
      mark_generation_ = 1;
    }
    auto sumAt = [&](std::size_t k, std::size_t j) {
      return k < rows && j < bins ? pair(k * row + j) : 0;
    };
    // touched_ lists each row's cells in turn, `voters` a row (n_touched in all): the row and
    // the bin follow without dividing.
    const auto per_row = static_cast<std::size_t>(voters);
    for (std::size_t k = 0, t = 0; k < rows; ++k) {
      const std::size_t base = k * row;
      for (std::size_t e = 0; e < per_row; ++e, ++t) {
        const std::size_t j0 = touched_[t] - base;
        if (j0 >= bins) continue;  // the dump cell
        for (std::size_t j = j0 == 0 ? 0 : j0 - 1; j <= j0; ++j) {
          const std::size_t c = base + j;
          if (cell_mark_[c] == mark_generation_) continue;
          cell_mark_[c] = mark_generation_;
          const int v = pair(c);
          if (v >= threshold && v >= sumAt(k, j + 1) && (j == 0 || v >= sumAt(k, j - 1)) &&
              v >= sumAt(k - 1, j) && v >= sumAt(k + 1, j)) {
            candidates[n_candidates++] = {static_cast<std::int16_t>(v), static_cast<std::uint32_t>(c)};
          }
        }
      }
    }
  } else {
    // Sums of neighbouring pairs, row by row, framed by a zero row above and below and a zero
    // in each row's dump position; then the local maxima over the threshold as a mask
    // (branchless, vectorised); only the few set cells are visited. A pair sum can be nonzero
    // only from the cell before a row's first voted bin to its last (row_span_): only that
    // span is summed and searched, the sums elsewhere are kept zero (cleared after the
    // search), and the candidates come out in the same order as from whole rows.
    std::int16_t* sums = pair_sums_.data() + row;  // row k of the sums starts at sums + k * row
    auto span = [&](std::size_t k, std::size_t& j0, std::size_t& j1) {
      const RowSpan& r = row_span_[k];
      if (r.lo > r.hi) return false;  // no vote in the row's bins
      j0 = r.lo == 0 ? 0 : static_cast<std::size_t>(r.lo) - 1;
      j1 = r.hi;  // inclusive
      return true;
    };
    for (std::size_t k = 0; k < rows; ++k) {
      std::size_t j0 = 0, j1 = 0;
      if (!span(k, j0, j1)) continue;
      const std::int16_t* r = a + k * row;
      std::int16_t* sr = sums + k * row;
      for (std::size_t j = j0; j <= j1; ++j) sr[j] = static_cast<std::int16_t>(r[j] + r[j + 1]);
    }
    std::uint8_t* mask = peak_mask_.data();
    for (std::size_t k = 0; k < rows; ++k) {
      std::size_t j0 = 0, j1 = 0;
      if (!span(k, j0, j1)) continue;
      const std::int16_t* sr = sums + k * row;
      const std::int16_t* up = sr - row;
      const std::int16_t* down = sr + row;
      std::size_t j = j0;
      if (j == 0) {
        mask[0] = static_cast<std::uint8_t>(sr[0] >= threshold && sr[0] >= sr[1] &&
                                            sr[0] >= up[0] && sr[0] >= down[0]);
        j = 1;
      }
      for (; j <= j1; ++j) {
        const std::int16_t v = sr[j];
        mask[j] = static_cast<std::uint8_t>((v >= threshold) & (v >= sr[j - 1]) & (v >= sr[j + 1]) &
                                            (v >= up[j]) & (v >= down[j]));
      }
      for (j = j0; j <= j1; j += 8) {
        const std::size_t end = std::min(j1 + 1, j + 8);
        std::uint64_t word = 0;
        std::memcpy(&word, mask + j, end - j);
        if (word == 0) continue;
        for (std::size_t b = j; b < end; ++b) {
          if (mask[b] != 0U) {
            candidates[n_candidates++] = {sr[b], static_cast<std::uint32_t>(k * row + b)};
          }
        }
      }
    }
  }
  auto suppress = [&](std::size_t peak) {
    const int k0 = static_cast<int>(peak / row);
    const int j0 = static_cast<int>(peak % row);
    for (int k = std::max(0, k0 - 1); k <= std::min(n_theta_ - 1, k0 + 1); ++k) {
      for (int j = std::max(0, j0 - 1); j <= std::min(n_rho_ - 1, j0 + 2); ++j) {
        a[static_cast<std::size_t>(k) * row + static_cast<std::size_t>(j)] = 0;
      }
    }
  };

  const int attempts = 3 * search_.max_lines + 2;
  int attempt = 0;
  while (attempt < attempts && out.count < search_.max_lines) {
    // The strongest candidate now; the ones whose score fell below the threshold go.
    std::size_t best = n_candidates;
    int current = min_votes - 1;
    for (std::size_t c = 0; c < n_candidates;) {
      const int score = pair(candidates[c].index);
      if (score < min_votes) {
        candidates[c] = candidates[--n_candidates];
        continue;
      }
      if (score > current || (score == current && candidates[c].index < candidates[best].index)) {
        current = score;
        best = c;
      }
      ++c;
    }
    if (best >= n_candidates) break;
    const std::size_t peak = candidates[best].index;
    candidates[best] = candidates[--n_candidates];
    ++attempt;
    const int k = static_cast<int>(peak / row);
    const int j = static_cast<int>(peak % row);
    const double theta = theta_lo_ + k * search_.theta_step_rad;
    geometry::Line2 line{(j + 1.0) * search_.rho_step_m, theta};

    // The grid only seeds the line: refits on the returns within a band of it.
    if (!tryLine(points, line, line.normal(), search_.coarse_band_m + 0.5 * search_.rho_step_m,
                 std::max(search_.refinements, 1), out)) {
      // Too few returns, or no piece long enough: this peak and its neighbours are clutter;
      // leave their returns to other lines.
      suppress(peak);
      continue;
    }
    // The returns it explains leave the accumulator, so no near-duplicate follows.
    int unvoters = 0;
    for (int e = 0; e < n_near_; ++e) {
      const int member = near_[static_cast<std::size_t>(e)];
      if (voted_[static_cast<std::size_t>(member)] == 0U) continue;
      voter_x_[static_cast<std::size_t>(unvoters)] = static_cast<float>(points.plane[static_cast<std::size_t>(member)].x());
      voter_y_[static_cast<std::size_t>(unvoters)] = static_cast<float>(points.plane[static_cast<std::size_t>(member)].y());
      ++unvoters;
    }
    voteAll(unvoters, -1, false, false);
    for (std::size_t kk = 0; kk < rows; ++kk) a[kk * row + bins] = 0;
    if (pair(peak) >= current) suppress(peak);  // progress whatever the band
  }
  // All zeros again for the next search: only the cells the voters touched can be nonzero
  // (and, dense, the sums of the rows' spans).
  if (sparse) {
    for (std::size_t t = 0; t < n_touched; ++t) a[touched_[t]] = 0;
  } else {
    std::int16_t* sums = pair_sums_.data() + row;
    for (std::size_t k = 0; k < rows; ++k) {
      a[k * row + bins] = 0;  // the dump cell
      const RowSpan& r = row_span_[k];
      if (r.lo > r.hi) continue;
      const std::size_t j0 = r.lo == 0 ? 0 : static_cast<std::size_t>(r.lo) - 1;
      std::fill(a + k * row + r.lo, a + k * row + r.hi + 1, std::int16_t{0});
      std::fill(sums + k * row + j0, sums + k * row + r.hi + 1, std::int16_t{0});
    }
  }
}

}  // namespace bi::perception
