#include "perception/line_fit.hpp"

#include <algorithm>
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

// The TLS line from the mean and the centred second moments of `count` points.
std::optional<LineFit> fitFromMoments(double mx, double my, double sxx, double syy, double sxy,
                                      int count, double hint_theta) {
  if (count < 2 || sxx + syy <= 1e-18) return std::nullopt;
  // The principal direction maximises spread; the normal is perpendicular to it.
  const double along = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  double theta = along + 0.5 * geometry::kPi;
  double rho = std::cos(theta) * mx + std::sin(theta) * my;
  if (std::abs(rho) < 1e-9 && std::cos(theta - hint_theta) < 0.0) {
    theta += geometry::kPi;
    rho = -rho;
  }
  LineFit fit;
  fit.line = normalised(rho, theta);
  // Residual variance is the smaller eigenvalue of the scatter matrix.
  const double trace = sxx + syy;
  const double diff = std::sqrt((sxx - syy) * (sxx - syy) + 4.0 * sxy * sxy);
  const double small = std::max(0.0, 0.5 * (trace - diff));
  fit.rms_m = std::sqrt(small / static_cast<double>(count));
  return fit;
}

}  // namespace

std::optional<LineFit> fitLineTls(const LineMoments& m, double hint_theta) {
  if (m.count < 2) return std::nullopt;
  const double n = static_cast<double>(m.count);
  const double mx = m.sx / n;
  const double my = m.sy / n;
  const double sxx = std::max(0.0, m.sxx - n * mx * mx);
  const double syy = std::max(0.0, m.syy - n * my * my);
  const double sxy = m.sxy - n * mx * my;
  return fitFromMoments(mx + m.origin.x(), my + m.origin.y(), sxx, syy, sxy, m.count, hint_theta);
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
