#include "perception/classifier.hpp"

#include <cmath>
#include <cstdint>

#include "perception/line_fit.hpp"

namespace bi::perception {
namespace {

double angleOff(double theta, double expected) { return std::abs(wrapTurn(theta - expected)); }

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

namespace {

enum class Match : std::uint8_t { kNone, kWhole, kContinued, kOpenStart };

// Where the line really starts when collinear pieces continue it beyond its unseen start (a
// line broken by dropouts or by something in front of it): the start of the lowest piece.
// `open`, when given: whether that start is hidden too.
double chainedStart(const LineSet& lines, const LineSegment& s, const SurfaceExpectation& e,
                    bool* still_open = nullptr) {
  constexpr double kMaxChainGap = 1.5;
  const double band = 2.0 * e.primary_search.inlier_band_m;
  const double tilt = 2.0 * e.primary_search.theta_step_rad;
  double start = s.start_offset_m;
  bool open = !s.start_edge_seen;
  bool lowest_open = open;
  for (int pass = 0; open && pass < 3; ++pass) {
    open = false;
    for (const LineSegment& o : lines) {
      if (&o == &s || o.end_offset_m >= start + 0.1 || start - o.end_offset_m > kMaxChainGap) continue;
      if (std::abs(o.line.rho - s.line.rho) > band || angleOff(o.line.theta, s.line.theta) > tilt) continue;
      if (o.start_offset_m < start) {
        start = o.start_offset_m;
        open = !o.start_edge_seen;
        lowest_open = open;
      }
    }
  }
  if (still_open != nullptr) *still_open = lowest_open;
  return start;
}

// Whether a line can be the expected surface: whole (both ends seen, its extent), or resting
// flush on another surface that continues it downwards (upper end seen, well past the extent).
Match matchPrimary(const LineSet& lines, const LineSegment& s, const SurfaceExpectation& e) {
  if (s.support < e.min_support) return Match::kNone;
  if (angleOff(s.line.theta, e.primary_search.normal_rad) > e.angle_tolerance_rad) return Match::kNone;
  if (s.line.rho < e.min_standoff_m || s.line.rho > e.max_standoff_m) return Match::kNone;
  // The true extent lies between the extreme returns and the far ends of the edge brackets.
  if ((!e.require_edges || (s.start_edge_seen && s.end_edge_seen)) &&
      s.length() <= e.max_extent_m && surfaceExtentBound(s) >= e.min_extent_m) {
    return Match::kWhole;
  }
  // Continued: only beside the surface part (the upper end above the scanner by no more than
  // the extent), so that a tall wall the scanner sees from its middle is not taken for it.
  // A line whose lower end is seen must run on past the surface's extent by the margin; one
  // whose lower end is hidden (vegetation, ground, dropouts in front of the surface below)
  // goes on beyond what is seen, so its returns alone, from the lowest to the highest (not the
  // upper edge, which a sparse scan brackets coarsely), spanning more than the extent prove it
  // longer than the surface.
  if (e.allow_continuation_below && s.end_edge_seen && s.end_edge_m >= 0.0 &&
      s.end_edge_m <= e.max_extent_m) {
    bool open = false;
    const double start = chainedStart(lines, s, e, &open);
    if (s.end_edge_m - start >= e.max_extent_m + e.continuation_min_m ||
        (open && s.end_offset_m - start > e.max_extent_m)) {
      return Match::kContinued;
    }
  }
  // Upper end seen and the scanner beside the surface (not below it, where a column behind
  // the web ends at the soffit): the extent from the lowest return up is the surface's
  // or less, since only its lower end is hidden.
  if (e.allow_hidden_start && !s.start_edge_seen && s.end_edge_seen && s.end_edge_m >= 0.0) {
    const double extent = s.end_edge_m - chainedStart(lines, s, e);
    if (extent >= e.min_extent_m && extent <= e.max_extent_m) return Match::kOpenStart;
  }
  return Match::kNone;
}

// Whether the offset ranges of two lines overlap (both near the expected orientation, so
// their offsets run the same way).
bool overlapAlong(const LineSegment& a, const LineSegment& b) {
  return a.start_offset_m <= b.end_offset_m && b.start_offset_m <= a.end_offset_m;
}

// `s` ends just where `web` begins, below it (vertical scan, girder expectation): a pier
// standing proud of the web's foot, meeting it at the soffit (VTTI's 8 m piers under a
// haunched soffit narrowed by leaning webs), not a second web. Two web-like lines with a gap
// between them stay rivals: which one is the girder cannot be told.
bool belowWeb(const LineSegment& s, const LineSegment& web, const SurfaceExpectation& e) {
  if (e.primary != ScanRole::kVertical || !e.allow_continuation_below || !web.end_edge_seen) {
    return false;
  }
  constexpr double kOverlap_m = 0.3;  // the two lines' end returns may interleave this much
  constexpr double kGap_m = 0.5;      // the soffit's corner: no more between the two
  const double top = std::max(s.start.y(), s.end.y());
  const double foot = std::min(web.start.y(), web.end.y());
  return foot >= top - kOverlap_m && foot <= top + kGap_m;
}

// `upper` lies above `s`, its top edge seen, with more than belowWeb's gap between them.
bool aboveApart(const LineSegment& upper, const LineSegment& s, const SurfaceExpectation& e) {
  if (e.primary != ScanRole::kVertical || !e.allow_continuation_below || !upper.end_edge_seen) {
    return false;
  }
  const double foot = std::min(upper.start.y(), upper.end.y());
  return foot > std::max(s.start.y(), s.end.y()) - 0.3 && !belowWeb(s, upper, e);
}

// A web candidate under another one that is a whole web with its upper edge seen (belowWeb):
// the pier; the web is the upper line, and the pier is what the column_below cue reports.
bool underAnotherWeb(const LineSet& lines, int index, const SurfaceExpectation& e) {
  const LineSegment& s = lines.lines[static_cast<std::size_t>(index)];
  for (int j = 0; j < lines.count; ++j) {
    if (j == index) continue;
    const LineSegment& u = lines.lines[static_cast<std::size_t>(j)];
    if (belowWeb(s, u, e) && matchPrimary(lines, u, e) == Match::kWhole) return true;
  }
  return false;
}

}  // namespace

PrimaryChoice choosePrimarySurface(const LineSet& lines, const SurfaceExpectation& expectation) {
  const double normal = expectation.primary_search.normal_rad;
  PrimaryChoice choice;
  int second = -1;
  bool second_continued = false;
  for (int i = 0; i < lines.count; ++i) {
    const LineSegment& s = lines.lines[static_cast<std::size_t>(i)];
    const Match match = matchPrimary(lines, s, expectation);
    if (match == Match::kNone) continue;
    if (underAnotherWeb(lines, i, expectation)) continue;
    const bool continued = match == Match::kContinued;
    const double rho = s.line.rho;
    if (choice.index < 0 || rho < lines.lines[static_cast<std::size_t>(choice.index)].line.rho) {
      second = choice.index;
      second_continued = choice.continued;
      choice.index = i;
      choice.continued = continued;
      choice.open_start = match == Match::kOpenStart;
      choice.chained_start_m = choice.open_start ? chainedStart(lines, s, expectation) : kNaN;
    } else if (second < 0 || rho < lines.lines[static_cast<std::size_t>(second)].line.rho) {
      second = i;
      second_continued = continued;
    }
  }
  if (choice.index < 0) {
    choice.status = FixStatus::kNoSurface;
    return choice;
  }
  const LineSegment& chosen = lines.lines[static_cast<std::size_t>(choice.index)];
  auto refuse = [&choice](FixStatus status) {
    choice.index = -1;
    choice.continued = false;
    choice.open_start = false;
    choice.status = status;
    return choice;
  };
  if (second >= 0) {
    const LineSegment& other = lines.lines[static_cast<std::size_t>(second)];
    // A column just behind the web, below it, is not a rival web (it does not overlap it).
    const bool beside = (choice.continued || second_continued) && !overlapAlong(chosen, other);
    if (other.line.rho - chosen.line.rho < expectation.ambiguity_gap_m && !beside) {
      return refuse(FixStatus::kAmbiguous);
    }
  }
  for (const LineSegment& s : lines) {
    if (s.support < expectation.min_support) continue;
    if (angleOff(s.line.theta, normal) > expectation.angle_tolerance_rad) continue;
    if (s.length() < 0.5 * expectation.min_extent_m) continue;
    if (belowWeb(s, chosen, expectation)) continue;  // the pier under it (underAnotherWeb)
    // A whole web with its top edge seen above the chosen line, apart from it (touching, the
    // chosen line would have been skipped as the pier under it): either could be the girder.
    if (&s != &chosen && aboveApart(s, chosen, expectation) &&
        matchPrimary(lines, s, expectation) == Match::kWhole) {
      return refuse(FixStatus::kAmbiguous);
    }
    // A surface of the right orientation in front of the chosen one, too short or too long to
    // be it, may be the real one broken up or partly hidden: then the chosen one could be
    // something behind it (a column, a second girder).
    if (s.line.rho < chosen.line.rho - expectation.ambiguity_gap_m &&
        s.line.rho >= expectation.min_standoff_m) {
      return refuse(FixStatus::kAmbiguous);
    }
    // A continued line's upper end must be the surface's upper end: with a surface of the
    // right orientation above it (a column standing proud of the web, the web behind and
    // above), the long line is the column, not the web.
    if (choice.continued && &s != &chosen && s.start_offset_m > chosen.end_edge_m - 0.1) {
      return refuse(FixStatus::kAmbiguous);
    }
  }
  choice.status = FixStatus::kValid;
  return choice;
}

int choosePrimary(const LineSet& lines, const SurfaceExpectation& expectation, FixStatus& status) {
  const PrimaryChoice choice = choosePrimarySurface(lines, expectation);
  status = choice.status;
  return choice.index;
}

SurfaceFix::Continuation splitContinued(const ScanPoints& points,
                                        const SurfaceExpectation& expectation,
                                        LineSegment& primary) {
  SurfaceFix::Continuation below;
  const geometry::Line2 line = primary.line;
  const geometry::Vec2 normal = line.normal();
  const geometry::Vec2 dir = primary.direction;
  const double band = expectation.primary_search.inlier_band_m;
  const double top = primary.end_edge_m;
  const double surface_from = top - expectation.min_extent_m;  // surely the surface itself
  const double below_from = top - expectation.max_extent_m;    // surely past it
  LineMoments upper;
  LineMoments lower;
  upper.origin = line.foot() + (top - 0.5 * expectation.min_extent_m) * dir;
  lower.origin = line.foot() + below_from * dir;
  for (const geometry::Vec2& p : points.plane) {
    if (std::abs(normal.dot(p) - line.rho) > band) continue;
    const double t = dir.dot(p);
    if (t >= surface_from && t <= top + band) upper.add(p);
    if (t < below_from) lower.add(p);
  }
  if (const auto fit = fitLineTls(upper, line.theta); fit && upper.count >= expectation.min_support) {
    // A flush column is rarely exactly flush: the web's own returns give its plane.
    if (std::abs(fit->line.rho - line.rho) <= band &&
        angleOff(fit->line.theta, line.theta) <= expectation.angle_tolerance_rad) {
      primary.line = fit->line;
      primary.rms_m = fit->rms_m;
    }
  }
  below.seen = true;
  below.length_m = below_from - primary.start_offset_m;
  below.support = lower.count;
  const auto fit = fitLineTls(lower, line.theta);
  below.rho_m = fit ? fit->line.rho : line.rho;
  return below;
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
