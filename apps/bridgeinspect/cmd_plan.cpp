// `bridgeinspect plan BRIDGE.yaml [...]`: the inspection plan of a bridge — the paper's GTSP
// over its surfaces, solved, expanded into the legs the supervisor flies.

#include <fmt/core.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "bridge/load.hpp"
#include "command_registry.hpp"
#include "core/exit_codes.hpp"
#include "core/input_error.hpp"
#include "mission/fly_bridge.hpp"
#include "mission/settings.hpp"
#include "planning/mission_planning.hpp"
#include "planning/plan_json.hpp"
#include "planning/plan_svg.hpp"
#include "planning/planner.hpp"

namespace {

struct PlanCommandOptions {
  std::string bridge;
  std::string mission;
  std::string start;
  std::string landing;
  std::string solver;
  double time_limit_s = -1.0;  // < 0: not given
  double lidar_range_m = -1.0;
  long long seed = -1;
  bool no_transits = false;
  bool json = false;
  bool pretty = false;
  std::string svg;
};

bi::geometry::Vec3 parsePoint(const std::string& text, const std::string& option) {
  std::stringstream in(text);
  std::string part;
  std::vector<double> values;
  while (std::getline(in, part, ',')) {
    try {
      std::size_t used = 0;
      const double value = std::stod(part, &used);
      if (used != part.size() || !std::isfinite(value) || std::abs(value) > 50000.0) {
        throw std::invalid_argument(part);
      }
      values.push_back(value);
    } catch (const std::exception&) {
      throw bi::InputError({option, 0, 0}, option,
                           "expected X,Y,Z in metres (finite, |v| <= 50000), got '" + text + "'");
    }
  }
  if (values.size() != 3) {
    throw bi::InputError({option, 0, 0}, option, "expected X,Y,Z in metres, got '" + text + "'");
  }
  return {values[0], values[1], values[2]};
}

std::string nodeName(const bi::planning::PlanNode& node) {
  if (node.id == bi::planning::kLaunchNodeId) return "launch";
  if (node.id == bi::planning::kLandingNodeId) return "landing";
  return std::to_string(node.id);
}

std::string joinIds(const std::vector<int>& ids) {
  std::string out;
  for (const int id : ids) out += (out.empty() ? "" : ", ") + std::to_string(id);
  return out;
}

void printTable(const bi::planning::Plan& plan, std::size_t surfaces) {
  fmt::print("{}: {} surfaces, {} legs, {:.1f} m, {:.0f} s at {:g} m/s; {} ({}, {:.4f} s)\n",
             plan.bridge, surfaces, plan.legs.size(), plan.length_m, plan.duration_s,
             plan.nominal_speed_mps, toString(plan.status), plan.solver, plan.solve_time_s);
  fmt::print("{:>3}  {:<8} {:<7} {:<8} {:<20} {:>9}\n", "#", "leg", "routine", "surface",
             "from -> to", "length m");
  int index = 0;
  for (const auto& leg : plan.legs) {
    fmt::print("{:>3}  {:<8} {:<7} {:<8} {:<20} {:>9.1f}\n", ++index, toString(leg.kind),
               leg.routine ? std::string(bi::bridge::toString(*leg.routine)) : std::string("-"),
               leg.surface.empty() ? std::string("-") : leg.surface,
               nodeName(leg.entry) + " -> " + nodeName(leg.exit), leg.length_m);
  }
  fmt::print("solver tour: {}\nnodes: {}\ncost: {:.1f} m\n", joinIds(plan.tour),
             joinIds(plan.nodes), plan.cost);
}

int runPlan(const PlanCommandOptions& options) {
  const auto bridge = bi::bridge::loadBridge(options.bridge);
  // The mission's planning section and its camera (which bounds how far a sweep may move out).
  bi::mission::MissionSettings settings;
  if (!options.mission.empty()) settings = bi::mission::loadMissionSettings(options.mission);
  bi::planning::PlannerOptions planner = bi::mission::plannerOptions(bridge, settings);
  if (!options.start.empty()) planner.launch = parsePoint(options.start, "--start");
  if (!options.landing.empty()) planner.landing = parsePoint(options.landing, "--landing");
  if (!options.solver.empty()) planner.solver = *bi::gtsp::parseSolver(options.solver);
  if (options.time_limit_s >= 0.0) planner.time_limit_s = options.time_limit_s;
  if (options.lidar_range_m >= 0.0) planner.reference.lidar_range_m = options.lidar_range_m;
  if (options.seed >= 0) planner.seed = static_cast<std::uint64_t>(options.seed);
  if (options.no_transits) planner.transits = false;

  const auto result = bi::planning::planInspection(bridge, planner);
  if (!result.plan) {
    if (options.json) {
      fmt::print("{}\n", nlohmann::json{{"status", std::string(bi::gtsp::toString(result.solve_status))},
                                        {"error", result.failure}}
                             .dump(options.pretty ? 2 : -1));
    }
    fmt::print(stderr, "error: {}: {}\n", options.bridge, result.failure);
    return bi::kExitFailure;
  }
  const auto& plan = *result.plan;
  for (const auto& warning : bi::planning::sweepClearanceWarnings(plan)) {
    fmt::print(stderr, "warning: {}\n", warning);
  }
  for (const auto& note : bi::planning::placementNotes(plan)) fmt::print(stderr, "{}\n", note);
  if (!options.svg.empty()) {
    std::ofstream out(options.svg);
    out << bi::planning::planSvg(bridge.surfaces, plan);
    if (!out) throw bi::InputError({options.svg, 0, 0}, "--svg", "cannot write the SVG file");
  }
  if (options.json) {
    fmt::print("{}\n", bi::planning::writePlanJson(plan, options.pretty ? 2 : -1));
  } else {
    printTable(plan, bridge.surfaces.surfaces.size());
  }
  return bi::kExitSuccess;
}

bi::cli::CommandRunner setupPlan(CLI::App& parent) {
  auto options = std::make_shared<PlanCommandOptions>();
  CLI::App* command = parent.add_subcommand(
      "plan",
      "Plan the inspection of a bridge: the order in which to sweep its surfaces, where to enter "
      "each, and which routine flies it (GR GL CU CD BR BL TR TL), as the paper's GTSP (one "
      "cluster per surface, two nodes per cluster, edge cost = sweep of A + flight from A's exit "
      "to B's entry), solved exactly when small (proven optimal) or by LNS.\n"
      "Pruning: a flight that leaves the LiDARs' range of every surface (40 m, --lidar-range) or "
      "passes through structure is not allowed; where no straight flight works the drone follows "
      "other surfaces without inspecting (transit legs) — see docs/planning.md.\n"
      "Inputs: BRIDGE, a bridge description (YAML, model or photo form; its `launch` is the "
      "default start); --mission, a mission file whose `planning:` section sets nominal_speed_mps, "
      "lidar_range_m, max_hop_m, long_hop_m, hop_clearance_m, support_clearance_m, solver, time_limit_s, seed, transits, launch, landing. Options override "
      "the file. Positions in metres, world frame (x along the bridge, y left, z up).\n"
      "Output: a table of legs (routine, surface, from -> to node, length m) with the solver's "
      "tour and its expansion into entry/exit nodes, the cost, status (optimal = proven) and "
      "solve time; with --json the plan as JSON {\"legs\":[{\"kind\",\"inspect\",\"surface\","
      "\"routine\",\"entry\":{\"id\",\"position\"},\"exit\",\"length_m\",\"duration_s\","
      "\"sweep_clearance_m\",...}],"
      "\"tour\",\"nodes\",\"cost\",\"status\",\"solver\",\"solve_time_s\",...} (node id 0 = launch, "
      "-1 = landing); --svg FILE draws the side view (and a top view for several faces). "
      "A sweep whose line passes nearer than 2.5 m (where the drone backs away) to the "
      "structure is warned about on stderr, naming the leg, the distance and where; the plan "
      "is still made.\n"
      "Exit codes: 0 planned; 1 no tour found (every order needs a pruned flight, or time ran "
      "out); 2 bad input (unreadable file, empty bridge, unreachable surface, start inside "
      "structure, exact solver on too many surfaces).");
  command->add_option("BRIDGE", options->bridge, "bridge description (YAML)")->required();
  command->add_option("--mission", options->mission, "mission file with a planning: section");
  command->add_option("--start", options->start, "launch point X,Y,Z in metres");
  command->add_option("--landing", options->landing, "landing point X,Y,Z in metres");
  command->add_option("--solver", options->solver, "exact | lns | auto (default auto)")
      ->check(CLI::IsMember({"auto", "exact", "lns"}));
  command->add_option("--time-limit", options->time_limit_s,
                      "solver time limit in seconds (0: adaptive)")
      ->check(CLI::Range(0.0, 3600.0));
  command->add_option("--lidar-range", options->lidar_range_m,
                      "LiDAR range for pruning, metres (default 40)")
      ->check(CLI::Range(0.1, 1000.0));
  command->add_option("--seed", options->seed, "random seed of the LNS (default 1)")
      ->check(CLI::Range(0LL, 1LL << 62));
  command->add_flag("--no-transits", options->no_transits,
                    "the paper's pruning alone: straight flights only, no transit legs");
  command->add_flag("--json", options->json, "print the plan as JSON");
  command->add_flag("--pretty", options->pretty, "indent the JSON output");
  command->add_option("--svg", options->svg, "write a picture of the plan to this SVG file");
  return [options]() { return runPlan(*options); };
}

const bool registered = bi::cli::registerCommand({"plan", 40, &setupPlan});

}  // namespace
