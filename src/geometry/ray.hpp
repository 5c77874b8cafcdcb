#pragma once
// Rays and ray-triangle intersection, the primitive under the simulator's LiDAR.

#include <optional>

#include "geometry/types.hpp"

namespace bi::geometry {

struct Ray {
  Vec3 origin = Vec3::Zero();
  Vec3 direction = Vec3::UnitX();  // unit length
};

// Möller–Trumbore. Returns the distance t > min_t along the ray to the triangle (a, b, c), both
// faces counted (bridge solids are closed, so a ray from outside meets the outer face first).
std::optional<double> intersectTriangle(const Ray& ray, const Vec3& a, const Vec3& b,
                                        const Vec3& c, double min_t = 1e-9);

// Slab test: the entry distance into the box when the ray meets it within [0, max_t].
std::optional<double> intersectAabb(const Ray& ray, const Vec3& inverse_direction,
                                    const Aabb& box, double max_t);

}  // namespace bi::geometry
