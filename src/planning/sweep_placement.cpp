#include "planning/sweep_placement.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>

#include "geometry/distance.hpp"

namespace bi::planning {
namespace {

using bridge::Surface;
using bridge::SurfaceKind;
using geometry::Vec3;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A GR/GL routine holds its altitude from the top edge it sees above it in the vertical scan:
// a sweep is never raised nearer the edge than this (nor than the description put it).
constexpr double kMinBelowTop_m = 0.5;
// A moved girder sweep still looks at its face: the point of the web square to the drone stays
// this far above the web's bottom edge.
constexpr double kFaceMargin_m = 0.25;
// A moved girder sweep's horizontal scan plane stays this far above the web's bottom edge, so the
// web is still in it with the drone tilted a few degrees at the standoff (5 deg at 6 m: 0.5 m).
constexpr double kScanAboveBottom_m = 1.0;
// Where the description's own sweep is nearer the bottom edge than that, a moved one may sink
// only this much below it (moving 1 m out from a 15 deg web lowers a sweep 0.26 m).
constexpr double kScanDrop_m = 0.3;
// Shorter than this, what is left of a sweep images nothing worth a leg.
constexpr double kMinSweep_m = 1.0;
// Clearance sampling: distance is 1-Lipschitz along a sweep, so after a sample that clears the
// limit by d (or misses it by d) the next may be d on without a change between them unseen;
// never nearer than this. A sweep is parametrised by its run along x (or up a column), and the
// path's own length is at most 1/kStepOverRun as long as that run for slopes to 75 %.
constexpr double kMinSampleStep_m = 0.25;
constexpr double kStepOverRun = 0.8;
// A sweep that keeps its clearance to within rounding keeps it: a column foot the description
// puts exactly 3 m above flat ground is clear of it.
constexpr double kClearanceTolerance_m = 1e-6;
// Where a moved girder sweep is checked against its face (the web's edges, the camera's view).
constexpr double kStation_m = 2.0;
// Failing stations remembered across candidates: the next candidate is tried there first.
constexpr std::size_t kHotStations = 4;

std::string point(const Vec3& p) { return fmt::format("({:.1f}, {:.1f}, {:.1f})", p.x(), p.y(), p.z()); }

// The polygon's boundary at station x, highest (top) or lowest point of its edges there. The
// edges are indexed by the intervals between the vertices' stations, so a lookup visits the
// two to four edges over x, not all of them; the answer is the one every edge would give.
class PolygonEdges {
 public:
  explicit PolygonEdges(const geometry::Polygon3& polygon) : polygon_(polygon) {
    const auto& v = polygon.vertices;
    for (const auto& p : v) xs_.push_back(p.x());
    std::sort(xs_.begin(), xs_.end());
    xs_.erase(std::unique(xs_.begin(), xs_.end()), xs_.end());
    const std::size_t intervals = xs_.size() >= 2 ? xs_.size() - 1 : 1;
    edges_.resize(intervals);
    for (std::size_t k = 0; k < intervals; ++k) {
      const double from = xs_.empty() ? 0.0 : xs_[k] - 2e-9;
      const double to = xs_.size() >= 2 ? xs_[k + 1] + 2e-9 : from + 4e-9;
      for (std::size_t i = 0; i < v.size(); ++i) {
        const Vec3& a = v[i];
        const Vec3& b = v[(i + 1) % v.size()];
        const double lo = std::min(a.x(), b.x()), hi = std::max(a.x(), b.x());
        if (xs_.size() < 2 || (hi >= from && lo <= to)) edges_[k].push_back(i);
      }
    }
  }

  std::optional<Vec3> at(double x, bool top) const {
    if (xs_.empty()) return std::nullopt;
    std::size_t k = 0;
    if (xs_.size() >= 2) {
      const auto it = std::upper_bound(xs_.begin(), xs_.end(), x);
      const auto index = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - xs_.begin() - 1));
      k = std::min(index, xs_.size() - 2);
    }
    std::optional<Vec3> best;
    const auto& v = polygon_.vertices;
    for (const std::size_t i : edges_[k]) {
      const Vec3& a = v[i];
      const Vec3& b = v[(i + 1) % v.size()];
      const double lo = std::min(a.x(), b.x()), hi = std::max(a.x(), b.x());
      if (x < lo - 1e-9 || x > hi + 1e-9) continue;
      const double t = hi - lo < 1e-12 ? ((a.z() > b.z()) == top ? 0.0 : 1.0) : (x - a.x()) / (b.x() - a.x());
      const Vec3 p = a + std::clamp(t, 0.0, 1.0) * (b - a);
      if (!best || (top ? p.z() > best->z() : p.z() < best->z())) best = p;
    }
    return best;
  }

 private:
  const geometry::Polygon3& polygon_;
  std::vector<double> xs_;                       // the vertices' stations, sorted, distinct
  std::vector<std::vector<std::size_t>> edges_;  // per interval between them: edges over it
};

// A way of flying a surface's sweep: out along its normal (in, when negative), and up along a
// girder web.
struct Move {
  double out_m = 0.0;
  double up_m = 0.0;
};

// How a moved girder sweep sees its web.
enum class View {
  OnFace,  // the routine's own: the web square to the drone, the horizontal scan on the web
  Camera,  // off the face: the camera looks (up) at the whole web within its limits
};

// The flown sweep of one surface as a curve over its length s in [0, length()].
class SweepCurve {
 public:
  SweepCurve(const Surface& surface, const SweepRules& rules)
      : surface_(surface), edges_(surface.polygon), rules_(rules) {
    const Vec3& a = surface.nodes[0].position;
    const Vec3& b = surface.nodes[1].position;
    along_x_ = surface.kind != SurfaceKind::Column;
    length_ = along_x_ ? std::abs(b.x() - a.x()) : (b - a).norm();
    x_min_ = kInfinity;
    x_max_ = -kInfinity;
    for (const auto& v : surface.polygon.vertices) {
      x_min_ = std::min(x_min_, v.x());
      x_max_ = std::max(x_max_, v.x());
    }
    if (surface.kind == SurfaceKind::Girder) {
      const Vec3& n = surface.outward_normal;
      up_ = n.cross(Vec3::UnitX());
      if (up_.z() < 0.0) up_ = -up_;
      up_.normalize();
      // The node sits off the top edge along the web's normal, which leans along x on a grade:
      // its station may lie a few centimetres past the polygon's end.
      if (const auto edge = edges_.at(std::clamp(a.x(), x_min_, x_max_), true)) {
        offset_ = a - *edge;
      }
      // The stations where a moved sweep is checked against its face, with the nominal sweep
      // there (the moves are offsets from it).
      for (double s = 0.0;; s = std::min(length_, s + kStation_m)) {
        stations_.push_back({s, at(s, Move{})});
        if (s >= length_) break;
      }
    }
  }

  double length() const { return length_; }
  const Surface& surface() const { return surface_; }
  bool girder() const { return surface_.kind == SurfaceKind::Girder && surface_.sweep_below_top_m; }

  Vec3 at(double s, const Move& move) const {
    const Vec3& a = surface_.nodes[0].position;
    const Vec3& b = surface_.nodes[1].position;
    const double t = length_ > 0.0 ? std::clamp(s / length_, 0.0, 1.0) : 0.0;
    switch (surface_.kind) {
      case SurfaceKind::Column: return a + t * (b - a) + move.out_m * surface_.outward_normal;
      case SurfaceKind::Girder: {
        const double x = a.x() + t * (b.x() - a.x());
        const auto edge = edges_.at(std::clamp(x - offset_.x(), x_min_, x_max_), true);
        const Vec3 nominal = edge ? Vec3(*edge + offset_) : Vec3(a + t * (b - a));
        return nominal + move.out_m * surface_.outward_normal + move.up_m * up_;
      }
      case SurfaceKind::Bottom:
      case SurfaceKind::Top: {
        const double x = a.x() + t * (b.x() - a.x());
        const auto z = [&](double at_x) {
          const auto edge = edges_.at(at_x, true);
          return edge ? edge->z() : a.z();
        };
        // The routine follows the slab itself: standoff along its local normal, its slope taken
        // over a metre inside the polygon.
        constexpr double kSlope_m = 0.5;
        const double before = std::max(x - kSlope_m, x_min_), after = std::min(x + kSlope_m, x_max_);
        const double slope = after > before ? (z(after) - z(before)) / (after - before) : 0.0;
        Vec3 normal = Vec3(-slope, 0.0, 1.0).normalized();
        if (surface_.outward_normal.z() < 0.0) normal = -normal;
        return Vec3(x, a.y(), z(x)) + (surface_.standoff_m + move.out_m) * normal;
      }
    }
    return a;
  }

  // How the drone sees its girder face from a sweep moved this way, if it does all along the
  // sweep. OnFace: at every station the routine follows the face itself — the point of the web
  // square to the drone stays on the web (the camera looks at it), and the horizontal LiDAR's
  // plane, at the drone's own height, still cuts the web clear of its bottom edge, or little
  // nearer to it than the description's sweep did (a leaning web's normal points down, so the
  // foot lies above the drone; where a haunched girder is shallow the bottom edge rises); the
  // sweep is no nearer than the description's standoff. Camera: at every station either that,
  // or the camera images the whole depth of the web there within its limits (seesWebAt), so a
  // sweep may follow a haunched web's deep part on its face and pass under its shallow part.
  std::optional<View> viewOf(const Move& move) const {
    if (surface_.kind != SurfaceKind::Girder || (move.up_m == 0.0 && move.out_m == 0.0)) {
      return View::OnFace;
    }
    if (!surface_.sweep_below_top_m) return std::nullopt;
    const bool routine_may = move.out_m >= 0.0 &&
                             belowTop(move) >= std::min(kMinBelowTop_m, *surface_.sweep_below_top_m);
    const Vec3 shift = move.out_m * surface_.outward_normal + move.up_m * up_;
    bool on_face = routine_may;
    for (const Station& station : stations_) {
      const Vec3 p = station.nominal + shift;
      // A normal leaning along x (a grade) puts the sweep's ends a hair past the polygon's.
      const double x = std::clamp(p.x(), x_min_, x_max_);
      const auto bottom = edges_.at(x, false);
      const auto top = edges_.at(x, true);
      if (!bottom || !top) return std::nullopt;
      if (routine_may && onFaceAt(station, p, move, *bottom, *top)) continue;
      on_face = false;
      if (!seesWebAt(p, *bottom, *top)) return std::nullopt;
    }
    return on_face ? View::OnFace : View::Camera;
  }

  // The altitude under the top edge the routine holds: a leaning web's normal points down, so
  // moving out lowers the sweep too.
  double belowTop(const Move& move) const {
    return surface_.sweep_below_top_m.value_or(0.0) - move.up_m * up_.z() -
           move.out_m * surface_.outward_normal.z();
  }

 private:
  struct Station {
    double s = 0.0;
    Vec3 nominal = Vec3::Zero();
  };

  bool onFaceAt(const Station& station, const Vec3& p, const Move& move, const Vec3& bottom,
                const Vec3& top) const {
    const Vec3 foot = p - (surface_.standoff_m + move.out_m) * surface_.outward_normal;
    if (foot.z() < bottom.z() + kFaceMargin_m || foot.z() > top.z()) return false;
    const double nominal_above = station.nominal.z() - bottom.z();
    return p.z() - bottom.z() >= std::min(kScanAboveBottom_m, nominal_above - kScanDrop_m);
  }

  // Whether the camera at p images the whole depth of the web's section there (its top and
  // bottom edges are the farthest points of it) within its limits: no more oblique than the
  // incidence limit and no coarser than the resolution limit (looking at a point at range r
  // and incidence i, a pixel spans r / cos(i) times what it spans at 1 m square on, so
  // r / cos(i) <= max_standoff_m). The drone stays in front of the web and no higher than its
  // top edge (the overhang would hide it).
  bool seesWebAt(const Vec3& p, const Vec3& bottom, const Vec3& top) const {
    const Vec3& n = surface_.outward_normal;
    if (p.z() > top.z()) return false;
    const double cos_limit = std::cos(rules_.max_incidence_rad);
    for (const Vec3& q : {bottom, top}) {
      const Vec3 view = q - p;
      const double depth = -view.dot(n);  // the drone's distance in front of the web's plane
      const double range2 = view.squaredNorm();
      if (!(depth > 0.0)) return false;
      if (depth < cos_limit * std::sqrt(range2)) return false;
      if (range2 > rules_.max_standoff_m * depth) return false;
    }
    return true;
  }
  const Surface& surface_;
  PolygonEdges edges_;
  const SweepRules& rules_;
  bool along_x_ = true;
  double length_ = 0.0;
  Vec3 up_ = Vec3::UnitZ();
  Vec3 offset_ = Vec3::Zero();
  double x_min_ = 0.0, x_max_ = 0.0;  // the polygon's extent along the bridge
  std::vector<Station> stations_;     // girders: where a move is checked against the face
};

// The sweep's clearance along its length: the longest stretch that keeps the limit, and the
// least distance met on it.
struct ClearRun {
  double from_m = 0.0;
  double to_m = 0.0;
  double least_m = kInfinity;
  Vec3 closest = Vec3::Zero();
  double nominal_least_m = kInfinity;  // over the whole length
  Vec3 nominal_closest = Vec3::Zero();
  std::vector<double> failed;          // where samples missed the limit
  double length() const { return to_m - from_m; }
};

ClearRun clearRun(const SweepCurve& curve, const Move& move, const StructureView& view,
                  double limit) {
  ClearRun best;
  best.from_m = best.to_m = 0.0;
  best.least_m = -kInfinity;
  double run_from = -1.0, run_least = kInfinity;
  Vec3 run_closest = Vec3::Zero();
  const double length = curve.length();
  auto close = [&](double end) {
    if (run_from >= 0.0 && end - run_from > best.length()) {
      best.from_m = run_from;
      best.to_m = end;
      best.least_m = run_least;
      best.closest = run_closest;
    }
    run_from = -1.0;
    run_least = kInfinity;
  };
  double previous = 0.0;
  for (double s = 0.0;;) {
    const Vec3 p = curve.at(s, move);
    const double here = view.clearance(p);
    if (here < best.nominal_least_m) {
      best.nominal_least_m = here;
      best.nominal_closest = p;
    }
    if (here >= limit - kClearanceTolerance_m) {
      if (run_from < 0.0) run_from = s;
      if (here < run_least) {
        run_least = here;
        run_closest = p;
      }
    } else {
      best.failed.push_back(s);
      close(s > 0.0 ? previous : 0.0);
    }
    if (s >= length) break;
    previous = s;
    s = std::min(length, s + std::max(kMinSampleStep_m, kStepOverRun * std::abs(here - limit)));
  }
  close(length);
  return best;
}

// Whether the whole sweep keeps the limit, sampled as clearRun samples it; the stations where
// earlier candidates failed are tried first (a candidate next to one that failed under an
// overhang or over a seat mostly fails there too), and the first failure ends the check.
// The stations where candidates failed last, most recent first.
struct HotStations {
  std::array<double, kHotStations> s{};
  std::size_t count = 0;
  void remember(double at) {
    std::size_t i = 0;
    while (i < count && s[i] != at) ++i;
    if (i == count) i = std::min(count++, kHotStations - 1);
    for (; i > 0; --i) s[i] = s[i - 1];
    s[0] = at;
  }
};

bool wholeClear(const SweepCurve& curve, const Move& move, const StructureView& view,
                double limit, HotStations& hot) {
  const auto fails = [&](double s) {
    return view.clearanceWithin(curve.at(s, move), limit) < limit - kClearanceTolerance_m;
  };
  for (std::size_t i = 0; i < hot.count; ++i) {
    const double s = hot.s[i];
    if (fails(s)) {
      hot.remember(s);
      return false;
    }
  }
  const auto remember = [&](double s) { hot.remember(s); };
  const double length = curve.length();
  for (double s = 0.0;;) {
    const double here = view.clearance(curve.at(s, move));
    if (here < limit - kClearanceTolerance_m) {
      remember(s);
      return false;
    }
    if (s >= length) break;
    s = std::min(length, s + std::max(kMinSampleStep_m, kStepOverRun * std::abs(here - limit)));
  }
  return true;
}

// The solid part nearest to p, named for the message (planning keeps the mesh's part names).
std::string nearestPartName(const bridge::Solids& solids, const Vec3& p) {
  double best = kInfinity;
  std::size_t part = 0;
  const auto& mesh = solids.mesh;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    const double d = geometry::distanceToTriangle(p, mesh.vertices[t.a], mesh.vertices[t.b],
                                                  mesh.vertices[t.c]);
    if (d < best) {
      best = d;
      part = mesh.tags[i];
    }
  }
  return part < solids.parts.size() ? solids.parts[part].name : std::string("the structure");
}

struct Candidate {
  Move move;
  View view = View::OnFace;
};

// Moves to try, nearest first within each view: the routine's own (farther out up to the
// resolution limit and, on a girder face, up or down the web while the drone still follows the
// face) first, then, on a girder face, those from which the camera sees the web where the drone
// does not follow the face (off it below its bottom edge, or nearer than the description's
// standoff), which the routine flies holding the leg's altitude and standoff while its
// horizontal scan misses the web there.
std::vector<Candidate> candidateMoves(const SweepCurve& curve, const SweepRules& rules) {
  const Surface& surface = curve.surface();
  std::vector<Candidate> on_face, camera;
  const double max_out = std::max(0.0, rules.max_standoff_m - surface.standoff_m);
  const bool girder = curve.girder();
  // A web is at most a few metres deep: its whole height is within reach of the grid.
  const double max_up = girder ? 20.0 : 0.0;
  // Off the face the drone may come nearer the web than the description's standoff, but the
  // clearance still holds it off the web itself.
  const double min_out = girder ? std::min(0.0, rules.clearance_m - surface.standoff_m) : 0.0;
  const int first = static_cast<int>(std::ceil(min_out / rules.step_m - 1e-9));
  const int last = static_cast<int>(std::floor(max_out / rules.step_m + 1e-9));
  const int ups = static_cast<int>(std::floor(max_up / rules.step_m + 1e-9));
  for (int o = first; o <= last; ++o) {
    const double out = o * rules.step_m;
    for (int u = 0; u <= ups; ++u) {
      for (const double sign : {-1.0, 1.0}) {
        if (u == 0 && sign > 0.0) continue;
        const Move move{out, sign * u * rules.step_m};
        const auto view = curve.viewOf(move);
        if (!view) continue;
        (*view == View::OnFace ? on_face : camera).push_back({move, *view});
      }
    }
  }
  // Nearest first: moving the camera off its designed standoff and altitude by the least.
  const auto nearer = [](const Candidate& a, const Candidate& b) {
    return std::hypot(a.move.out_m, a.move.up_m) < std::hypot(b.move.out_m, b.move.up_m);
  };
  std::stable_sort(on_face.begin(), on_face.end(), nearer);
  std::stable_sort(camera.begin(), camera.end(), nearer);
  on_face.insert(on_face.end(), camera.begin(), camera.end());
  return on_face;
}

std::string describeMove(const SweepCurve& curve, const Candidate& candidate,
                         double nominal_standoff) {
  const Move& move = candidate.move;
  std::string what;
  if (move.up_m != 0.0) {
    what = fmt::format("{:.2f} m {} on its face ({:.2f} m below the top edge)", std::abs(move.up_m),
                       move.up_m < 0.0 ? "lower" : "higher", curve.belowTop(move));
  }
  if (move.out_m != 0.0) {
    if (!what.empty()) what += " and ";
    what += fmt::format("{:.2f} m {} ({:.2f} m from the surface instead of {:.2f} m)",
                        std::abs(move.out_m), move.out_m > 0.0 ? "out" : "in",
                        nominal_standoff + move.out_m, nominal_standoff);
  }
  if (candidate.view == View::Camera) {
    what += ", off the face where the horizontal scan no longer cuts the web (the camera looks "
            "up at all of it there)";
  }
  return what;
}

// The longest clear part over the candidates (the first of equals), skipping a candidate that
// fails at stations other candidates failed at, spaced closer than the best part so far: no
// part between them can be longer.
struct Longest {
  Candidate candidate;
  ClearRun run;
  bool found = false;
};

Longest longestClearPart(const SweepCurve& curve, const std::vector<Candidate>& candidates,
                         const StructureView& view, double limit) {
  Longest best;
  best.run.from_m = best.run.to_m = 0.0;
  std::vector<double> failures;  // stations where some candidate failed, sorted
  const double length = curve.length();
  for (const Candidate& candidate : candidates) {
    if (best.found && !failures.empty()) {
      double last = 0.0, widest = 0.0;
      bool any = false;
      for (const double s : failures) {
        if (view.clearanceWithin(curve.at(s, candidate.move), limit) >= limit - kClearanceTolerance_m) continue;
        widest = std::max(widest, s - last);
        last = s;
        any = true;
      }
      widest = std::max(widest, length - last);
      if (any && widest <= best.run.length() + 1e-6) continue;
    }
    ClearRun run = clearRun(curve, candidate.move, view, limit);
    for (const double s : run.failed) {
      const auto at = std::lower_bound(failures.begin(), failures.end(), s);
      // Stations a metre apart are enough to rule out parts longer than that.
      const bool near = (at != failures.end() && *at - s < 1.0) ||
                        (at != failures.begin() && s - *(at - 1) < 1.0);
      if (!near) failures.insert(at, s);
    }
    if (run.length() > best.run.length() + 1e-6 && run.least_m >= limit - kClearanceTolerance_m) {
      best.candidate = candidate;
      best.run = std::move(run);
      best.found = true;
    }
  }
  return best;
}

}  // namespace

double resolutionLimitedStandoff(double width_px, double horizontal_fov_rad, double max_gsd_m) {
  return max_gsd_m * width_px / (2.0 * std::tan(0.5 * horizontal_fov_rad));
}

PlacedSweeps placeSweeps(const bridge::Surfaces& surfaces, const StructureView& view,
                         const SweepRules& rules, const bridge::Solids* solids) {
  const auto started = std::chrono::steady_clock::now();
  PlacedSweeps out;
  out.surfaces.from_model = surfaces.from_model;
  for (const Surface& surface : surfaces.surfaces) {
    if (!surface.nodes[0].position.allFinite() || !surface.nodes[1].position.allFinite()) {
      // Not a sweep anyone can fly: kept as it is for the planner's checks to name.
      SweepPlacement unknown;
      unknown.standoff_m = surface.standoff_m;
      unknown.clearance_m = kInfinity;
      out.surfaces.surfaces.push_back(surface);
      out.placements.push_back(unknown);
      continue;
    }
    SweepCurve curve(surface, rules);
    SweepPlacement placement;
    placement.standoff_m = surface.standoff_m;
    placement.below_top_m = surface.sweep_below_top_m;
    const double limit = rules.clearance_m;
    const ClearRun nominal = clearRun(curve, Move{}, view, limit > 0.0 ? limit : 0.0);
    placement.clearance_m = nominal.nominal_least_m;
    if (std::isfinite(nominal.nominal_least_m)) placement.closest = nominal.nominal_closest;
    if (!(limit > 0.0) || !std::isfinite(nominal.nominal_least_m) ||
        nominal.nominal_least_m >= limit - kClearanceTolerance_m) {
      out.surfaces.surfaces.push_back(surface);
      out.placements.push_back(placement);
      continue;
    }
    const std::string near_what = solids ? nearestPartName(*solids, nominal.nominal_closest)
                                         : std::string("the structure");
    const std::string why = fmt::format("the nominal sweep passes {:.2f} m from {} at {}",
                                        nominal.nominal_least_m, near_what,
                                        point(nominal.nominal_closest));
    // The nearest move that keeps the whole sweep clear, the routine's own placements before
    // the camera's; failing that, the one that keeps the longest part of it.
    const std::vector<Candidate> candidates = candidateMoves(curve, rules);
    Candidate best;
    ClearRun best_run;
    bool whole = false;
    HotStations hot;
    for (const Candidate& candidate : candidates) {
      if (!wholeClear(curve, candidate.move, view, limit, hot)) continue;
      best = candidate;
      best_run = clearRun(curve, candidate.move, view, limit);
      whole = true;
      break;
    }
    if (!whole) {
      const Longest longest = longestClearPart(curve, candidates, view, limit);
      if (longest.found) {
        best = longest.candidate;
        best_run = longest.run;
      }
    }
    if (best_run.length() < std::min(kMinSweep_m, curve.length()) ||
        best_run.least_m < limit - kClearanceTolerance_m) {
      out.refused.push_back(
          {surface.id,
           why + fmt::format(", and no sweep up to {:.2f} m from it (the camera's resolution "
                             "limit){} keeps {:.2f} m from every solid",
                             std::max(rules.max_standoff_m, surface.standoff_m),
                             curve.girder() ? fmt::format(", at any height on its face or off it "
                                                          "below (looking at the whole web no "
                                                          "more than {:.0f} deg off square),",
                                                          geometry::radToDeg(rules.max_incidence_rad))
                                            : std::string(),
                             limit)});
      continue;
    }
    Surface placed = surface;
    placed.standoff_m = surface.standoff_m + best.move.out_m;
    if (surface.sweep_below_top_m) placed.sweep_below_top_m = curve.belowTop(best.move);
    placed.nodes[0].position = curve.at(best_run.from_m, best.move);
    placed.nodes[1].position = curve.at(best_run.to_m, best.move);
    placement.standoff_m = placed.standoff_m;
    placement.below_top_m = placed.sweep_below_top_m;
    placement.not_flown_m = curve.length() - best_run.length();
    placement.clearance_m = best_run.least_m;
    placement.closest = best_run.closest;
    placement.off_face = best.view == View::Camera;
    std::string how = describeMove(curve, best, surface.standoff_m);
    if (!whole) {
      if (!how.empty()) how += ", and ";
      const double start = best_run.from_m, end = curve.length() - best_run.to_m;
      std::string ends;
      if (start >= 0.05) ends = fmt::format("{:.1f} m at its start", start);
      if (end >= 0.05) ends += fmt::format("{}{:.1f} m at its end", ends.empty() ? "" : " and ", end);
      how += "shortened (" + (ends.empty() ? std::string("a few centimetres") : ends) + " not flown)";
    }
    placement.adjusted_because = why + ": flown " + how;
    out.surfaces.surfaces.push_back(std::move(placed));
    out.placements.push_back(std::move(placement));
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace bi::planning
