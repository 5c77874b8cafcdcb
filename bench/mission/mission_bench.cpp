// The whole simulated mission on the paper's five-span bridge: plan, then fly it in closed
// loop with the Supervisor (two LiDARs, the vehicle at 500 Hz, camera coverage), timed end to
// end. The figure that matters is the real-time factor (target >= 200x). Results and the
// command: docs/benchmarks.md, "Missions".

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "bridge/load.hpp"
#include "mission/fly_bridge.hpp"
#include "planning/planner.hpp"

namespace {

// A cost probe, not autonomy: flies the plan's legs open loop (straight segments from node to
// node at the nominal speed, heading held), so the simulator, the LiDARs, the camera and the
// loop do a whole mission's work even while the Supervisor cannot finish one yet.
class OpenLoopPilot final : public bi::mission::Autopilot {
 public:
  OpenLoopPilot(const bi::planning::Plan& plan, double yaw) {
    double t = 0.0;
    bi::geometry::Vec3 from = bi::geometry::Vec3::Zero();
    if (plan.launch.has_value()) {
      from = plan.launch.value();
    } else if (!plan.legs.empty()) {
      from = plan.legs[0].entry.position;
    }
    for (std::size_t i = 0; i < plan.legs.size(); ++i) {
      std::vector<bi::geometry::Vec3> points;
      points.reserve(plan.legs[i].waypoints.size() + 2);
      points.push_back(plan.legs[i].entry.position);
      for (const auto& corner : plan.legs[i].waypoints) points.push_back(corner);
      points.push_back(plan.legs[i].exit.position);
      for (const auto& to : points) {
        const bi::geometry::Vec3 d = to - from;
        const double duration = d.norm() / plan.nominal_speed_mps;
        if (duration > 1e-6) {
          const bi::geometry::Vec3 v = d / duration;
          // World to body (FLU) at the held heading.
          const bi::geometry::Vec3 body(std::cos(yaw) * v.x() + std::sin(yaw) * v.y(),
                                        -std::sin(yaw) * v.x() + std::cos(yaw) * v.y(), v.z());
          t += duration;
          segments_.push_back({t, static_cast<int>(i), body});
        }
        from = to;
      }
    }
  }
  bi::msg::VelocityCommand step(const bi::msg::SensorFrame& frame) override {
    bi::msg::VelocityCommand command;
    command.stamp_s = frame.stamp_s;
    while (next_ < segments_.size() && frame.stamp_s >= segments_[next_].end_s) ++next_;
    if (next_ >= segments_.size()) {
      finished_ = true;
      return command;
    }
    status_.leg = segments_[next_].leg;
    status_.following = true;
    command.linear_body = segments_[next_].body;
    return command;
  }
  bi::mission::AutopilotStatus status() const override { return status_; }
  bool finished() const override { return finished_; }
  bool aborted() const override { return false; }
  const std::vector<bi::mission::AutopilotEvent>& events() const override { return events_; }
  const std::vector<bi::mission::SwitchRecord>& switches() const override { return switches_; }

 private:
  struct Segment {
    double end_s;
    int leg;
    bi::geometry::Vec3 body;
  };
  std::vector<Segment> segments_;
  std::size_t next_ = 0;
  bool finished_ = false;
  bi::mission::AutopilotStatus status_;
  std::vector<bi::mission::AutopilotEvent> events_;
  std::vector<bi::mission::SwitchRecord> switches_;
};

// The loop, simulator and camera over the whole planned mission, flown open loop.
void BM_PaperFiveSpanOpenLoop(benchmark::State& state) {
  const auto bridge = bi::bridge::loadBridge(std::string(BI_SOURCE_DIR) +
                                             "/examples/paper-five-span.yaml");
  bi::planning::PlannerOptions planner;
  planner.launch = bridge.launch;
  const auto planned = bi::planning::planInspection(bridge, planner);
  if (!planned.plan || !bridge.solids) {
    state.SkipWithError("no plan");
    return;
  }
  bi::mission::MissionSetup setup;
  setup.world = std::make_shared<const bi::sim::World>(*bridge.solids);
  setup.surfaces = &bridge.surfaces;
  setup.plan = &*planned.plan;
  setup.simulator.wind.mean_speed_mps = static_cast<double>(state.range(0));
  // Open loop needs a driftless velocity estimate to stay on the planned path for 13 minutes;
  // the cost per step is the same.
  setup.simulator.vehicle.velocity_bias_sigma_mps = 0.0;
  setup.simulator.vehicle.velocity_noise_sigma_mps = 0.0;
  setup.loop.progress_interval_s = 0.0;
  double sim_time = 0.0, wall_time = 0.0;
  bi::mission::MissionResult result;
  for (auto _ : state) {
    OpenLoopPilot pilot(*planned.plan, bi::mission::startState(*planned.plan, bridge.surfaces).yaw);
    result = bi::mission::runMission(setup, pilot).result;
    sim_time += result.sim_time_s;
    wall_time += result.wall_time_s;
  }
  state.counters["real_time_factor"] = wall_time > 0.0 ? sim_time / wall_time : 0.0;
  state.counters["sim_time_s"] = result.sim_time_s;
  state.counters["coverage_mean_pct"] = result.coverage_mean_pct;
  state.counters["coverage_min_pct"] = result.coverage_min_pct;
  state.counters["collision"] = result.outcome == bi::mission::Outcome::Collision ? 1.0 : 0.0;
  state.counters["min_clearance_m"] = result.min_clearance_m;
}
BENCHMARK(BM_PaperFiveSpanOpenLoop)->Arg(0)->Arg(3)->Unit(benchmark::kSecond)->Iterations(1);

void flyAndCount(benchmark::State& state, const std::string& bridge,
                 const bi::mission::FlyOptions& options) {
  double sim_time = 0.0, wall_time = 0.0;
  bi::mission::FlownBridge flown;
  for (auto _ : state) {
    flown = bi::mission::flyBridge(bridge, options);
    if (!flown.plan) {
      state.SkipWithError(("no plan: " + flown.plan_failure).c_str());
      return;
    }
    sim_time += flown.run.result.sim_time_s;
    wall_time += flown.run.result.wall_time_s;
  }
  const auto& r = flown.run.result;
  state.counters["real_time_factor"] = wall_time > 0.0 ? sim_time / wall_time : 0.0;
  state.counters["sim_time_s"] = r.sim_time_s;
  state.counters["completed"] = r.completed ? 1.0 : 0.0;
  state.counters["coverage_min_pct"] = r.coverage_min_pct;
  state.counters["min_clearance_m"] = r.min_clearance_m;
  state.counters["standoff_rms_m"] = r.standoff_rms_m;
  state.counters["edge_rms_m"] = r.edge_rms_m;
  state.counters["legs"] = static_cast<double>(r.legs.size());
  state.counters["coverage_mean_pct"] = r.coverage_mean_pct;
}

const std::string kPaper = std::string(BI_SOURCE_DIR) + "/examples/paper-five-span.yaml";

// Args: seed, mean wind (m/s) along +x with the default turbulence.
void BM_PaperFiveSpanMission(benchmark::State& state) {
  bi::mission::FlyOptions options;
  options.seed = static_cast<std::uint64_t>(state.range(0));
  options.wind_mps = static_cast<double>(state.range(1));
  flyAndCount(state, kPaper, options);
}

// Issue 7's acceptance wind (examples/missions/windy.yaml: 3 m/s onto the face, moderate
// turbulence, an 8 m/s gust). Arg: seed.
void BM_PaperFiveSpanWindy(benchmark::State& state) {
  bi::mission::FlyOptions options;
  options.mission_path = std::string(BI_SOURCE_DIR) + "/examples/missions/windy.yaml";
  options.seed = static_cast<std::uint64_t>(state.range(0));
  flyAndCount(state, kPaper, options);
}
BENCHMARK(BM_PaperFiveSpanWindy)->DenseRange(1, 5)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_PaperFiveSpanMission)
    ->Args({1, 0})
    ->Args({1, 3})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
