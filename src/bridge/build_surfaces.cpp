// Model → inspection surfaces (docs/bridge-format.md, "How surfaces are derived").

#include <algorithm>
#include <cmath>

#include "bridge/model.hpp"
#include "bridge/surface_ids.hpp"

namespace bi::bridge {
namespace {

using geometry::Vec3;

// +1 on the left face (+y), -1 on the right face (-y).
double sideSign(Face face) { return face == Face::Left ? 1.0 : -1.0; }

struct SpanExtent {
  double x0 = 0.0;  // polygon extent: the end spans reach the girder's ends
  double x1 = 0.0;
  double node_x0 = 0.0;  // node stations: the support centre lines
  double node_x1 = 0.0;
};

SpanExtent spanExtent(const Model& model, std::size_t span) {
  SpanExtent extent;
  extent.node_x0 = model.supports[span].x_m;
  extent.node_x1 = model.supports[span + 1].x_m;
  extent.x0 = span == 0 ? model.girderStartX() : extent.node_x0;
  extent.x1 = span + 1 == model.spanCount() ? model.girderEndX() : extent.node_x1;
  return extent;
}

// Stations over [x0, x1] that also include the node stations, so node feet lie on vertices.
std::vector<double> polygonStations(const Model& model, const SpanExtent& extent) {
  std::vector<double> stations = stationsBetween(model, extent.x0, extent.x1);
  if (stations.size() == 2) return stations;  // prismatic: the corners are enough
  stations.clear();
  auto add = [&](const std::vector<double>& more) {
    for (const double x : more) {
      if (stations.empty() || x > stations.back() + 1e-9) stations.push_back(x);
    }
  };
  if (extent.x0 < extent.node_x0) add(stationsBetween(model, extent.x0, extent.node_x0));
  add(stationsBetween(model, extent.node_x0, extent.node_x1));
  if (extent.x1 > extent.node_x1) add(stationsBetween(model, extent.node_x1, extent.x1));
  return stations;
}

// Deck flush with a vertical web: the girder's side face runs up to the deck top.
bool deckFlushWithWeb(const Model& model) {
  return model.girder.web_inclination_rad == 0.0 &&
         0.5 * model.girder.deck_width_m <= model.webTopHalfWidth() + 1e-9;
}

Vec3 webNormal(const Model& model, Face face) {
  const double theta = model.girder.web_inclination_rad;
  return Vec3(0.0, sideSign(face) * std::cos(theta), -std::sin(theta));
}

// A side sweep ends at a support's centre line, where the next span's sweep begins. An
// abutment seat deeper than the girder is wide sits under the sweep's end, about a metre below
// it where the girder is shallow: the sweep then ends `clearance` short of it instead (the
// soffit's sweeps end short of their supports the same way). `end` 0 is the sweep's start.
template <class NodeAt>
double clearOfAbutment(const Model& model, std::size_t support, int end, const NodeAt& node_at,
                       double clearance) {
  const double x = model.supports[support].x_m;
  if (model.supports[support].kind != SupportKind::Abutment) return x;
  const geometry::Aabb box = model.columnBox(support);
  const Vec3 p = node_at(x).position;
  const double dy = std::max({0.0, box.min.y() - p.y(), p.y() - box.max.y()});
  const double dz = std::max({0.0, box.min.z() - p.z(), p.z() - box.max.z()});
  const double across = std::hypot(dy, dz);
  if (across >= clearance) return x;
  const double along = std::sqrt(clearance * clearance - across * across);
  // The start end lies before the next span's side of the seat, the far end after it.
  return end == 0 ? box.max.x() + along : box.min.x() - along;
}

Surface girderFace(const Model& model, std::size_t span, Face face, const std::string& letters) {
  const SpanExtent extent = spanExtent(model, span);
  const double sign = sideSign(face);
  const bool flush = deckFlushWithWeb(model);
  Surface surface;
  surface.id = surfaceId(face, letters);
  surface.kind = SurfaceKind::Girder;
  surface.face = face;
  surface.standoff_m = model.inspection.standoff.girder_m;
  surface.index_along_bridge = static_cast<int>(span);
  surface.outward_normal = webNormal(model, face);
  const auto stations = polygonStations(model, extent);
  auto& ring = surface.polygon.vertices;
  for (const double x : stations) {
    ring.emplace_back(x, sign * model.bottomHalfWidth(x), model.girderBottomZ(x));
  }
  for (auto it = stations.rbegin(); it != stations.rend(); ++it) {
    const double x = *it;
    const double z = flush ? model.deckTopZ(x) : model.deckUndersideZ(x);
    ring.emplace_back(x, sign * model.webTopHalfWidth(), z);
  }
  orientOutward(surface.polygon, surface.outward_normal);
  // On a grade the web plane tilts along x too; the polygon knows its exact normal.
  const Vec3 exact = surface.polygon.normal();
  if (exact.dot(surface.outward_normal) > 0.5) surface.outward_normal = exact;

  // The node is at standoff along the web's normal and at the sweep altitude.
  const Vec3& n = surface.outward_normal;
  auto node = [&](double x) {
    const double z_node = model.girderTopZ(x) - model.inspection.sweep_below_top_m;
    const double z_foot = z_node - surface.standoff_m * n.z();
    const Vec3 foot(x, sign * model.webHalfWidthAt(x, z_foot), z_foot);
    return Node{0, foot + surface.standoff_m * n};
  };
  double x0 = clearOfAbutment(model, span, 0, node, surface.standoff_m);
  double x1 = clearOfAbutment(model, span + 1, 1, node, surface.standoff_m);
  if (x0 > x1) x0 = x1 = 0.5 * (x0 + x1);
  surface.nodes = {node(x0), node(x1)};
  surface.sweep_below_top_m = model.inspection.sweep_below_top_m;
  // docs/conventions.md: on the right face GR moves +x, on the left face GR moves -x.
  surface.routines = face == Face::Right ? std::array{Routine::GR, Routine::GL}
                                         : std::array{Routine::GL, Routine::GR};
  return surface;
}

Surface columnFace(const Model& model, std::size_t index, Face face, const std::string& letters) {
  const Support& support = model.supports[index];
  const double sign = sideSign(face);
  const double y = sign * 0.5 * support.depth_m;
  const double x0 = support.x_m - 0.5 * support.width_m;
  const double x1 = support.x_m + 0.5 * support.width_m;
  Surface surface;
  surface.id = surfaceId(face, letters);
  surface.kind = SurfaceKind::Column;
  surface.face = face;
  surface.standoff_m = model.inspection.standoff.column_m;
  surface.index_along_bridge = static_cast<int>(index);
  surface.outward_normal = Vec3(0.0, sign, 0.0);
  surface.polygon.vertices = {Vec3(x0, y, support.ground_z_m), Vec3(x1, y, support.ground_z_m),
                              Vec3(x1, y, model.girderBottomZ(x1)),
                              Vec3(x0, y, model.girderBottomZ(x0))};
  orientOutward(surface.polygon, surface.outward_normal);
  const double y_node = y + sign * surface.standoff_m;
  const double z_foot = support.ground_z_m + model.inspection.column_foot_clearance_m;
  // The top node is at the girder sweep altitude, beside the girder end it leads to.
  const double z_top = model.girderTopZ(support.x_m) - model.inspection.sweep_below_top_m;
  surface.nodes = {Node{0, Vec3(support.x_m, y_node, z_foot)},
                   Node{0, Vec3(support.x_m, y_node, z_top)}};
  surface.routines = {Routine::CU, Routine::CD};
  return surface;
}

// Half-width of a soffit (the bottom flange, narrower where the girder is deeper) or of the
// deck top at x.
double slabHalfWidth(const Model& model, Face face, double x) {
  return face == Face::Bottom ? model.bottomHalfWidth(x) : 0.5 * model.girder.deck_width_m;
}

// Where boundary `i` of `lanes` lies across a slab, as a fraction of its local half-width:
// -1 at the -y edge, +1 at the +y edge. Neighbouring lanes evaluate the same expression for
// their shared boundary, so they tile the slab without gap or overlap.
double laneBoundary(int i, int lanes) {
  return -1.0 + 2.0 * static_cast<double>(i) / static_cast<double>(lanes);
}

// The mean of the slab's half-width over [x0, x1]: the deck's is constant, the soffit's is
// integrated with trapezoids at the girder's stations.
double meanHalfWidth(const Model& model, Face face, double x0, double x1) {
  if (face == Face::Top || !(x1 > x0)) return slabHalfWidth(model, face, x0);  // constant
  const auto stations = stationsBetween(model, x0, x1);
  double integral = 0.0;
  for (std::size_t i = 1; i < stations.size(); ++i) {
    integral += 0.5 * (stations[i] - stations[i - 1]) *
                (slabHalfWidth(model, face, stations[i - 1]) + slabHalfWidth(model, face, stations[i]));
  }
  return integral / (x1 - x0);
}

// Soffit (bottom) or deck top of one span: lane `lane` (0 is the -y one) of `lanes` equal
// lanes across it, the whole span when `lanes` is 1.
Surface horizontalFace(const Model& model, std::size_t span, Face face,
                       const std::string& letters, int lane, int lanes) {
  const SpanExtent extent = spanExtent(model, span);
  const bool bottom = face == Face::Bottom;
  Surface surface;
  surface.id = laneSurfaceId(surfaceId(face, letters), lane, lanes);
  surface.kind = bottom ? SurfaceKind::Bottom : SurfaceKind::Top;
  surface.face = face;
  surface.standoff_m = model.inspection.standoff.of(surface.kind);
  surface.index_along_bridge = static_cast<int>(span);
  const auto stations = polygonStations(model, extent);
  // Lane boundaries at fixed fractions of the local width: soffit lanes narrow with the soffit.
  const double low = laneBoundary(lane, lanes);
  const double high = laneBoundary(lane + 1, lanes);
  const double centre = -1.0 + static_cast<double>(2 * lane + 1) / static_cast<double>(lanes);
  auto slabZ = [&](double x) { return bottom ? model.girderBottomZ(x) : model.deckTopZ(x); };
  auto edge = [&](double x, double fraction) {
    return Vec3(x, fraction * slabHalfWidth(model, face, x), slabZ(x));
  };
  auto& ring = surface.polygon.vertices;
  for (const double x : stations) ring.push_back(edge(x, low));
  for (auto it = stations.rbegin(); it != stations.rend(); ++it) ring.push_back(edge(*it, high));
  const Vec3 outward_hint(0.0, 0.0, bottom ? -1.0 : 1.0);
  orientOutward(surface.polygon, outward_hint);
  surface.outward_normal = surface.polygon.normal();
  if (surface.outward_normal.dot(outward_hint) <= 0.0) surface.outward_normal = outward_hint;
  auto node = [&](double x) {
    return Node{0, edge(x, centre) + surface.standoff_m * surface.outward_normal};
  };
  double x0 = extent.node_x0;
  double x1 = extent.node_x1;
  if (bottom) {
    // Under the girder the supports are in the way: the soffit sweep ends the standoff short of
    // each support's face, not at its centre line (which is inside the support).
    const Support& first = model.supports[span];
    const Support& second = model.supports[span + 1];
    x0 = first.x_m + 0.5 * first.width_m + surface.standoff_m;
    x1 = second.x_m - 0.5 * second.width_m - surface.standoff_m;
    if (x0 > x1) x0 = x1 = 0.5 * (x0 + x1);
  }
  surface.nodes = {node(x0), node(x1)};
  surface.routines = bottom ? std::array{Routine::BR, Routine::BL}
                            : std::array{Routine::TR, Routine::TL};
  // The sweep line sits at the fraction `centre` of the local half-width h(x), so it is
  // (1 - centre) h from the +y edge and (1 + centre) h from the -y edge.
  const double mean_half_width = meanHalfWidth(model, face, x0, x1);
  surface.slab_edges = SlabEdges{(1.0 - centre) * mean_half_width, (1.0 + centre) * mean_half_width};
  return surface;
}

}  // namespace

int slabLaneCount(const Model& model, std::size_t span, Face face) {
  if (span >= model.spanCount() || (face != Face::Bottom && face != Face::Top)) return 1;
  double widest = 0.0;
  for (const double x : polygonStations(model, spanExtent(model, span))) {
    widest = std::max(widest, 2.0 * slabHalfWidth(model, face, x));
  }
  const double lane_width = model.inspection.slab_lane_width_m;
  if (!(lane_width > 0.0) || !(widest > lane_width)) return 1;
  // Capped only so that the count fits an int; the reader refuses more than kMaxSlabLanes.
  return static_cast<int>(std::min(std::ceil(widest / lane_width), 1e6));
}

Surfaces buildSurfaces(const Model& model) {
  Surfaces out;
  out.from_model = true;
  if (model.supports.size() < 2) return out;
  // One letter per position along the bridge: column, span, column, ... (abutments get none).
  std::vector<std::string> column_letters(model.supports.size());
  std::vector<std::string> span_letters(model.spanCount());
  std::size_t position = 0;
  for (std::size_t i = 0; i < model.supports.size(); ++i) {
    if (model.supports[i].kind == SupportKind::Column) column_letters[i] = positionLetters(position++);
    if (i < model.spanCount()) span_letters[i] = positionLetters(position++);
  }
  for (const Face face : {Face::Right, Face::Left}) {
    if (!model.inspection.inspects(face)) continue;
    for (std::size_t i = 0; i < model.supports.size(); ++i) {
      if (model.supports[i].kind == SupportKind::Column) {
        out.surfaces.push_back(columnFace(model, i, face, column_letters[i]));
      }
      if (i < model.spanCount()) out.surfaces.push_back(girderFace(model, i, face, span_letters[i]));
    }
  }
  for (const Face face : {Face::Bottom, Face::Top}) {
    if (!model.inspection.inspects(face)) continue;
    for (std::size_t span = 0; span < model.spanCount(); ++span) {
      // A hand-built Model is not checked by the reader: cap its lanes here.
      const int lanes = std::min(slabLaneCount(model, span, face), ModelLimits::kMaxSlabLanes);
      for (int lane = 0; lane < lanes; ++lane) {
        out.surfaces.push_back(horizontalFace(model, span, face, span_letters[span], lane, lanes));
      }
    }
  }
  numberNodes(out);
  return out;
}

}  // namespace bi::bridge
