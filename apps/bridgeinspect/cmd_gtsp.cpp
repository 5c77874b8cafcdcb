// `bridgeinspect gtsp FILE`: solve a GTSPLIB instance with the project's own solvers.

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "core/exit_codes.hpp"
#include "gtsp/gtsplib.hpp"
#include "gtsp/solve.hpp"

namespace {

struct GtspArgs {
  std::string file;
  std::string solver = "auto";
  double time_limit_s = 0.0;
  std::uint64_t seed = 1;
  bool json = false;
  bool path = false;
  int start_cluster = 0;  // 1-based as in the file; 0 = not set
  int end_cluster = 0;
  std::string write_gtsp;
};

int fail(int code, const std::string& message) {
  std::fprintf(stderr, "error: %s\n", message.c_str());
  return code;
}

int runGtsp(const GtspArgs& args) {
  using namespace bi::gtsp;
  const auto solver = parseSolver(args.solver);
  if (!solver) return fail(bi::kExitBadInput, "--solver must be auto, exact or lns, got '" + args.solver + "'");
  if (!(args.time_limit_s >= 0.0) || !std::isfinite(args.time_limit_s))
    return fail(bi::kExitBadInput, "--time-limit must be a finite number of seconds >= 0");
  if (!args.path && (args.start_cluster || args.end_cluster))
    return fail(bi::kExitBadInput, "--start-cluster/--end-cluster need --path");
  Instance instance;
  try {
    instance = readGtsplib(args.file);
  } catch (const ParseError& error) {
    return fail(bi::kExitBadInput, error.what());
  }
  if (std::string problem = instance.validate(); !problem.empty())
    return fail(bi::kExitBadInput, args.file + ": " + problem);
  if (!args.write_gtsp.empty()) {
    try {
      writeGtsplibFile(instance, args.write_gtsp);
    } catch (const ParseError& error) {
      return fail(bi::kExitBadInput, error.what());
    }
  }
  SolveOptions options;
  options.solver = *solver;
  options.time_limit_s = args.time_limit_s;
  options.seed = args.seed;
  if (args.path) {
    options.shape = TourShape::kPath;
    const int m = instance.clusterCount();
    for (int c : {args.start_cluster, args.end_cluster})
      if (c < 0 || c > m)
        return fail(bi::kExitBadInput, "cluster " + std::to_string(c) + " outside 1.." + std::to_string(m));
    if (args.start_cluster) options.start_cluster = args.start_cluster - 1;
    if (args.end_cluster) options.end_cluster = args.end_cluster - 1;
  }
  const SolveResult result = solve(instance, options);
  if (result.status == SolveStatus::kInvalidInput) return fail(bi::kExitBadInput, result.stop_reason);
  const bool solved = result.status == SolveStatus::kOptimal || result.status == SolveStatus::kFeasible;

  if (args.json) {
    nlohmann::json out;
    out["cost"] = solved ? nlohmann::json(result.cost) : nlohmann::json(nullptr);
    nlohmann::json tour = nlohmann::json::array();
    for (int v : result.tour) tour.push_back(v + 1);
    out["tour"] = tour;
    out["status"] = std::string(toString(result.status));
    out["time_s"] = result.time_s;
    out["time_to_best_s"] = result.time_to_best_s;
    out["solver"] = std::string(toString(result.solver));
    out["stop_reason"] = result.stop_reason;
    out["iterations"] = result.iterations;
    out["restarts"] = result.restarts;
    out["shape"] = std::string(toString(options.shape));
    out["instance"] = instance.name();
    std::printf("%s\n", out.dump().c_str());
  } else {
    std::string tour;
    for (int v : result.tour) tour += (tour.empty() ? "" : " ") + std::to_string(v + 1);
    if (solved) std::printf("cost: %s\n", fmt::format("{}", result.cost).c_str());
    std::printf("status: %s (%s)\nsolver: %s\ntime: %.6f s (best found at %.6f s)\ntour: %s\n",
                std::string(toString(result.status)).c_str(), result.stop_reason.c_str(),
                std::string(toString(result.solver)).c_str(), result.time_s, result.time_to_best_s,
                tour.c_str());
  }
  return solved ? bi::kExitSuccess : bi::kExitFailure;
}

bi::cli::CommandRunner setupGtsp(CLI::App& parent) {
  auto args = std::make_shared<GtspArgs>();
  CLI::App* cmd = parent.add_subcommand(
      "gtsp",
      "Solve a Generalized TSP instance from a GTSPLIB file (TSPLIB 95 + GTSP_SETS / "
      "GTSP_SET_SECTION; TYPE GTSP or AGTSP; EUC_2D, CEIL_2D, ATT, GEO, MAN_2D, MAX_2D or EXPLICIT "
      "weights; an EXPLICIT entry 'inf' is a forbidden edge). Costs are in the file's units.\n"
      "Solvers: exact (dynamic programming over cluster subsets, proves optimality, refuses "
      "instances beyond its size limit), lns (heuristic: a memetic population search, then "
      "annealed large-neighbourhood trials; best found, no proof), auto (exact where it is fast, "
      "else lns). The lns stops by its own rules (generations, populations and trials without "
      "progress); a safety-net time cap far above its convergence time (30 s up to 31 "
      "clusters, 300 s at 100, 1413 s at 217, at most 1 h) only stops a run gone wrong; "
      "--time-limit replaces the cap.\n"
      "Output: cost and tour (one node per cluster, 1-based ids as in the file, in visiting "
      "order); with --json one object {cost, tour, status, time_s, time_to_best_s, solver, "
      "stop_reason, iterations, restarts, shape, instance}; status is optimal (proven), feasible "
      "(best found), infeasible (no tour avoids the forbidden edges) or timeout.\n"
      "Exit codes: 0 a tour was found, 1 infeasible or no tour within the limit, 2 malformed file "
      "or bad option (one line on stderr naming file, line and problem).");
  cmd->add_option("FILE", args->file, "GTSPLIB instance (.gtsp)")->required();
  cmd->add_option("--solver", args->solver, "auto | exact | lns (default auto)");
  cmd->add_option("--time-limit", args->time_limit_s,
                  "wall-clock limit in seconds; 0 (default) = the search's own stop rules, with a "
                  "safety-net cap");
  cmd->add_option("--seed", args->seed, "random seed of the LNS (default 1); same seed, same tour "
                                        "unless the time limit cuts the search");
  cmd->add_flag("--json", args->json, "print one JSON object instead of text");
  cmd->add_flag("--path", args->path, "open path instead of a closed tour");
  cmd->add_option("--start-cluster", args->start_cluster,
                  "with --path: the path starts in this set (1-based GTSP set id)");
  cmd->add_option("--end-cluster", args->end_cluster,
                  "with --path: the path ends in this set (1-based GTSP set id)");
  cmd->add_option("--write-gtsp", args->write_gtsp,
                  "also write the instance in the GLNS form (explicit FULL_MATRIX) to this file, "
                  "to cross-check with GLNS");
  return [args] { return runGtsp(*args); };
}

const bool registered = bi::cli::registerCommand({"gtsp", 30, &setupGtsp});

}  // namespace
