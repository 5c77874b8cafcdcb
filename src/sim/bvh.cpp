#include "sim/bvh.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

#include "geometry/distance.hpp"

namespace bi::sim {
namespace {

using geometry::Aabb;
using geometry::Vec3;

constexpr int kBins = 12;
constexpr std::uint32_t kMaxLeaf = 4;
constexpr int kStackSize = 128;
// Past this depth splits are by count, so no tree is deeper than the traversal stack.
constexpr int kMaxSahDepth = 40;
// Float boxes are widened so that rounding never makes them miss a ray the triangle meets.
constexpr double kBoxPad = 1e-3;
// Rays per common volume, and the most candidate triangles one volume may collect before the
// batch falls back to one traversal per ray.
constexpr std::size_t kBatchChunk = 32;
constexpr std::size_t kBatchCandidates = 512;

struct BuildItem {
  Aabb box;
  Vec3 centre;
  std::uint32_t id;
  Vec3 a, b, c;
};

double surfaceArea(const Aabb& box) {
  if (box.empty()) return 0.0;
  const Vec3 e = box.extent();
  return 2.0 * (e.x() * e.y() + e.y() * e.z() + e.z() * e.x());
}

// Squared, to compare with the squared search radius. geometry's closest point also handles a
// degenerate (collinear) triangle.
double squaredDistanceToTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  return (p - geometry::closestPointOnTriangle(p, a, b, c)).squaredNorm();
}

}  // namespace

// Möller–Trumbore; keeps the hit when it is nearer than (or as near as) `best`. One definition
// for the single-ray and the batched paths, so both compute every distance bit for bit alike.
inline void Bvh::testTriangle(const geometry::Ray& ray, const Tri& tri, std::uint32_t index,
                              double& best, std::uint32_t& best_index) {
  const Vec3 p = ray.direction.cross(tri.edge2);
  const double det = tri.edge1.dot(p);
  if (std::abs(det) < 1e-14) return;
  const double inverse_det = 1.0 / det;
  const Vec3 s = ray.origin - tri.a;
  const double u = s.dot(p) * inverse_det;
  if (u < 0.0 || u > 1.0) return;
  const Vec3 q = s.cross(tri.edge1);
  const double v = ray.direction.dot(q) * inverse_det;
  if (v < 0.0 || u + v > 1.0) return;
  const double t = tri.edge2.dot(q) * inverse_det;
  if (t > 1e-9 && t <= best) {
    best = t;
    best_index = index;
  }
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Candidates are tested several per vector register (GCC vector extensions: portable, no
// intrinsics): two doubles with SSE2, four where the CPU has AVX2. Lists are padded to whole
// vectors of the widest kind.
using Lanes2 = double __attribute__((vector_size(16)));
using Lanes4 = double __attribute__((vector_size(32)));
constexpr std::size_t kLanes = 4;

struct Candidates {
  // [axis][candidate]
  double a[3][kBatchCandidates + kLanes];
  double edge1[3][kBatchCandidates + kLanes];
  double edge2[3][kBatchCandidates + kLanes];
};

// testTriangle() on every candidate at once, a vector of them at a time: the same operations
// in the same order (Eigen's cross products, and its dot products summed as (x + y) + z), with
// no fused multiply-adds (AVX2 here does not bring FMA), so the same bits; a rejected
// candidate's distance is +inf. `count` is a multiple of kLanes (padding candidates are
// degenerate and always rejected). Returns the smallest distance (+inf: no hit) and, in
// `index`, the first candidate at it. Written without vector
// arguments or results so that no function boundary depends on the vector ABI.
template <class Lanes>
__attribute__((always_inline)) inline double nearestCandidateIn(const geometry::Ray& ray,
                                                                const Candidates& k,
                                                                std::size_t count,
                                                                std::size_t& index) {
  constexpr std::size_t n = sizeof(Lanes) / sizeof(double);
  const Lanes zero = Lanes{} + 0.0;
  const Lanes ox = zero + ray.origin.x(), oy = zero + ray.origin.y(), oz = zero + ray.origin.z();
  const Lanes dx = zero + ray.direction.x(), dy = zero + ray.direction.y(),
              dz = zero + ray.direction.z();
  const Lanes one = zero + 1.0, inf = zero + kInf;
  const Lanes tiny_det = zero + 1e-14, min_t = zero + 1e-9;
  Lanes best = inf;
  // Each lane's nearest candidate so far (its index, exact in a double); a later candidate
  // replaces it only when strictly nearer, so of equal distances the first is kept.
  Lanes best_index = zero;
  Lanes lane_index = zero;
  for (std::size_t lane = 0; lane < n; ++lane) lane_index[lane] = static_cast<double>(lane);
  for (std::size_t c = 0; c < count; c += n, lane_index += static_cast<double>(n)) {
    Lanes e1x, e1y, e1z, e2x, e2y, e2z, ax, ay, az;
    std::memcpy(&e1x, &k.edge1[0][c], sizeof(Lanes));
    std::memcpy(&e1y, &k.edge1[1][c], sizeof(Lanes));
    std::memcpy(&e1z, &k.edge1[2][c], sizeof(Lanes));
    std::memcpy(&e2x, &k.edge2[0][c], sizeof(Lanes));
    std::memcpy(&e2y, &k.edge2[1][c], sizeof(Lanes));
    std::memcpy(&e2z, &k.edge2[2][c], sizeof(Lanes));
    std::memcpy(&ax, &k.a[0][c], sizeof(Lanes));
    std::memcpy(&ay, &k.a[1][c], sizeof(Lanes));
    std::memcpy(&az, &k.a[2][c], sizeof(Lanes));
    const Lanes px = dy * e2z - dz * e2y;
    const Lanes py = dz * e2x - dx * e2z;
    const Lanes pz = dx * e2y - dy * e2x;
    const Lanes det = (e1x * px + e1y * py) + e1z * pz;
    // !(|det| < 1e-14), NaN included, as testTriangle() has it.
    const auto det_ok = ~((det < tiny_det) & (det > -tiny_det));
    const Lanes inverse_det = one / (det_ok ? det : one);
    const Lanes sx = ox - ax, sy = oy - ay, sz = oz - az;
    const Lanes u = ((sx * px + sy * py) + sz * pz) * inverse_det;
    const Lanes qx = sy * e1z - sz * e1y;
    const Lanes qy = sz * e1x - sx * e1z;
    const Lanes qz = sx * e1y - sy * e1x;
    const Lanes v = ((dx * qx + dy * qy) + dz * qz) * inverse_det;
    const Lanes t = ((e2x * qx + e2y * qy) + e2z * qz) * inverse_det;
    const auto ok = det_ok & ~(u < zero) & ~(u > one) & ~(v < zero) & ~(u + v > one) & (t > min_t);
    const Lanes found = ok ? t : inf;
    const auto nearer = found < best;
    best = nearer ? found : best;
    best_index = nearer ? lane_index : best_index;
  }
  double nearest = best[0];
  double nearest_index = best_index[0];
  for (std::size_t lane = 1; lane < n; ++lane) {
    if (best[lane] < nearest || (best[lane] == nearest && best_index[lane] < nearest_index)) {
      nearest = best[lane];
      nearest_index = best_index[lane];
    }
  }
  index = static_cast<std::size_t>(nearest_index);
  return nearest;
}

double nearestCandidateSse2(const geometry::Ray& ray, const Candidates& k, std::size_t count,
                            std::size_t& index) {
  return nearestCandidateIn<Lanes2>(ray, k, count, index);
}

__attribute__((target("avx2"))) double nearestCandidateAvx2(const geometry::Ray& ray,
                                                            const Candidates& k,
                                                            std::size_t count,
                                                            std::size_t& index) {
  return nearestCandidateIn<Lanes4>(ray, k, count, index);
}

const bool kCpuHasAvx2 = __builtin_cpu_supports("avx2");
std::atomic<bool> wide_vectors_allowed{true};

// The smallest distance and, in `index`, the first candidate at it.
double nearestCandidate(const geometry::Ray& ray, const Candidates& k, std::size_t count,
                        std::size_t& index) {
  return kCpuHasAvx2 && wide_vectors_allowed.load(std::memory_order_relaxed)
             ? nearestCandidateAvx2(ray, k, count, index)
             : nearestCandidateSse2(ray, k, count, index);
}

}  // namespace

bool Bvh::wideVectors() {
  return kCpuHasAvx2 && wide_vectors_allowed.load(std::memory_order_relaxed);
}

void Bvh::allowWideVectors(bool allowed) {
  wide_vectors_allowed.store(allowed, std::memory_order_relaxed);
}

Bvh::Bvh(const geometry::TriangleMesh& mesh) {
  std::vector<std::uint32_t> ids(mesh.triangles.size());
  for (std::uint32_t i = 0; i < ids.size(); ++i) ids[i] = i;
  build(mesh, std::move(ids));
}

Bvh::Bvh(const geometry::TriangleMesh& mesh, const std::vector<std::uint32_t>& subset) {
  build(mesh, subset);
}

void Bvh::build(const geometry::TriangleMesh& mesh, std::vector<std::uint32_t> ids) {
  std::vector<BuildItem> items;
  items.reserve(ids.size());
  for (const std::uint32_t id : ids) {
    if (id >= mesh.triangles.size()) continue;
    const auto& t = mesh.triangles[id];
    if (t.a >= mesh.vertices.size() || t.b >= mesh.vertices.size() ||
        t.c >= mesh.vertices.size()) {
      continue;
    }
    if (!mesh.vertices[t.a].allFinite() || !mesh.vertices[t.b].allFinite() ||
        !mesh.vertices[t.c].allFinite()) {
      continue;  // unusable input: leave the triangle out rather than poison the tree
    }
    BuildItem item;
    item.a = mesh.vertices[t.a];
    item.b = mesh.vertices[t.b];
    item.c = mesh.vertices[t.c];
    item.box.extend(item.a);
    item.box.extend(item.b);
    item.box.extend(item.c);
    item.centre = item.box.centre();
    item.id = id;
    items.push_back(item);
  }
  nodes_.clear();
  triangles_.clear();
  ids_.clear();
  if (items.empty()) return;
  nodes_.reserve(2 * items.size());

  struct Task {
    std::uint32_t node;
    std::uint32_t begin;
    std::uint32_t end;
    int depth;
  };
  std::vector<Task> tasks;
  nodes_.push_back(Node{});
  tasks.push_back({0, 0, static_cast<std::uint32_t>(items.size()), 0});
  while (!tasks.empty()) {
    const Task task = tasks.back();
    tasks.pop_back();
    Aabb box;
    Aabb centres;
    for (std::uint32_t i = task.begin; i < task.end; ++i) {
      box.extend(items[i].box);
      centres.extend(items[i].centre);
    }
    Node& node = nodes_[task.node];
    for (int axis = 0; axis < 3; ++axis) {
      node.min[axis] = static_cast<float>(box.min[axis] - kBoxPad);
      node.max[axis] = static_cast<float>(box.max[axis] + kBoxPad);
    }
    const std::uint32_t count = task.end - task.begin;
    std::uint32_t split = task.begin;
    if (count > kMaxLeaf) {
      // Binned SAH over the widest centroid axis.
      const Vec3 extent = centres.extent();
      int axis = 0;
      if (extent.y() > extent[axis]) axis = 1;
      if (extent.z() > extent[axis]) axis = 2;
      const double lo = centres.min[axis];
      const double width = extent[axis];
      if (width > 1e-12 && task.depth < kMaxSahDepth) {
        std::array<Aabb, kBins> bin_boxes;
        std::array<std::uint32_t, kBins> bin_counts{};
        const auto binOf = [&](const BuildItem& item) {
          const int b = static_cast<int>((item.centre[axis] - lo) / width * kBins);
          return std::clamp(b, 0, kBins - 1);
        };
        for (std::uint32_t i = task.begin; i < task.end; ++i) {
          const int b = binOf(items[i]);
          bin_boxes[static_cast<std::size_t>(b)].extend(items[i].box);
          ++bin_counts[static_cast<std::size_t>(b)];
        }
        std::array<double, kBins> right_cost{};
        Aabb acc;
        std::uint32_t acc_count = 0;
        for (int b = kBins - 1; b > 0; --b) {
          acc.extend(bin_boxes[static_cast<std::size_t>(b)]);
          acc_count += bin_counts[static_cast<std::size_t>(b)];
          right_cost[static_cast<std::size_t>(b)] = surfaceArea(acc) * acc_count;
        }
        double best_cost = std::numeric_limits<double>::infinity();
        int best_bin = -1;
        acc = Aabb{};
        acc_count = 0;
        for (int b = 0; b + 1 < kBins; ++b) {
          acc.extend(bin_boxes[static_cast<std::size_t>(b)]);
          acc_count += bin_counts[static_cast<std::size_t>(b)];
          if (acc_count == 0 || acc_count == count) continue;
          const double cost =
              surfaceArea(acc) * acc_count + right_cost[static_cast<std::size_t>(b + 1)];
          if (cost < best_cost) {
            best_cost = cost;
            best_bin = b;
          }
        }
        if (best_bin >= 0) {
          const auto middle = std::partition(
              items.begin() + task.begin, items.begin() + task.end,
              [&](const BuildItem& item) { return binOf(item) <= best_bin; });
          split = static_cast<std::uint32_t>(middle - items.begin());
        }
      }
      if (split == task.begin || split == task.end) {
        // Degenerate centroids: split by count so the tree still terminates.
        split = task.begin + count / 2;
        std::nth_element(items.begin() + task.begin, items.begin() + split,
                         items.begin() + task.end, [axis](const BuildItem& a, const BuildItem& b) {
                           return a.centre[axis] < b.centre[axis];
                         });
      }
    }
    if (count <= kMaxLeaf) {
      node.index = task.begin;
      node.count = count;
      continue;
    }
    const auto left = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(Node{});
    nodes_.push_back(Node{});
    nodes_[task.node].index = left;
    nodes_[task.node].count = 0;
    tasks.push_back({left + 1, split, task.end, task.depth + 1});
    tasks.push_back({left, task.begin, split, task.depth + 1});
  }
  triangles_.reserve(items.size());
  ids_.reserve(items.size());
  for (const auto& item : items) {
    triangles_.push_back({item.a, item.b - item.a, item.c - item.a});
    ids_.push_back(item.id);
  }
}

std::optional<BvhHit> Bvh::intersect(const geometry::Ray& ray, double max_distance) const {
  if (nodes_.empty() || !ray.origin.allFinite() || !ray.direction.allFinite() ||
      !(max_distance > 0.0)) {
    return std::nullopt;
  }
  if (ray.direction.squaredNorm() < 1e-24) return std::nullopt;
  // Slab distances as t = bound * inverse - origin * inverse, one fused multiply-add each.
  float inverse[3];
  float scaled_origin[3];
  for (int axis = 0; axis < 3; ++axis) {
    double d = ray.direction[axis];
    if (std::abs(d) < 1e-20) d = d < 0.0 ? -1e-20 : 1e-20;
    inverse[axis] = static_cast<float>(1.0 / d);
    scaled_origin[axis] = static_cast<float>(ray.origin[axis]) * inverse[axis];
  }
  double best = max_distance;
  std::uint32_t best_index = std::numeric_limits<std::uint32_t>::max();
  constexpr float kMiss = std::numeric_limits<float>::infinity();

  // Entry distance of the ray into a node's box, or +inf when it misses before `limit`.
  const auto enter = [&](const Node& node, float limit) {
    float t_near = 0.0f;
    float t_far = limit;
    for (int axis = 0; axis < 3; ++axis) {
      const float t0 = node.min[axis] * inverse[axis] - scaled_origin[axis];
      const float t1 = node.max[axis] * inverse[axis] - scaled_origin[axis];
      t_near = std::max(t_near, std::min(t0, t1));
      t_far = std::min(t_far, std::max(t0, t1));
    }
    return t_near <= t_far ? t_near : kMiss;
  };

  // The stack keeps each deferred node's entry distance, so a node that a closer hit has
  // since ruled out is dropped without testing its box again.
  struct Deferred {
    std::uint32_t node;
    float entry;
  };
  Deferred stack[kStackSize];
  int top = 0;
  std::uint32_t current = 0;
  if (enter(nodes_[0], static_cast<float>(max_distance)) == kMiss) return std::nullopt;
  while (true) {
    const Node& node = nodes_[current];
    if (node.count > 0) {
      for (std::uint32_t i = node.index; i < node.index + node.count; ++i) {
        testTriangle(ray, triangles_[i], i, best, best_index);
      }
    } else {
      const float limit = static_cast<float>(best) + 1e-3f;
      const std::uint32_t left = node.index;
      const std::uint32_t right = node.index + 1;
      const float t_left = enter(nodes_[left], limit);
      const float t_right = enter(nodes_[right], limit);
      if (t_left != kMiss && t_right != kMiss) {
        const bool left_first = t_left <= t_right;
        current = left_first ? left : right;
        if (top < kStackSize) stack[top++] = {left_first ? right : left, left_first ? t_right : t_left};
        continue;
      }
      if (t_left != kMiss) {
        current = left;
        continue;
      }
      if (t_right != kMiss) {
        current = right;
        continue;
      }
    }
    // Pop the next node still worth visiting.
    bool found = false;
    const float limit = static_cast<float>(best) + 1e-3f;
    while (top > 0) {
      const Deferred candidate = stack[--top];
      if (candidate.entry <= limit) {
        current = candidate.node;
        found = true;
        break;
      }
    }
    if (!found) break;
  }
  if (best_index == std::numeric_limits<std::uint32_t>::max()) return std::nullopt;
  return BvhHit{best, ids_[best_index]};
}

void Bvh::intersectBatch(const geometry::Ray* rays, std::size_t count, double max_distance,
                         std::optional<BvhHit>* hits) const {
  for (std::size_t begin = 0; begin < count; begin += kBatchChunk) {
    intersectChunk(rays + begin, std::min(kBatchChunk, count - begin), max_distance, hits + begin);
  }
}

void Bvh::intersectChunk(const geometry::Ray* rays, std::size_t count, double max_distance,
                         std::optional<BvhHit>* hits) const {
  // The single-ray path wherever a common volume would not help or would not be finite.
  const auto one_by_one = [&] {
    for (std::size_t i = 0; i < count; ++i) hits[i] = intersect(rays[i], max_distance);
  };
  for (std::size_t i = 0; i < count; ++i) hits[i] = std::nullopt;
  if (nodes_.empty() || !(max_distance > 0.0)) return;
  if (count < 2 || !std::isfinite(max_distance)) return one_by_one();
  std::array<bool, kBatchChunk> usable{};
  std::size_t first = count;
  std::size_t last = count;
  for (std::size_t i = 0; i < count; ++i) {
    const auto& ray = rays[i];
    // The same rays intersect() refuses.
    usable[i] = ray.origin.allFinite() && ray.direction.allFinite() &&
                !(ray.direction.squaredNorm() < 1e-24);
    if (!usable[i]) continue;
    if (first == count) first = i;
    last = i;
  }
  if (first == count) return;
  if (first == last) return one_by_one();

  // The volume: the intersection of an axis-aligned box, a slab about the rays' common plane and
  // two half-spaces bounding the fan. Each bound is taken over both ends of every ray's segment
  // [origin, origin + max_distance * direction]; the segments are the convex hulls of their ends,
  // so whatever the planes' orientation the volume holds every point any ray can hit. Only the
  // tightness depends on the orientation: the plane through the first and last directions.
  Vec3 normal = rays[first].direction.cross(rays[last].direction);
  const bool fan = normal.squaredNorm() > 1e-12 * rays[first].direction.squaredNorm() *
                                              rays[last].direction.squaredNorm();
  if (fan) normal.normalize();
  const Vec3 side_first = normal.cross(rays[first].direction);
  const Vec3 side_last = rays[last].direction.cross(normal);
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  double slab_lo = std::numeric_limits<double>::infinity();
  double slab_hi = -slab_lo;
  double first_min = slab_lo;
  double last_min = slab_lo;
  double scale = 1.0;
  for (std::size_t i = first; i <= last; ++i) {
    if (!usable[i]) continue;
    for (const Vec3& end : {rays[i].origin, Vec3(rays[i].origin + max_distance * rays[i].direction)}) {
      lo = lo.cwiseMin(end);
      hi = hi.cwiseMax(end);
      const double s = normal.dot(end);
      slab_lo = std::min(slab_lo, s);
      slab_hi = std::max(slab_hi, s);
      first_min = std::min(first_min, side_first.dot(end));
      last_min = std::min(last_min, side_last.dot(end));
      scale = std::max(scale, end.cwiseAbs().maxCoeff());
    }
  }
  // Rounding in the bounds above is ~1e-16 of the coordinates; the node boxes are padded by
  // kBoxPad besides, so this margin only has to beat the former.
  const double margin = 1e-9 * scale;
  lo.array() -= margin;
  hi.array() += margin;
  slab_lo -= margin;
  slab_hi += margin;
  first_min -= margin;
  last_min -= margin;
  const Vec3 abs_normal = normal.cwiseAbs();
  const Vec3 abs_first = side_first.cwiseAbs();
  const Vec3 abs_last = side_last.cwiseAbs();
  const auto box_overlaps = [&](const Vec3& box_lo, const Vec3& box_hi) {
    for (int axis = 0; axis < 3; ++axis) {
      if (box_lo[axis] > hi[axis] || box_hi[axis] < lo[axis]) return false;
    }
    if (!fan) return true;
    const Vec3 centre = 0.5 * (box_lo + box_hi);
    const Vec3 half = 0.5 * (box_hi - box_lo);
    const double s = normal.dot(centre);
    const double s_half = abs_normal.dot(half);
    if (s - s_half > slab_hi || s + s_half < slab_lo) return false;
    if (side_first.dot(centre) + abs_first.dot(half) < first_min) return false;
    return side_last.dot(centre) + abs_last.dot(half) >= last_min;
  };
  const auto overlaps = [&](const Node& node) {
    // The node's float bounds widened explicitly (clang's -Wdouble-promotion).
    return box_overlaps(Vec3(static_cast<double>(node.min[0]), static_cast<double>(node.min[1]),
                             static_cast<double>(node.min[2])),
                        Vec3(static_cast<double>(node.max[0]), static_cast<double>(node.max[1]),
                             static_cast<double>(node.max[2])));
  };

  std::array<std::uint32_t, kBatchCandidates> candidates;
  std::size_t candidate_count = 0;
  std::uint32_t stack[kStackSize];
  int top = 0;
  if (!overlaps(nodes_[0])) return;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (node.count > 0) {
      if (candidate_count + node.count > candidates.size()) return one_by_one();
      for (std::uint32_t i = node.index; i < node.index + node.count; ++i) {
        // A leaf's box holds all its triangles; each triangle's own box (padded like the
        // nodes', for the rounding of a + edge) often clears the volume when the leaf's does not.
        const Tri& tri = triangles_[i];
        const Vec3 b = tri.a + tri.edge1;
        const Vec3 c = tri.a + tri.edge2;
        const Vec3 pad = Vec3::Constant(kBoxPad);
        if (!box_overlaps(tri.a.cwiseMin(b).cwiseMin(c) - pad, tri.a.cwiseMax(b).cwiseMax(c) + pad)) {
          continue;
        }
        candidates[candidate_count++] = i;
      }
      continue;
    }
    for (const std::uint32_t child : {node.index, node.index + 1}) {
      if (!overlaps(nodes_[child])) continue;
      if (top == kStackSize) return one_by_one();
      stack[top++] = child;
    }
  }
  if (candidate_count == 0) return;
  // The candidates as columns, so each ray's tests run branch-free over them (vectorised).
  Candidates columns;
  for (std::size_t c = 0; c < candidate_count; ++c) {
    const Tri& tri = triangles_[candidates[c]];
    for (int axis = 0; axis < 3; ++axis) {
      columns.a[axis][c] = tri.a[axis];
      columns.edge1[axis][c] = tri.edge1[axis];
      columns.edge2[axis][c] = tri.edge2[axis];
    }
  }
  // Pad to whole vectors with a degenerate triangle (zero edges: always rejected).
  std::size_t padded = candidate_count;
  for (; padded % kLanes != 0; ++padded) {
    for (int axis = 0; axis < 3; ++axis) {
      columns.a[axis][padded] = 0.0;
      columns.edge1[axis][padded] = 0.0;
      columns.edge2[axis][padded] = 0.0;
    }
  }
  for (std::size_t i = first; i <= last; ++i) {
    if (!usable[i]) continue;
    std::size_t c = 0;
    const double best = nearestCandidate(rays[i], columns, padded, c);
    if (!(best <= max_distance)) continue;
    hits[i] = BvhHit{best, ids_[candidates[c]]};
  }
}

std::optional<double> Bvh::nearestDistance(const geometry::Vec3& point,
                                           double max_distance) const {
  if (nodes_.empty() || !point.allFinite() || !(max_distance > 0.0)) return std::nullopt;
  double best_squared = max_distance * max_distance;
  bool found_any = false;
  const auto boxSquared = [&](const Node& node) {
    double sum = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      const double lo = static_cast<double>(node.min[axis]);
      const double hi = static_cast<double>(node.max[axis]);
      const double d = point[axis] < lo ? lo - point[axis] : (point[axis] > hi ? point[axis] - hi : 0.0);
      sum += d * d;
    }
    return sum;
  };
  std::uint32_t stack[kStackSize];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const std::uint32_t current = stack[--top];
    const Node& node = nodes_[current];
    if (boxSquared(node) >= best_squared) continue;
    if (node.count > 0) {
      for (std::uint32_t i = node.index; i < node.index + node.count; ++i) {
        const Tri& tri = triangles_[i];
        const double d2 =
            squaredDistanceToTriangle(point, tri.a, tri.a + tri.edge1, tri.a + tri.edge2);
        if (d2 < best_squared) {
          best_squared = d2;
          found_any = true;
        }
      }
      continue;
    }
    const std::uint32_t left = node.index;
    const std::uint32_t right = node.index + 1;
    const double d_left = boxSquared(nodes_[left]);
    const double d_right = boxSquared(nodes_[right]);
    // Visit the nearer child first (pushed last).
    
    if (d_left <= d_right) {
      stack[top++] = right;
      stack[top++] = left;
    } else {
      stack[top++] = left;
      stack[top++] = right;
    }
  }
  if (!found_any) return std::nullopt;
  return std::sqrt(best_squared);
}

}  // namespace bi::sim
