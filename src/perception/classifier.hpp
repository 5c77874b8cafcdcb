#pragma once
// Classification by expected characteristics, as the paper does: of the lines found, keep the
// ones whose orientation, extent, range and support match the surface the routine follows;
// take the nearest (anything behind it is another structure); refuse when two plausible
// surfaces are too close to tell apart or the two scans disagree. A wrong fix is far worse
// than none, so every doubt makes the fix invalid.

#include "perception/config.hpp"
#include "perception/scan_points.hpp"
#include "perception/types.hpp"

namespace bi::perception {

struct PrimaryChoice {
  int index = -1;  // in `lines`, or −1
  FixStatus status = FixStatus::kNoSurface;  // why not, when index < 0
  // The line is the surface plus another flush below it (allow_continuation_below).
  bool continued = false;
  // The line's start end is hidden (allow_hidden_start): its start edge is not reported and
  // the other scan must confirm the surface.
  bool open_start = false;
  // For an open start: the lowest return of the line and the collinear pieces below it that
  // dropouts or something in front split off (the surface's extent as seen).
  double chained_start_m = kNaN;
};

// The line that is the expected surface in its primary scan.
PrimaryChoice choosePrimarySurface(const LineSet& lines, const SurfaceExpectation& expectation);

// Index in `lines` of the line that is the expected surface in its primary scan, or −1;
// `status` says why not (kNoSurface, kAmbiguous).
int choosePrimary(const LineSet& lines, const SurfaceExpectation& expectation, FixStatus& status);

// For a continued primary line: refits its upper `min_extent_m` (the surface itself) in place
// and describes the part below `max_extent_m` from the primary scan's returns. One pass over
// the returns, no allocation.
SurfaceFix::Continuation splitContinued(const ScanPoints& points,
                                        const SurfaceExpectation& expectation,
                                        LineSegment& primary);

// Index of the line in the other scan that is the same surface, or −1. `primary` is the chosen
// primary line (its scan given by expectation.primary).
int chooseSecondary(const LineSet& lines, const SurfaceExpectation& expectation,
                    const LineSegment& primary);

// Builds the fix from the chosen lines (secondary may be null).
SurfaceFix makeFix(SurfaceKind kind, const SurfaceExpectation& expectation,
                   const LineSegment& primary, const LineSegment* secondary);

// The extent of a segment between its edges where seen, else between its extreme returns.
double surfaceExtent(const LineSegment& segment);
// The largest extent its returns allow: out to the first rays past the surface where seen.
double surfaceExtentBound(const LineSegment& segment);

}  // namespace bi::perception
