#include "planning/reference_graph.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>

#include <fmt/core.h>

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
  adjacency_.assign(n, {});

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
  // Free space is searched where there are solids to plan round; a photo description has
  // none, and its blocked hops try the fixed ways round.
  const bool free_space = view.solids() != nullptr && !view.solids()->mesh.triangles.empty();
  const auto straight_start = std::chrono::steady_clock::now();
  std::vector<BlockedPair> blocked;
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
        ++stats_.straight;
        continue;
      }
      if (free_space) {
        blocked.push_back({a, b, straight});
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
  std::vector<ClimbPair> climbs;
  if (free_space && max_hop > 0.0) addClimbs(view, climbs);
  stats_.straight_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - straight_start).count();
  if (free_space) planThroughFreeSpace(view, std::move(blocked), std::move(climbs));
  solveShortestPaths();
}

double ReferenceGraph::weightWithin(int a, int b, double limit) const {
  std::vector<double> best(nodes_.size(), kInfinity);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  best[static_cast<std::size_t>(a)] = 0.0;
  open.push({0.0, a});
  while (!open.empty()) {
    const auto [w, at] = open.top();
    open.pop();
    if (w > limit) break;
    if (at == b) return w;
    if (w > best[static_cast<std::size_t>(at)]) continue;
    for (const auto& [next, weight] : adjacency_[static_cast<std::size_t>(at)]) {
      const double candidate = w + weight;
      if (candidate < best[static_cast<std::size_t>(next)]) {
        best[static_cast<std::size_t>(next)] = candidate;
        open.push({candidate, next});
      }
    }
  }
  return kInfinity;
}

// A climb is flown straight up from the ground (down to it, landing). Where a vertical face
// of the structure — a pier, an abutment, the girder above them — is cut by the horizontal
// scan's plane within the LiDAR range, the scan holds the drone's position across the climb:
// those metres are not flown blind, and neither max_hop_m nor long_hop_m counts them (the
// rest of the climb, near sloping ground below a pier's foot say, counts as a hop's). A climb
// rises to the level of the surface node it leads to, or to the highest level below that where
// the scan still holds the structure (the deck's, beside a deck inspected from above); the
// flight on from its top is an ordinary hop.
void ReferenceGraph::addClimbs(const StructureView& view, std::vector<ClimbPair>& searches) {
  const auto& rules = view.rules();
  const double max_hop = rules.max_hop_m;
  const int surface_nodes = static_cast<int>(std::count_if(
      nodes_.begin(), nodes_.end(), [](const GraphNode& node) { return node.surface >= 0; }));
  // Shorter than this, a climb is no different from the hop itself.
  constexpr double kMinClimb_m = 1.0;
  // The horizontal scan's hold on the structure is checked every this much of the climb.
  constexpr double kClimbStep_m = 0.5;
  double highest = -kInfinity;
  for (int q = 0; q < surface_nodes; ++q) {
    highest = std::max(highest, nodes_[static_cast<std::size_t>(q)].position.z());
  }
  for (int g = surface_nodes; g < nodeCount(); ++g) {
    const Vec3 ground = nodes_[static_cast<std::size_t>(g)].position;
    // Whether the scan holds the structure at each step up from the ground.
    std::vector<bool> held;
    for (double z = ground.z(); z <= highest + kClimbStep_m; z += kClimbStep_m) {
      held.push_back(view.horizontalDistanceInView(Vec3(ground.x(), ground.y(), z)) <=
                     rules.lidar_range_m);
    }
    std::vector<std::pair<double, bool>> tried;  // climb tops' heights, and whether they pass
    const auto climbPasses = [&](const Vec3& top) {
      for (const auto& [z, passes] : tried) {
        if (z == top.z()) return passes;
      }
      const bool passes = !view.checkFlight(ground, top);
      tried.emplace_back(top.z(), passes);
      return passes;
    };
    for (int q = 0; q < surface_nodes; ++q) {
      const Vec3& target = nodes_[static_cast<std::size_t>(q)].position;
      // The highest step at or below the target's level where the scan holds.
      int top_step = -1;
      for (int k = 0; k < static_cast<int>(held.size()); ++k) {
        if (ground.z() + k * kClimbStep_m > target.z()) break;
        if (held[static_cast<std::size_t>(k)]) top_step = k;
      }
      if (top_step < 0) continue;
      const double top_z = ground.z() + top_step * kClimbStep_m;
      const double climb = top_z - ground.z();
      if (climb < kMinClimb_m) continue;
      int blind_steps = 0;
      for (int k = 0; k < top_step; ++k) blind_steps += held[static_cast<std::size_t>(k)] ? 0 : 1;
      const double blind = blind_steps * kClimbStep_m;
      const Vec3 top(ground.x(), ground.y(), top_z);
      const double on = (target - top).norm();
      if (blind + on > max_hop) continue;  // flown blind, the climb's gaps and the flight on
      if (!climbPasses(top)) continue;
      const std::array<Vec3, 3> path{ground, top, target};
      if (!view.checkHop(path)) {
        // Straight up to the node itself: no corner.
        std::vector<Vec3> corners;
        if (on > 1e-9) corners.push_back(top);
        addEdge({g, q, EdgeKind::Hop, -1, climb + on, std::move(corners), climb - blind});
        ++stats_.climbs;
      } else {
        searches.push_back({g, q, top, climb - blind, blind});
      }
    }
  }
}

void ReferenceGraph::planThroughFreeSpace(const StructureView& view,
                                          std::vector<BlockedPair> blocked,
                                          std::vector<ClimbPair> climbs) {
  stats_.blocked = static_cast<int>(blocked.size());
  if (blocked.empty() && climbs.empty()) return;
  using Clock = std::chrono::steady_clock;
  const auto grid_start = Clock::now();
  std::vector<Vec3> points;
  for (const auto& node : nodes_) points.push_back(node.position);
  for (const auto& climb : climbs) points.push_back(climb.top);
  const FreeSpace space(*view.solids(), view, points);
  stats_.cells = space.cellCount();
  stats_.cell_m = space.cellSize();
  const auto search_start = Clock::now();
  stats_.grid_s = std::chrono::duration<double>(search_start - grid_start).count();

  std::stable_sort(blocked.begin(), blocked.end(), [](const BlockedPair& x, const BlockedPair& y) {
    return x.straight_m < y.straight_m;
  });
  const double max_hop = view.rules().max_hop_m;
  const double clearance = std::max(view.rules().hop_clearance_m, kDefaultWayOut_m);
  // The longest hop whose weight stays below w (hopWeight inverted).
  const auto longestBelow = [&](double w) {
    const double linear = w / (1.0 + kHopPreference);
    if (long_hop_m_ <= 0.0 || linear <= long_hop_m_) return linear;
    return (w + long_hop_m_) / (2.0 + kHopPreference);
  };
  // Coincident nodes (a span's end and the next span's start, a column's top beside them) ask
  // for the same search: its answer is kept. A path found is the answer to any search between
  // the same points that allows its length; none found within a length, to any that allows
  // no more.
  struct Searched {
    Vec3 from, to;
    double longest = 0.0;
    FreeSpaceResult result;
  };
  std::vector<Searched> searched;
  const auto search = [&](const Vec3& from, const Vec3& to, double longest) {
    for (const Searched& done : searched) {
      if (done.from != from || done.to != to) continue;
      FreeSpaceResult again = done.result;
      again.expanded = 0;
      if (done.result.hop) {
        if (done.result.hop->length_m <= longest) return again;
        FreeSpaceResult none;
        none.reason = NoPathReason::NoPath;
        return none;
      }
      if (longest <= done.longest) return again;
    }
    FreeSpaceResult result = space.plan(from, to, longest);
    searched.push_back({from, to, longest, result});
    return result;
  };
  for (const BlockedPair& pair : blocked) {
    // A hop is never shorter than the straight line: if the graph already has a way no
    // heavier than that, no hop here can shorten any way through the graph.
    const double floor = hopWeight(pair.straight_m);
    const double ceiling = max_hop > 0.0 ? hopWeight(max_hop) : kInfinity;
    const double existing = weightWithin(pair.a, pair.b, ceiling);
    if (existing <= floor) {
      ++stats_.unneeded;
      continue;
    }
    double longest = max_hop > 0.0 ? max_hop : kInfinity;
    if (existing < kInfinity) longest = std::min(longest, longestBelow(existing));
    // Without a hop limit a search still ends: a way round the structure is not longer than
    // going out by the clearance, round, and back several times over.
    if (!std::isfinite(longest)) longest = 3.0 * pair.straight_m + 8.0 * clearance + 20.0;
    ++stats_.planned;
    const auto& p = nodes_[static_cast<std::size_t>(pair.a)].position;
    const auto& q = nodes_[static_cast<std::size_t>(pair.b)].position;
    FreeSpaceResult result = search(p, q, longest);
    stats_.expanded += result.expanded;
    if (!result.hop) {
      std::string why;
      switch (result.reason) {
        case NoPathReason::OutsideGrid:
          why = "an end lies outside the free-space grid";
          break;
        case NoPathReason::EndBlocked:
          why = "no way out of an end keeps the hop clearance";
          break;
        case NoPathReason::RuleFailed:
          why = result.loss && result.loss->reason == LossReason::TooClose
                    ? fmt::format("the path found through free space passes {:.2f} m from {} "
                                  "(allowed {:.2f} m)",
                                  result.loss->distance_m, result.loss->what,
                                  result.loss->allowed_m)
                    : "the path found through free space loses the reference";
          break;
        case NoPathReason::NoPath:
        case NoPathReason::None:
          why = fmt::format("no path through free space of at most {:.1f} m keeps the hop "
                            "clearance and the structure in range",
                            longest);
          break;
      }
      no_path_.emplace_back(pair.a, pair.b, std::move(why));
      continue;
    }
    ++stats_.found;
    std::vector<Vec3> corners(result.hop->points.begin() + 1, result.hop->points.end() - 1);
    addEdge({pair.a, pair.b, EdgeKind::Hop, -1, result.hop->length_m, std::move(corners)});
  }
  // Climbs whose flight on from the top is blocked: through free space from the top, the
  // climb itself not counted against the hop limit.
  std::stable_sort(climbs.begin(), climbs.end(), [&](const ClimbPair& x, const ClimbPair& y) {
    const auto lower = [&](const ClimbPair& c) {
      return c.climb_m + c.blind_m + (nodes_[static_cast<std::size_t>(c.node)].position - c.top).norm();
    };
    return lower(x) < lower(y);
  });
  for (const ClimbPair& climb : climbs) {
    const Vec3& target = nodes_[static_cast<std::size_t>(climb.node)].position;
    const double floor = climb.climb_m + hopWeight(climb.blind_m + (target - climb.top).norm());
    const double ceiling = climb.climb_m + hopWeight(max_hop);
    const double existing = weightWithin(climb.ground, climb.node, ceiling);
    if (existing <= floor) continue;
    // The flight on from the top, counted with the climb's blind metres.
    double longest = max_hop - climb.blind_m;
    if (existing < kInfinity) {
      longest = std::min(longest, longestBelow(existing - climb.climb_m) - climb.blind_m);
    }
    ++stats_.climbs_searched;
    FreeSpaceResult result = search(climb.top, target, longest);
    stats_.expanded += result.expanded;
    if (!result.hop) continue;
    std::vector<Vec3> path{nodes_[static_cast<std::size_t>(climb.ground)].position};
    path.insert(path.end(), result.hop->points.begin(), result.hop->points.end());
    if (view.checkHop(path)) continue;
    std::vector<Vec3> corners(path.begin() + 1, path.end() - 1);
    addEdge({climb.ground, climb.node, EdgeKind::Hop, -1,
             climb.climb_m + climb.blind_m + result.hop->length_m, std::move(corners),
             climb.climb_m});
    ++stats_.climbs;
  }
  stats_.search_s = std::chrono::duration<double>(Clock::now() - search_start).count();
}

std::optional<std::string> ReferenceGraph::whyNoPath(int from, int to) const {
  const int a = std::min(from, to);
  const int b = std::max(from, to);
  for (const auto& [x, y, why] : no_path_) {
    if (x == a && y == b) return why;
  }
  return std::nullopt;
}

void ReferenceGraph::addEdge(GraphEdge edge) {
  const int id = static_cast<int>(edges_.size());
  // A take-off climb holds the structure in the horizontal scan: it is not weighed as a hop.
  const double weight = edge.kind == EdgeKind::Hop
                            ? edge.climb_m + hopWeight(edge.length_m - edge.climb_m)
                            : edge.length_m;
  adjacency_[static_cast<std::size_t>(edge.a)].emplace_back(edge.b, weight);
  adjacency_[static_cast<std::size_t>(edge.b)].emplace_back(edge.a, weight);
  for (const auto& [from, to] : {std::pair{edge.a, edge.b}, std::pair{edge.b, edge.a}}) {
    const std::size_t k = index(from, to);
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
