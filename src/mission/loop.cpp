#include "mission/loop.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "mission/localization_figures.hpp"
#include "mission/tracking.hpp"

namespace bi::mission {
namespace {

constexpr double kTimeEpsilon = 1e-9;  // s: schedules compare against accumulated steps

std::string legRoutine(const planning::Plan& plan, int leg) {
  if (leg < 0 || static_cast<std::size_t>(leg) >= plan.legs.size()) return "-";
  const auto& l = plan.legs[static_cast<std::size_t>(leg)];
  return l.routine ? std::string(bridge::toString(*l.routine)) : std::string("hop");
}

double coveredPct(const sim::CameraCoverage& camera) {
  const auto cells = camera.totalCells();
  return cells == 0 ? 0.0
                    : 100.0 * static_cast<double>(camera.totalCovered()) /
                          static_cast<double>(cells);
}

double surfaceCoverage(const sim::Simulator& simulator, const std::string& id) {
  for (const auto& surface : simulator.coverage()) {
    if (surface.id == id) return surface.coverage_pct;
  }
  return kNotReached;
}

std::vector<LegResult> emptyLegs(const planning::Plan& plan) {
  std::vector<LegResult> legs;
  legs.reserve(plan.legs.size());
  for (const auto& leg : plan.legs) {
    LegResult result;
    result.kind = std::string(planning::toString(leg.kind));
    result.surface = leg.surface;
    if (leg.routine) result.routine = std::string(bridge::toString(*leg.routine));
    legs.push_back(std::move(result));
  }
  return legs;
}

// Keeps the per-leg bookkeeping as the autopilot moves from leg to leg.
class LegBook {
 public:
  explicit LegBook(const planning::Plan& plan) : legs_(emptyLegs(plan)) {}

  void update(int leg, double t, const sim::Simulator& simulator) {
    if (leg == current_) return;
    close(t, simulator);
    if (leg >= 0 && static_cast<std::size_t>(leg) < legs_.size()) {
      // The plan's order means: each new leg is the next one, never a skip or a step back.
      if (leg != highest_ + 1) in_order_ = false;
      highest_ = std::max(highest_, leg);
      auto& record = legs_[static_cast<std::size_t>(leg)];
      if (std::isnan(record.start_s)) record.start_s = t;
    }
    current_ = leg;
  }

  void close(double t, const sim::Simulator& simulator) {
    if (current_ < 0 || static_cast<std::size_t>(current_) >= legs_.size()) return;
    auto& record = legs_[static_cast<std::size_t>(current_)];
    record.end_s = t;
    if (!record.surface.empty()) record.coverage_pct = surfaceCoverage(simulator, record.surface);
  }

  bool inOrder(bool finished) const {
    return in_order_ && (!finished || highest_ + 1 == static_cast<int>(legs_.size()));
  }
  std::vector<LegResult>& legs() { return legs_; }

 private:
  std::vector<LegResult> legs_;
  int current_ = -1;
  int highest_ = -1;
  bool in_order_ = true;
};

// Injected faults starting and ending, as the simulator's events (state "sim"), marked so that
// nobody takes them for the autonomy's decisions.
void logFaults(const sim::Simulator& simulator, int leg, std::size_t& seen,
               std::vector<AutopilotEvent>& events) {
  const auto& transitions = simulator.faults().transitions();
  for (; seen < transitions.size(); ++seen) {
    const auto& change = transitions[seen];
    const auto& fault = simulator.faults().faults()[change.fault];
    AutopilotEvent event;
    event.t_s = change.t_s;
    event.leg = leg;
    event.state = "sim";
    event.decision = change.started ? "fault_injected" : "fault_cleared";
    event.reason = "INJECTED FAULT (simulator): " + sim::describe(fault);
    if (change.started) event.reason += "; expected: " + sim::expectedBehaviour(fault);
    events.push_back(std::move(event));
  }
}

std::vector<FaultRecord> faultRecords(const sim::FaultInjector& injector) {
  std::vector<FaultRecord> records;
  for (const auto& fault : injector.faults()) {
    FaultRecord r;
    r.kind = std::string(sim::toString(fault.kind));
    r.description = sim::describe(fault);
    r.expected = sim::expectedBehaviour(fault);
    r.start_s = fault.start_s;
    if (std::isfinite(fault.duration_s)) r.end_s = fault.start_s + fault.duration_s;
    records.push_back(std::move(r));
  }
  for (const auto& change : injector.transitions()) {
    if (change.started) records[change.fault].reached = true;
  }
  return records;
}

}  // namespace

std::string_view toString(Outcome outcome) {
  switch (outcome) {
    case Outcome::Completed: return "completed";
    case Outcome::Aborted: return "aborted";
    case Outcome::Collision: return "collision";
    case Outcome::GroundCollision: return "ground_collision";
    case Outcome::Timeout: return "timeout";
  }
  return "unknown";
}

std::string formatProgress(const Progress& p) {
  return fmt::format("t={:.0f}s leg {}/{} {} {} covered {:.1f}% {:.0f}x real time", p.sim_time_s,
                     p.leg + 1, p.legs, p.routine, p.phase.empty() ? "-" : p.phase,
                     p.covered_pct, p.real_time_factor);
}

sim::StartState startState(const planning::Plan& plan, const bridge::Surfaces& surfaces) {
  sim::StartState start;
  if (plan.launch) {
    start.position = *plan.launch;
  } else if (!plan.legs.empty()) {
    start.position = plan.legs.front().entry.position;
  }
  for (const auto& leg : plan.legs) {
    const auto* surface = surfaces.find(leg.surface);
    if (surface == nullptr) continue;
    const geometry::Vec3 n = surface->outward_normal;
    // Side faces: look at the face. Soffit and deck: face +y (docs/conventions.md).
    start.yaw = std::hypot(n.x(), n.y()) > 0.3 ? std::atan2(-n.y(), -n.x()) : std::numbers::pi / 2.0;
    break;
  }
  return start;
}

double timeLimit(const planning::Plan& plan, const LoopConfig& loop) {
  const double planned = std::isfinite(plan.duration_s) ? std::max(plan.duration_s, 0.0) : 0.0;
  return std::min(loop.max_sim_time_s, loop.time_limit_factor * planned + loop.time_limit_margin_s);
}

MissionRun runMission(const MissionSetup& setup, Autopilot& autopilot,
                      const ProgressCallback& progress) {
  if (!setup.world || setup.surfaces == nullptr || setup.plan == nullptr) {
    throw InputError({}, "runMission: world, surfaces and plan are required");
  }
  validate(setup.loop);
  const planning::Plan& plan = *setup.plan;
  const auto wall_start = std::chrono::steady_clock::now();
  auto wallSeconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };

  sim::Simulator simulator(setup.world,
                           setup.world_surfaces ? *setup.world_surfaces : *setup.surfaces,
                           setup.simulator, startState(plan, *setup.surfaces));
  const LegTracker tracker(plan, *setup.surfaces, &simulator.world());
  const double limit = timeLimit(plan, setup.loop);
  const double control_dt = 1.0 / setup.loop.control_rate_hz;
  const double log_dt = 1.0 / setup.loop.log_rate_hz;

  MissionRun run;
  run.log.trajectory.reserve(static_cast<std::size_t>(limit / log_dt) + 2);
  LegBook book(plan);
  Rms standoff, girder_edge, column_edge;
  std::uint64_t control_steps = 0, log_samples = 0, progress_lines = 0;
  std::size_t autopilot_seen = 0, injected_seen = 0;  // events copied into the log so far
  msg::VelocityCommand command;
  AutopilotStatus status;
  Outcome outcome = Outcome::Timeout;

  auto sample = [&](double t) {
    const auto& truth = simulator.truth();
    TrajectorySample s;
    s.t_s = t;
    s.position = truth.position;
    s.velocity = truth.velocity;
    s.roll = truth.roll;
    s.pitch = truth.pitch;
    s.yaw = truth.yaw;
    s.wind = truth.wind;
    s.holding = truth.holding;
    s.clearance_m = simulator.currentClearance();
    s.command = command;
    s.leg = status.leg;
    s.following = status.following;
    if (status.leg >= 0) {
      if (const auto e = tracker.error(static_cast<std::size_t>(status.leg), truth.position)) {
        s.standoff_error_m = e->standoff_m;
        s.edge_error_m = e->edge_m;
      }
    }
    s.covered_pct = coveredPct(simulator.camera());
    s.gimbal_pitch_rad = simulator.gimbalState().pitch_rad;
    s.gimbal_yaw_rad = simulator.gimbalState().yaw_rad;
    s.phase = status.phase;
    s.standoff_measured_m = status.standoff_measured_m;
    s.standoff_target_m = status.standoff_target_m;
    s.edge_error_measured_m = status.edge_error_measured_m;
    s.correction_body = status.correction_body;
    s.localized_position = status.localized_position;
    s.localized_sigma_m = status.localized_sigma_m;
    run.log.trajectory.push_back(s);
  };

  auto report = [&](double t) {
    if (!progress) return;
    Progress p;
    p.sim_time_s = t;
    p.leg = status.leg;
    p.legs = static_cast<int>(plan.legs.size());
    p.routine = legRoutine(plan, status.leg);
    p.phase = status.phase;
    p.covered_pct = coveredPct(simulator.camera());
    const double wall = wallSeconds();
    p.real_time_factor = wall > 0.0 ? t / wall : 0.0;
    progress(p);
  };

  while (true) {
    const double t = simulator.time();
    bool stop = false;
    if (t + kTimeEpsilon >= static_cast<double>(control_steps) * control_dt) {
      ++control_steps;
      command = autopilot.step(simulator.sensorFrame());
      simulator.setCommand(command);
      if (const auto gimbal = autopilot.gimbal()) simulator.setGimbal(*gimbal);
      status = autopilot.status();
      book.update(status.leg, t, simulator);
      logFaults(simulator, status.leg, injected_seen, run.log.events);
      const auto& events = autopilot.events();
      for (; autopilot_seen < events.size(); ++autopilot_seen) {
        run.log.events.push_back(events[autopilot_seen]);
      }
      if (autopilot.finished()) {
        outcome = Outcome::Completed;
        stop = true;
      } else if (autopilot.aborted()) {
        outcome = Outcome::Aborted;
        stop = true;
      }
    }
    if (status.following && status.leg >= 0 &&
        plan.legs[static_cast<std::size_t>(std::min<int>(
                      status.leg, static_cast<int>(plan.legs.size()) - 1))]
            .inspect()) {
      const auto leg = static_cast<std::size_t>(status.leg);
      if (const auto e = tracker.error(leg, simulator.truth().position)) {
        standoff.add(e->standoff_m);
        const auto kind = tracker.kind(leg);
        if (kind == bridge::SurfaceKind::Girder) girder_edge.add(e->edge_m);
        if (kind == bridge::SurfaceKind::Column) column_edge.add(e->edge_m);
      }
    }
    if (simulator.collided()) {
      outcome = simulator.collisionKind() == sim::CollisionKind::Terrain ? Outcome::GroundCollision
                                                                         : Outcome::Collision;
      stop = true;
    } else if (!stop && t >= limit) {
      outcome = Outcome::Timeout;
      stop = true;
    }
    if (stop || t + kTimeEpsilon >= static_cast<double>(log_samples) * log_dt) {
      ++log_samples;
      sample(t);
    }
    if (setup.loop.progress_interval_s > 0.0 &&
        t + kTimeEpsilon >= static_cast<double>(progress_lines) * setup.loop.progress_interval_s) {
      ++progress_lines;
      if (t > 0.0) report(t);
    }
    if (stop) break;
    simulator.step();
  }

  const double end_t = simulator.time();
  book.close(end_t, simulator);
  report(end_t);

  MissionResult& r = run.result;
  r.outcome = outcome;
  r.completed = outcome == Outcome::Completed;
  r.in_planned_order = book.inOrder(r.completed);
  r.legs = std::move(book.legs());
  r.surfaces = simulator.coverage();
  logFaults(simulator, status.leg, injected_seen, run.log.events);
  r.faults = faultRecords(simulator.faults());
  if (!r.surfaces.empty()) {
    double sum = 0.0;
    r.coverage_min_pct = r.surfaces.front().coverage_pct;
    for (const auto& s : r.surfaces) {
      sum += s.coverage_pct;
      r.coverage_min_pct = std::min(r.coverage_min_pct, s.coverage_pct);
    }
    r.coverage_mean_pct = sum / static_cast<double>(r.surfaces.size());
  }
  r.min_clearance_m = simulator.minClearance();
  r.standoff_rms_m = standoff.value();
  r.edge_rms_m = girder_edge.value();
  r.column_edge_rms_m = column_edge.value();
  r.tracking_samples = standoff.count();
  r.switches = autopilot.switches();
  r.safety_interventions = autopilot.safetyInterventions();
  measureLocalization(run.log, plan, r);
  r.sim_time_s = end_t;
  r.time_limit_s = limit;
  r.wall_time_s = wallSeconds();
  r.real_time_factor = r.wall_time_s > 0.0 ? end_t / r.wall_time_s : 0.0;
  r.seed = setup.simulator.sim.seed;
  r.wind_mean_mps = setup.simulator.wind.mean_speed_mps;
  return run;
}

}  // namespace bi::mission
