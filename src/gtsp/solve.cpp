#include "gtsp/solve.hpp"

#include "gtsp/shape_setup.hpp"

namespace bi::gtsp {

SolveResult solve(const Instance& instance, const SolveOptions& options) {
  switch (options.solver) {
    case Solver::kExact: return solveExact(instance, options);
    case Solver::kLns: return solveLns(instance, options);
    case Solver::kAuto: break;
  }
  if (std::string problem = instance.validate(); !problem.empty()) {
    SolveResult invalid;
    invalid.stop_reason = "invalid instance: " + problem;
    return invalid;
  }
  const ExactEstimate estimate = estimateExact(instance, options);
  if (exactRefusal(instance, options).empty() && estimate.work <= options.exact.auto_max_work) {
    SolveResult exact = solveExact(instance, options);
    if (exact.status != SolveStatus::kTimeout) return exact;
  }
  return solveLns(instance, options);
}

}  // namespace bi::gtsp
