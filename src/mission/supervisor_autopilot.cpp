#include "mission/supervisor_autopilot.hpp"

#include <algorithm>

namespace bi::mission {

SupervisorAutopilot::SupervisorAutopilot(const planning::Plan& plan,
                                         const autonomy::SupervisorConfig& config,
                                         const perception::PerceptionConfig& perception,
                                         std::shared_ptr<const localization::StructureMap> map)
    : supervisor_(plan, config, perception, std::move(map)) {}

msg::VelocityCommand SupervisorAutopilot::step(const msg::SensorFrame& frame) {
  const msg::VelocityCommand command = supervisor_.step(frame);
  const autonomy::SupervisorStatus& s = supervisor_.status();
  // Finished or landing after the last leg: still the last leg for the logs.
  status_.leg = std::min(s.leg, static_cast<int>(supervisor_.plan().legs.size()) - 1);
  status_.following = s.state == autonomy::State::kFollow && s.fix_valid;
  status_.phase = std::string(autonomy::toString(s.state));
  status_.standoff_measured_m = s.standoff_m;
  status_.standoff_target_m = s.standoff_target_m;
  status_.edge_error_measured_m = s.edge_error_m;
  status_.correction_body = s.correction_body;
  status_.nominal_body = s.nominal_body;
  status_.localized_position = s.localized_position;
  status_.localized_sigma_m = s.localized_sigma_m;
  const auto& events = supervisor_.events();
  for (; supervisor_seen_ < events.size(); ++supervisor_seen_) {
    const auto& e = events[supervisor_seen_];
    events_.push_back({e.t_s, e.leg, std::string(autonomy::toString(e.state)), e.decision,
                       e.reason});
  }
  // The safety layer's episodes, in the state the supervisor was in when they began or ended.
  const auto& safety = supervisor_.safetyEvents();
  for (; safety_seen_ < safety.size(); ++safety_seen_) {
    const auto& e = safety[safety_seen_];
    events_.push_back({e.t_s, status_.leg, status_.phase, e.decision, e.reason});
  }
  const auto& switches = supervisor_.switches();
  for (std::size_t i = switches_.size(); i < switches.size(); ++i) {
    switches_.push_back({switches[i].t_s, switches[i].from, switches[i].to, switches[i].cue});
  }
  return command;
}

}  // namespace bi::mission
