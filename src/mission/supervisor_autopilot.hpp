#pragma once
// The autonomy's Supervisor as the mission loop's autopilot: frames in, commands out, and its
// status, decisions and switches translated into the mission's log records (the safety layer's
// episodes among the decisions, as `safety_limit` and `safety_release`).

#include <vector>

#include "autonomy/supervisor.hpp"
#include "mission/autopilot.hpp"

namespace bi::mission {

class SupervisorAutopilot final : public Autopilot {
 public:
  // Throws InputError when the supervisor refuses the plan or a configuration.
  // `map`: the bridge as the drone knows it (localization and the safety layer's map); none:
  // without either.
  SupervisorAutopilot(const planning::Plan& plan, const autonomy::SupervisorConfig& config,
                      const perception::PerceptionConfig& perception,
                      std::shared_ptr<const localization::StructureMap> map = nullptr);

  msg::VelocityCommand step(const msg::SensorFrame& frame) override;
  std::optional<msg::GimbalCommand> gimbal() const override { return supervisor_.gimbal(); }
  AutopilotStatus status() const override { return status_; }
  bool finished() const override { return supervisor_.finished(); }
  bool aborted() const override { return supervisor_.aborted(); }
  const std::vector<AutopilotEvent>& events() const override { return events_; }
  const std::vector<SwitchRecord>& switches() const override { return switches_; }
  int safetyInterventions() const override { return supervisor_.safetyInterventions(); }

 private:
  autonomy::Supervisor supervisor_;
  AutopilotStatus status_;
  std::vector<AutopilotEvent> events_;
  std::size_t supervisor_seen_ = 0;  // of supervisor_.events(), copied into events_
  std::size_t safety_seen_ = 0;      // of supervisor_.safetyEvents()
  std::vector<SwitchRecord> switches_;
};

}  // namespace bi::mission
