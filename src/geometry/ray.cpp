#include "geometry/ray.hpp"

#include <algorithm>
#include <cmath>

namespace bi::geometry {

std::optional<double> intersectTriangle(const Ray& ray, const Vec3& a, const Vec3& b,
                                        const Vec3& c, double min_t) {
  const Vec3 edge1 = b - a;
  const Vec3 edge2 = c - a;
  const Vec3 p = ray.direction.cross(edge2);
  const double det = edge1.dot(p);
  if (std::abs(det) < 1e-14) return std::nullopt;  // ray parallel to the triangle's plane
  const double inverse_det = 1.0 / det;
  const Vec3 s = ray.origin - a;
  const double u = s.dot(p) * inverse_det;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  const Vec3 q = s.cross(edge1);
  const double v = ray.direction.dot(q) * inverse_det;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  const double t = edge2.dot(q) * inverse_det;
  if (t <= min_t) return std::nullopt;
  return t;
}

std::optional<double> intersectAabb(const Ray& ray, const Vec3& inverse_direction,
                                    const Aabb& box, double max_t) {
  double t_near = 0.0;
  double t_far = max_t;
  for (int axis = 0; axis < 3; ++axis) {
    double t0 = (box.min[axis] - ray.origin[axis]) * inverse_direction[axis];
    double t1 = (box.max[axis] - ray.origin[axis]) * inverse_direction[axis];
    if (t0 > t1) std::swap(t0, t1);
    // NaN (0 * inf on a slab boundary) compares false and leaves the interval unchanged.
    t_near = t0 > t_near ? t0 : t_near;
    t_far = t1 < t_far ? t1 : t_far;
    if (t_near > t_far) return std::nullopt;
  }
  return t_near;
}

}  // namespace bi::geometry
