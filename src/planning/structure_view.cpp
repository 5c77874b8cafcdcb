#include "planning/structure_view.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "geometry/distance.hpp"
#include "geometry/polygon.hpp"
#include "geometry/ray.hpp"

namespace bi::planning {
namespace {

using geometry::distanceToBox;
using geometry::Vec2;
using geometry::Vec3;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// The clearance is sampled along a hop: the next sample is as far on as the slack allows (the
// distance is 1-Lipschitz, the limit grows at kClearanceGrowth), but never closer than this,
// so a pass between two samples can dip below the limit by at most (1 + growth) / 2 of it.
constexpr double kClearanceStep_m = 0.1;
// Slack beyond this is not looked for: it bounds the step (and the work per sample) in the open.
constexpr double kClearanceSlackCap_m = 10.0;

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
    : rules_(rules), solids_(solids) {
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
    part_clearance_.assign(part_names_.size() + 1, std::max(0.0, rules_.hop_clearance_m));
    part_in_view_.assign(part_names_.size() + 1, false);
    for (std::size_t part = 0; part < solids->parts.size(); ++part) {
      const bridge::SolidKind kind = solids->parts[part].kind;
      part_in_view_[part] = kind != bridge::SolidKind::Terrain && kind != bridge::SolidKind::Clutter;
      if (kind == bridge::SolidKind::Column || kind == bridge::SolidKind::Abutment) {
        part_clearance_[part] = std::max(part_clearance_[part], rules_.support_clearance_m);
      }
    }
    max_part_clearance_ = *std::max_element(part_clearance_.begin(), part_clearance_.end());
    const auto& mesh = solids->mesh;
    std::vector<BvhTriangle> all, in_view;
    all.reserve(mesh.triangles.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      const auto& t = mesh.triangles[i];
      const std::size_t tag = i < mesh.tags.size() ? mesh.tags[i] : 0;
      BvhTriangle triangle{mesh.vertices[t.a], mesh.vertices[t.b], mesh.vertices[t.c],
                           std::min(tag, part_names_.size())};
      solids_box_.extend(triangle.a);
      solids_box_.extend(triangle.b);
      solids_box_.extend(triangle.c);
      all.push_back(triangle);
      if (part_in_view_[triangle.part]) in_view.push_back(triangle);
    }
    solids_bvh_ = TriangleBvh(std::move(all));
    in_view_bvh_ = TriangleBvh(std::move(in_view));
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

double StructureView::distanceInView(const Vec3& point) const {
  return nearestSolid(point, distanceToSurfaces(point), true);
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
  if (length <= 2.0 * rules_.contact_tolerance_m || solids_bvh_.empty()) return std::nullopt;
  const geometry::Ray ray{a, (b - a) / length};
  // The first crossing along the segment is the one reported.
  double first = kInfinity;
  std::size_t part = 0;
  solids_bvh_.visitSegment(a, b, [&](const BvhTriangle& triangle) {
    const auto t = geometry::intersectTriangle(ray, triangle.a, triangle.b, triangle.c);
    if (t && *t > rules_.contact_tolerance_m && *t < length - rules_.contact_tolerance_m &&
        *t < first) {
      first = *t;
      part = triangle.part;
    }
    return false;
  });
  if (!std::isfinite(first)) return std::nullopt;
  ReferenceLoss loss;
  loss.reason = LossReason::ThroughSolid;
  loss.where = a + first * ray.direction;
  loss.what = partName(part);
  return loss;
}

const std::string& StructureView::partName(std::size_t part) const {
  static const std::string kUntagged = "structure";
  return part < part_names_.size() ? part_names_[part] : kUntagged;
}

double StructureView::clearance(const Vec3& point) const {
  return nearestSolid(point, kInfinity, false);
}

// The least of `best` and the distance to the solids (only those in view when asked).
double StructureView::nearestSolid(const Vec3& point, double best, bool in_view_only) const {
  const TriangleBvh& bvh = in_view_only ? in_view_bvh_ : solids_bvh_;
  bvh.visitNear(point, best, 0.0, [&](const BvhTriangle& t, double& bound) {
    bound = std::min(bound, geometry::distanceToTriangle(point, t.a, t.b, t.c));
  });
  return best;
}

// The triangle's cut by the plane z = p.z is a segment (or nothing); its distance from p in
// that plane is at least the 3D distance to the triangle, so boxes farther than the best so
// far are skipped as in nearestSolid.
double StructureView::horizontalDistanceInView(const Vec3& point) const {
  double best = kInfinity;
  const double z = point.z();
  in_view_bvh_.visitNear(point, best, 0.0, [&](const BvhTriangle& t, double& bound) {
    const Vec3* v[3] = {&t.a, &t.b, &t.c};
    Vec2 cut[2];
    int n = 0;
    for (int i = 0; i < 3 && n < 2; ++i) {
      const Vec3& a = *v[i];
      const Vec3& b = *v[(i + 1) % 3];
      if ((a.z() - z) * (b.z() - z) > 0.0) continue;  // the edge is wholly above or below
      if (a.z() == b.z()) {
        if (a.z() != z) continue;
        cut[0] = Vec2(a.x(), a.y());  // the edge lies in the plane: it is the cut
        cut[1] = Vec2(b.x(), b.y());
        n = 2;
        break;
      }
      const double f = (z - a.z()) / (b.z() - a.z());
      cut[n++] = Vec2(a.x() + f * (b.x() - a.x()), a.y() + f * (b.y() - a.y()));
    }
    if (n == 0) return;
    if (n == 1) cut[1] = cut[0];
    bound = std::min(bound, distanceToSegment2(Vec2(point.x(), point.y()), cut[0], cut[1]));
  });
  return best;
}

std::optional<ClosestApproach> StructureView::closestApproach(std::span<const Vec3> points) const {
  if (solids_bvh_.empty() || points.empty()) return std::nullopt;
  constexpr double kMinStep_m = 0.05;
  ClosestApproach closest{clearance(points.front()), points.front()};
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Vec3& a = points[i];
    const Vec3 d = points[i + 1] - a;
    const double length = d.norm();
    double here = clearance(a);
    for (double s = 0.0; s < length;) {
      s = std::min(length, s + std::max(kMinStep_m, here - closest.distance_m));
      const Vec3 p = a + d * (s / length);
      here = clearance(p);
      if (here < closest.distance_m) closest = {here, p};
    }
  }
  return closest;
}

std::optional<ReferenceLoss> StructureView::tooClose(std::span<const Vec3> points) const {
  const bool any = std::any_of(part_clearance_.begin(), part_clearance_.end(),
                               [](double c) { return c > 0.0; });
  if (!any || solids_bvh_.empty() || points.size() < 2) return std::nullopt;
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) total += (points[i + 1] - points[i]).norm();
  // How near the structure the ends are: the hop may come that near there, no nearer.
  const double from_first = clearance(points.front());
  const double from_last = clearance(points.back());
  std::vector<double> allowed(part_clearance_.size());
  double flown = 0.0;  // along the hop, from its first end to the current segment's start
  ReferenceLoss worst;
  double worst_slack = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Vec3& a = points[i];
    const Vec3& b = points[i + 1];
    const double length = (b - a).norm();
    const Vec3 direction = length > 0.0 ? Vec3((b - a) / length) : Vec3::Zero();
    for (double t = 0.0;;) {
      const Vec3 point = a + t * direction;
      const double s = flown + t;
      for (std::size_t part = 0; part < allowed.size(); ++part) {
        allowed[part] = std::min({part_clearance_[part], from_first + kClearanceGrowth * s,
                                  from_last + kClearanceGrowth * (total - s)});
      }
      double slack = kClearanceSlackCap_m;
      std::size_t nearest_part = 0;
      double nearest = kInfinity;
      // A triangle can matter only when its distance less its part's limit is below the
      // slack so far: boxes are skipped against the largest limit.
      solids_bvh_.visitNear(point, slack, max_part_clearance_,
                            [&](const BvhTriangle& tri, double& bound) {
                              const double d = geometry::distanceToTriangle(point, tri.a, tri.b, tri.c);
                              if (d - allowed[tri.part] < bound) {
                                bound = d - allowed[tri.part];
                                nearest_part = tri.part;
                                nearest = d;
                              }
                            });
      // A hair of tolerance: at an end the distance and the limit are the same number.
      if (slack < -1e-9 && slack < worst_slack) {
        worst_slack = slack;
        worst.reason = LossReason::TooClose;
        worst.where = point;
        worst.distance_m = nearest;
        worst.allowed_m = allowed[nearest_part];
        worst.what = partName(nearest_part);
      }
      if (t >= length) break;
      t = std::min(length, t + std::max(slack / (1.0 + kClearanceGrowth), kClearanceStep_m));
    }
    flown += length;
  }
  // The worst pass, not the first: the one to act on.
  if (worst.reason != LossReason::None) return worst;
  return std::nullopt;
}

std::optional<ReferenceLoss> StructureView::checkSegment(const Vec3& a, const Vec3& b) const {
  const double length = (b - a).norm();
  const Vec3 direction = length > 0.0 ? Vec3((b - a) / length) : Vec3::Zero();
  const double range = rules_.lidar_range_m;
  const double min_step = std::max(rules_.min_sample_step_m, 1e-3);
  for (double s = 0.0;;) {
    const Vec3 point = a + s * direction;
    const double distance = distanceInView(point);
    if (!(distance <= range)) {
      return ReferenceLoss{LossReason::OutOfRange, point, distance, 0.0, {}};
    }
    if (s >= length) break;
    s = std::min(length, s + std::max(range - distance, min_step));
  }
  for (const auto& polygon : polygons_) {
    if (crossesInterior(polygon, a, b)) {
      return ReferenceLoss{LossReason::ThroughSurface, a, 0.0, 0.0, "surface " + polygon.name};
    }
  }
  return throughSolid(a, b);
}

std::optional<ReferenceLoss> StructureView::checkFlight(const Vec3& a, const Vec3& b) const {
  const std::array<Vec3, 2> points{a, b};
  return checkHop(points);
}

std::optional<ReferenceLoss> StructureView::checkHop(std::span<const Vec3> points) const {
  for (const Vec3& point : points) {
    if (!point.allFinite()) {
      return ReferenceLoss{LossReason::OutOfRange, points.front(), kInfinity, 0.0,
                           "a non-finite position"};
    }
  }
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    if (auto loss = checkSegment(points[i], points[i + 1])) return loss;
  }
  return tooClose(points);
}

std::optional<std::string> StructureView::containingStructure(const Vec3& point) const {
  if (!solids_bvh_.empty()) {
    // Parity of crossings along one ray, per part: odd means inside that closed solid. The
    // direction is skewed so the ray does not run along the axis-aligned faces bridges have.
    const geometry::Ray up{point, Vec3(0.1234, 0.2345, 0.9641).normalized()};
    const auto insideOf = [&](const Vec3& origin) {
      geometry::Ray ray = up;
      ray.origin = origin;
      std::vector<int> crossings(part_names_.size() + 1, 0);
      // Past the solids' box nothing is crossed.
      const double reach = geometry::distanceToBox(solids_box_, origin) +
                           solids_box_.extent().norm() + 1.0;
      solids_bvh_.visitSegment(origin, origin + reach * ray.direction, [&](const BvhTriangle& t) {
        if (geometry::intersectTriangle(ray, t.a, t.b, t.c)) ++crossings[t.part];
        return false;
      });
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
