#pragma once
// The planner's front door: surfaces in, the plan the supervisor flies out.

#include <optional>
#include <string>

#include "bridge/load.hpp"
#include "gtsp/solve_types.hpp"
#include "planning/plan.hpp"
#include "planning/planner_options.hpp"

namespace bi::planning {

struct PlanningResult {
  std::optional<Plan> plan;  // set when the solver found a tour (optimal or not)
  gtsp::SolveStatus solve_status = gtsp::SolveStatus::kInvalidInput;
  std::string failure;  // without a plan: why (no tour keeps the reference, time ran out, ...)
};

// Throws bi::InputError for bad input (see CoverageProblem); a solve that finds no tour is a
// result without a plan, not an exception.
PlanningResult planInspection(const bridge::Surfaces& surfaces, const bridge::Solids* solids,
                              const PlannerOptions& options, const std::string& source,
                              const std::string& bridge_name = {});
PlanningResult planInspection(const bridge::LoadedBridge& bridge, const PlannerOptions& options);

}  // namespace bi::planning
