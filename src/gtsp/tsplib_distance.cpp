#include "gtsp/tsplib_distance.hpp"

#include <algorithm>
#include <cmath>

namespace bi::gtsp {
namespace {

// TSPLIB's nint: round half up, as (int)(x + 0.5).
double nint(double x) { return std::floor(x + 0.5); }

// TSPLIB 95 GEO: coordinates are DDD.MM (degrees, minutes); the degree part is truncated.
double geoRadians(double x) {
  constexpr double kPi = 3.141592;  // TSPLIB's value, not M_PI: the optima depend on it
  const double deg = std::trunc(x);
  const double min = x - deg;
  return kPi * (deg + 5.0 * min / 3.0) / 180.0;
}

}  // namespace

std::optional<CoordinateMetric> parseCoordinateMetric(std::string_view type) {
  if (type == "EUC_2D") return CoordinateMetric::kEuc2d;
  if (type == "CEIL_2D") return CoordinateMetric::kCeil2d;
  if (type == "ATT") return CoordinateMetric::kAtt;
  if (type == "GEO") return CoordinateMetric::kGeo;
  if (type == "MAN_2D") return CoordinateMetric::kMan2d;
  if (type == "MAX_2D") return CoordinateMetric::kMax2d;
  return std::nullopt;
}

double tsplibDistance(CoordinateMetric metric, double xi, double yi, double xj, double yj) {
  const double dx = xi - xj;
  const double dy = yi - yj;
  switch (metric) {
    case CoordinateMetric::kEuc2d: return nint(std::sqrt(dx * dx + dy * dy));
    case CoordinateMetric::kCeil2d: return std::ceil(std::sqrt(dx * dx + dy * dy));
    case CoordinateMetric::kMan2d: return nint(std::fabs(dx) + std::fabs(dy));
    case CoordinateMetric::kMax2d: return std::max(nint(std::fabs(dx)), nint(std::fabs(dy)));
    case CoordinateMetric::kAtt: {
      const double r = std::sqrt((dx * dx + dy * dy) / 10.0);
      const double t = nint(r);
      return t < r ? t + 1.0 : t;
    }
    case CoordinateMetric::kGeo: {
      constexpr double kRrr = 6378.388;
      const double lat_i = geoRadians(xi), lon_i = geoRadians(yi);
      const double lat_j = geoRadians(xj), lon_j = geoRadians(yj);
      const double q1 = std::cos(lon_i - lon_j);
      const double q2 = std::cos(lat_i - lat_j);
      const double q3 = std::cos(lat_i + lat_j);
      const double arg = std::clamp(0.5 * ((1.0 + q1) * q2 - (1.0 - q1) * q3), -1.0, 1.0);
      return std::trunc(kRrr * std::acos(arg) + 1.0);
    }
  }
  return 0.0;
}

}  // namespace bi::gtsp
