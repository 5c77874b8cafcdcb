#include "planning/triangle_bvh.hpp"

#include <algorithm>
#include <cmath>

namespace bi::planning {
namespace {

constexpr std::uint32_t kLeafTriangles = 4;

// The float just below (or above) a double, so a float box never shrinks the double one.
float down(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}
float up(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

}  // namespace

TriangleBvh::TriangleBvh(std::vector<BvhTriangle> triangles) {
  if (triangles.empty()) return;
  std::vector<std::uint32_t> order(triangles.size());
  std::vector<geometry::Vec3> centres(triangles.size());
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    order[i] = static_cast<std::uint32_t>(i);
    centres[i] = (triangles[i].a + triangles[i].b + triangles[i].c) / 3.0;
  }
  nodes_.reserve(2 * triangles.size() / kLeafTriangles + 2);
  nodes_.emplace_back();
  build(order, centres, triangles);
  triangles_.reserve(triangles.size());
  for (const std::uint32_t i : order) triangles_.push_back(triangles[i]);
}

// Builds the tree under the root (nodes_[0], already allocated), reordering `order`; a node's
// two children are allocated next to each other.
void TriangleBvh::build(std::vector<std::uint32_t>& order, const std::vector<geometry::Vec3>& centres,
                        const std::vector<BvhTriangle>& input) {
  struct Task {
    std::uint32_t node, begin, end;
  };
  std::vector<Task> tasks{{0, 0, static_cast<std::uint32_t>(order.size())}};
  while (!tasks.empty()) {
    const Task task = tasks.back();
    tasks.pop_back();
    geometry::Aabb box, centre_box;
    for (std::uint32_t i = task.begin; i < task.end; ++i) {
      const BvhTriangle& t = input[order[i]];
      box.extend(t.a);
      box.extend(t.b);
      box.extend(t.c);
      centre_box.extend(centres[order[i]]);
    }
    Node& node = nodes_[task.node];
    for (int k = 0; k < 3; ++k) {
      node.min[k] = down(box.min[k]);
      node.max[k] = up(box.max[k]);
    }
    const std::uint32_t count = task.end - task.begin;
    if (count <= kLeafTriangles) {
      node.first = task.begin;
      node.count = count;
      continue;
    }
    int axis = 0;
    centre_box.extent().maxCoeff(&axis);
    const std::uint32_t mid = task.begin + count / 2;
    std::nth_element(order.begin() + task.begin, order.begin() + mid, order.begin() + task.end,
                     [&](std::uint32_t x, std::uint32_t y) {
                       const double cx = centres[x][axis], cy = centres[y][axis];
                       return cx != cy ? cx < cy : x < y;
                     });
    const auto left = static_cast<std::uint32_t>(nodes_.size());
    nodes_[task.node].first = left;
    nodes_[task.node].count = 0;
    nodes_.emplace_back();
    nodes_.emplace_back();
    tasks.push_back({left + 1, mid, task.end});
    tasks.push_back({left, task.begin, mid});
  }
}

}  // namespace bi::planning
