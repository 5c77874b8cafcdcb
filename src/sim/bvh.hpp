#pragma once
// A bounding-volume hierarchy over a triangle mesh: nearest ray hit and nearest-point distance.
// Built once (binned surface-area heuristic); queries never allocate and never throw.

#include <cstdint>
#include <optional>
#include <vector>

#include "geometry/mesh.hpp"
#include "geometry/ray.hpp"

namespace bi::sim {

struct BvhHit {
  double distance = 0.0;       // along the ray, metres
  std::uint32_t triangle = 0;  // index into the mesh the BVH was built from
};

class Bvh {
 public:
  Bvh() = default;
  // Over every triangle of the mesh, or only over `subset` (triangle indices).
  explicit Bvh(const geometry::TriangleMesh& mesh);
  Bvh(const geometry::TriangleMesh& mesh, const std::vector<std::uint32_t>& subset);

  // Nearest hit with distance in (0, max_distance]; a ray with a non-finite or zero direction
  // has no hit.
  std::optional<BvhHit> intersect(const geometry::Ray& ray, double max_distance) const;
  // The nearest hits of `count` rays: hits[i] is what intersect(rays[i], max_distance) gives,
  // the same distance bit for bit (of two triangles at exactly the same distance either may be
  // named). Faster for coherent rays such as consecutive samples of a spinning LiDAR: the tree
  // is searched once per few rays for everything their common bounding volume overlaps, and each
  // ray is then tested exactly against that short list.
  void intersectBatch(const geometry::Ray* rays, std::size_t count, double max_distance,
                      std::optional<BvhHit>* hits) const;
  // Distance from a point to the nearest triangle, when closer than max_distance.
  std::optional<double> nearestDistance(const geometry::Vec3& point, double max_distance) const;

  // Whether batched casts test four candidates per AVX2 register (this CPU has AVX2 and it is
  // allowed) rather than two per SSE2 register; the same bits either way. The switch lets the
  // tests check the SSE2 path on a machine with AVX2.
  static bool wideVectors();
  static void allowWideVectors(bool allowed);

  std::size_t triangleCount() const { return triangles_.size(); }
  std::size_t nodeCount() const { return nodes_.size(); }
  bool empty() const { return triangles_.empty(); }

 private:
  // 32 bytes: two per cache line. Leaves hold `count` triangles from `index`; inner nodes
  // (count == 0) have their two children at `index` and `index + 1`.
  struct Node {
    float min[3];
    std::uint32_t index;
    float max[3];
    std::uint32_t count;
  };
  // Precomputed for Möller–Trumbore.
  struct Tri {
    geometry::Vec3 a;
    geometry::Vec3 edge1;
    geometry::Vec3 edge2;
  };

  void build(const geometry::TriangleMesh& mesh, std::vector<std::uint32_t> ids);
  void intersectChunk(const geometry::Ray* rays, std::size_t count, double max_distance,
                      std::optional<BvhHit>* hits) const;
  static void testTriangle(const geometry::Ray& ray, const Tri& tri, std::uint32_t index,
                           double& best, std::uint32_t& best_index);

  std::vector<Node> nodes_;
  std::vector<Tri> triangles_;       // in leaf order
  std::vector<std::uint32_t> ids_;   // leaf order → mesh triangle index
};

}  // namespace bi::sim
