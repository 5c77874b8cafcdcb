#pragma once
// Total-least-squares line fit: minimises orthogonal distances, so it has no preferred axis
// and is exact for any orientation. Used to refine each Hough line on its inliers, since the
// Hough grid alone limits accuracy to a bin.

#include <optional>

#include "geometry/types.hpp"

namespace bi::perception {

struct LineFit {
  geometry::Line2 line;  // rho ≥ 0
  double rms_m = 0.0;
};

// Fits the points `points[indices[k]]`, k < count. `hint_theta` picks the normal's sign when the
// line passes (almost) through the origin. Needs two distinct points; none when degenerate.
std::optional<LineFit> fitLineTls(const geometry::Vec2* points, const int* indices, int count,
                                  double hint_theta);

// The line with rho ≥ 0: flips the normal when rho is negative; theta wrapped to (−π, π].
geometry::Line2 normalised(double rho, double theta);

}  // namespace bi::perception
