#pragma once
// Scenario tests fly the real thing: a purpose-built bridge (bridges/*.yaml) in the simulator
// (ray-cast LiDARs, the PX4-like vehicle, Dryden wind, a drifting velocity estimate), the
// autonomy's Supervisor through mission::SupervisorAutopilot, and mission::runMission as the
// loop. The tests read truth (positions, clearance) to judge the flight; the autonomy never does.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bridge/load.hpp"
#include "mission/autonomy_setup.hpp"
#include "mission/autopilot.hpp"
#include "mission/loop.hpp"
#include "mission/result.hpp"
#include "mission/supervisor_autopilot.hpp"
#include "planning/plan.hpp"
#include "sim/config.hpp"
#include "sim/world.hpp"

namespace bi::scenario {

// The supervisor's minimum clearance (autonomy::SupervisorConfig::min_clearance_m): the issue's
// bound on the closest approach to any structure.
inline constexpr double kMinClearanceM = 2.5;

inline std::string bridgePath(const std::string& name) {
  return std::string(BI_SOURCE_DIR) + "/tests/scenario/bridges/" + name;
}

// A bridge loaded once per test binary (loading and building the BVH costs a little).
struct Scene {
  bridge::LoadedBridge bridge;
  std::shared_ptr<const sim::World> world;
};

inline const Scene& scene(const std::string& name) {
  static std::vector<std::pair<std::string, std::unique_ptr<Scene>>> cache;
  for (const auto& [key, value] : cache) {
    if (key == name) return *value;
  }
  auto s = std::make_unique<Scene>();
  s->bridge = bridge::loadBridge(bridgePath(name));
  s->world = std::make_shared<const sim::World>(*s->bridge.solids);
  cache.emplace_back(name, std::move(s));
  return *cache.back().second;
}

// One inspect leg over `surface_id` with `routine`, between the surface's own nodes in the
// routine's direction (routines[i] sweeps nodes[i] → nodes[1 − i]), as the planner emits it.
inline planning::Plan oneLegPlan(const bridge::Surfaces& surfaces, const std::string& surface_id,
                                 bridge::Routine routine) {
  const bridge::Surface* s = surfaces.find(surface_id);
  if (s == nullptr) throw std::runtime_error("no surface " + surface_id);
  const int i = s->routines[0] == routine ? 0 : 1;
  if (s->routines[static_cast<std::size_t>(i)] != routine) {
    throw std::runtime_error("surface " + surface_id + " has no routine " +
                             std::string(bridge::toString(routine)));
  }
  planning::Plan plan;
  plan.bridge = "scenario";
  planning::Leg leg;
  leg.kind = planning::LegKind::Inspect;
  leg.surface = surface_id;
  leg.routine = routine;
  leg.entry = {s->nodes[static_cast<std::size_t>(i)].id,
               s->nodes[static_cast<std::size_t>(i)].position};
  leg.exit = {s->nodes[static_cast<std::size_t>(1 - i)].id,
              s->nodes[static_cast<std::size_t>(1 - i)].position};
  leg.standoff_m = s->standoff_m;
  leg.length_m = (leg.exit.position - leg.entry.position).norm();
  leg.duration_s = leg.length_m / plan.nominal_speed_mps;
  plan.legs.push_back(leg);
  plan.length_m = leg.length_m;
  plan.duration_s = leg.duration_s;
  return plan;
}

// The paper's conditions unless a test says otherwise: calm air, fixed seed; the watchdog
// at twice the plan plus a minute (a stuck routine fails fast instead of hovering for 5 min).
// The autonomy is configured as `bridgeinspect simulate` configures it without a mission file
// (mission::autonomySetup: the defaults, perception sized from the bridge).
struct FlightSetup {
  sim::SimulatorConfig simulator;
  mission::LoopConfig loop;
  // Changes to the supervisor's configuration after autonomySetup (none by default).
  std::function<void(autonomy::SupervisorConfig&)> tune_supervisor;
  FlightSetup() {
    simulator.sim.seed = 1;
    loop.time_limit_margin_s = 60.0;
    loop.progress_interval_s = 0.0;
  }
};

// Wraps the real autopilot (a fault injector in the fault tests); identity by default.
using AutopilotWrapper = std::function<mission::Autopilot&(mission::Autopilot& real)>;

struct Flight {
  mission::MissionRun run;
  std::vector<mission::AutopilotEvent> events;  // the supervisor's decisions (== run.log.events)
};

inline Flight fly(const Scene& s, const planning::Plan& plan, const FlightSetup& setup,
                  const AutopilotWrapper& wrap = {}) {
  mission::MissionSetup mission;
  mission.world = s.world;
  mission.surfaces = &s.bridge.surfaces;
  mission.plan = &plan;
  mission.simulator = setup.simulator;
  // BI_SCENARIO_SEED=N reruns every flight with another seed (robustness sweeps by hand).
  if (const char* seed = std::getenv("BI_SCENARIO_SEED")) {
    mission.simulator.sim.seed = std::strtoull(seed, nullptr, 10);
  }
  mission.loop = setup.loop;
  static const mission::MissionSettings kNoMissionFile;
  mission::AutonomySetup autonomy =
      mission::autonomySetup(kNoMissionFile, s.bridge.model ? &*s.bridge.model : nullptr);
  // The operator knows which way the drone faces at launch (as flyBridge does).
  autonomy.supervisor.initial_yaw_rad = mission::startState(plan, s.bridge.surfaces).yaw;
  if (setup.tune_supervisor) setup.tune_supervisor(autonomy.supervisor);
  mission::SupervisorAutopilot real(plan, autonomy.supervisor, autonomy.perception);
  mission::Autopilot& pilot = wrap ? wrap(real) : real;
  Flight flight;
  flight.run = mission::runMission(mission, pilot);
  flight.events = flight.run.log.events;
  return flight;
}

// Every decision, one per line, for failure messages and the DISABLED tests' bug reports.
inline std::string describe(const Flight& f) {
  std::string out = "outcome " + std::string(mission::toString(f.run.result.outcome)) +
                    " at t=" + std::to_string(f.run.result.sim_time_s) + " s, min clearance " +
                    std::to_string(f.run.result.min_clearance_m) + " m";
  if (!f.run.log.trajectory.empty()) {
    const auto& end = f.run.log.trajectory.back();
    char where[128];
    std::snprintf(where, sizeof where, ", truth at the end (%.2f, %.2f, %.2f) m, phase %s",
                  end.position.x(), end.position.y(), end.position.z(), end.phase.c_str());
    out += where;
  }
  out += "\n";
  for (const auto& e : f.events) {
    char line[64];
    std::snprintf(line, sizeof line, "  t=%7.2f leg %d ", e.t_s, e.leg);
    out += line + e.state + " " + e.decision + ": " + e.reason + "\n";
  }
  for (const auto& sw : f.run.result.switches) {
    out += "  switch t=" + std::to_string(sw.t_s) + " " + sw.from + " -> " + sw.to + " on " +
           sw.cue + "\n";
  }
  return out;
}

// With BI_SCENARIO_VERBOSE set, every test prints its decisions, passing or not.
inline void printIfVerbose(const Flight& f) {
  if (std::getenv("BI_SCENARIO_VERBOSE") != nullptr) std::printf("%s", describe(f).c_str());
}

// Truth while the autopilot says it follows its leg: the errors the issue bounds.
struct Tracking {
  int samples = 0;
  double standoff_rms_m = std::numeric_limits<double>::quiet_NaN();
  double edge_rms_m = std::numeric_limits<double>::quiet_NaN();
  double standoff_max_abs_m = 0.0;
  double edge_max_abs_m = 0.0;
};

// edge_of(sample) gives the second axis' error; by default the tracker's (the offset from the
// sweep line across it, in the surface's plane). leg >= 0: that leg's samples only.
inline Tracking tracking(const Flight& f,
                         const std::function<double(const mission::TrajectorySample&)>& edge_of =
                             {},
                         int leg = -1) {
  Tracking t;
  double ss = 0.0, es = 0.0;
  for (const auto& s : f.run.log.trajectory) {
    if (!s.following || !std::isfinite(s.standoff_error_m)) continue;
    if (leg >= 0 && s.leg != leg) continue;
    const double e = edge_of ? edge_of(s) : s.edge_error_m;
    ++t.samples;
    ss += s.standoff_error_m * s.standoff_error_m;
    es += e * e;
    t.standoff_max_abs_m = std::max(t.standoff_max_abs_m, std::abs(s.standoff_error_m));
    t.edge_max_abs_m = std::max(t.edge_max_abs_m, std::abs(e));
  }
  if (t.samples > 0) {
    t.standoff_rms_m = std::sqrt(ss / t.samples);
    t.edge_rms_m = std::sqrt(es / t.samples);
  }
  return t;
}

inline const mission::TrajectorySample& lastSample(const Flight& f) {
  return f.run.log.trajectory.back();
}

// Truth where the last leg ended (its switch), not where the flight ended: after the last leg
// the supervisor lands (mission::autonomySetup sets land_at_end).
inline const mission::TrajectorySample& legEndSample(const Flight& f) {
  const auto& switches = f.run.result.switches;
  if (switches.empty()) return lastSample(f);
  for (const auto& s : f.run.log.trajectory) {
    if (s.t_s >= switches.back().t_s) return s;
  }
  return lastSample(f);
}

// The first event with this decision at or after t (nullptr: none).
inline const mission::AutopilotEvent* findEvent(const Flight& f, const std::string& decision,
                                                double from_t = -1.0) {
  for (const auto& e : f.events) {
    if (e.decision == decision && e.t_s >= from_t) return &e;
  }
  return nullptr;
}

}  // namespace bi::scenario
