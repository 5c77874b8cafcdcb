#pragma once
// One check for every referee test: a solver's result against the known optimum (brute force or
// the exact solver); kForbidden as the reference means no tour exists.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "gtsp/instance.hpp"
#include "gtsp/solve_types.hpp"
#include "gtsp/tour.hpp"

namespace bi::gtsp::test {

// `expected` is the status a solver reports on success (kOptimal for the exact solver,
// kFeasible for the LNS).
inline void expectMatchesReference(const Instance& instance, const SolveOptions& options,
                                   const SolveResult& result, double reference, SolveStatus expected,
                                   const std::string& what) {
  if (reference == kForbidden) {
    EXPECT_NE(result.status, SolveStatus::kFeasible) << what;
    EXPECT_NE(result.status, SolveStatus::kOptimal) << what;
    EXPECT_TRUE(result.tour.empty()) << what;
    return;
  }
  ASSERT_EQ(result.status, expected) << what << ": " << result.stop_reason;
  const double tolerance = 1e-9 * (1.0 + std::fabs(reference));
  EXPECT_NEAR(result.cost, reference, tolerance) << what;
  EXPECT_EQ(checkTour(instance, result.tour, options), "") << what;
  EXPECT_NEAR(tourCost(instance, result.tour, options.shape), result.cost, tolerance) << what;
  EXPECT_LE(result.time_to_best_s, result.time_s) << what;
}

}  // namespace bi::gtsp::test
