#pragma once
// A bounding-volume hierarchy over a bridge's solid triangles: the planner's distance and
// crossing queries (StructureView) visit the few triangles near a point or a segment instead
// of every box of every part. Built once per view by splitting at the median of the longest
// axis of the triangles' centres, four triangles a leaf; a query descends nearer child first,
// so the bound it keeps tightens early. Exact: a subtree is skipped only when its box is
// farther than the bound (docs/planning.md, "Plan time").

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "geometry/types.hpp"

namespace bi::planning {

struct BvhTriangle {
  geometry::Vec3 a, b, c;
  std::size_t part = 0;
};

class TriangleBvh {
 public:
  TriangleBvh() = default;
  // The triangles are kept in the hierarchy's order (triangle(i) is not the input's i-th).
  explicit TriangleBvh(std::vector<BvhTriangle> triangles);

  bool empty() const { return triangles_.empty(); }
  std::size_t size() const { return triangles_.size(); }
  const BvhTriangle& triangle(std::size_t i) const { return triangles_[i]; }

  // Calls visit(triangle, bound) for every triangle in a leaf whose box lies nearer to p than
  // bound + offset, nearer subtrees first; visit may lower bound (a nearest-distance search
  // keeps the least distance there; offset lets a search compare distance less a limit).
  template <class Visit>
  void visitNear(const geometry::Vec3& p, double& bound, double offset, Visit&& visit) const;

  // Calls visit(triangle) for every triangle in a leaf whose box the segment a → b meets
  // (slab test), until visit returns true. Returns whether one did.
  template <class Visit>
  bool visitSegment(const geometry::Vec3& a, const geometry::Vec3& b, Visit&& visit) const;

 private:
  struct Node {
    // Box as floats widened outwards, so the tests stay conservative.
    float min[3] = {0.0f, 0.0f, 0.0f};
    float max[3] = {0.0f, 0.0f, 0.0f};
    std::uint32_t first = 0;  // leaf: first triangle; inner: left child (right is first + 1)
    std::uint32_t count = 0;  // leaf: triangles; 0: inner
  };
  double boxDistance2(const Node& node, const geometry::Vec3& p) const;
  bool segmentMeets(const Node& node, const geometry::Vec3& origin, const geometry::Vec3& inverse,
                    double length) const;
  void build(std::vector<std::uint32_t>& order, const std::vector<geometry::Vec3>& centres,
             const std::vector<BvhTriangle>& input);

  std::vector<BvhTriangle> triangles_;
  std::vector<Node> nodes_;
};

inline double TriangleBvh::boxDistance2(const Node& node, const geometry::Vec3& p) const {
  double sum = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double lo = static_cast<double>(node.min[k]);
    const double hi = static_cast<double>(node.max[k]);
    const double d = p[k] < lo ? lo - p[k] : (p[k] > hi ? p[k] - hi : 0.0);
    sum += d * d;
  }
  return sum;
}

template <class Visit>
void TriangleBvh::visitNear(const geometry::Vec3& p, double& bound, double offset,
                            Visit&& visit) const {
  if (nodes_.empty()) return;
  struct Item {
    std::uint32_t node;
    double distance2;
  };
  // Depth is at most log2(triangles) + 2 (median splits); each level pushes one item.
  Item stack[96];
  int top = 0;
  const auto limit2 = [&] {
    const double reach = bound + offset;
    return reach > 0.0 ? reach * reach : -1.0;
  };
  const double root = boxDistance2(nodes_[0], p);
  if (!(root < limit2())) return;
  stack[top++] = {0, root};
  while (top > 0) {
    const Item item = stack[--top];
    if (!(item.distance2 < limit2())) continue;
    const Node& node = nodes_[item.node];
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) visit(triangles_[i], bound);
      continue;
    }
    const std::uint32_t left = node.first, right = node.first + 1;
    const double dl = boxDistance2(nodes_[left], p);
    const double dr = boxDistance2(nodes_[right], p);
    const double reach2 = limit2();
    // The nearer child is pushed last, so it is visited first.
    if (dl <= dr) {
      if (dr < reach2) stack[top++] = {right, dr};
      if (dl < reach2) stack[top++] = {left, dl};
    } else {
      if (dl < reach2) stack[top++] = {left, dl};
      if (dr < reach2) stack[top++] = {right, dr};
    }
  }
}

inline bool TriangleBvh::segmentMeets(const Node& node, const geometry::Vec3& origin,
                                      const geometry::Vec3& inverse, double length) const {
  double t0 = 0.0, t1 = length;
  for (int k = 0; k < 3; ++k) {
    const double lo = static_cast<double>(node.min[k]);
    const double hi = static_cast<double>(node.max[k]);
    if (!std::isfinite(inverse[k])) {
      if (origin[k] < lo || origin[k] > hi) return false;
      continue;
    }
    double a = (lo - origin[k]) * inverse[k];
    double b = (hi - origin[k]) * inverse[k];
    if (a > b) std::swap(a, b);
    t0 = a > t0 ? a : t0;
    t1 = b < t1 ? b : t1;
    if (t0 > t1) return false;
  }
  return true;
}

template <class Visit>
bool TriangleBvh::visitSegment(const geometry::Vec3& a, const geometry::Vec3& b,
                               Visit&& visit) const {
  if (nodes_.empty()) return false;
  const geometry::Vec3 d = b - a;
  const double length = d.norm();
  geometry::Vec3 direction = length > 0.0 ? geometry::Vec3(d / length) : geometry::Vec3::UnitX();
  geometry::Vec3 inverse;
  for (int k = 0; k < 3; ++k) {
    inverse[k] = direction[k] != 0.0 ? 1.0 / direction[k] : std::numeric_limits<double>::infinity();
  }
  std::uint32_t stack[96];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!segmentMeets(node, a, inverse, length)) continue;
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
        if (visit(triangles_[i])) return true;
      }
      continue;
    }
    stack[top++] = node.first + 1;
    stack[top++] = node.first;
  }
  return false;
}

}  // namespace bi::planning
