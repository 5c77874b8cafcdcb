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
  // line.normal(), kept from the fit's own sine and cosine of the angle when it did not turn.
  geometry::Vec2 normal = geometry::Vec2::UnitX();
};

// Fits the points `points[indices[k]]`, k < count. `hint_theta` picks the normal's sign when the
// line passes (almost) through the origin. Needs two distinct points; none when degenerate.
std::optional<LineFit> fitLineTls(const geometry::Vec2* points, const int* indices, int count,
                                  double hint_theta);

// Running sums of points for a TLS fit without an index list (one pass, no allocation). Sums
// are taken about `origin` (put it near the points) so the centred moments keep their digits.
struct LineMoments {
  geometry::Vec2 origin = geometry::Vec2::Zero();
  int count = 0;
  double sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0;

  void add(const geometry::Vec2& p) {
    const double x = p.x() - origin.x();
    const double y = p.y() - origin.y();
    ++count;
    sx += x;
    sy += y;
    sxx += x * x;
    syy += y * y;
    sxy += x * y;
  }
};

// The TLS line through the accumulated points (as fitLineTls); none when degenerate.
std::optional<LineFit> fitLineTls(const LineMoments& moments, double hint_theta);

// What fitLineTls(moments) computes before any trigonometry: the mean (about the moments'
// origin) and the centred second moments.
struct CentredMoments {
  int count = 0;
  double mx = 0.0, my = 0.0;
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
};
CentredMoments centredMoments(const LineMoments& moments);
// fitLineTls(moments) has a line exactly when this holds.
inline bool fittable(const CentredMoments& c) { return c.count >= 2 && c.sxx + c.syy > 1e-18; }
// Its rms_m, bit for bit, without the line's angle (for a fittable c).
double residualRms(const CentredMoments& c);
// The cosine of the angle between its normal (ρ ≥ 0) and `expected` (a unit vector), from
// square roots instead of an arctangent, a sine and a cosine: within about 1e-15 of the fit's
// own. None when the normal's sign is a close call (the line passes within 1e-6 m of the plane
// origin, where the fit consults its hint) or the scatter is isotropic. `origin`: the moments'.
std::optional<double> normalCosine(const CentredMoments& c, const geometry::Vec2& origin,
                                   const geometry::Vec2& expected);

// The line with rho ≥ 0: flips the normal when rho is negative; theta wrapped to (−π, π].
geometry::Line2 normalised(double rho, double theta);

// geometry::wrapAngle for an angle within a turn or so of (−π, π] (sums and differences of
// wrapped angles) without its std::remainder, which the line fits would otherwise pay per call.
inline double wrapTurn(double radians) {
  if (radians > geometry::kPi) {
    radians -= 2.0 * geometry::kPi;
  } else if (radians <= -geometry::kPi) {
    radians += 2.0 * geometry::kPi;
  }
  return radians > geometry::kPi || radians <= -geometry::kPi ? geometry::wrapAngle(radians) : radians;
}

}  // namespace bi::perception
