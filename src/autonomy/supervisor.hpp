#pragma once
// Executes a planning::Plan leg by leg with no human in the loop: acquire the leg's surface,
// follow it with the leg's routine, recognise from LiDAR cues that it is done, carry out the
// transition to the next leg, fly hops by dead reckoning. Failsafes (stale scans → hold, too
// close → back away, reference lost → hold, re-acquire, abort) come before everything else.
// Every command then passes the safety layer (safety_layer.hpp: stale stream, speed envelope,
// braking clearance from the scans and the map) on its way out: step() and stepWith() cannot
// return a command it has not seen. It never sees ground truth: only SensorFrames, the plan,
// its own commands and (setMapObstacles) what the caller found in the bridge model.
//
//   bi::autonomy::Supervisor supervisor(plan, bi::autonomy::defaultSupervisorConfig(),
//                                       bi::perception::defaultPerceptionConfig());
//   while (!supervisor.finished() && !supervisor.aborted()) {
//     const bi::msg::VelocityCommand command = supervisor.step(frame);  // at the LiDAR rate
//     ...
//   }
//   for (const auto& event : supervisor.events()) { ... }  // → events.csv

#include <memory>
#include <optional>
#include <vector>

#include "autonomy/safety_layer.hpp"
#include "autonomy/supervisor_config.hpp"
#include "autonomy/supervisor_types.hpp"
#include "core/messages.hpp"
#include "localization/localizer.hpp"
#include "perception/config.hpp"
#include "perception/perception.hpp"
#include "planning/plan.hpp"

namespace bi::autonomy {

class SupervisorCore;

class Supervisor {
 public:
  // Throws bi::InputError when the configuration or the perception configuration is unusable
  // or the plan has a leg without a routine where one is needed.
  // `map`: the bridge as the drone knows it, for localization (hops flown on the localized
  // position) and for the safety layer (the solids near the localized pose); none: neither.
  Supervisor(const planning::Plan& plan, const SupervisorConfig& config,
             const perception::PerceptionConfig& perception_config,
             std::shared_ptr<const localization::StructureMap> map = nullptr);
  ~Supervisor();
  Supervisor(Supervisor&&) noexcept;
  Supervisor& operator=(Supervisor&&) noexcept;

  // One control period: perception on the frame's scans, then the decision, then the safety
  // layer. Never throws.
  msg::VelocityCommand step(const msg::SensorFrame& frame);
  // The same decision with the perception result given (tests, replay). The frame's scans are
  // still used for the clearance checks and its stamps and freshness for the timeouts.
  msg::VelocityCommand stepWith(const msg::SensorFrame& frame,
                                const perception::PerceptionResult& perceived);

  // Solids near the drone from elsewhere (a test, an outer layer) for the next steps' safety
  // layer, in the body frame; kept until replaced (an empty list: none). With a map, the
  // solids near the localized pose are added at every step while the pose is healthy.
  void setMapObstacles(std::vector<MapObstacle> obstacles);
  // The pose against the map (none without a map).
  const localization::PoseEstimate* localized() const;
  // Episodes in which the safety layer changed a command (each counted once), their log, and
  // what it did at the last step.
  int safetyInterventions() const;
  const std::vector<SafetyEvent>& safetyEvents() const;
  const SafetyStep& safetyStep() const;
  const SafetyLayer& safety() const;

  // The surface kind perception should look for at the next step.
  perception::SurfaceKind expectedSurface() const;

  bool finished() const;
  bool aborted() const;
  State state() const;
  // Index into Plan::legs of the leg being flown (== legs.size() once finished).
  int currentLeg() const;
  const SupervisorStatus& status() const;
  // The camera gimbal's set point for this step (see SupervisorCore::aimGimbal).
  const msg::GimbalCommand& gimbal() const;
  const std::vector<SupervisorEvent>& events() const;
  const std::vector<RoutineSwitch>& switches() const;
  const planning::Plan& plan() const;

 private:
  // Taking off or landing (the ground below is where the drone is meant to go): the core's
  // state after its decision and the plan's launch and landing points.
  bool groundBelowExpected() const;
  msg::VelocityCommand guarded(const msg::SensorFrame& frame, const msg::VelocityCommand& command);
  // The map's solids within reach of the healthy localized pose, in the body frame.
  void addLocalizedObstacles(std::vector<MapObstacle>& out) const;

  std::unique_ptr<SupervisorCore> core_;
  std::unique_ptr<SafetyLayer> safety_;
  std::vector<MapObstacle> map_obstacles_;
  std::vector<MapObstacle> step_obstacles_;  // map_obstacles_ and the localized ones, this step
};

}  // namespace bi::autonomy
