#pragma once
// The closed loop: the simulator at its fixed physics step, the autopilot at the control rate
// (its command held in between, as PX4 holds a velocity setpoint), a watchdog on sim time
// (factor · the plan's duration + margin), and a stop on completion, abort or collision.
// The autopilot sees only sensor frames; truth goes to the log and the summary.

#include <functional>
#include <memory>
#include <string>

#include "bridge/surfaces.hpp"
#include "mission/autopilot.hpp"
#include "mission/result.hpp"
#include "mission/settings.hpp"
#include "planning/plan.hpp"
#include "sim/simulator.hpp"
#include "sim/world.hpp"

namespace bi::mission {

struct Progress {
  double sim_time_s = 0.0;
  int leg = -1;  // 0-based; -1 before the first
  int legs = 0;
  std::string routine;  // the current leg's routine ("hop" for a hop)
  std::string phase;
  double covered_pct = 0.0;
  double real_time_factor = 0.0;
};
using ProgressCallback = std::function<void(const Progress&)>;

// "t=120s leg 3/21 GR phase=follow covered 12.5% 340x real time"
std::string formatProgress(const Progress& progress);

// Where the flight starts: the plan's launch point (else the first leg's entry), facing the
// first surface the plan follows.
sim::StartState startState(const planning::Plan& plan, const bridge::Surfaces& surfaces);

// The watchdog's limit for this plan.
double timeLimit(const planning::Plan& plan, const LoopConfig& loop);

struct MissionSetup {
  std::shared_ptr<const sim::World> world;
  const bridge::Surfaces* surfaces = nullptr;
  const planning::Plan* plan = nullptr;
  // The surfaces as built, for the camera's coverage (same ids); null: `surfaces`.
  const bridge::Surfaces* world_surfaces = nullptr;
  sim::SimulatorConfig simulator;
  LoopConfig loop;
};

// Throws InputError for invalid settings (before flying); everything that happens in flight is
// in the result.
MissionRun runMission(const MissionSetup& setup, Autopilot& autopilot,
                      const ProgressCallback& progress = {});

}  // namespace bi::mission
