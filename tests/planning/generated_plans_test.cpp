// Generated bridges (bridge::generateBridge), planned as `plan` plans them: no leg of any plan
// comes nearer any solid than its limit, checked by the test's own distance query
// (independent_clearance.hpp: every triangle of the mesh near the leg, by brute force, along
// the path the bridge model and the plan give) rather than the planner's own figures:
//   - a sweep (inspect or transit leg): planning.sweep_clearance_m all along it;
//   - a hop: the hop rule, min(hop_clearance_m, e_A + 0.25 s, e_B + 0.25 (L - s)).
// BI_GENERATED_SEEDS=A-B runs other seeds (docs/planning.md records 1-500).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>

#include "bridge/generate.hpp"
#include "bridge/load.hpp"
#include "core/input_error.hpp"
#include "independent_clearance.hpp"
#include "planning/planner.hpp"

namespace bi::planning {
namespace {

using geometry::Vec3;
constexpr double kInf = std::numeric_limits<double>::infinity();
// A sweep is sampled every 25 cm here and by the planner, which steps by the slack it sees: a
// pass between samples dips below the limit by no more than this.
constexpr double kSweepTolerance_m = 0.05;

struct SeedRange {
  std::uint64_t first = 1, last = 1;
};

SeedRange seedRange() {
#ifdef BI_SANITIZED_BUILD
  SeedRange range{1, 3};
#else
  SeedRange range{1, 12};
#endif
  if (const char* text = std::getenv("BI_GENERATED_SEEDS")) {
    const std::string s(text);
    const auto dash = s.find('-');
    range.first = std::stoull(s.substr(0, dash));
    range.last = dash == std::string::npos ? range.first : std::stoull(s.substr(dash + 1));
  }
  return range;
}

struct Worst {
  double margin = kInf;  // least (distance - limit)
  std::string where;
  void note(double m, const std::string& what) {
    if (m < margin) {
      margin = m;
      where = what;
    }
  }
};

TEST(GeneratedPlans, NoLegComesNearerAnySolidThanItsLimitByAnIndependentQuery) {
  const SeedRange range = seedRange();
  int bridges = 0, planned = 0, every_face = 0, legs = 0, sweeps_too_near = 0, hops_too_near = 0;
  Worst sweep, hop;
  for (std::uint64_t seed = range.first; seed <= range.last; ++seed) {
    ++bridges;
    const std::string name = "generated seed " + std::to_string(seed);
    SCOPED_TRACE(name);
    const auto generated = bridge::generateBridge(seed);
    const auto bridge = bridge::parseBridge(generated.yaml, generated.name + ".yaml");
    PlannerOptions options;
    options.launch = bridge.launch;
    std::optional<Plan> plan;
    try {
      auto result = planInspection(bridge, options);
      if (!result.plan) continue;
      plan = std::move(result.plan);
    } catch (const InputError& error) {
      std::cout << name << ": refused: " << error.what() << "\n";
      continue;
    }
    ++planned;
    if (plan->refused.empty()) ++every_face;
    for (std::size_t i = 0; i < plan->legs.size(); ++i) {
      const Leg& leg = plan->legs[i];
      ++legs;
      const std::string what = name + " leg " + std::to_string(i) + " (" +
                               std::string(toString(leg.kind)) + " " + leg.surface + ")";
      if (leg.kind == LegKind::Hop) {
        const auto check = independent::checkHopPath(*bridge.solids, independent::pathOf(leg),
                                                     options.reference.hop_clearance_m);
        hop.note(check.worst_slack, what);
        if (check.worst_slack < -independent::kHopTolerance_m) {
          ++hops_too_near;
          ADD_FAILURE() << what << " passes " << -check.worst_slack << " m nearer than the hop "
                        << "rule allows at (" << check.where.x() << ", " << check.where.y()
                        << ", " << check.where.z() << ")";
        }
        continue;
      }
      const double limit = options.sweeps.clearance_m;
      const double least =
          independent::meshClearance(*bridge.solids, independent::flownSweep(*bridge.model, leg));
      sweep.note(least - limit, what);
      if (least < limit - kSweepTolerance_m) {
        ++sweeps_too_near;
        ADD_FAILURE() << what << " passes " << least << " m from the structure (limit " << limit
                      << " m)";
      }
    }
  }
  std::cout << "seeds " << range.first << "-" << range.last << ": " << bridges << " bridges, "
            << planned << " planned, " << every_face << " with every requested face planned; "
            << legs << " legs checked, " << sweeps_too_near << " sweeps and " << hops_too_near
            << " hops nearer than their limit; closest to the limit: sweep " << sweep.margin
            << " m (" << sweep.where << "), hop " << hop.margin << " m (" << hop.where << ")\n";
  EXPECT_GT(planned, 0);
}

}  // namespace
}  // namespace bi::planning
