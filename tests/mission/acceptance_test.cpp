// Issue 7's acceptance run, as a test: the whole mission on the paper's bridge in the issue's
// wind. About a second optimised, many under the sanitizers: labelled `slow`
// (tests/mission/CMakeLists.txt), so scripts/test.sh runs it in the optimised build only.

#include <gtest/gtest.h>

#include <string>

#include "mission/loop.hpp"
#ifdef BI_HAVE_SUPERVISOR
#include "mission/fly_bridge.hpp"

namespace bi::mission {
namespace {

// Issue 7's acceptance run itself: the paper's five spans, seed 1, 3 m/s mean wind onto the
// face with moderate turbulence and an 8 m/s gust (examples/missions/windy.yaml).
TEST(FlyBridge, PaperFiveSpanInTheIssuesWindMeetsItsFigures) {
  FlyOptions options;
  options.mission_path = std::string(BI_SOURCE_DIR) + "/examples/missions/windy.yaml";
  options.seed = 1;
  const auto flown = flyBridge(std::string(BI_SOURCE_DIR) + "/examples/paper-five-span.yaml",
                               options);
  ASSERT_TRUE(flown.plan.has_value()) << flown.plan_failure;
  const auto& r = flown.run.result;
  EXPECT_DOUBLE_EQ(r.wind_mean_mps, 3.0);
  EXPECT_TRUE(r.completed) << toString(r.outcome);
  EXPECT_TRUE(r.in_planned_order);
  EXPECT_EQ(r.switches.size(), flown.plan->legs.size());
  EXPECT_GE(r.coverage_min_pct, 95.0);
  EXPECT_GE(r.min_clearance_m, 2.5);
  EXPECT_LE(r.standoff_rms_m, 0.15);
  EXPECT_LE(r.edge_rms_m, 0.20);
  EXPECT_GT(r.tracking_samples, 100000u);  // the figures stand on most of the flight
  // Off the ground at K and back on it at A's foot.
  ASSERT_FALSE(flown.run.log.events.empty());
  EXPECT_EQ(flown.run.log.events.front().decision, "take_off");
  EXPECT_EQ(flown.run.log.events.back().decision, "landed");
  EXPECT_LT(flown.run.log.trajectory.back().position.z(), 1.0);
}

}  // namespace
}  // namespace bi::mission
#endif  // BI_HAVE_SUPERVISOR
