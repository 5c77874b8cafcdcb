// `bridgeinspect simulate BRIDGE.yaml [--mission M.yaml] --out DIR`: plans the inspection,
// flies the plan in the simulator in closed loop with the autonomy, and writes the mission's
// summary, logs and report.

#include <fmt/core.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "core/exit_codes.hpp"
#include "core/input_error.hpp"
#include "mission/loop.hpp"
#include "report/mission_json.hpp"
#include "report/outputs.hpp"
#include "sim/faults.hpp"
#ifdef BI_HAVE_SUPERVISOR
#include "mission/fly_bridge.hpp"
#endif

namespace {

struct SimulateOptions {
  std::string bridge;
  std::string mission;
  std::string out;
  long long seed = -1;  // < 0: the file's sim.seed
  double wind_mps = -1.0;  // < 0: the file's wind.mean_speed_mps
  double as_built_error_m = -1.0;  // < 0: the file's as_built.error_m (0 without one)
  std::vector<std::string> faults;  // --fault SPEC, each as sim::parseFaultSpec reads it
  bool json = false;
  bool quiet = false;
};

int runSimulate(const SimulateOptions& options) {
#ifndef BI_HAVE_SUPERVISOR
  (void)options;
  fmt::print(stderr, "error: this build has no autonomy (src/autonomy is not built yet)\n");
  return bi::kExitFailure;
#else
  bi::mission::FlyOptions fly;
  fly.mission_path = options.mission;
  if (options.seed >= 0) fly.seed = static_cast<std::uint64_t>(options.seed);
  if (options.wind_mps >= 0.0) fly.wind_mps = options.wind_mps;
  if (options.as_built_error_m >= 0.0) fly.as_built_error_m = options.as_built_error_m;
  for (const auto& spec : options.faults) fly.faults.push_back(bi::sim::parseFaultSpec(spec));
  if (!options.quiet) {
    fly.on_plan = [](const bi::planning::Plan& plan, double limit) {
      fmt::print(stderr, "simulate: {} legs, planned {:.0f} s; watchdog at {:.0f} s sim time\n",
                 plan.legs.size(), plan.duration_s, limit);
      for (const auto& warning : bi::planning::sweepClearanceWarnings(plan)) {
        fmt::print(stderr, "warning: {}\n", warning);
      }
      for (const auto& note : bi::planning::placementNotes(plan)) fmt::print(stderr, "{}\n", note);
    };
    fly.progress = [](const bi::mission::Progress& p) {
      fmt::print(stderr, "{}\n", bi::mission::formatProgress(p));
    };
  }
  const auto flown = bi::mission::flyBridge(options.bridge, fly);
  if (!flown.plan) {
    fmt::print(stderr, "error: {}: no plan: {}\n", options.bridge, flown.plan_failure);
    return bi::kExitFailure;
  }
  bi::report::ReportInputs inputs;
  inputs.bridge_path = options.bridge;
  inputs.mission_path = options.mission;
  inputs.surfaces = &flown.bridge.surfaces;
  inputs.plan = &*flown.plan;
  inputs.run = &flown.run;
  if (flown.as_built) inputs.as_built = &*flown.as_built;
  const auto paths = bi::report::writeMissionOutputs(options.out, inputs);
  const auto& r = flown.run.result;
  if (options.json) {
    auto json = bi::report::missionJson(r);
    json["outputs"] = {{"mission_json", paths.mission_json},
                       {"trajectory_csv", paths.trajectory_csv},
                       {"events_csv", paths.events_csv},
                       {"report_html", paths.report_html}};
    if (!paths.as_built_json.empty()) json["outputs"]["as_built_json"] = paths.as_built_json;
    fmt::print("{}\n", json.dump());
  } else {
    fmt::print("{}: {} ({}), coverage min {:.1f}% mean {:.1f}%, closest {:.2f} m, standoff RMS "
               "{:.3f} m, edge RMS {:.3f} m, {} switches, {:.0f} s simulated in {:.1f} s "
               "({:.0f}x real time)\nreport: {}\n",
               flown.plan->bridge, r.completed ? "completed" : "FAILED",
               bi::mission::toString(r.outcome), r.coverage_min_pct, r.coverage_mean_pct,
               r.min_clearance_m, r.standoff_rms_m, r.edge_rms_m, r.switches.size(), r.sim_time_s,
               r.wall_time_s, r.real_time_factor, paths.report_html);
  }
  return r.completed ? bi::kExitSuccess : bi::kExitFailure;
#endif
}

bi::cli::CommandRunner setupSimulate(CLI::App& parent) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* command = parent.add_subcommand(
      "simulate",
      "Plan the inspection of a bridge, then fly the plan in the built-in simulator in closed "
      "loop: two simulated 2D LiDARs and the autopilot's IMU and velocity estimate feed the "
      "autonomy (perception, the eight routines, the supervisor), whose body-frame velocity "
      "commands drive a PX4-like multirotor in wind. The autonomy never sees ground truth; "
      "truth is logged for the report only.\n"
      "Inputs: BRIDGE, a bridge description in the model form (YAML, metres); --mission, a "
      "mission settings file (YAML) with the sections mission (control rate, logging, watchdog), "
      "vehicle, lidars, camera, wind, clutter, sim, planning, control (gains, targets, limits), "
      "supervisor (thresholds, timeouts, take-off and landing) and perception (surface "
      "expectations, sized from the bridge by default) — every field, unit, default and range "
      "in docs/missions.md; without it the paper's defaults (S900, Scanse Sweep at 2 Hz, 4.5 m "
      "standoff, 0.5 m/s, no wind). The flight takes off from the launch point (ground below "
      "ignored while climbing off it) and, when the plan ends at a column's foot or a landing "
      "point, lands at the end. --seed N sets sim.seed (every random process of the "
      "simulator: noise, dropouts, turbulence, gusts); --wind M_PER_S sets the mean wind speed "
      "(m/s, turbulence follows it); --as-built-error M flies a world built from a perturbed "
      "copy of the bridge (sigma M m of the positional error, sizes, deck elevation and grade "
      "scaled from it; the mission file's as_built section sets each; planning and the "
      "autonomy keep the file as described; DIR/as-built.json holds both); --fault SPEC "
      "(repeatable) injects a fault in the simulator, KIND:key=value,... with KIND "
      "lidar_blackout, lidar_dead, velocity_bias, gyro_bias, gust or command_loss (e.g. "
      "lidar_blackout:start_s=60,duration_s=5,lidar=both; docs/simulator.md, \"Injected "
      "faults\"), logged in events.csv and mission.json's faults. Options override the file "
      "(faults add to the file's).\n"
      "Output: a progress line on stderr every mission.progress_interval_s simulated seconds "
      "(sim time, leg i/n, routine, state, coverage so far, real-time factor), then a one-line "
      "summary on stdout (with --json the mission.json object plus \"outputs\" paths), and in "
      "DIR: mission.json (completed, legs with start_s/end_s/coverage_pct, coverage_min_pct, "
      "coverage_mean_pct, min_clearance_m, standoff_rms_m, edge_rms_m, switches, sim_time_s, "
      "wall_time_s, seed, ...), trajectory.csv (truth and commands over time), events.csv (the "
      "supervisor's decisions with reasons) and report.html (self-contained page: plan, side "
      "and top views of the flown path with switch points, control plots, coverage per "
      "surface).\n"
      "Exit codes: 0 the mission completed; 1 it failed (aborted, collision, watchdog timeout) "
      "(then the outputs are still written) or no plan was found (nothing written); 2 bad input (unreadable or "
      "invalid bridge or mission file, a photo-form bridge, an unwritable DIR).");
  command->add_option("BRIDGE", options->bridge, "bridge description (YAML, model form)")
      ->required();
  command->add_option("--mission", options->mission, "mission settings file (YAML)");
  command->add_option("--out", options->out, "directory for the outputs (created if missing)")
      ->required();
  command->add_option("--seed", options->seed, "simulator seed (default: the file's sim.seed, 1)")
      ->check(CLI::Range(0LL, 1LL << 62));
  command->add_option("--wind", options->wind_mps, "mean wind speed in m/s (0 to 40)")
      ->check(CLI::Range(0.0, 40.0));
  command->add_option("--as-built-error", options->as_built_error_m,
                      "sigma of the as-built world's positional error in m (0 to 10; default "
                      "the mission file's as_built.error_m, 0: the world is the description)")
      ->check(CLI::Range(0.0, 10.0));
  command->add_option("--fault", options->faults,
                      "inject a fault, KIND:key=value,... (repeatable; docs/simulator.md)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->allow_extra_args(false);
  command->add_flag("--json", options->json, "print the summary as JSON");
  command->add_flag("--quiet", options->quiet, "no progress lines on stderr");
  return [options]() { return runSimulate(*options); };
}

const bool registered = bi::cli::registerCommand({"simulate", 60, &setupSimulate});

}  // namespace
