#pragma once
// Executes a planning::Plan leg by leg with no human in the loop: acquire the leg's surface,
// follow it with the leg's routine, recognise from LiDAR cues that it is done, carry out the
// transition to the next leg, fly hops by dead reckoning. Failsafes (stale scans → hold, too
// close → back away, reference lost → hold, re-acquire, abort) come before everything else.
// It never sees ground truth: only SensorFrames, the plan and its own commands.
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

#include "autonomy/supervisor_config.hpp"
#include "autonomy/supervisor_types.hpp"
#include "core/messages.hpp"
#include "perception/config.hpp"
#include "perception/perception.hpp"
#include "planning/plan.hpp"

namespace bi::autonomy {

class SupervisorCore;

class Supervisor {
 public:
  // Throws bi::InputError when the configuration or the perception configuration is unusable
  // or the plan has a leg without a routine where one is needed.
  Supervisor(const planning::Plan& plan, const SupervisorConfig& config,
             const perception::PerceptionConfig& perception_config);
  ~Supervisor();
  Supervisor(Supervisor&&) noexcept;
  Supervisor& operator=(Supervisor&&) noexcept;

  // One control period: perception on the frame's scans, then the decision. Never throws.
  msg::VelocityCommand step(const msg::SensorFrame& frame);
  // The same decision with the perception result given (tests, replay). The frame's scans are
  // still used for the clearance check and its stamps and freshness for the timeouts.
  msg::VelocityCommand stepWith(const msg::SensorFrame& frame,
                                const perception::PerceptionResult& perceived);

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
  std::unique_ptr<SupervisorCore> core_;
};

}  // namespace bi::autonomy
