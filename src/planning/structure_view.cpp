#include "planning/structure_view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/polygon.hpp"
#include "geometry/ray.hpp"

namespace bi::planning {
namespace {

using geometry::Vec2;
using geometry::Vec3;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double distanceToSegment2(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double distanceToRing(const std::vector<Vec2>& ring, const Vec2& p) {
  double best = kInfinity;
  for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
    best = std::min(best, distanceToSegment2(p, ring[i], ring[(i + 1) % n]));
  }
  return best;
}

bool ringContains(const std::vector<Vec2>& ring, const Vec2& p) {
  return geometry::Polygon2{ring}.contains(p);
}

double distanceToBox(const geometry::Aabb& box, const Vec3& p) {
  const Vec3 below = (box.min - p).cwiseMax(0.0);
  const Vec3 above = (p - box.max).cwiseMax(0.0);
  return (below + above).norm();
}

bool boxesOverlap(const geometry::Aabb& a, const geometry::Aabb& b) {
  return (a.min.array() <= b.max.array()).all() && (b.min.array() <= a.max.array()).all();
}

// Parameter along ab (in [0, 1]) where it crosses segment cd, if it does at a single point.
std::optional<double> crossingParameter(const Vec2& a, const Vec2& b, const Vec2& c,
                                        const Vec2& d) {
  const Vec2 r = b - a;
  const Vec2 s = d - c;
  const double denominator = r.x() * s.y() - r.y() * s.x();
  if (std::abs(denominator) < 1e-15) return std::nullopt;  // parallel: midpoints decide
  const Vec2 ac = c - a;
  const double t = (ac.x() * s.y() - ac.y() * s.x()) / denominator;
  const double u = (ac.x() * r.y() - ac.y() * r.x()) / denominator;
  if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return t;
}

}  // namespace

StructureView::StructureView(const bridge::Surfaces& surfaces, const bridge::Solids* solids,
                             ReferenceRules rules)
    : rules_(rules) {
  for (const auto& surface : surfaces.surfaces) {
    const auto& vertices = surface.polygon.vertices;
    if (vertices.size() < 3) continue;
    FlatPolygon flat;
    flat.name = surface.id;
    flat.origin = vertices[0];
    flat.normal = surface.polygon.normal();
    if (flat.normal.squaredNorm() == 0.0) continue;  // degenerate: nothing to see or to cross
    flat.u = (vertices[1] - vertices[0]).normalized();
    if (!flat.u.allFinite() || std::abs(flat.u.dot(flat.normal)) > 1e-6) {
      flat.u = flat.normal.unitOrthogonal();
    }
    flat.v = flat.normal.cross(flat.u);
    for (const auto& vertex : vertices) {
      const Vec3 local = vertex - flat.origin;
      flat.ring.emplace_back(local.dot(flat.u), local.dot(flat.v));
      flat.bounds.extend(vertex);
    }
    polygons_.push_back(std::move(flat));
  }
  if (solids != nullptr) {
    for (const auto& part : solids->parts) part_names_.push_back(part.name);
    const auto& mesh = solids->mesh;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      const auto& t = mesh.triangles[i];
      SolidTriangle triangle{mesh.vertices[t.a], mesh.vertices[t.b], mesh.vertices[t.c], {}, 0};
      triangle.bounds.extend(triangle.a);
      triangle.bounds.extend(triangle.b);
      triangle.bounds.extend(triangle.c);
      triangle.part = i < mesh.tags.size() ? mesh.tags[i] : 0;
      triangles_.push_back(triangle);
    }
    // Columns and abutments are boxes: their bounds are their shape.
    std::vector<std::optional<geometry::Aabb>> boxes(solids->parts.size());
    for (const SolidTriangle& triangle : triangles_) {
      if (triangle.part >= solids->parts.size()) continue;
      const bridge::SolidKind kind = solids->parts[triangle.part].kind;
      if (kind != bridge::SolidKind::Column && kind != bridge::SolidKind::Abutment) continue;
      auto& box = boxes[triangle.part];
      if (!box) box = geometry::Aabb{};
      box->extend(triangle.bounds.min);
      box->extend(triangle.bounds.max);
    }
    for (std::size_t part = 0; part < boxes.size(); ++part) {
      if (boxes[part]) supports_.push_back({*boxes[part], solids->parts[part].name});
    }
  }
}

double StructureView::distanceTo(const FlatPolygon& polygon, const Vec3& point) const {
  const Vec3 local = point - polygon.origin;
  const Vec2 in_plane(local.dot(polygon.u), local.dot(polygon.v));
  if (ringContains(polygon.ring, in_plane)) return std::abs(local.dot(polygon.normal));
  // Outside the outline: the nearest point is on its boundary (Pythagoras over the plane).
  const double off_plane = local.dot(polygon.normal);
  const double along = distanceToRing(polygon.ring, in_plane);
  return std::sqrt(off_plane * off_plane + along * along);
}

double StructureView::distanceToSurfaces(const Vec3& point) const {
  double best = kInfinity;
  for (const auto& polygon : polygons_) {
    if (distanceToBox(polygon.bounds, point) >= best) continue;
    best = std::min(best, distanceTo(polygon, point));
  }
  return best;
}

bool StructureView::crossesInterior(const FlatPolygon& polygon, const Vec3& a,
                                    const Vec3& b) const {
  const double tolerance = rules_.contact_tolerance_m;
  const auto project = [&](const Vec3& p) {
    const Vec3 local = p - polygon.origin;
    return Vec2(local.dot(polygon.u), local.dot(polygon.v));
  };
  const auto deepInside = [&](const Vec2& p) {
    return ringContains(polygon.ring, p) && distanceToRing(polygon.ring, p) > tolerance;
  };
  const double da = (a - polygon.origin).dot(polygon.normal);
  const double db = (b - polygon.origin).dot(polygon.normal);
  if (std::abs(da) <= tolerance && std::abs(db) <= tolerance) {
    // In the polygon's plane (the photo form): cut the segment at the outline's edges and ask
    // whether any piece runs inside.
    const Vec2 a2 = project(a);
    const Vec2 b2 = project(b);
    std::vector<double> cuts{0.0, 1.0};
    for (std::size_t i = 0, n = polygon.ring.size(); i < n; ++i) {
      if (const auto t = crossingParameter(a2, b2, polygon.ring[i], polygon.ring[(i + 1) % n])) {
        cuts.push_back(*t);
      }
    }
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      if (cuts[i + 1] - cuts[i] < 1e-9) continue;
      if (deepInside(a2 + 0.5 * (cuts[i] + cuts[i + 1]) * (b2 - a2))) return true;
    }
    return false;
  }
  const bool crosses = (da > tolerance && db < -tolerance) || (da < -tolerance && db > tolerance);
  if (!crosses) return false;
  const Vec3 hit = a + (da / (da - db)) * (b - a);
  return deepInside(project(hit));
}

std::optional<ReferenceLoss> StructureView::throughSolid(const Vec3& a, const Vec3& b) const {
  const double length = (b - a).norm();
  if (length <= 2.0 * rules_.contact_tolerance_m || triangles_.empty()) return std::nullopt;
  const geometry::Ray ray{a, (b - a) / length};
  geometry::Aabb span;
  span.extend(a);
  span.extend(b);
  for (const auto& triangle : triangles_) {
    if (!boxesOverlap(span, triangle.bounds)) continue;
    const auto t = geometry::intersectTriangle(ray, triangle.a, triangle.b, triangle.c);
    if (t && *t > rules_.contact_tolerance_m && *t < length - rules_.contact_tolerance_m) {
      ReferenceLoss loss;
      loss.reason = LossReason::ThroughSolid;
      loss.where = a + *t * ray.direction;
      loss.what = triangle.part < part_names_.size() ? part_names_[triangle.part] : "structure";
      return loss;
    }
  }
  return std::nullopt;
}

std::optional<ReferenceLoss> StructureView::nearSupport(const Vec3& a, const Vec3& b) const {
  const double clearance = rules_.support_clearance_m;
  if (!(clearance > 0.0) || supports_.empty()) return std::nullopt;
  const double length = (b - a).norm();
  constexpr double kStep = 0.2;  // m: the distance is sampled, to within half a step
  const int steps = std::max(1, static_cast<int>(std::ceil(length / kStep)));
  for (const SupportBox& support : supports_) {
    // A node may sit nearer than the clearance (a girder's end beside an abutment): the flight
    // must then come no nearer than its ends are.
    const double from_a = distanceToBox(support.box, a);
    const double from_b = distanceToBox(support.box, b);
    if (from_a > clearance + length && from_b > clearance + length) {
      continue;  // too far for any point between to come near
    }
    const double allowed = std::min({clearance, from_a, from_b});
    // Report the closest pass, not the first sample inside the limit.
    double closest = kInfinity;
    Vec3 where = a;
    for (int k = 1; k < steps; ++k) {
      const Vec3 point = a + (b - a) * (static_cast<double>(k) / steps);
      const double distance = distanceToBox(support.box, point);
      if (distance < closest) {
        closest = distance;
        where = point;
      }
    }
    if (closest < allowed - 0.5 * kStep) {
      return ReferenceLoss{LossReason::NearSupport, where, closest, support.name};
    }
  }
  return std::nullopt;
}

std::optional<ReferenceLoss> StructureView::checkFlight(const Vec3& a, const Vec3& b) const {
  if (!a.allFinite() || !b.allFinite()) {
    return ReferenceLoss{LossReason::OutOfRange, a, kInfinity, "a non-finite position"};
  }
  const double length = (b - a).norm();
  const Vec3 direction = length > 0.0 ? Vec3((b - a) / length) : Vec3::Zero();
  const double range = rules_.lidar_range_m;
  const double min_step = std::max(rules_.min_sample_step_m, 1e-3);
  for (double s = 0.0;;) {
    const Vec3 point = a + s * direction;
    const double distance = distanceToSurfaces(point);
    if (!(distance <= range)) return ReferenceLoss{LossReason::OutOfRange, point, distance, {}};
    if (s >= length) break;
    s = std::min(length, s + std::max(range - distance, min_step));
  }
  for (const auto& polygon : polygons_) {
    if (crossesInterior(polygon, a, b)) {
      return ReferenceLoss{LossReason::ThroughSurface, a, 0.0, "surface " + polygon.name};
    }
  }
  if (auto loss = throughSolid(a, b)) return loss;
  return nearSupport(a, b);
}

std::optional<std::string> StructureView::containingStructure(const Vec3& point) const {
  if (!triangles_.empty()) {
    // Parity of crossings along one ray, per part: odd means inside that closed solid. The
    // direction is skewed so the ray does not run along the axis-aligned faces bridges have.
    const geometry::Ray up{point, Vec3(0.1234, 0.2345, 0.9641).normalized()};
    const auto insideOf = [&](const Vec3& origin) {
      geometry::Ray ray = up;
      ray.origin = origin;
      std::vector<int> crossings(part_names_.size() + 1, 0);
      for (const auto& triangle : triangles_) {
        if (geometry::intersectTriangle(ray, triangle.a, triangle.b, triangle.c)) {
          ++crossings[std::min(triangle.part, part_names_.size())];
        }
      }
      std::vector<bool> inside(crossings.size());
      for (std::size_t part = 0; part < crossings.size(); ++part) inside[part] = crossings[part] % 2 == 1;
      return inside;
    };
    // Inside only when deeper than the contact tolerance: a node placed exactly on a face
    // (an abutment's side flush with the sweep line) touches it and is outside.
    std::vector<bool> inside = insideOf(point);
    const double d = rules_.contact_tolerance_m;
    for (const Vec3& offset : {Vec3(d, 0, 0), Vec3(-d, 0, 0), Vec3(0, d, 0), Vec3(0, -d, 0),
                               Vec3(0, 0, d), Vec3(0, 0, -d)}) {
      if (std::none_of(inside.begin(), inside.end(), [](bool b) { return b; })) break;
      const auto moved = insideOf(point + offset);
      for (std::size_t part = 0; part < inside.size(); ++part) inside[part] = inside[part] && moved[part];
    }
    for (std::size_t part = 0; part < inside.size(); ++part) {
      if (inside[part]) return part < part_names_.size() ? part_names_[part] : std::string("structure");
    }
    return std::nullopt;
  }
  for (const auto& polygon : polygons_) {
    const Vec3 local = point - polygon.origin;
    if (std::abs(local.dot(polygon.normal)) > rules_.contact_tolerance_m) continue;
    const Vec2 in_plane(local.dot(polygon.u), local.dot(polygon.v));
    if (ringContains(polygon.ring, in_plane) &&
        distanceToRing(polygon.ring, in_plane) > rules_.contact_tolerance_m) {
      return "surface " + polygon.name;
    }
  }
  return std::nullopt;
}

}  // namespace bi::planning
