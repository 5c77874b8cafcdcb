#include "bridge/model.hpp"

#include <algorithm>
#include <cmath>

namespace bi::bridge {

double Standoffs::of(SurfaceKind kind) const {
  switch (kind) {
    case SurfaceKind::Girder: return girder_m;
    case SurfaceKind::Column: return column_m;
    case SurfaceKind::Bottom: return bottom_m;
    case SurfaceKind::Top: return top_m;
  }
  return girder_m;
}

bool Inspection::inspects(Face face) const {
  switch (face) {
    case Face::Left: return left;
    case Face::Right: return right;
    case Face::Bottom: return bottom;
    case Face::Top: return top;
  }
  return false;
}

std::size_t Model::columnCount() const {
  return static_cast<std::size_t>(std::count_if(supports.begin(), supports.end(), [](const auto& s) {
    return s.kind == SupportKind::Column;
  }));
}

double Model::deckTopZ(double x) const {
  const double linear = profile.start_z_m + profile.grade * x;
  if (!profile.curve || x <= profile.curve->start_x_m) return linear;
  const VerticalCurve& curve = *profile.curve;
  const double s = std::min(x - curve.start_x_m, curve.length_m);
  // A parabolic vertical curve: the grade changes linearly from `grade` to `end_grade`.
  const double along_curve = profile.start_z_m + profile.grade * curve.start_x_m +
                             profile.grade * s +
                             (curve.end_grade - profile.grade) * s * s / (2.0 * curve.length_m);
  const double beyond = x - curve.start_x_m - s;
  return along_curve + curve.end_grade * beyond;
}

double Model::girderDepth(double x) const {
  const auto& depths = girder.depth_at_supports_m;
  if (supports.size() < 2 || depths.size() != supports.size()) {
    return depths.empty() ? 0.0 : depths.front();
  }
  if (x <= supports.front().x_m) return depths.front();
  if (x >= supports.back().x_m) return depths.back();
  const auto after = std::upper_bound(supports.begin(), supports.end(), x,
                                      [](double value, const Support& s) { return value < s.x_m; });
  const auto span = static_cast<std::size_t>(after - supports.begin()) - 1;
  const double t = (x - supports[span].x_m) / spanLength(span);
  const double d0 = depths[span];
  const double d1 = depths[span + 1];
  if (girder.mid_span_depth_m) {
    const double dm = *girder.mid_span_depth_m;
    const double u = t < 0.5 ? 1.0 - 2.0 * t : 2.0 * t - 1.0;  // 1 at a support, 0 mid-span
    const double d_end = t < 0.5 ? d0 : d1;
    return girder.haunch == Haunch::Linear ? dm + (d_end - dm) * u : dm + (d_end - dm) * u * u;
  }
  if (girder.haunch == Haunch::Linear) return d0 + (d1 - d0) * t;
  // Parabolic haunch with a horizontal tangent at the shallower end.
  return d0 >= d1 ? d1 + (d0 - d1) * (1.0 - t) * (1.0 - t) : d0 + (d1 - d0) * t * t;
}

double Model::groundZ(double x) const {
  if (!terrain.empty()) {
    if (x <= terrain.front().x_m) return terrain.front().z_m;
    if (x >= terrain.back().x_m) return terrain.back().z_m;
    const auto after = std::upper_bound(
        terrain.begin(), terrain.end(), x,
        [](double value, const TerrainPoint& p) { return value < p.x_m; });
    const TerrainPoint& b = *after;
    const TerrainPoint& a = *(after - 1);
    return a.z_m + (b.z_m - a.z_m) * (x - a.x_m) / (b.x_m - a.x_m);
  }
  if (supports.empty()) return 0.0;
  if (x <= supports.front().x_m) return supports.front().ground_z_m;
  if (x >= supports.back().x_m) return supports.back().ground_z_m;
  const auto after = std::upper_bound(supports.begin(), supports.end(), x,
                                      [](double value, const Support& s) { return value < s.x_m; });
  const Support& b = *after;
  const Support& a = *(after - 1);
  return a.ground_z_m + (b.ground_z_m - a.ground_z_m) * (x - a.x_m) / (b.x_m - a.x_m);
}

double Model::webTopHalfWidth() const {
  double min_depth = *std::min_element(girder.depth_at_supports_m.begin(),
                                       girder.depth_at_supports_m.end());
  if (girder.mid_span_depth_m) min_depth = std::min(min_depth, *girder.mid_span_depth_m);
  // The webs are planes: fixed at the top, so a deeper section has a narrower soffit.
  return 0.5 * girder.bottom_width_m +
         (min_depth - girder.deck_thickness_m) * std::tan(girder.web_inclination_rad);
}

double Model::webHalfWidthAt(double x, double z) const {
  return webTopHalfWidth() - (deckUndersideZ(x) - z) * std::tan(girder.web_inclination_rad);
}

double Model::girderStartX() const {
  return supports.front().x_m - 0.5 * supports.front().width_m;
}

double Model::girderEndX() const { return supports.back().x_m + 0.5 * supports.back().width_m; }

geometry::Aabb Model::columnBox(std::size_t index) const {
  const Support& s = supports[index];
  const double x0 = s.x_m - 0.5 * s.width_m;
  const double x1 = s.x_m + 0.5 * s.width_m;
  // A column reaches up to the highest point of the soffit over its width, and a little into
  // the girder, so that no gap opens under a sloping or haunched soffit. No higher: a pier
  // deeper across than the girder's bottom (VTTI's 8 m piers under a 5.2 m soffit at the
  // haunch, its webs leaning out) would otherwise stand out of the webs up to mid-depth, where
  // the side sweeps fly. An abutment is a seat under the girder's end: it stops at the soffit.
  constexpr double kColumnEmbedment_m = 0.1;
  const double lowest = std::min({girderBottomZ(x0), girderBottomZ(s.x_m), girderBottomZ(x1)});
  const double highest = std::max({girderBottomZ(x0), girderBottomZ(s.x_m), girderBottomZ(x1)});
  const double top = s.kind == SupportKind::Abutment
                         ? lowest
                         : highest + kColumnEmbedment_m;
  geometry::Aabb box;
  box.extend(geometry::Vec3(x0, -0.5 * s.depth_m, s.ground_z_m));
  box.extend(geometry::Vec3(x1, 0.5 * s.depth_m, top));
  return box;
}

geometry::Aabb Model::bounds() const {
  geometry::Aabb box;
  for (std::size_t i = 0; i < supports.size(); ++i) box.extend(columnBox(i));
  const double half = 0.5 * std::max(girder.deck_width_m, 2.0 * webTopHalfWidth());
  for (std::size_t span = 0; span < spanCount(); ++span) {
    for (const double x : stationsBetween(*this, supports[span].x_m, supports[span + 1].x_m)) {
      box.extend(geometry::Vec3(x, -half, girderBottomZ(x)));
      box.extend(geometry::Vec3(x, half, deckTopZ(x)));
    }
  }
  for (const double x : {girderStartX(), girderEndX()}) {
    box.extend(geometry::Vec3(x, -half, girderBottomZ(x)));
    box.extend(geometry::Vec3(x, half, deckTopZ(x)));
  }
  return box;
}

std::vector<double> stationsBetween(const Model& model, double x0, double x1) {
  const auto& depths = model.girder.depth_at_supports_m;
  const bool constant_depth =
      !model.girder.mid_span_depth_m &&
      std::all_of(depths.begin(), depths.end(), [&](double d) { return d == depths.front(); });
  bool curved = false;
  if (model.profile.curve) {
    const double c0 = model.profile.curve->start_x_m;
    const double c1 = c0 + model.profile.curve->length_m;
    curved = c0 < x1 && c1 > x0;
  }
  if (constant_depth && !curved) return {x0, x1};
  constexpr double kMaxSpacing_m = 2.0;
  constexpr double kMaxStations = 400.0;
  const double count = std::clamp(std::ceil((x1 - x0) / kMaxSpacing_m), 1.0, kMaxStations);
  const auto n = static_cast<std::size_t>(count);
  std::vector<double> stations;
  stations.reserve(n + 1);
  for (std::size_t i = 0; i <= n; ++i) {
    stations.push_back(x0 + (x1 - x0) * static_cast<double>(i) / count);
  }
  stations.back() = x1;
  return stations;
}

}  // namespace bi::bridge
