#include "planning/reference_graph.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bi::planning {
namespace {

using geometry::Vec3;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kHopPreference = 1e-6;  // relative; far below any length that matters
// How far out the ways round a blocked hop go when no clearance is asked for: the
// supervisor's back-away distance, about.
constexpr double kDefaultWayOut_m = 2.5;

// A way round a blocked hop p → q: its corners and its length.
struct Candidate {
  std::vector<Vec3> corners;
  double length_m = 0.0;
};

// The ways round tried when the straight hop from p (leaving along the normal np) to q
// (arriving along nq) is blocked, shortest first (ties in the order built). One corner: along
// q's normal to its level, or from q along p's normal to p's (rounds a girder's corner from the
// side to the soffit or the deck); vertical then horizontal, either way round; out along one
// end's normal, then straight. Two corners: out from p along its normal, along q's normal to
// q's level, then in (out from under the deck's overhang, up past its edge, over to the deck
// node), the same mirrored, and out along both normals with a straight flight between. "Out"
// is the clearance and twice it, so a way round an obstacle that far in exists.
std::vector<Candidate> waysRound(const Vec3& p, const Vec3& np, const Vec3& q, const Vec3& nq,
                                 double clearance_m) {
  std::vector<Candidate> ways;
  const auto add = [&](std::vector<Vec3> corners) {
    double length = 0.0;
    Vec3 at = p;
    for (const Vec3& corner : corners) {
      length += (corner - at).norm();
      at = corner;
    }
    length += (q - at).norm();
    if (!std::isfinite(length)) return;
    ways.push_back({std::move(corners), length});
  };
  const auto level = [](const Vec3& point, const Vec3& normal, const Vec3& target) {
    return Vec3(point + normal * (target - point).dot(normal));
  };
  add({level(p, nq, q)});
  add({level(q, np, p)});
  add({Vec3(p.x(), p.y(), q.z())});
  add({Vec3(q.x(), q.y(), p.z())});
  const double out = clearance_m > 0.0 ? clearance_m : kDefaultWayOut_m;
  for (const double distance : {out, 2.0 * out}) {
    const Vec3 from_p = p + np * distance;
    const Vec3 to_q = q + nq * distance;
    add({from_p});
    add({to_q});
    add({from_p, level(from_p, nq, q)});
    add({level(to_q, np, p), to_q});
    add({from_p, to_q});
  }
  std::stable_sort(ways.begin(), ways.end(), [](const Candidate& x, const Candidate& y) {
    return x.length_m < y.length_m;
  });
  return ways;
}

}  // namespace

double ReferenceGraph::hopWeight(double length_m) const {
  const double long_hop = long_hop_m_ > 0.0 ? std::max(0.0, length_m - long_hop_m_) : 0.0;
  return length_m * (1.0 + kHopPreference) + long_hop;
}

ReferenceGraph::ReferenceGraph(const bridge::Surfaces& surfaces, const StructureView& view,
                               const std::vector<GraphNode>& extra)
    : long_hop_m_(view.rules().long_hop_m) {
  for (std::size_t s = 0; s < surfaces.surfaces.size(); ++s) {
    for (int k = 0; k < 2; ++k) {
      const auto& node = surfaces.surfaces[s].nodes[static_cast<std::size_t>(k)];
      nodes_.push_back({node.id, static_cast<int>(s), k, node.position});
    }
  }
  for (auto node : extra) {
    node.surface = -1;
    nodes_.push_back(node);
  }
  const std::size_t n = nodes_.size();
  distance_.assign(n * n, kInfinity);
  weight_.assign(n * n, kInfinity);
  straight_.assign(n * n, kInfinity);
  best_edge_.assign(n * n, -1);
  next_.assign(n * n, -1);

  for (std::size_t s = 0; s < surfaces.surfaces.size(); ++s) {
    const int a = static_cast<int>(2 * s);
    const double length = (nodes_[2 * s].position - nodes_[2 * s + 1].position).norm();
    addEdge({a, a + 1, EdgeKind::Sweep, static_cast<int>(s), length, {}});
  }

  const double max_hop = view.rules().max_hop_m;
  // Which way a node leaves its surface: the launch and landing points sit on the ground.
  const auto normalOf = [&](const GraphNode& node) -> Vec3 {
    if (node.surface < 0) return Vec3::UnitZ();
    return surfaces.surfaces[static_cast<std::size_t>(node.surface)].outward_normal;
  };
  std::vector<Vec3> points;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const GraphNode& p = nodes_[i];
      const GraphNode& q = nodes_[j];
      if (p.surface >= 0 && p.surface == q.surface) continue;  // joined by the sweep
      const int a = static_cast<int>(i);
      const int b = static_cast<int>(j);
      const double straight = (q.position - p.position).norm();
      if (max_hop > 0.0 && straight > max_hop) continue;  // no detour can be shorter
      if (!view.checkFlight(p.position, q.position)) {
        straight_[index(a, b)] = straight_[index(b, a)] = straight;
        addEdge({a, b, EdgeKind::Hop, -1, straight, {}});
        continue;
      }
      // Blocked: the shortest way round that passes, if any.
      std::vector<Candidate> candidates = waysRound(p.position, normalOf(p), q.position,
                                                    normalOf(q), view.rules().hop_clearance_m);
      for (const Candidate& candidate : candidates) {
        if (max_hop > 0.0 && candidate.length_m > max_hop) break;  // sorted: none shorter
        points.assign({p.position});
        points.insert(points.end(), candidate.corners.begin(), candidate.corners.end());
        points.push_back(q.position);
        if (view.checkHop(points)) continue;
        addEdge({a, b, EdgeKind::Hop, -1, candidate.length_m, candidate.corners});
        break;
      }
    }
  }
  solveShortestPaths();
}

void ReferenceGraph::addEdge(GraphEdge edge) {
  const int id = static_cast<int>(edges_.size());
  for (const auto& [from, to] : {std::pair{edge.a, edge.b}, std::pair{edge.b, edge.a}}) {
    const std::size_t k = index(from, to);
    const double weight = edge.kind == EdgeKind::Hop ? hopWeight(edge.length_m) : edge.length_m;
    if (weight < weight_[k]) {
      weight_[k] = weight;
      distance_[k] = edge.length_m;
      best_edge_[k] = id;
    }
  }
  edges_.push_back(std::move(edge));
}

void ReferenceGraph::solveShortestPaths() {
  const int n = nodeCount();
  for (int i = 0; i < n; ++i) {
    distance_[index(i, i)] = 0.0;
    weight_[index(i, i)] = 0.0;
    next_[index(i, i)] = i;
    for (int j = 0; j < n; ++j) {
      if (best_edge_[index(i, j)] >= 0) next_[index(i, j)] = j;
    }
  }
  // Floyd–Warshall: a few hundred nodes at most, and the all-pairs table is what the GTSP needs.
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < n; ++i) {
      const double ik = weight_[index(i, k)];
      if (ik == kInfinity) continue;
      const double ik_length = distance_[index(i, k)];
      double* row = weight_.data() + index(i, 0);
      double* row_length = distance_.data() + index(i, 0);
      const double* via = weight_.data() + index(k, 0);
      const double* via_length = distance_.data() + index(k, 0);
      for (int j = 0; j < n; ++j) {
        const double candidate = ik + via[j];
        if (candidate < row[j]) {
          row[j] = candidate;
          row_length[j] = ik_length + via_length[j];
          next_[index(i, j)] = next_[index(i, k)];
        }
      }
    }
  }
  component_.assign(static_cast<std::size_t>(n), -1);
  int label = 0;
  for (int i = 0; i < n; ++i) {
    if (component_[static_cast<std::size_t>(i)] >= 0) continue;
    for (int j = 0; j < n; ++j) {
      if (distance_[index(i, j)] < kInfinity) component_[static_cast<std::size_t>(j)] = label;
    }
    ++label;
  }
}

std::optional<int> ReferenceGraph::straightHopEdge(int from, int to) const {
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    const auto& edge = edges_[e];
    if (edge.kind == EdgeKind::Hop && edge.corners.empty() &&
        ((edge.a == from && edge.b == to) || (edge.a == to && edge.b == from))) {
      return static_cast<int>(e);
    }
  }
  return std::nullopt;
}

std::vector<PathStep> ReferenceGraph::shortestPath(int from, int to) const {
  std::vector<PathStep> steps;
  if (distance(from, to) == kInfinity) return steps;
  for (int at = from; at != to;) {
    const int next = next_[index(at, to)];
    if (next < 0 || steps.size() > nodes_.size()) return {};  // cannot happen on a solved table
    steps.push_back({best_edge_[index(at, next)], at, next});
    at = next;
  }
  return steps;
}

}  // namespace bi::planning
