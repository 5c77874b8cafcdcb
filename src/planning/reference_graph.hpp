#pragma once
// The reference graph: where the drone can fly without losing its LiDAR reference. Its nodes
// are the surfaces' entry/exit nodes (plus the launch and landing points); its edges are the
// sweeps along surfaces (flown with the surface's routine) and hops, short flights between
// nodes that keep the structure in view and clear of it: straight where the straight line
// passes, else a path through free space (FreeSpace: under the girder, round its end, over
// the deck), or, without solids (a photo description), turning at one or two corners from a
// fixed list of ways round. The planner's transition cost between two nodes is the shortest
// path here; a path that uses a sweep is a transit leg.

#include <optional>
#include <tuple>
#include <string>
#include <vector>

#include "bridge/surfaces.hpp"
#include "planning/free_space.hpp"
#include "planning/structure_view.hpp"

namespace bi::planning {

struct GraphNode {
  int id = 0;          // surface node id, or kLaunchNodeId / kLandingNodeId
  int surface = -1;    // index into Surfaces::surfaces; -1 for launch/landing
  int end = 0;         // which of the surface's two nodes (0 or 1)
  geometry::Vec3 position = geometry::Vec3::Zero();
};

enum class EdgeKind { Sweep, Hop };

struct GraphEdge {
  int a = 0;  // graph node indices; edges are flown either way
  int b = 0;
  EdgeKind kind = EdgeKind::Hop;
  int surface = -1;  // the swept surface (Sweep only)
  double length_m = 0.0;
  std::vector<geometry::Vec3> corners;  // Hop only: where a non-straight hop turns, in order a → b
  // Hop only: of its length, the metres of a take-off climb (or landing descent) over which the
  // horizontal scan holds the structure, which max_hop_m and long_hop_m do not count.
  double climb_m = 0.0;
};

// What planning the blocked hops through free space did (for benchmarks and reports).
struct HopPlanningStats {
  int straight = 0;      // pairs joined by a straight hop
  int blocked = 0;       // pairs within max_hop_m whose straight hop fails
  int unneeded = 0;      // blocked pairs the graph already joins no dearer than the straight line
  int planned = 0;       // blocked pairs searched through free space
  int found = 0;         // of those, joined by a hop
  int climbs = 0;        // take-off / landing hops that climb beside structure first
  int climbs_searched = 0;  // of those, searched through free space after the climb
  std::size_t cells = 0;     // free-space grid cells (0: no grid built)
  double cell_m = 0.0;       // its cell size
  std::size_t expanded = 0;  // cells expanded over all searches
  double straight_s = 0.0;   // wall time checking the straight hops (and the climbs)
  double grid_s = 0.0;       // wall time building the grid
  double search_s = 0.0;     // wall time searching
};

// One step of a path, oriented in the direction flown.
struct PathStep {
  int edge = 0;
  int from = 0;
  int to = 0;
};

class ReferenceGraph {
 public:
  // Node 2 s + k is surface s's nodes[k]; `extra` nodes (launch, landing) follow in order.
  ReferenceGraph(const bridge::Surfaces& surfaces, const StructureView& view,
                 const std::vector<GraphNode>& extra);

  int nodeCount() const { return static_cast<int>(nodes_.size()); }
  const GraphNode& node(int index) const { return nodes_[static_cast<std::size_t>(index)]; }
  const std::vector<GraphEdge>& edges() const { return edges_; }

  // Length of the flight chosen between two nodes through the graph: the shortest, except that
  // a hop's metres beyond ReferenceRules::long_hop_m weigh double in the choice; +inf when none.
  double distance(int from, int to) const { return distance_[index(from, to)]; }
  // Length of the straight hop between two nodes (the paper's D with its pruning); +inf when
  // that flight loses the reference.
  double straightHop(int from, int to) const { return straight_[index(from, to)]; }
  // The edge of a straight hop between two nodes, if there is one.
  std::optional<int> straightHopEdge(int from, int to) const;
  std::vector<PathStep> shortestPath(int from, int to) const;

  // Connected component label of each node (same label: reachable from each other).
  int component(int node) const { return component_[static_cast<std::size_t>(node)]; }

  // Why no hop joins two nodes after their straight flight failed, when free space was
  // searched for one (e.g. "no path through free space of at most 40 m keeps the hop
  // clearance"); nullopt when it was not searched.
  std::optional<std::string> whyNoPath(int from, int to) const;
  const HopPlanningStats& hopStats() const { return stats_; }

 private:
  // What a hop weighs when the way between two nodes is chosen (long hops weigh more).
  double hopWeight(double length_m) const;
  double long_hop_m_ = 0.0;
  std::size_t index(int from, int to) const {
    return static_cast<std::size_t>(from) * nodes_.size() + static_cast<std::size_t>(to);
  }
  void addEdge(GraphEdge edge);
  void solveShortestPaths();
  struct BlockedPair {
    int a = 0, b = 0;
    double straight_m = 0.0;
  };
  // Joins blocked pairs through free space, shortest first, skipping a pair the graph
  // already joins no dearer than its straight line (no hop between them could then shorten
  // any way through the graph).
  // A take-off (or landing) hop that climbs straight up from the ground node to `top` before
  // flying on to a surface node, when the straight flight from there is blocked.
  struct ClimbPair {
    int ground = 0, node = 0;
    geometry::Vec3 top = geometry::Vec3::Zero();
    double climb_m = 0.0;  // of the climb, the metres the horizontal scan holds the structure
    double blind_m = 0.0;  // and those it does not
  };
  // Joins the launch and landing points to the surface nodes by climbs (docs/planning.md,
  // "Take-off and landing"): straight where the flight after the climb passes, else listed in
  // `searches` for free space.
  void addClimbs(const StructureView& view, std::vector<ClimbPair>& searches);
  void planThroughFreeSpace(const StructureView& view, std::vector<BlockedPair> blocked,
                            std::vector<ClimbPair> climbs);
  // The least weight of a way from a to b through the edges so far, or +inf when it would
  // exceed `limit` (Dijkstra, stopped there).
  double weightWithin(int a, int b, double limit) const;

  std::vector<GraphNode> nodes_;
  std::vector<GraphEdge> edges_;
  std::vector<double> distance_;
  // What the shortest paths minimise: the length, with hops a hair dearer than sweeps so that
  // on a tie the drone follows a surface (its routine holds the reference by construction)
  // rather than flying a straight line beside it.
  std::vector<double> weight_;
  std::vector<double> straight_;
  std::vector<int> best_edge_;  // edge joining a pair directly (-1: none), for path recovery
  std::vector<int> next_;       // first node after `from` on the shortest path to `to`
  std::vector<int> component_;
  std::vector<std::vector<std::pair<int, double>>> adjacency_;  // (node, weight) per node
  std::vector<std::tuple<int, int, std::string>> no_path_;       // (a, b, why), a < b
  HopPlanningStats stats_;
};

}  // namespace bi::planning
