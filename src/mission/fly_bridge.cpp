#include "mission/fly_bridge.hpp"

#include <cmath>

#include "localization/structure_map.hpp"
#include "mission/autonomy_setup.hpp"
#include "mission/supervisor_autopilot.hpp"
#include "planning/mission_planning.hpp"
#include "planning/planner.hpp"
#include "sim/clutter.hpp"

namespace bi::mission {
namespace {

// The command line's faults join the file's; the as-built world is drawn from its own seed.
void applyFaultsAndAsBuilt(const FlyOptions& options, FlownBridge& flown) {
  auto& simulator = flown.settings.simulator;
  simulator.faults.insert(simulator.faults.end(), options.faults.begin(), options.faults.end());
  sim::AsBuiltConfig& as_built = flown.settings.as_built;
  if (options.as_built_error_m) {
    as_built.error_m = *options.as_built_error_m;
    sim::validate(as_built, {"--as-built-error", 0, 0});
  }
  const sim::AsBuiltSigmas sigmas = sim::resolveSigmas(as_built, *flown.bridge.model);
  if (sigmas.zero()) return;  // the world is the description, bit for bit
  flown.as_built = sim::perturb(*flown.bridge.model, sigmas,
                                sim::asBuiltSeed(as_built, simulator.sim.seed));
}

}  // namespace

planning::PlannerOptions plannerOptions(const bridge::LoadedBridge& bridge,
                                        const MissionSettings& settings) {
  planning::PlannerOptions planner;
  planner.launch = bridge.launch;
  if (!settings.text.empty()) planning::applyMissionPlanningText(settings.text, settings.path, planner);
  const sim::CameraConfig& camera = settings.simulator.camera;
  planner.sweeps.max_standoff_m = planning::resolutionLimitedStandoff(
      camera.width_px, geometry::degToRad(camera.horizontal_fov_deg), camera.max_gsd_mm / 1000.0);
  return planner;
}

FlownBridge flyBridge(const std::string& bridge_path, const FlyOptions& options) {
  FlownBridge flown;
  flown.bridge = bridge::loadBridge(bridge_path);
  if (!flown.bridge.solids) {
    throw InputError({bridge_path, 0, 0},
                     "simulate needs a bridge in the model form (a photo description has no "
                     "3D solids to fly around)");
  }
  if (!options.mission_path.empty()) flown.settings = loadMissionSettings(options.mission_path);
  auto& simulator = flown.settings.simulator;
  if (options.seed) simulator.sim.seed = *options.seed;
  if (options.wind_mps) {
    if (!(std::isfinite(*options.wind_mps) && *options.wind_mps >= 0.0 &&
          *options.wind_mps <= 40.0)) {
      throw InputError({"--wind", 0, 0}, "--wind", "the mean wind must be within [0, 40] m/s");
    }
    simulator.wind.mean_speed_mps = *options.wind_mps;
  }

  applyFaultsAndAsBuilt(options, flown);

  const planning::PlannerOptions planner = plannerOptions(flown.bridge, flown.settings);
  auto planned = planning::planInspection(flown.bridge, planner);
  if (!planned.plan) {
    flown.plan_failure = planned.failure;
    return flown;
  }
  flown.plan = std::move(planned.plan);
  const planning::Plan& plan = *flown.plan;

  // Planning and the autonomy keep the description; only the world is built as built.
  bridge::Solids solids = *flown.bridge.solids;
  std::optional<bridge::Surfaces> world_surfaces;
  if (flown.as_built) {
    solids = sim::asBuiltSolids(*flown.as_built);
    world_surfaces = sim::asBuiltSurfaces(*flown.as_built);
  }
  sim::appendClutter(solids, flown.settings.clutter);
  MissionSetup setup;
  setup.world = std::make_shared<const sim::World>(std::move(solids));
  setup.surfaces = &flown.bridge.surfaces;
  if (world_surfaces) setup.world_surfaces = &*world_surfaces;
  setup.plan = &plan;
  setup.simulator = simulator;
  setup.loop = flown.settings.loop;

  AutonomySetup autonomy = autonomySetup(
      flown.settings, flown.bridge.model ? &*flown.bridge.model : nullptr);
  // The operator knows which way the drone faces at launch; nothing else comes from the world.
  autonomy.supervisor.initial_yaw_rad = startState(plan, flown.bridge.surfaces).yaw;
  // The drone's map is the description's solids (the drawings), never the as-built world.
  auto map = std::make_shared<const localization::StructureMap>(
      localization::StructureMap::fromSolids(*flown.bridge.solids));
  SupervisorAutopilot autopilot(plan, autonomy.supervisor, autonomy.perception, std::move(map));
  if (options.on_plan) options.on_plan(plan, timeLimit(plan, setup.loop));
  flown.run = runMission(setup, autopilot, options.progress);
  flown.run.result.as_built_error_m = flown.settings.as_built.error_m;
  return flown;
}

}  // namespace bi::mission
