#include "planning/sweep_placement.hpp"

#include <fmt/core.h>

#include <algorithm>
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

std::string point(const Vec3& p) { return fmt::format("({:.1f}, {:.1f}, {:.1f})", p.x(), p.y(), p.z()); }

// The polygon's boundary at station x: the highest (top) or lowest point of its edges there.
std::optional<Vec3> edgeAt(const geometry::Polygon3& polygon, double x, bool top) {
  std::optional<Vec3> best;
  const auto& v = polygon.vertices;
  for (std::size_t i = 0; i < v.size(); ++i) {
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

// A way of flying a surface's sweep: out along its normal, up along a girder web, and the part
// [from_m, to_m] of its length.
struct Move {
  double out_m = 0.0;
  double up_m = 0.0;
};

// The flown sweep of one surface as a curve over its length s in [0, length()].
class SweepCurve {
 public:
  explicit SweepCurve(const Surface& surface) : surface_(surface) {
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
      if (const auto edge = edgeAt(surface.polygon, std::clamp(a.x(), x_min_, x_max_), true)) {
        offset_ = a - *edge;
      }
    }
  }

  double length() const { return length_; }
  const Surface& surface() const { return surface_; }

  Vec3 at(double s, const Move& move) const {
    const Vec3& a = surface_.nodes[0].position;
    const Vec3& b = surface_.nodes[1].position;
    const double t = length_ > 0.0 ? std::clamp(s / length_, 0.0, 1.0) : 0.0;
    switch (surface_.kind) {
      case SurfaceKind::Column: return a + t * (b - a) + move.out_m * surface_.outward_normal;
      case SurfaceKind::Girder: {
        const double x = a.x() + t * (b.x() - a.x());
        const auto edge = edgeAt(surface_.polygon, std::clamp(x - offset_.x(), x_min_, x_max_), true);
        const Vec3 nominal = edge ? Vec3(*edge + offset_) : Vec3(a + t * (b - a));
        return nominal + move.out_m * surface_.outward_normal + move.up_m * up_;
      }
      case SurfaceKind::Bottom:
      case SurfaceKind::Top: {
        const double x = a.x() + t * (b.x() - a.x());
        const auto z = [&](double at_x) {
          const auto edge = edgeAt(surface_.polygon, at_x, true);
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

  // Whether a girder sweep moved this way still looks at its face from a routine's altitude.
  // Whether a girder sweep moved this way still follows its face: the point of the web square to
  // the drone stays on the web (the camera looks at it), and the horizontal LiDAR's plane, at
  // the drone's own height, still cuts the web clear of its bottom edge all along the sweep, or
  // little nearer to it than the description's sweep did (a leaning web's normal points down, so
  // the foot lies above the drone; where a haunched girder is shallow the bottom edge rises).
  bool onFace(const Move& move) const {
    if (surface_.kind != SurfaceKind::Girder || (move.up_m == 0.0 && move.out_m == 0.0)) return true;
    const double below = belowTop(move);
    if (below < std::min(kMinBelowTop_m, *surface_.sweep_below_top_m)) return false;
    constexpr double kStation_m = 2.0;
    for (double s = 0.0;; s = std::min(length_, s + kStation_m)) {
      const Vec3 p = at(s, move);
      const Vec3 foot = p - (surface_.standoff_m + move.out_m) * surface_.outward_normal;
      // A normal leaning along x (a grade) puts the sweep's ends a hair past the polygon's.
      const double x = std::clamp(p.x(), x_min_, x_max_);
      const auto bottom = edgeAt(surface_.polygon, x, false);
      const auto top = edgeAt(surface_.polygon, x, true);
      if (!bottom || !top) return false;
      if (foot.z() < bottom->z() + kFaceMargin_m || foot.z() > top->z()) return false;
      const double nominal_above = at(s, Move{}).z() - bottom->z();
      if (p.z() - bottom->z() < std::min(kScanAboveBottom_m, nominal_above - kScanDrop_m)) return false;
      if (s >= length_) break;
    }
    return true;
  }

  // The altitude under the top edge the routine holds: a leaning web's normal points down, so
  // moving out lowers the sweep too.
  double belowTop(const Move& move) const {
    return surface_.sweep_below_top_m.value_or(0.0) - move.up_m * up_.z() -
           move.out_m * surface_.outward_normal.z();
  }

 private:
  const Surface& surface_;
  bool along_x_ = true;
  double length_ = 0.0;
  Vec3 up_ = Vec3::UnitZ();
  Vec3 offset_ = Vec3::Zero();
  double x_min_ = 0.0, x_max_ = 0.0;  // the polygon's extent along the bridge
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
      close(s > 0.0 ? previous : 0.0);
    }
    if (s >= length) break;
    previous = s;
    s = std::min(length, s + std::max(kMinSampleStep_m, kStepOverRun * std::abs(here - limit)));
  }
  close(length);
  return best;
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

// Moves to try, nearest first: farther out up to the resolution limit and, on a girder face,
// up or down the web.
std::vector<Move> candidateMoves(const SweepCurve& curve, const SweepRules& rules) {
  const Surface& surface = curve.surface();
  std::vector<Move> moves;
  const double max_out = std::max(0.0, rules.max_standoff_m - surface.standoff_m);
  const bool girder = surface.kind == SurfaceKind::Girder && surface.sweep_below_top_m;
  // A web is at most a few metres deep: its whole height is within reach of the grid.
  const double max_up = girder ? 20.0 : 0.0;
  for (double out = 0.0; out <= max_out + 1e-9; out += rules.step_m) {
    for (double up = 0.0; up <= max_up + 1e-9; up += rules.step_m) {
      for (const double sign : {-1.0, 1.0}) {
        if (up == 0.0 && sign > 0.0) continue;
        const Move move{out, sign * up};
        if (!curve.onFace(move)) continue;
        moves.push_back(move);
      }
    }
  }
  // Nearest first: moving the camera off its designed standoff and altitude by the least.
  std::stable_sort(moves.begin(), moves.end(), [](const Move& a, const Move& b) {
    return std::hypot(a.out_m, a.up_m) < std::hypot(b.out_m, b.up_m);
  });
  return moves;
}

std::string describeMove(const SweepCurve& curve, const Move& move, double nominal_standoff) {
  std::string what;
  if (move.up_m != 0.0) {
    what = fmt::format("{:.2f} m {} on its face ({:.2f} m below the top edge)", std::abs(move.up_m),
                       move.up_m < 0.0 ? "lower" : "higher", curve.belowTop(move));
  }
  if (move.out_m > 0.0) {
    if (!what.empty()) what += " and ";
    what += fmt::format("{:.2f} m out ({:.2f} m from the surface instead of {:.2f} m)", move.out_m,
                        nominal_standoff + move.out_m, nominal_standoff);
  }
  return what;
}

}  // namespace

double resolutionLimitedStandoff(double width_px, double horizontal_fov_rad, double max_gsd_m) {
  return max_gsd_m * width_px / (2.0 * std::tan(0.5 * horizontal_fov_rad));
}

PlacedSweeps placeSweeps(const bridge::Surfaces& surfaces, const StructureView& view,
                         const SweepRules& rules, const bridge::Solids* solids) {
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
    SweepCurve curve(surface);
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
    // The nearest move that keeps the whole sweep clear; failing that, the one that keeps the
    // longest part of it.
    Move best_move;
    ClearRun best_run;
    best_run.to_m = best_run.from_m = 0.0;
    bool whole = false;
    for (const Move& move : candidateMoves(curve, rules)) {
      const ClearRun run = clearRun(curve, move, view, limit);
      if (run.length() >= curve.length() - 1e-6) {
        best_move = move;
        best_run = run;
        whole = true;
        break;
      }
      if (run.length() > best_run.length() + 1e-6) {
        best_move = move;
        best_run = run;
      }
    }
    if (best_run.length() < std::min(kMinSweep_m, curve.length()) ||
        best_run.least_m < limit - kClearanceTolerance_m) {
      out.refused.push_back(
          {surface.id, why + fmt::format(", and no sweep up to {:.2f} m from it (the camera's "
                                         "resolution limit){} keeps {:.2f} m from every solid",
                                         std::max(rules.max_standoff_m, surface.standoff_m),
                                         surface.kind == SurfaceKind::Girder ? ", at any height on its face" : "",
                                         limit)});
      continue;
    }
    Surface placed = surface;
    placed.standoff_m = surface.standoff_m + best_move.out_m;
    if (surface.sweep_below_top_m) placed.sweep_below_top_m = curve.belowTop(best_move);
    placed.nodes[0].position = curve.at(best_run.from_m, best_move);
    placed.nodes[1].position = curve.at(best_run.to_m, best_move);
    placement.standoff_m = placed.standoff_m;
    placement.below_top_m = placed.sweep_below_top_m;
    placement.not_flown_m = curve.length() - best_run.length();
    placement.clearance_m = best_run.least_m;
    placement.closest = best_run.closest;
    std::string how = describeMove(curve, best_move, surface.standoff_m);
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
  return out;
}

}  // namespace bi::planning
