#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/input_error.hpp"
#include "gtsp/solve.hpp"
#include "paper_bridge.hpp"
#include "planning/coverage_problem.hpp"
#include "planning/planner.hpp"

namespace bi::planning {
namespace {

using geometry::Vec3;
using test::paperLaunch;
using test::paperSideFace;

PlannerOptions fromLaunch(gtsp::Solver solver = gtsp::Solver::kExact) {
  PlannerOptions options;
  options.launch = paperLaunch();
  options.solver = solver;
  return options;
}

std::vector<std::string> routinesOf(const Plan& plan) {
  std::vector<std::string> out;
  for (const auto& leg : plan.legs) {
    if (leg.inspect()) out.emplace_back(bridge::toString(*leg.routine));
  }
  return out;
}

TEST(Planner, PaperSideFaceFromTheFootOfKGivesThePapersTour) {
  const auto bridge = paperSideFace();
  const auto result = planInspection(bridge.surfaces, &bridge.solids, fromLaunch(), "paper");
  ASSERT_TRUE(result.plan) << result.failure;
  const Plan& plan = *result.plan;
  EXPECT_EQ(plan.status, PlanStatus::Optimal);
  EXPECT_EQ(plan.solver, "exact");
  // CU on K, GL on J, CD on I, ... through to column A (the paper's result).
  EXPECT_EQ(plan.inspectionOrder(), (std::vector<std::string>{"K", "J", "I", "H", "G", "F", "E",
                                                               "D", "C", "B", "A"}));
  EXPECT_EQ(routinesOf(plan), (std::vector<std::string>{"CU", "GL", "CD", "GL", "CD", "GL", "CD",
                                                         "GL", "CD", "GL", "CD"}));
  EXPECT_EQ(plan.tour.size(), 11U);
  EXPECT_EQ(plan.nodes.size(), 22U);
  EXPECT_EQ(plan.tour.front(), 11);  // K's foot
  EXPECT_EQ(plan.nodes[1], 22);      // K's top
}

TEST(Planner, EverySurfaceIsInspectedExactlyOnceAndLegsAreContinuous) {
  const auto bridge = paperSideFace();
  const auto result = planInspection(bridge.surfaces, &bridge.solids, fromLaunch(), "paper");
  ASSERT_TRUE(result.plan);
  const Plan& plan = *result.plan;
  std::multiset<std::string> inspected;
  for (const auto& leg : plan.legs) {
    if (leg.inspect()) inspected.insert(leg.surface);
  }
  for (const auto& surface : bridge.surfaces.surfaces) EXPECT_EQ(inspected.count(surface.id), 1U);
  // The drone starts at the launch point and each leg starts where the last one ended.
  Vec3 at = paperLaunch();
  double length = 0.0;
  for (const auto& leg : plan.legs) {
    EXPECT_LT((leg.entry.position - at).norm(), 1e-9);
    at = leg.exit.position;
    EXPECT_NEAR(leg.duration_s, leg.length_m / plan.nominal_speed_mps, 1e-9);
    length += leg.length_m;
  }
  EXPECT_NEAR(plan.length_m, length, 1e-9);
  // The objective pays the same sweeps and flights as the legs (no landing: nothing after).
  EXPECT_NEAR(plan.cost, plan.length_m, 1e-6);
}

TEST(Planner, EdgeCostIsTheSweepOfAPlusTheFlightToB) {
  const auto bridge = paperSideFace();
  const CoverageProblem problem(bridge.surfaces, &bridge.solids, fromLaunch(), "paper");
  // The surfaces as placed (the hand-built columns' feet, 2 m over the ground, are raised clear
  // of it): the nodes the costs are made of.
  const auto& s = problem.surfaces().surfaces;
  // GTSP node 2 s + k is surface s's nodes[k]. A1 → B1: cover A from its foot, fly A's top → B1.
  const double expected = (s[0].nodes[1].position - s[0].nodes[0].position).norm() +
                          (s[1].nodes[0].position - s[0].nodes[1].position).norm();
  EXPECT_NEAR(problem.instance().cost(0, 2), expected, 1e-9);
  // Entering A at its top instead: the sweep is the same, the flight from its foot is longer.
  EXPECT_GT(problem.instance().cost(1, 2), expected);
  EXPECT_FALSE(problem.instance().allowed(0, 1));  // intra-cluster edges are pruned
}

TEST(Planner, LnsFindsTheExactOptimumOnThePaperInstance) {
  const auto bridge = paperSideFace();
  const auto exact = planInspection(bridge.surfaces, &bridge.solids, fromLaunch(), "paper");
  const auto lns = planInspection(bridge.surfaces, &bridge.solids,
                                  fromLaunch(gtsp::Solver::kLns), "paper");
  ASSERT_TRUE(exact.plan && lns.plan);
  EXPECT_EQ(lns.plan->status, PlanStatus::Feasible);  // the LNS proves nothing
  EXPECT_NEAR(lns.plan->cost, exact.plan->cost, 1e-6);
}

TEST(Planner, SameSeedSamePlan) {
  const auto bridge = paperSideFace();
  PlannerOptions options = fromLaunch(gtsp::Solver::kLns);
  options.seed = 42;
  const auto a = planInspection(bridge.surfaces, &bridge.solids, options, "paper");
  const auto b = planInspection(bridge.surfaces, &bridge.solids, options, "paper");
  ASSERT_TRUE(a.plan && b.plan);
  EXPECT_EQ(a.plan->tour, b.plan->tour);
  EXPECT_EQ(a.plan->nodes, b.plan->nodes);
  EXPECT_EQ(a.plan->legs.size(), b.plan->legs.size());
}

TEST(Planner, SolverOutputExpandsToEntryExitPairsAsInThePaper) {
  // The paper's Fig. GTSP: five clusters A..E, nodes 1..5 and 6..10.
  bridge::Surfaces surfaces;
  for (int i = 0; i < 5; ++i) {
    bridge::Surface s = test::girderSurface(std::string(1, static_cast<char>('A' + i)), i, -1.0);
    surfaces.surfaces.push_back(s);
  }
  test::numberNodes(surfaces);
  PlannerOptions options;
  options.closed_tour = true;
  const CoverageProblem problem(surfaces, nullptr, options, "fig");
  gtsp::SolveResult solved;
  solved.status = gtsp::SolveStatus::kFeasible;
  solved.tour = {0, 2, 5, 6, 8};  // node ids 1, 2, 8, 4, 5
  const Plan plan = problem.toPlan(solved);
  EXPECT_EQ(plan.tour, (std::vector<int>{1, 2, 8, 4, 5}));
  EXPECT_EQ(plan.nodes, (std::vector<int>{1, 6, 2, 7, 8, 3, 4, 9, 5, 10}));
  EXPECT_EQ(plan.inspectionOrder(), (std::vector<std::string>{"A", "B", "C", "D", "E"}));
}

TEST(Planner, ShortLidarRangePrunesTransitionsAndTransitsRestoreThem) {
  const auto bridge = paperSideFace();
  PlannerOptions paper_only = fromLaunch();
  paper_only.reference.lidar_range_m = 12.0;
  paper_only.transits = false;
  const CoverageProblem pruned(bridge.surfaces, &bridge.solids, paper_only, "paper");
  EXPECT_TRUE(pruned.instance().hasForbiddenEdges());
  // From A's top (exit when entered at its foot) straight to K's foot: 225 m under the girder
  // at 2 m above the ground, more than 12 m from every surface mid-span.
  EXPECT_FALSE(pruned.instance().allowed(0, 20));

  PlannerOptions with_transits = paper_only;
  with_transits.transits = true;
  const CoverageProblem joined(bridge.surfaces, &bridge.solids, with_transits, "paper");
  EXPECT_TRUE(joined.instance().allowed(0, 20));
  // The flight is the shortest path along the girder, so it costs at least the straight line.
  const auto& s = bridge.surfaces.surfaces;
  EXPECT_GE(joined.instance().cost(0, 20) + 1e-9,
            (s[0].nodes[1].position - s[0].nodes[0].position).norm() +
                (s[10].nodes[0].position - s[0].nodes[1].position).norm());
}

TEST(Planner, TransitLegsFollowSurfacesWhenNoStraightFlightKeepsTheReference) {
  const auto bridge = paperSideFace();
  PlannerOptions options = fromLaunch();
  options.reference.lidar_range_m = 12.0;
  options.landing = Vec3(0.0, -7.5, 0.0);  // land at the foot of A, far from the last surface
  // With the paper's order the tour ends at A's foot: land at K instead, 225 m away.
  options.landing = Vec3(225.0, -9.0, 0.0);
  const auto result = planInspection(bridge.surfaces, &bridge.solids, options, "paper");
  ASSERT_TRUE(result.plan) << result.failure;
  const Plan& plan = *result.plan;
  int transits = 0;
  for (const auto& leg : plan.legs) transits += leg.kind == LegKind::Transit ? 1 : 0;
  EXPECT_GT(transits, 0);
  EXPECT_EQ(plan.legs.back().exit.id, kLandingNodeId);
  EXPECT_LT((plan.legs.back().exit.position - *options.landing).norm(), 1e-9);
  EXPECT_NEAR(plan.cost, plan.length_m, 1e-6);
}

// A hop is flown by dead reckoning, and without GPS its error grows with its length: a long
// way is flown along a surface (a transit) instead, however clear the straight line is.
TEST(Planner, NoHopIsLongerThanMaxHopTheLongWayFollowsTheGirder) {
  const auto bridge = paperSideFace();
  PlannerOptions options = fromLaunch();
  options.landing = Vec3(225.0, -9.0, 0.0);  // the tour ends at A's foot: land at K, 225 m on
  const auto longestHop = [](const Plan& plan) {
    double longest = 0.0;
    for (const auto& leg : plan.legs) {
      if (leg.kind == LegKind::Hop) longest = std::max(longest, leg.length_m);
    }
    return longest;
  };
  const auto transits = [](const Plan& plan) {
    int n = 0;
    for (const auto& leg : plan.legs) n += leg.kind == LegKind::Transit ? 1 : 0;
    return n;
  };
  options.reference.max_hop_m = 0.0;  // the paper's pruning alone
  // The long flight is along the ground from A's foot, which the clearance forbids anyway:
  // this test is about the length limit alone.
  options.reference.hop_clearance_m = 0.0;
  const auto unlimited = planInspection(bridge.surfaces, &bridge.solids, options, "paper");
  ASSERT_TRUE(unlimited.plan) << unlimited.failure;
  EXPECT_GT(longestHop(*unlimited.plan), 40.0);  // a long straight flight under the girder

  options.reference.max_hop_m = 40.0;
  const auto limited = planInspection(bridge.surfaces, &bridge.solids, options, "paper");
  ASSERT_TRUE(limited.plan) << limited.failure;
  EXPECT_LE(longestHop(*limited.plan), 40.0 + 1e-9);
  EXPECT_GT(transits(*limited.plan), 0);
  EXPECT_EQ(limited.plan->legs.back().exit.id, kLandingNodeId);
  EXPECT_GE(limited.plan->length_m, unlimited.plan->length_m - 1e-6);
}

TEST(Planner, AnUnreachableSurfaceIsNamedWithTheReason) {
  auto bridge = paperSideFace();
  // A lone column 400 m beyond the bridge: nothing flies there within 40 m of a surface.
  bridge::Surface far = test::columnSurface("Z", 14, -1.0);
  bridge.surfaces.surfaces.push_back(far);
  test::numberNodes(bridge.surfaces);
  try {
    (void)planInspection(bridge.surfaces, &bridge.solids, fromLaunch(), "far.yaml");
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("far.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("surface Z"), std::string::npos) << what;
    EXPECT_NE(what.find("range"), std::string::npos) << what;
    EXPECT_EQ(what.find("surface K "), std::string::npos) << what;
  }
}

TEST(Planner, AnEmptyBridgeIsAnInputError) {
  const bridge::Surfaces none;
  EXPECT_THROW((void)planInspection(none, nullptr, PlannerOptions{}, "empty.yaml"), InputError);
}

TEST(Planner, ALaunchPointInsideStructureIsAnInputErrorNamingThePart) {
  const auto bridge = paperSideFace();
  PlannerOptions options;
  options.launch = Vec3(225.0, 0.0, 5.0);  // inside column K
  try {
    (void)planInspection(bridge.surfaces, &bridge.solids, options, "paper");
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("inside column K"), std::string::npos)
        << error.what();
  }
  options.launch = Vec3(100.0, 0.0, 18.0);  // inside the girder
  EXPECT_THROW((void)planInspection(bridge.surfaces, &bridge.solids, options, "paper"), InputError);
  options.launch = Vec3(std::nan(""), 0.0, 0.0);
  EXPECT_THROW((void)planInspection(bridge.surfaces, &bridge.solids, options, "paper"), InputError);
}

TEST(Planner, NonFiniteOrDuplicateNodesAreInputErrors) {
  auto bridge = paperSideFace();
  bridge.surfaces.surfaces[3].nodes[1].position.x() = std::nan("");
  EXPECT_THROW((void)planInspection(bridge.surfaces, &bridge.solids, fromLaunch(), "p"), InputError);
  bridge = paperSideFace();
  bridge.surfaces.surfaces[3].nodes[1].id = bridge.surfaces.surfaces[2].nodes[0].id;
  EXPECT_THROW((void)planInspection(bridge.surfaces, &bridge.solids, fromLaunch(), "p"), InputError);
}

TEST(Planner, ExactSolverOnTooManySurfacesIsAUsageError) {
  auto bridge = paperSideFace();
  for (int i = 0; i < 11; ++i) {
    bridge.surfaces.surfaces.push_back(
        i % 2 == 0 ? test::columnSurface("L" + std::to_string(i), i / 2, 1.0)
                   : test::girderSurface("L" + std::to_string(i), i / 2, 1.0));
  }
  for (int span = 0; span < 5; ++span) {
    bridge::Surface bottom = test::girderSurface("S" + std::to_string(span), span, -1.0);
    bottom.kind = bridge::SurfaceKind::Bottom;
    bottom.face = bridge::Face::Bottom;
    const double x0 = 45.0 * span;
    const double x1 = 45.0 * (span + 1);
    bottom.polygon.vertices = {Vec3(x0, -3, 16), Vec3(x0, 3, 16), Vec3(x1, 3, 16), Vec3(x1, -3, 16)};
    bottom.outward_normal = Vec3(0, 0, -1);
    // Nodes clear of the columns (which fill the width of the girder).
    bottom.nodes = {bridge::Node{0, Vec3(x0 + 6, 0, 11.5)}, bridge::Node{0, Vec3(x1 - 6, 0, 11.5)}};
    bottom.routines = {bridge::Routine::BR, bridge::Routine::BL};
    bridge.surfaces.surfaces.push_back(bottom);
  }
  test::numberNodes(bridge.surfaces);
  EXPECT_THROW((void)planInspection(bridge.surfaces, &bridge.solids, fromLaunch(), "p"), InputError);

  // Both sides and the soffit with the default solver: every surface once, sides joined under
  // the girder through the soffit's nodes.
  const auto result =
      planInspection(bridge.surfaces, &bridge.solids, fromLaunch(gtsp::Solver::kAuto), "p");
  ASSERT_TRUE(result.plan) << result.failure;
  std::multiset<std::string> inspected;
  for (const auto& leg : result.plan->legs) {
    if (leg.inspect()) inspected.insert(leg.surface);
  }
  EXPECT_EQ(inspected.size(), bridge.surfaces.surfaces.size());
  for (const auto& surface : bridge.surfaces.surfaces) EXPECT_EQ(inspected.count(surface.id), 1U);
}

}  // namespace
}  // namespace bi::planning
