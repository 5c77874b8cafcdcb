#include "geometry/polygon.hpp"

#include <algorithm>
#include <cmath>

namespace bi::geometry {
namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Orientation of c relative to the directed line ab: +1 left, -1 right, 0 collinear.
int orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double value = cross(b - a, c - a);
  const double scale = std::max({1.0, (b - a).squaredNorm(), (c - a).squaredNorm()});
  if (std::abs(value) <= 1e-12 * scale) return 0;
  return value > 0 ? 1 : -1;
}

bool onSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return p.x() <= std::max(a.x(), b.x()) && p.x() >= std::min(a.x(), b.x()) &&
         p.y() <= std::max(a.y(), b.y()) && p.y() >= std::min(a.y(), b.y());
}

}  // namespace

bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = orientation(a, b, c);
  const int o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a);
  const int o4 = orientation(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && onSegment(a, b, c)) return true;
  if (o2 == 0 && onSegment(a, b, d)) return true;
  if (o3 == 0 && onSegment(c, d, a)) return true;
  if (o4 == 0 && onSegment(c, d, b)) return true;
  return false;
}

double Polygon2::signedArea() const {
  double twice = 0.0;
  for (std::size_t i = 0, n = vertices.size(); i < n; ++i) {
    twice += cross(vertices[i], vertices[(i + 1) % n]);
  }
  return 0.5 * twice;
}

Vec2 Polygon2::centroid() const {
  const double a = signedArea();
  if (vertices.empty()) return Vec2::Zero();
  if (std::abs(a) < 1e-15) {
    Vec2 mean = Vec2::Zero();
    for (const auto& v : vertices) mean += v;
    return mean / static_cast<double>(vertices.size());
  }
  Vec2 sum = Vec2::Zero();
  for (std::size_t i = 0, n = vertices.size(); i < n; ++i) {
    const Vec2& p = vertices[i];
    const Vec2& q = vertices[(i + 1) % n];
    sum += (p + q) * cross(p, q);
  }
  return sum / (6.0 * a);
}

std::optional<std::pair<std::size_t, std::size_t>> Polygon2::firstSelfIntersection() const {
  const std::size_t n = vertices.size();
  if (n < 3) return std::nullopt;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      if (adjacent) {
        // Adjacent edges share a vertex; they are bad only when they fold back onto each other.
        const std::size_t shared = (j == i + 1) ? j : i;
        const Vec2& prev = vertices[(shared + n - 1) % n];
        const Vec2& here = vertices[shared];
        const Vec2& next = vertices[(shared + 1) % n];
        if (orientation(prev, here, next) == 0 && (prev - here).dot(next - here) > 0) {
          return std::make_pair(i, j);
        }
        continue;
      }
      if (segmentsIntersect(vertices[i], vertices[(i + 1) % n], vertices[j],
                            vertices[(j + 1) % n])) {
        return std::make_pair(i, j);
      }
    }
  }
  return std::nullopt;
}

bool Polygon2::isSimple() const {
  const std::size_t n = vertices.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!vertices[i].allFinite()) return false;
    for (std::size_t j = i + 1; j < n; ++j) {
      if ((vertices[i] - vertices[j]).norm() == 0.0) return false;
    }
  }
  return !firstSelfIntersection().has_value() && std::abs(signedArea()) > 0.0;
}

bool Polygon2::contains(const Vec2& point) const {
  bool inside = false;
  for (std::size_t i = 0, n = vertices.size(), j = n - 1; i < n; j = i++) {
    const Vec2& a = vertices[i];
    const Vec2& b = vertices[j];
    if ((a.y() > point.y()) != (b.y() > point.y()) &&
        point.x() < (b.x() - a.x()) * (point.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

Vec3 Polygon3::areaVector() const {
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0, n = vertices.size(); i < n; ++i) {
    sum += vertices[i].cross(vertices[(i + 1) % n]);
  }
  return 0.5 * sum;
}

Vec3 Polygon3::normal() const {
  const Vec3 a = areaVector();
  const double norm = a.norm();
  return norm > 0.0 ? Vec3(a / norm) : Vec3(Vec3::Zero());
}

Vec3 Polygon3::centroid() const {
  if (vertices.empty()) return Vec3::Zero();
  const Vec3 n = normal();
  Vec3 mean = Vec3::Zero();
  for (const auto& v : vertices) mean += v;
  mean /= static_cast<double>(vertices.size());
  if (n.isZero()) return mean;
  // Fan triangulation from the vertex mean; signed areas make it exact for non-convex input.
  Vec3 weighted = Vec3::Zero();
  double total = 0.0;
  for (std::size_t i = 0, m = vertices.size(); i < m; ++i) {
    const Vec3& p = vertices[i];
    const Vec3& q = vertices[(i + 1) % m];
    const double area = 0.5 * n.dot((p - mean).cross(q - mean));
    weighted += area * (mean + p + q) / 3.0;
    total += area;
  }
  return std::abs(total) > 0.0 ? Vec3(weighted / total) : mean;
}

Aabb Polygon3::bounds() const {
  Aabb box;
  for (const auto& v : vertices) box.extend(v);
  return box;
}

double Polygon3::planarityError() const {
  const Vec3 n = normal();
  if (n.isZero()) return 0.0;
  const Vec3 c = centroid();
  double worst = 0.0;
  for (const auto& v : vertices) worst = std::max(worst, std::abs(n.dot(v - c)));
  return worst;
}

double distanceToSegment(const Vec3& point, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 == 0.0) return (point - a).norm();
  const double t = std::clamp((point - a).dot(ab) / length2, 0.0, 1.0);
  return (point - (a + t * ab)).norm();
}

}  // namespace bi::geometry
