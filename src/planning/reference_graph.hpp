#pragma once
// The reference graph: where the drone can fly without losing its LiDAR reference. Its nodes
// are the surfaces' entry/exit nodes (plus the launch and landing points); its edges are the
// sweeps along surfaces (flown with the surface's routine) and hops, short flights between
// nodes that keep the structure in view and clear of it (straight, or turning at one or two
// corners when the straight line would cut through structure or pass too near it). The planner's transition cost between two nodes
// is the shortest path here; a path that uses a sweep is a transit leg.

#include <optional>
#include <string>
#include <vector>

#include "bridge/surfaces.hpp"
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

 private:
  // What a hop weighs when the way between two nodes is chosen (long hops weigh more).
  double hopWeight(double length_m) const;
  double long_hop_m_ = 0.0;
  std::size_t index(int from, int to) const {
    return static_cast<std::size_t>(from) * nodes_.size() + static_cast<std::size_t>(to);
  }
  void addEdge(GraphEdge edge);
  void solveShortestPaths();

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
};

}  // namespace bi::planning
