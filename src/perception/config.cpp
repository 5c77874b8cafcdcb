#include "perception/config.hpp"

#include <cmath>

namespace bi::perception {
namespace {

using geometry::degToRad;

LineSearch frontSearch(double normal_deg, double max_range_m) {
  LineSearch search;
  search.normal_rad = degToRad(normal_deg);
  search.roi.max_range_m = max_range_m;
  // Only the half-plane facing the surface: the rest is airframe, sky or ground.
  search.roi.min_bearing_rad = degToRad(normal_deg - 75.0);
  search.roi.max_bearing_rad = degToRad(normal_deg + 75.0);
  search.window_rad = degToRad(18.0);  // the classification tolerance (15°) plus a bin
  // Coarse: the grid only seeds the lines, the TLS refits make them exact (2° gave the same
  // fixes at 1.3× the time; 4° loses fixes on cluttered scans).
  search.theta_step_rad = degToRad(3.0);
  search.min_support = 5;
  search.max_lines = 5;
  return search;
}

bool finitePositive(double v) { return std::isfinite(v) && v > 0.0; }

std::string checkSearch(const LineSearch& s, const std::string& where) {
  if (!finitePositive(s.roi.max_range_m) || !std::isfinite(s.roi.min_range_m) ||
      s.roi.min_range_m < 0.0 || s.roi.min_range_m >= s.roi.max_range_m) {
    return where + ": region range limits must satisfy 0 <= min_range_m < max_range_m";
  }
  if (!std::isfinite(s.roi.min_bearing_rad) || !std::isfinite(s.roi.max_bearing_rad)) {
    return where + ": region bearings must be finite";
  }
  if (!std::isfinite(s.normal_rad) || !finitePositive(s.window_rad)) {
    return where + ": the theta window needs a finite centre and a positive half-width";
  }
  if (!finitePositive(s.theta_step_rad) || s.theta_step_rad > 0.5) {
    return where + ": theta_step_rad must be in (0, 0.5]";
  }
  if (!finitePositive(s.rho_step_m) || !finitePositive(s.coarse_band_m) ||
      !finitePositive(s.inlier_band_m) || !std::isfinite(s.min_gap_m) ||
      !std::isfinite(s.gap_spacings)) {
    return where + ": rho step, bands and gaps must be positive and finite";
  }
  if (s.roi.max_range_m / s.rho_step_m > 8000.0) {
    return where + ": max_range_m / rho_step_m exceeds 8000 accumulator bins";
  }
  if (s.min_support < 2 || s.max_lines < 0 || s.max_lines > kMaxLinesPerScan) {
    return where + ": min_support must be >= 2 and max_lines in [0, 16]";
  }
  return {};
}

}  // namespace

LineSearch allLinesSearch(int max_lines) {
  LineSearch search;
  search.roi.max_range_m = 40.0;
  search.window_rad = geometry::kPi;
  search.theta_step_rad = geometry::degToRad(1.0);
  search.rho_step_m = 0.08;
  search.max_lines = max_lines;
  search.min_support = 6;
  return search;
}

std::string_view toString(SurfaceKind kind) {
  switch (kind) {
    case SurfaceKind::kGirder: return "girder";
    case SurfaceKind::kColumn: return "column";
    case SurfaceKind::kBottom: return "bottom";
    case SurfaceKind::kTop: return "top";
  }
  return "unknown";
}

std::string_view toString(ScanRole role) {
  return role == ScanRole::kHorizontal ? "horizontal" : "vertical";
}

std::string_view toString(FixStatus status) {
  switch (status) {
    case FixStatus::kValid: return "valid";
    case FixStatus::kNoPoints: return "no_points";
    case FixStatus::kNoSurface: return "no_surface";
    case FixStatus::kAmbiguous: return "ambiguous";
  }
  return "unknown";
}

PerceptionConfig defaultPerceptionConfig() {
  PerceptionConfig config;

  SurfaceExpectation& girder = config.expectation(SurfaceKind::kGirder);
  girder.primary = ScanRole::kVertical;          // the web's cross-section: ≈90°, 3–5 m
  girder.primary_search = frontSearch(0.0, 12.0);
  // The web meets the deck overhang's underside: a concave corner up to the overhang's width
  // in front of the web (1.5 m covers usual box girder decks).
  girder.primary_search.corner_distance_m = 1.5;
  // Its lower edge is the soffit's convex corner (or a column flush under it): no surface
  // meets the web in front of it there, so anything in front hides it.
  girder.primary_search.start_corner_distance_m = 0.0;
  girder.secondary_search = frontSearch(0.0, 12.0);  // the web at the drone's height
  girder.min_extent_m = 3.0;
  girder.max_extent_m = 5.0;
  girder.allow_continuation_below = true;  // a column flush with the web under it
  girder.allow_hidden_start = true;        // GR/GL hold standoff and the top edge only
  girder.secondary_min_extent_m = 2.0;

  SurfaceExpectation& column = config.expectation(SurfaceKind::kColumn);
  column.primary = ScanRole::kHorizontal;        // the column's cross-section: its width
  column.primary_search = frontSearch(0.0, 12.0);
  column.secondary_search = frontSearch(0.0, 12.0);
  column.min_extent_m = 1.5;
  column.max_extent_m = 2.5;
  column.secondary_min_extent_m = 1.0;

  SurfaceExpectation& bottom = config.expectation(SurfaceKind::kBottom);
  bottom.primary = ScanRole::kVertical;          // the soffit above
  bottom.primary_search = frontSearch(90.0, 15.0);
  bottom.secondary_search = frontSearch(0.0, 12.0);
  bottom.use_secondary = false;
  bottom.require_edges = false;  // the soffit may reach beyond the region across a wide box
  bottom.min_extent_m = 2.0;
  bottom.max_extent_m = 25.0;

  SurfaceExpectation& top = config.expectation(SurfaceKind::kTop);
  top.primary = ScanRole::kVertical;             // the deck below
  top.primary_search = frontSearch(-90.0, 15.0);
  top.secondary_search = frontSearch(0.0, 12.0);
  top.use_secondary = false;
  top.require_edges = false;
  top.min_extent_m = 2.0;
  top.max_extent_m = 30.0;
  return config;
}

std::string checkConfig(const PerceptionConfig& config) {
  for (const MountPose* mount : {&config.horizontal_mount, &config.vertical_mount}) {
    if (!mount->sensor_to_body.matrix().allFinite()) return "mount poses must be finite";
  }
  for (int k = 0; k < kSurfaceKindCount; ++k) {
    const auto kind = static_cast<SurfaceKind>(k);
    const SurfaceExpectation& e = config.expectation(kind);
    const std::string name(toString(kind));
    for (const auto& [search, label] :
         {std::pair{&e.primary_search, "primary_search"}, {&e.secondary_search, "secondary_search"}}) {
      std::string problem = checkSearch(*search, name + "." + label);
      if (!problem.empty()) return problem;
    }
    if (!std::isfinite(e.min_extent_m) || !std::isfinite(e.max_extent_m) ||
        e.min_extent_m < 0.0 || e.min_extent_m > e.max_extent_m) {
      return name + ": extents must satisfy 0 <= min_extent_m <= max_extent_m";
    }
    if (!std::isfinite(e.min_standoff_m) || !std::isfinite(e.max_standoff_m) ||
        e.min_standoff_m < 0.0 || e.min_standoff_m > e.max_standoff_m) {
      return name + ": standoffs must satisfy 0 <= min_standoff_m <= max_standoff_m";
    }
    if (!std::isfinite(e.continuation_min_m) || e.continuation_min_m < 0.0) {
      return name + ": continuation_min_m must be finite and >= 0";
    }
    if (!finitePositive(e.angle_tolerance_rad) || !std::isfinite(e.ambiguity_gap_m) ||
        !std::isfinite(e.consistency_tolerance_m) || e.min_support < 2) {
      return name + ": tolerances must be finite and positive, min_support >= 2";
    }
  }
  return checkHeadingFilterConfig(config.heading_filter);
}

}  // namespace bi::perception
