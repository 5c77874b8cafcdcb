#pragma once
// TSPLIB 95 distance functions for coordinate instances, with its exact integer rounding.

#include <optional>
#include <string_view>

namespace bi::gtsp {

enum class CoordinateMetric { kEuc2d, kCeil2d, kAtt, kGeo, kMan2d, kMax2d };

std::optional<CoordinateMetric> parseCoordinateMetric(std::string_view edge_weight_type);
double tsplibDistance(CoordinateMetric metric, double xi, double yi, double xj, double yj);

}  // namespace bi::gtsp
