#pragma once
// The entry point: solve a GTSP instance with the chosen solver. Never throws for any Instance
// (an invalid one gives status kInvalidInput with the reason in stop_reason); bounded by
// options.time_limit_s when set; otherwise the LNS stops by its own rules under a safety-net cap
// (defaultLnsTimeCap) and the exact solver is bounded by its size limits.

#include "gtsp/exact.hpp"
#include "gtsp/instance.hpp"
#include "gtsp/lns.hpp"
#include "gtsp/solve_types.hpp"
#include "gtsp/tour.hpp"

namespace bi::gtsp {

SolveResult solve(const Instance& instance, const SolveOptions& options);

}  // namespace bi::gtsp
