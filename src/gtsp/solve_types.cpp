#include "gtsp/solve_types.hpp"

namespace bi::gtsp {

std::string_view toString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kOptimal: return "optimal";
    case SolveStatus::kFeasible: return "feasible";
    case SolveStatus::kInfeasible: return "infeasible";
    case SolveStatus::kInvalidInput: return "invalid_input";
    case SolveStatus::kTimeout: return "timeout";
  }
  return "invalid_input";
}

std::string_view toString(Solver solver) {
  switch (solver) {
    case Solver::kAuto: return "auto";
    case Solver::kExact: return "exact";
    case Solver::kLns: return "lns";
  }
  return "auto";
}

std::string_view toString(TourShape shape) {
  return shape == TourShape::kCycle ? "cycle" : "path";
}

std::optional<Solver> parseSolver(std::string_view text) {
  if (text == "auto") return Solver::kAuto;
  if (text == "exact") return Solver::kExact;
  if (text == "lns") return Solver::kLns;
  return std::nullopt;
}

}  // namespace bi::gtsp
