#pragma once
// Classification by expected characteristics, as the paper does: of the lines found, keep the
// ones whose orientation, extent, range and support match the surface the routine follows;
// take the nearest (anything behind it is another structure); refuse when two plausible
// surfaces are too close to tell apart or the two scans disagree. A wrong fix is far worse
// than none, so every doubt makes the fix invalid.

#include "perception/config.hpp"
#include "perception/types.hpp"

namespace bi::perception {

// Index in `lines` of the line that is the expected surface in its primary scan, or −1;
// `status` says why not (kNoSurface, kAmbiguous).
int choosePrimary(const LineSet& lines, const SurfaceExpectation& expectation, FixStatus& status);

// Index of the line in the other scan that is the same surface, or −1. `primary` is the chosen
// primary line (its scan given by expectation.primary).
int chooseSecondary(const LineSet& lines, const SurfaceExpectation& expectation,
                    const LineSegment& primary);

// Builds the fix from the chosen lines (secondary may be null). `primary_points` are the
// usable returns of the primary scan.
SurfaceFix makeFix(SurfaceKind kind, const SurfaceExpectation& expectation,
                   const LineSegment& primary, const LineSegment* secondary);

// The extent of a segment between its edges where seen, else between its extreme returns.
double surfaceExtent(const LineSegment& segment);
// The largest extent its returns allow: out to the first rays past the surface where seen.
double surfaceExtentBound(const LineSegment& segment);

}  // namespace bi::perception
