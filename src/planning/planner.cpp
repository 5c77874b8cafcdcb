#include "planning/planner.hpp"

#include "planning/throw_input_error.hpp"
#include "gtsp/solve.hpp"
#include "planning/coverage_problem.hpp"

namespace bi::planning {

PlanningResult planInspection(const bridge::Surfaces& surfaces, const bridge::Solids* solids,
                              const PlannerOptions& options, const std::string& source,
                              const std::string& bridge_name) {
  const CoverageProblem problem(surfaces, solids, options, source);
  const gtsp::SolveResult solved = gtsp::solve(problem.instance(), problem.solveOptions());
  PlanningResult result;
  result.solve_status = solved.status;
  switch (solved.status) {
    case gtsp::SolveStatus::kOptimal:
    case gtsp::SolveStatus::kFeasible:
      result.plan = problem.toPlan(solved);
      result.plan->bridge = bridge_name;
      break;
    case gtsp::SolveStatus::kInfeasible:
      result.failure =
          "no order of the surfaces keeps the structure in view: every tour needs a pruned "
          "transition (" + solved.stop_reason + ")";
      break;
    case gtsp::SolveStatus::kTimeout:
      result.failure = "no tour found within the time limit (" + solved.stop_reason + ")";
      break;
    case gtsp::SolveStatus::kInvalidInput:
      // The instance is built valid, so this is the options asking too much (e.g. the exact
      // solver on more surfaces than it accepts): a usage error.
      throwInputError(source, "the solver refused the problem: " + solved.stop_reason);
  }
  return result;
}

PlanningResult planInspection(const bridge::LoadedBridge& bridge, const PlannerOptions& options) {
  return planInspection(bridge.surfaces, bridge.solids ? &*bridge.solids : nullptr, options,
                        bridge.source_path, bridge.name);
}

}  // namespace bi::planning
