#include "planning/coverage_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <fmt/core.h>

#include "planning/throw_input_error.hpp"

namespace bi::planning {
namespace {

using geometry::Vec3;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kDescentTieBreak = 1e-7;  // per metre: decides ties only, never a real choice

std::string formatPoint(const Vec3& p) {
  return fmt::format("({:.2f}, {:.2f}, {:.2f})", p.x(), p.y(), p.z());
}

std::string describe(const bridge::Surface& surface) {
  return fmt::format("surface {} ({} on the {} face)", surface.id, bridge::toString(surface.kind),
                     bridge::toString(surface.face));
}

// A cap on the work (gtsp::LnsOptions::max_iterations) of the default, deterministic plan.
// Plans this size stop on their own well before it (VTTI's 35 clusters: stalled after about
// 0.2 s here); the time backstop only guards against a pathological instance.
constexpr std::int64_t kPlanIterationBudget = 200000;
constexpr double kPlanTimeBackstop_s = 60.0;

std::string describeLoss(const ReferenceLoss& loss, double range) {
  switch (loss.reason) {
    case LossReason::OutOfRange:
      return fmt::format("it leaves the LiDARs' {:g} m range of every surface at {} ({:.1f} m from "
                         "the nearest)",
                         range, formatPoint(loss.where), loss.distance_m);
    case LossReason::ThroughSolid:
      return fmt::format("it passes through {} at {}", loss.what, formatPoint(loss.where));
    case LossReason::ThroughSurface:
      return fmt::format("it passes through {}", loss.what);
    case LossReason::TooClose:
      return fmt::format("it passes {:.2f} m from {} at {}, where the clearance rule allows no "
                         "nearer than {:.2f} m (planning.hop_clearance_m, less near a hop's ends)",
                         loss.distance_m, loss.what, formatPoint(loss.where), loss.allowed_m);
    case LossReason::None:
      break;
  }
  return "it loses the reference";
}

// How far a girder face's polygon reaches past a sweep's exit, along the sweep.
std::optional<double> beyondExit(const bridge::Surface& surface, const geometry::Vec3& entry,
                                 const geometry::Vec3& exit) {
  const bool girder = surface.kind == bridge::SurfaceKind::Girder;
  if (!girder && surface.kind != bridge::SurfaceKind::Column) return std::nullopt;
  geometry::Vec3 d = exit - entry;
  if (girder) d.z() = 0.0;  // along the bridge; a column is swept up or down
  if (d.norm() < 1e-9) return std::nullopt;
  d.normalize();
  // A girder's exit lies on its face, so at worst 0; a column's top node may lie past its face.
  double beyond = girder ? 0.0 : -std::numeric_limits<double>::infinity();
  for (const auto& v : surface.polygon.vertices) beyond = std::max(beyond, (v - exit).dot(d));
  return std::isfinite(beyond) ? std::optional<double>(beyond) : std::nullopt;
}

}  // namespace

CoverageProblem::CoverageProblem(bridge::Surfaces surfaces, const bridge::Solids* solids,
                                 PlannerOptions options, std::string source)
    : options_(std::move(options)),
      source_(std::move(source)),
      view_(surfaces, solids, options_.reference),
      placed_(placeSweeps(surfaces, view_, options_.sweeps, solids)),
      surfaces_(placed_.surfaces),
      graph_(checkedGraph()) {
  const int n = static_cast<int>(2 * surfaces_.surfaces.size());
  int next = n;
  if (!options_.closed_tour) {
    if (options_.launch) launch_ = next++;
    if (options_.landing) landing_ = next++;
    end_ = landing_ >= 0 ? landing_ : next;
  }
  checkReachable();
  buildInstance();
}

ReferenceGraph CoverageProblem::checkedGraph() const {
  const std::string& where = source_;
  if (surfaces_.surfaces.empty()) {
    if (!placed_.refused.empty()) {
      std::string reasons;
      for (const auto& refusal : placed_.refused) {
        reasons += fmt::format("; surface {}: {}", refusal.surface, refusal.reason);
      }
      throwInputError(where, "no surface can be inspected clear of the structure" + reasons);
    }
    throwInputError(where, "the bridge has no surfaces to inspect: nothing to plan (is every "
                            "face switched off in its inspection section?)");
  }
  const auto& rules = options_.reference;
  if (!(rules.lidar_range_m > 0.0) || !std::isfinite(rules.lidar_range_m)) {
    throwInputError(where, 0, 0, "planning.lidar_range_m",
                     fmt::format("the LiDAR range must be a positive number of metres (got {})",
                                 rules.lidar_range_m));
  }
  if (!(options_.nominal_speed_mps > 0.0) || !std::isfinite(options_.nominal_speed_mps)) {
    throwInputError(where, 0, 0, "planning.nominal_speed_mps",
                     fmt::format("the nominal speed must be a positive number of m/s (got {})",
                                 options_.nominal_speed_mps));
  }
  std::set<int> ids;
  for (const auto& surface : surfaces_.surfaces) {
    for (const auto& node : surface.nodes) {
      if (!node.position.allFinite()) {
        throwInputError(where, fmt::format("{} has a node ({}) with a non-finite position",
                                            describe(surface), node.id));
      }
      if (node.id <= 0 || !ids.insert(node.id).second) {
        throwInputError(where, fmt::format("{} has node id {}, which is not a unique positive id",
                                            describe(surface), node.id));
      }
    }
  }
  for (const auto& surface : surfaces_.surfaces) {
    for (const auto& node : surface.nodes) {
      if (const auto inside = view_.containingStructure(node.position)) {
        throwInputError(where, fmt::format("{}: its node {} at {} is inside {}, where no drone "
                                            "can fly (the bridge description puts it there)",
                                            describe(surface), node.id,
                                            formatPoint(node.position), *inside));
      }
    }
  }
  std::vector<GraphNode> extra;
  if (!options_.closed_tour) {
    const auto addPoint = [&](const std::optional<Vec3>& point, int id, const char* what) {
      if (!point) return;
      if (!point->allFinite()) {
        throwInputError(where, fmt::format("the {} point is not finite", what));
      }
      if (const auto inside = view_.containingStructure(*point)) {
        throwInputError(where, fmt::format("the {} point {} is inside {}: move it out of the "
                                            "structure",
                                            what, formatPoint(*point), *inside));
      }
      extra.push_back({id, -1, 0, *point});
    };
    addPoint(options_.launch, kLaunchNodeId, "launch");
    addPoint(options_.landing, kLandingNodeId, "landing");
  }
  return ReferenceGraph(surfaces_, view_, extra);
}

void CoverageProblem::checkReachable() const {
  // Everything must share one component with the launch point (or, without one, with the
  // component that holds most surfaces).
  const int n_surfaces = static_cast<int>(surfaces_.surfaces.size());
  int reference = -1;
  if (launch_ >= 0) {
    reference = graph_.component(launch_);
  } else {
    std::vector<int> counts(static_cast<std::size_t>(graph_.nodeCount()), 0);
    for (int s = 0; s < n_surfaces; ++s) ++counts[static_cast<std::size_t>(graph_.component(2 * s))];
    reference = static_cast<int>(std::max_element(counts.begin(), counts.end()) - counts.begin());
  }
  std::vector<int> lost;
  for (int s = 0; s < n_surfaces; ++s) {
    if (graph_.component(2 * s) != reference) lost.push_back(2 * s);
  }
  if (landing_ >= 0 && graph_.component(landing_) != reference) lost.push_back(landing_);
  if (lost.empty()) return;

  const auto name = [&](int node) {
    if (graph_.node(node).surface >= 0) {
      return describe(surfaces_.surfaces[static_cast<std::size_t>(graph_.node(node).surface)]);
    }
    return std::string(node == launch_ ? "the launch point" : "the landing point");
  };
  const auto nodeLabel = [&](int node) {
    return node == launch_    ? std::string("the launch point")
           : node == landing_ ? std::string("the landing point")
                              : fmt::format("node {}", graph_.node(node).id);
  };
  // The closest pair (from a node in `from_component`, to one of `targets`), and why the
  // straight flight between them fails.
  const auto nearestFailure = [&](const std::vector<int>& targets, int from_component) {
    int best_from = -1;
    int best_to = -1;
    double best = kInfinity;
    for (const int here : targets) {
      for (int other = 0; other < graph_.nodeCount(); ++other) {
        if (graph_.component(other) != from_component) continue;
        const double d = (graph_.node(other).position - graph_.node(here).position).norm();
        if (d < best) {
          best = d;
          best_from = other;
          best_to = here;
        }
      }
    }
    if (best_from < 0) return std::string();
    const auto loss =
        view_.checkFlight(graph_.node(best_from).position, graph_.node(best_to).position);
    return fmt::format(": the nearest flight, {} → {} ({:.1f} m), fails because {}",
                       nodeLabel(best_from), nodeLabel(best_to), best,
                       (loss ? describeLoss(*loss, options_.reference.lidar_range_m)
                             : std::string("no hop turning at one corner avoids the structure")) +
                           (graph_.whyNoPath(best_from, best_to)
                                ? ", and " + *graph_.whyNoPath(best_from, best_to)
                                : std::string()));
  };

  std::string message;
  const auto lost_surfaces = std::count_if(lost.begin(), lost.end(), [&](int node) {
    return graph_.node(node).surface >= 0;
  });
  const bool launch_alone = launch_ >= 0 && lost_surfaces == n_surfaces;
  if (launch_alone) {
    std::vector<int> all;
    for (int s = 0; s < n_surfaces; ++s) {
      all.push_back(2 * s);
      all.push_back(2 * s + 1);
    }
    message = "the launch point " + formatPoint(*options_.launch) +
              " cannot reach any surface while keeping the structure in view" +
              nearestFailure(all, reference);
  } else {
    constexpr std::size_t kListed = 5;  // enough to act on; the rest are usually the same cause
    for (std::size_t i = 0; i < lost.size() && i < kListed; ++i) {
      const int node = lost[i];
      std::vector<int> ends{node};
      if (graph_.node(node).surface >= 0) ends.push_back(node + 1);
      if (!message.empty()) message += "; ";
      message += name(node) + " cannot be reached while keeping the structure in view" +
                 nearestFailure(ends, reference);
    }
    if (lost.size() > kListed) message += fmt::format("; and {} more", lost.size() - kListed);
  }
  throwInputError(source_, message);
}

double CoverageProblem::transition(int from, int to) const {
  if (from == to) return 0.0;
  const double length =
      options_.transits ? graph_.distance(from, to) : graph_.straightHop(from, to);
  // Ties are common (a column flown CD then climbed back, or descended then flown CU, costs the
  // same). Break them towards descending while inspecting and climbing while not: a multirotor
  // sinks into its own downwash in a fast descent, so non-inspecting flights, flown faster than
  // the routines, should not descend when an equal plan exists that does not.
  const double descent =
      std::max(0.0, graph_.node(from).position.z() - graph_.node(to).position.z());
  return length + kDescentTieBreak * descent;
}

void CoverageProblem::buildInstance() {
  const int n_surfaces = static_cast<int>(surfaces_.surfaces.size());
  std::vector<std::vector<int>> clusters;
  for (int s = 0; s < n_surfaces; ++s) clusters.push_back({2 * s, 2 * s + 1});
  if (launch_ >= 0) clusters.push_back({launch_});
  if (end_ >= 0) clusters.push_back({end_});

  std::vector<double> sweep(static_cast<std::size_t>(n_surfaces));
  for (int s = 0; s < n_surfaces; ++s) {
    sweep[static_cast<std::size_t>(s)] = graph_.edges()[static_cast<std::size_t>(s)].length_m;
  }
  const int n_surface_nodes = 2 * n_surfaces;
  const auto cost = [&](int from, int to) -> double {
    const bool from_surface = from < n_surface_nodes;
    const bool to_surface = to < n_surface_nodes;
    if (from_surface) {
      // The paper's C(A_i, B_j) = D(A_i, A_other) + D(A_other, B_j).
      const double cover = sweep[static_cast<std::size_t>(from / 2)];
      const int exit = from ^ 1;
      if (to_surface) return (to / 2 == from / 2) ? gtsp::kForbidden : cover + transition(exit, to);
      if (to == end_) return landing_ >= 0 ? cover + transition(exit, landing_) : cover;
      return gtsp::kForbidden;  // nothing flies back to the launch point
    }
    if (from == launch_ && to_surface) return transition(launch_, to);
    return gtsp::kForbidden;  // launch → end directly, or anything out of the end
  };
  instance_ = gtsp::Instance::fromClusters(
      clusters, [&](int from, int to) {
        const double c = cost(from, to);
        return c < kInfinity ? c : gtsp::kForbidden;
      },
      "coverage");
}

gtsp::SolveOptions CoverageProblem::solveOptions() const {
  gtsp::SolveOptions solve;
  solve.solver = options_.solver;
  solve.time_limit_s = options_.time_limit_s;
  solve.seed = options_.seed;
  if (options_.time_limit_s <= 0.0) {
    // The same bridge and seed must give the same plan on a busy machine too: the LNS's own
    // budget is wall time, so bound its work instead and leave time only as a backstop.
    solve.lns.max_iterations = kPlanIterationBudget;
    solve.time_limit_s = kPlanTimeBackstop_s;
  }
  if (options_.closed_tour) {
    solve.shape = gtsp::TourShape::kCycle;
  } else {
    const int n_surfaces = static_cast<int>(surfaces_.surfaces.size());
    solve.shape = gtsp::TourShape::kPath;
    if (launch_ >= 0) solve.start_cluster = n_surfaces;
    solve.end_cluster = n_surfaces + (launch_ >= 0 ? 1 : 0);
  }
  return solve;
}

void CoverageProblem::appendTransition(int from, int to, std::vector<Leg>& legs) const {
  std::vector<PathStep> steps;
  if (options_.transits) {
    steps = graph_.shortestPath(from, to);
  } else if (from != to) {
    if (const auto edge = graph_.straightHopEdge(from, to)) steps.push_back({*edge, from, to});
  }
  for (const auto& step : steps) {
    const GraphEdge& edge = graph_.edges()[static_cast<std::size_t>(step.edge)];
    const GraphNode& a = graph_.node(step.from);
    const GraphNode& b = graph_.node(step.to);
    if (edge.length_m <= 1e-9) continue;  // coincident nodes: the switch happens in place
    Leg leg;
    leg.entry = {a.id, a.position};
    leg.exit = {b.id, b.position};
    leg.length_m = edge.length_m;
    leg.duration_s = edge.length_m / options_.nominal_speed_mps;
    if (edge.kind == EdgeKind::Sweep) {
      const auto& surface = surfaces_.surfaces[static_cast<std::size_t>(edge.surface)];
      leg.kind = LegKind::Transit;
      leg.surface = surface.id;
      leg.standoff_m = surface.standoff_m;
      leg.slab_edges = surface.slab_edges;
      leg.routine = surface.routines[static_cast<std::size_t>(a.end)];
      leg.surface_beyond_exit_m = beyondExit(surface, leg.entry.position, leg.exit.position);
    } else {
      leg.kind = LegKind::Hop;
      if (b.surface >= 0) leg.surface = surfaces_.surfaces[static_cast<std::size_t>(b.surface)].id;
      leg.waypoints = edge.corners;  // listed from edge.a to edge.b
      if (step.from == edge.b) std::reverse(leg.waypoints.begin(), leg.waypoints.end());
    }
    legs.push_back(std::move(leg));
  }
}

// What the placement decided for the leg's surface: where it is flown, how near it passes.
void CoverageProblem::applyPlacement(Leg& leg) const {
  for (std::size_t i = 0; i < surfaces_.surfaces.size(); ++i) {
    if (surfaces_.surfaces[i].id != leg.surface) continue;
    const SweepPlacement& placement = placed_.placements[i];
    if (std::isfinite(placement.clearance_m)) {
      leg.sweep_clearance_m = placement.clearance_m;
      leg.sweep_closest = placement.closest;
    }
    leg.below_top_m = placement.below_top_m;
    leg.adjusted_because = placement.adjusted_because;
    leg.not_flown_m = placement.not_flown_m;
    leg.off_face = placement.off_face;
    return;
  }
}

Plan CoverageProblem::toPlan(const gtsp::SolveResult& result) const {
  Plan plan;
  plan.from_model = surfaces_.from_model;
  if (!options_.closed_tour) {
    plan.launch = options_.launch;
    plan.landing = options_.landing;
  }
  plan.nominal_speed_mps = options_.nominal_speed_mps;
  plan.status = result.status == gtsp::SolveStatus::kOptimal ? PlanStatus::Optimal
                                                              : PlanStatus::Feasible;
  plan.solver = std::string(gtsp::toString(result.solver));
  plan.solve_time_s = result.time_s;

  const int n_surface_nodes = static_cast<int>(2 * surfaces_.surfaces.size());
  int at = launch_;  // where the drone is: -1 before the first surface without a launch point
  int first_entry = -1;
  for (const int node : result.tour) {
    if (node >= n_surface_nodes) continue;  // launch / end clusters
    const auto& surface = surfaces_.surfaces[static_cast<std::size_t>(node / 2)];
    const auto end = static_cast<std::size_t>(node % 2);
    if (at >= 0) appendTransition(at, node, plan.legs);
    if (first_entry < 0) first_entry = node;
    Leg leg;
    leg.kind = LegKind::Inspect;
    leg.surface = surface.id;
    leg.standoff_m = surface.standoff_m;
    leg.slab_edges = surface.slab_edges;
    leg.routine = surface.routines[end];
    leg.entry = {surface.nodes[end].id, surface.nodes[end].position};
    leg.exit = {surface.nodes[1 - end].id, surface.nodes[1 - end].position};
    leg.surface_beyond_exit_m = beyondExit(surface, leg.entry.position, leg.exit.position);
    leg.length_m = (leg.exit.position - leg.entry.position).norm();
    leg.duration_s = leg.length_m / options_.nominal_speed_mps;
    plan.legs.push_back(leg);
    plan.tour.push_back(leg.entry.id);
    plan.nodes.push_back(leg.entry.id);
    plan.nodes.push_back(leg.exit.id);
    at = node ^ 1;
  }
  if (at >= 0 && landing_ >= 0) appendTransition(at, landing_, plan.legs);
  if (options_.closed_tour && at >= 0 && first_entry >= 0) {
    appendTransition(at, first_entry, plan.legs);
  }
  for (const auto& leg : plan.legs) {
    plan.length_m += leg.length_m;
    plan.duration_s += leg.duration_s;
  }
  // The objective without the tie-break term: every sweep and every flight, in metres.
  plan.cost = plan.length_m;
  for (Leg& leg : plan.legs) {
    if (leg.kind != LegKind::Hop) applyPlacement(leg);
    leg.path.assign({leg.entry.position});
    leg.path.insert(leg.path.end(), leg.waypoints.begin(), leg.waypoints.end());
    leg.path.push_back(leg.exit.position);
    if (const auto closest = view_.closestApproach(leg.path)) leg.clearance_m = closest->distance_m;
  }
  plan.refused = placed_.refused;
  return plan;
}

}  // namespace bi::planning
