#pragma once
// Large-neighbourhood search for the GTSP in the spirit of GLNS (Smith & Imeson 2017): destroy
// (worst, segment, distance, random removal) and repair (cheapest, nearest, farthest, random
// insertion, with noise) chosen by adaptive weights, exact node re-selection for the cluster
// order, local improvement (2-opt, or-opt, cluster re-insertion with neighbour lists),
// simulated-annealing acceptance, independent restarts. docs/gtsp.md describes it in full.

#include "gtsp/instance.hpp"
#include "gtsp/solve_types.hpp"

namespace bi::gtsp {

// Status kFeasible with the best tour found (the LNS proves nothing), kInfeasible only when the
// instance is trivially infeasible (some cluster cannot be entered or left at all), kTimeout when
// no tour avoiding forbidden edges was found within the limits.
SolveResult solveLns(const Instance& instance, const SolveOptions& options);

// The default time cap (seconds) for an instance of m clusters: a safety net far above the
// search's own convergence time, used when SolveOptions::time_limit_s <= 0.
double defaultLnsTimeCap(int clusters);

}  // namespace bi::gtsp
