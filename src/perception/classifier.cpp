#include "perception/classifier.hpp"

#include <cmath>

namespace bi::perception {
namespace {

double angleOff(double theta, double expected) { return std::abs(geometry::wrapAngle(theta - expected)); }

const LineSearch& searchFor(const SurfaceExpectation& expectation, ScanRole role) {
  return role == expectation.primary ? expectation.primary_search : expectation.secondary_search;
}

// The standoff the primary line implies in the horizontal plane, given the heading from the
// horizontal line: a vertical wall at yaw ψ cuts the vertical scan plane at ρ_h / cos ψ.
double horizontalEquivalent(const LineSegment& vertical, double heading) {
  return vertical.line.rho * std::cos(heading);
}

}  // namespace

double surfaceExtent(const LineSegment& segment) {
  const double lo = segment.start_edge_seen ? segment.start_edge_m : segment.start_offset_m;
  const double hi = segment.end_edge_seen ? segment.end_edge_m : segment.end_offset_m;
  return hi - lo;
}

double surfaceExtentBound(const LineSegment& segment) {
  // An edge estimate is the middle of [last return, first ray past the surface].
  const double lo = segment.start_edge_seen ? 2.0 * segment.start_edge_m - segment.start_offset_m
                                            : segment.start_offset_m;
  const double hi = segment.end_edge_seen ? 2.0 * segment.end_edge_m - segment.end_offset_m
                                          : segment.end_offset_m;
  return hi - lo;
}

int choosePrimary(const LineSet& lines, const SurfaceExpectation& expectation, FixStatus& status) {
  const double normal = expectation.primary_search.normal_rad;
  int best = -1;
  int second = -1;
  for (int i = 0; i < lines.count; ++i) {
    const LineSegment& s = lines.lines[static_cast<std::size_t>(i)];
    if (s.support < expectation.min_support) continue;
    if (angleOff(s.line.theta, normal) > expectation.angle_tolerance_rad) continue;
    if (s.line.rho < expectation.min_standoff_m || s.line.rho > expectation.max_standoff_m) continue;
    if (expectation.require_edges && !(s.start_edge_seen && s.end_edge_seen)) continue;
    // The true extent lies between the extreme returns and the far ends of the edge brackets.
    if (s.length() > expectation.max_extent_m) continue;
    if (surfaceExtentBound(s) < expectation.min_extent_m) continue;
    const double rho = s.line.rho;
    if (best < 0 || rho < lines.lines[static_cast<std::size_t>(best)].line.rho) {
      second = best;
      best = i;
    } else if (second < 0 || rho < lines.lines[static_cast<std::size_t>(second)].line.rho) {
      second = i;
    }
  }
  if (best < 0) {
    status = FixStatus::kNoSurface;
    return -1;
  }
  if (second >= 0 && lines.lines[static_cast<std::size_t>(second)].line.rho -
                             lines.lines[static_cast<std::size_t>(best)].line.rho <
                         expectation.ambiguity_gap_m) {
    status = FixStatus::kAmbiguous;
    return -1;
  }
  // A surface of the right orientation in front of the chosen one, too short or too long to
  // be it, may be the real one broken up or partly hidden: then the chosen one could be
  // something behind it (a column, a second girder).
  const double chosen_rho = lines.lines[static_cast<std::size_t>(best)].line.rho;
  for (const LineSegment& s : lines) {
    if (s.support < expectation.min_support) continue;
    if (angleOff(s.line.theta, normal) > expectation.angle_tolerance_rad) continue;
    if (s.length() < 0.5 * expectation.min_extent_m) continue;
    if (s.line.rho < chosen_rho - expectation.ambiguity_gap_m &&
        s.line.rho >= expectation.min_standoff_m) {
      status = FixStatus::kAmbiguous;
      return -1;
    }
  }
  status = FixStatus::kValid;
  return best;
}

int chooseSecondary(const LineSet& lines, const SurfaceExpectation& expectation,
                    const LineSegment& primary) {
  const ScanRole secondary_role =
      expectation.primary == ScanRole::kHorizontal ? ScanRole::kVertical : ScanRole::kHorizontal;
  const double normal = searchFor(expectation, secondary_role).normal_rad;
  const double primary_heading =
      geometry::wrapAngle(primary.line.theta - expectation.primary_search.normal_rad);
  int best = -1;
  double best_mismatch = expectation.consistency_tolerance_m;
  for (int i = 0; i < lines.count; ++i) {
    const LineSegment& s = lines.lines[static_cast<std::size_t>(i)];
    if (s.support < std::max(2, expectation.min_support / 2)) continue;
    if (angleOff(s.line.theta, normal) > expectation.angle_tolerance_rad) continue;
    if (s.length() < expectation.secondary_min_extent_m) continue;
    double mismatch = 0.0;
    if (secondary_role == ScanRole::kHorizontal) {
      const double heading = geometry::wrapAngle(s.line.theta - normal);
      mismatch = std::abs(horizontalEquivalent(primary, heading) - s.line.rho);
    } else {
      mismatch = std::abs(horizontalEquivalent(s, primary_heading) - primary.line.rho);
    }
    if (mismatch <= best_mismatch) {
      best_mismatch = mismatch;
      best = i;
    }
  }
  return best;
}

SurfaceFix makeFix(SurfaceKind kind, const SurfaceExpectation& expectation,
                   const LineSegment& primary, const LineSegment* secondary) {
  SurfaceFix fix;
  fix.valid = true;
  fix.status = FixStatus::kValid;
  fix.kind = kind;
  fix.primary = expectation.primary;
  fix.support = primary.support;
  fix.primary_line = primary;
  fix.secondary_seen = secondary != nullptr;
  if (secondary != nullptr) fix.secondary_line = *secondary;

  const LineSegment* horizontal = expectation.primary == ScanRole::kHorizontal ? &primary : secondary;
  const LineSegment* vertical = expectation.primary == ScanRole::kVertical ? &primary : secondary;
  if (horizontal != nullptr) {
    const double normal = searchFor(expectation, ScanRole::kHorizontal).normal_rad;
    fix.standoff_m = horizontal->line.rho;
    fix.heading_valid = true;
    fix.heading_error_rad = geometry::wrapAngle(horizontal->line.theta - normal);
    fix.left = {horizontal->end_edge_seen, horizontal->end_edge_m};
    fix.right = {horizontal->start_edge_seen, horizontal->start_edge_m};
    if (fix.left.valid && fix.right.valid) {
      fix.centre = {true, 0.5 * (fix.left.offset_m + fix.right.offset_m)};
    }
  } else {
    // Only the vertical scan sees it: the soffit, the deck, or a girder whose web the
    // horizontal scan missed. The tilt in that plane is all the orientation there is.
    fix.standoff_m = primary.line.rho;
    fix.heading_valid = kind == SurfaceKind::kBottom || kind == SurfaceKind::kTop;
    if (fix.heading_valid) {
      fix.heading_error_rad =
          geometry::wrapAngle(primary.line.theta - expectation.primary_search.normal_rad);
    }
  }
  if (vertical != nullptr) {
    fix.top = {vertical->end_edge_seen, vertical->end_edge_m};
    fix.bottom = {vertical->start_edge_seen, vertical->start_edge_m};
  }
  return fix;
}

}  // namespace bi::perception
