#pragma once
// Everything the planner can be told. Defaults are the paper's: 40 m LiDAR range, 0.5 m/s.
// docs/planning.md lists the matching mission-file fields (`planning:` section).

#include <cstdint>
#include <optional>

#include "geometry/types.hpp"
#include "gtsp/solve_types.hpp"
#include "planning/structure_view.hpp"
#include "planning/sweep_placement.hpp"

namespace bi::planning {

struct PlannerOptions {
  ReferenceRules reference;        // LiDAR range and the sampling behind pruning
  SweepRules sweeps;               // how far every sweep keeps from the solids, and its limits
  double nominal_speed_mps = 0.5;  // the routines' nominal speed: leg durations
  gtsp::Solver solver = gtsp::Solver::kAuto;
  double time_limit_s = 0.0;       // <= 0: the solver's own adaptive budget
  std::uint64_t seed = 1;
  std::optional<geometry::Vec3> launch;   // take-off point; none: start at the best surface
  std::optional<geometry::Vec3> landing;  // none: end wherever the last surface ends
  // false: the paper's pruning alone — a transition is the straight flight or nothing; no
  // transit legs, no turning hops.
  bool transits = true;
  // The paper's closed tour over the surfaces (no launch, no landing).
  bool closed_tour = false;
};

}  // namespace bi::planning
