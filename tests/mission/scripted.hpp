#pragma once
// A wall world, a one-sweep plan along it, and scripted autopilots that fly it from the LiDAR
// alone: enough to test the mission loop without the real supervisor.

#include <cmath>
#include <memory>
#include <vector>

#include "bridge/surfaces.hpp"
#include "geometry/mesh.hpp"
#include "mission/autopilot.hpp"
#include "mission/loop.hpp"
#include "planning/plan.hpp"
#include "sim/world.hpp"

namespace bi::mission::test {

// A wall 1 m thick with its face at x = 10, y in [-30, 30], z in [0, 10]; inspected from -x.
struct WallScene {
  bridge::Surfaces surfaces;
  std::shared_ptr<const sim::World> world;
  planning::Plan plan;
};

// with_ground: a flat terrain slab whose top is z = 0 under the whole scene.
inline WallScene wallScene(bool with_ground = false) {
  WallScene scene;
  bridge::Solids solids;
  solids.parts.push_back({bridge::SolidKind::Girder, "wall"});
  geometry::appendBox(solids.mesh, {10.0, -30.0, 0.0}, {11.0, 30.0, 10.0}, 0);
  if (with_ground) {
    solids.parts.push_back({bridge::SolidKind::Terrain, "ground"});
    geometry::appendBox(solids.mesh, {-50.0, -50.0, -2.0}, {50.0, 50.0, 0.0}, 1);
  }
  scene.world = std::make_shared<const sim::World>(std::move(solids));

  bridge::Surface face;
  face.id = "A";
  face.kind = bridge::SurfaceKind::Girder;
  face.outward_normal = -geometry::Vec3::UnitX();
  face.polygon.vertices = {{10.0, 30.0, 0.0}, {10.0, -30.0, 0.0}, {10.0, -30.0, 10.0},
                           {10.0, 30.0, 10.0}};
  face.standoff_m = 4.5;
  face.nodes = {bridge::Node{1, {5.5, -10.0, 5.0}}, bridge::Node{2, {5.5, 10.0, 5.0}}};
  face.routines = {bridge::Routine::GL, bridge::Routine::GR};
  scene.surfaces.surfaces.push_back(face);

  planning::Plan& plan = scene.plan;
  plan.bridge = "wall";
  plan.launch = geometry::Vec3(5.5, -10.0, 5.0);
  planning::Leg sweep;
  sweep.kind = planning::LegKind::Inspect;
  sweep.surface = "A";
  sweep.routine = bridge::Routine::GL;
  sweep.entry = {1, {5.5, -10.0, 5.0}};
  sweep.exit = {2, {5.5, 10.0, 5.0}};
  sweep.length_m = 20.0;
  sweep.duration_s = 40.0;
  planning::Leg hop;
  hop.kind = planning::LegKind::Hop;
  hop.entry = sweep.exit;
  hop.exit = {planning::kLandingNodeId, {3.0, 10.0, 5.0}};
  hop.length_m = 2.5;
  hop.duration_s = 5.0;
  plan.legs = {sweep, hop};
  plan.length_m = 22.5;
  plan.duration_s = 45.0;
  return scene;
}

// The range straight ahead in the horizontal scan (NaN when there is no return).
inline double rangeAhead(const msg::LaserScan& scan) {
  if (scan.ranges.empty() || !(scan.angle_increment > 0.0)) return std::nan("");
  const double index = std::round(-scan.angle_min / scan.angle_increment);
  if (index < 0.0 || index >= static_cast<double>(scan.ranges.size())) return std::nan("");
  const double r = scan.ranges[static_cast<std::size_t>(index)];
  return r >= scan.range_min && r <= scan.range_max ? r : std::nan("");
}

// Holds 4.5 m from the wall ahead with a P loop and drives left (body +y) at 0.5 m/s for
// `sweep_s`, then backs off for `hop_s` and reports finished. Options make it misbehave.
class WallFollower : public Autopilot {
 public:
  double sweep_s = 30.0;
  double hop_s = 4.0;
  bool never_finish = false;
  bool ram = false;         // fly into the wall
  bool dive = false;        // descend into the ground at full speed
  double abort_at_s = -1.0;  // give up at this time
  int steps = 0;

  msg::VelocityCommand step(const msg::SensorFrame& frame) override {
    ++steps;
    const double t = frame.stamp_s;
    msg::VelocityCommand command;
    command.stamp_s = t;
    if (abort_at_s >= 0.0 && t >= abort_at_s) {
      aborted_ = true;
      events_.push_back({t, status_.leg, "aborted", "abort", "scripted abort"});
      return command;
    }
    if (ram) {
      command.linear_body.x() = 2.0;
      return command;
    }
    if (dive) {
      command.linear_body.z() = -3.0;
      return command;
    }
    if (status_.leg < 0) {
      status_.leg = 0;
      status_.phase = "follow";
      events_.push_back({t, 0, "follow", "acquire", "wall ahead"});
      switches_.push_back({t, "launch", "GL A", "start"});
    }
    const double ahead = rangeAhead(frame.horizontal);
    if (status_.leg == 0) {
      if (std::isfinite(ahead)) {
        status_.standoff_measured_m = ahead;
        status_.standoff_target_m = 4.5;
        status_.correction_body.x() = 0.8 * (ahead - 4.5);
        command.linear_body.x() = status_.correction_body.x();
      }
      status_.following = t >= 2.0;
      command.linear_body.y() = 0.5;
      if (t >= sweep_s && !never_finish) {
        status_.leg = 1;
        status_.following = false;
        status_.phase = "hop";
        switches_.push_back({t, "GL A", "hop", "scripted end"});
        events_.push_back({t, 1, "hop", "switch", "swept for " + std::to_string(sweep_s) + " s"});
      }
    } else {
      command.linear_body.x() = -0.5;
      if (t >= sweep_s + hop_s) finished_ = true;
    }
    return command;
  }
  AutopilotStatus status() const override { return status_; }
  bool finished() const override { return finished_; }
  bool aborted() const override { return aborted_; }
  const std::vector<AutopilotEvent>& events() const override { return events_; }
  const std::vector<SwitchRecord>& switches() const override { return switches_; }

 private:
  AutopilotStatus status_;
  bool finished_ = false;
  bool aborted_ = false;
  std::vector<AutopilotEvent> events_;
  std::vector<SwitchRecord> switches_;
};

inline MissionSetup wallSetup(const WallScene& scene) {
  MissionSetup setup;
  setup.world = scene.world;
  setup.surfaces = &scene.surfaces;
  setup.plan = &scene.plan;
  setup.simulator.camera.cell_size_m = 1.0;  // keeps the grid small: fast tests
  setup.loop.progress_interval_s = 0.0;
  return setup;
}

}  // namespace bi::mission::test
