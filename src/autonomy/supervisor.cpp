#include "autonomy/supervisor.hpp"

#include "autonomy/supervisor_core.hpp"

namespace bi::autonomy {

Supervisor::Supervisor(const planning::Plan& plan, const SupervisorConfig& config,
                       const perception::PerceptionConfig& perception_config)
    : core_(std::make_unique<SupervisorCore>(plan, config, perception_config)) {}
Supervisor::~Supervisor() = default;
Supervisor::Supervisor(Supervisor&&) noexcept = default;
Supervisor& Supervisor::operator=(Supervisor&&) noexcept = default;

msg::VelocityCommand Supervisor::step(const msg::SensorFrame& frame) { return core_->step(frame); }
msg::VelocityCommand Supervisor::stepWith(const msg::SensorFrame& frame,
                                          const perception::PerceptionResult& perceived) {
  return core_->stepWith(frame, perceived);
}
perception::SurfaceKind Supervisor::expectedSurface() const { return core_->expectedSurface(); }
bool Supervisor::finished() const { return core_->state() == State::kFinished; }
bool Supervisor::aborted() const { return core_->state() == State::kAborted; }
State Supervisor::state() const { return core_->state(); }
int Supervisor::currentLeg() const { return core_->currentLeg(); }
const SupervisorStatus& Supervisor::status() const { return core_->status(); }
const msg::GimbalCommand& Supervisor::gimbal() const { return core_->gimbal(); }
const std::vector<SupervisorEvent>& Supervisor::events() const { return core_->events(); }
const std::vector<RoutineSwitch>& Supervisor::switches() const { return core_->switches(); }
const planning::Plan& Supervisor::plan() const { return core_->plan(); }

}  // namespace bi::autonomy
