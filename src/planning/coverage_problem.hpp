#pragma once
// Surfaces → the paper's GTSP. One cluster per surface, its two nodes the ends of its sweep;
// edge A_i → B_j costs D(A_i, A_other) + T(A_other, B_j): sweep A from the chosen entry, then
// fly from its exit to B's entry. T is the shortest flight in the reference graph (or, with
// transits off, the straight flight), +inf (pruned) when none keeps the LiDAR reference.
// An open tour adds a launch cluster (edges out only) and an end cluster (edges in only: the
// landing point, or "done" at no cost), so every sweep, the last one included, is paid.

#include <string>
#include <vector>

#include "bridge/surfaces.hpp"
#include "gtsp/instance.hpp"
#include "gtsp/solve_types.hpp"
#include "planning/plan.hpp"
#include "planning/planner_options.hpp"
#include "planning/reference_graph.hpp"
#include "planning/structure_view.hpp"
#include "planning/sweep_placement.hpp"

namespace bi::planning {

class CoverageProblem {
 public:
  // Throws bi::InputError, located at `source`, for: no surfaces, a surface with non-finite or
  // duplicate nodes, a launch or landing point that is not finite or inside structure, and any
  // surface (or the landing) that cannot be reached while keeping the reference — naming it
  // and the reason.
  CoverageProblem(bridge::Surfaces surfaces, const bridge::Solids* solids, PlannerOptions options,
                  std::string source);

  const gtsp::Instance& instance() const { return instance_; }
  gtsp::SolveOptions solveOptions() const;
  const ReferenceGraph& graph() const { return graph_; }
  // The surfaces planned: the description's, each sweep placed clear of the solids (its nodes
  // moved where the nominal sweep passes too near), without those refused.
  const bridge::Surfaces& surfaces() const { return surfaces_; }
  const PlacedSweeps& placedSweeps() const { return placed_; }
  const PlannerOptions& options() const { return options_; }

  // The solver's tour (status optimal or feasible) as the plan the supervisor flies.
  Plan toPlan(const gtsp::SolveResult& result) const;

 private:
  ReferenceGraph checkedGraph() const;
  void checkReachable() const;
  void applyPlacement(Leg& leg) const;
  void buildInstance();
  double transition(int from, int to) const;
  void appendTransition(int from, int to, std::vector<Leg>& legs) const;

  PlannerOptions options_;
  std::string source_;
  // Built from every surface of the description, the refused ones too: they are still there
  // to be seen and not flown through.
  StructureView view_;
  PlacedSweeps placed_;      // after view_: placed against it
  bridge::Surfaces surfaces_;  // placed_.surfaces
  ReferenceGraph graph_;  // after view_ and surfaces_: built from them
  gtsp::Instance instance_;
  int launch_ = -1;   // graph/GTSP node index of the launch point, -1 if none
  int landing_ = -1;  // graph/GTSP node index of the landing point, -1 if none
  int end_ = -1;      // GTSP node that ends an open tour (the landing, or a virtual "done")
};

}  // namespace bi::planning
