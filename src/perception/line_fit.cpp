#include "perception/line_fit.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>

namespace bi::perception {

geometry::Line2 normalised(double rho, double theta) {
  if (rho < 0.0) {
    rho = -rho;
    theta += geometry::kPi;
  }
  return {rho, wrapTurn(theta)};
}

namespace {

// Residual RMS: the smaller eigenvalue of the scatter matrix, per point.
double rmsFromMoments(double sxx, double syy, double sxy, int count) {
  const double trace = sxx + syy;
  const double diff = std::sqrt((sxx - syy) * (sxx - syy) + 4.0 * sxy * sxy);
  const double small = std::max(0.0, 0.5 * (trace - diff));
  return std::sqrt(small / static_cast<double>(count));
}

// The TLS line from the mean and the centred second moments of `count` points.
std::optional<LineFit> fitFromMoments(double mx, double my, double sxx, double syy, double sxy,
                                      int count, double hint_theta) {
  if (count < 2 || sxx + syy <= 1e-18) return std::nullopt;
  // The principal direction maximises spread; the normal is perpendicular to it.
  const double along = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  const double theta0 = along + 0.5 * geometry::kPi;
  double theta = theta0;
  const double c = std::cos(theta0);
  const double s = std::sin(theta0);
  double rho = c * mx + s * my;
  if (std::abs(rho) < 1e-9 && std::cos(theta - hint_theta) < 0.0) {
    theta += geometry::kPi;
    rho = -rho;
  }
  LineFit fit;
  fit.line = normalised(rho, theta);
  // The same values as fit.line.normal() when the angle came through unchanged (bit for bit:
  // not even a zero's sign), else anew.
  fit.normal = std::bit_cast<std::uint64_t>(fit.line.theta) == std::bit_cast<std::uint64_t>(theta0)
                   ? geometry::Vec2(c, s)
                   : fit.line.normal();
  fit.rms_m = rmsFromMoments(sxx, syy, sxy, count);
  return fit;
}

}  // namespace

CentredMoments centredMoments(const LineMoments& m) {
  CentredMoments c;
  c.count = m.count;
  if (m.count < 2) return c;
  const double n = static_cast<double>(m.count);
  c.mx = m.sx / n;
  c.my = m.sy / n;
  c.sxx = std::max(0.0, m.sxx - n * c.mx * c.mx);
  c.syy = std::max(0.0, m.syy - n * c.my * c.my);
  c.sxy = m.sxy - n * c.mx * c.my;
  return c;
}

double residualRms(const CentredMoments& c) { return rmsFromMoments(c.sxx, c.syy, c.sxy, c.count); }

std::optional<double> normalCosine(const CentredMoments& c, const geometry::Vec2& origin,
                                   const geometry::Vec2& expected) {
  // The fit's normal is at along + π/2 with along = ½·atan2(2 sxy, sxx − syy) in (−π/2, π/2]:
  // its half-angle cosine and sine from the doubled angle's, each from the stable formula.
  const double a = c.sxx - c.syy;
  const double b = 2.0 * c.sxy;
  const double r = std::sqrt(a * a + b * b);
  if (!(r > 1e-300) || !std::isfinite(r)) return std::nullopt;
  const double c2 = a / r;
  const double s2 = b / r;
  double cos_along = 0.0;
  double sin_along = 0.0;
  if (c2 >= 0.0) {
    cos_along = std::sqrt(0.5 * (1.0 + c2));
    sin_along = s2 / (2.0 * cos_along);
  } else {
    sin_along = std::copysign(std::sqrt(0.5 * (1.0 - c2)), s2);
    cos_along = s2 / (2.0 * sin_along);
  }
  geometry::Vec2 normal(-sin_along, cos_along);
  const double rho = normal.x() * (c.mx + origin.x()) + normal.y() * (c.my + origin.y());
  if (std::abs(rho) < 1e-6) return std::nullopt;
  if (rho < 0.0) normal = -normal;
  return normal.dot(expected);
}

std::optional<LineFit> fitLineTls(const LineMoments& m, double hint_theta) {
  if (m.count < 2) return std::nullopt;
  const CentredMoments c = centredMoments(m);
  return fitFromMoments(c.mx + m.origin.x(), c.my + m.origin.y(), c.sxx, c.syy, c.sxy, m.count,
                        hint_theta);
}

std::optional<LineFit> fitLineTls(const geometry::Vec2* points, const int* indices, int count,
                                  double hint_theta) {
  if (count < 2) return std::nullopt;
  double mx = 0.0;
  double my = 0.0;
  for (int k = 0; k < count; ++k) {
    mx += points[indices[k]].x();
    my += points[indices[k]].y();
  }
  const double inv = 1.0 / static_cast<double>(count);
  mx *= inv;
  my *= inv;
  // Centred second moments: no cancellation for points far from the origin.
  double sxx = 0.0;
  double syy = 0.0;
  double sxy = 0.0;
  for (int k = 0; k < count; ++k) {
    const double dx = points[indices[k]].x() - mx;
    const double dy = points[indices[k]].y() - my;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
  }
  return fitFromMoments(mx, my, sxx, syy, sxy, count, hint_theta);
}

}  // namespace bi::perception
