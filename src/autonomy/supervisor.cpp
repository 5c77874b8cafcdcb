#include "autonomy/supervisor.hpp"

#include "autonomy/supervisor_core.hpp"

namespace bi::autonomy {
namespace {

// The hop off the launch point or down to the landing point (as the core takes it).
bool takeOffOrLandingHop(const planning::Plan& plan, int leg) {
  if (leg < 0 || leg >= static_cast<int>(plan.legs.size())) return false;
  const planning::Leg& l = plan.legs[static_cast<std::size_t>(leg)];
  if (l.kind != planning::LegKind::Hop) return false;
  constexpr double kSamePoint_m = 0.5;
  const bool take_off =
      leg == 0 && plan.launch && (l.entry.position - *plan.launch).norm() < kSamePoint_m;
  const bool landing = leg + 1 == static_cast<int>(plan.legs.size()) && plan.landing &&
                       (l.exit.position - *plan.landing).norm() < kSamePoint_m;
  return take_off || landing;
}

}  // namespace

Supervisor::Supervisor(const planning::Plan& plan, const SupervisorConfig& config,
                       const perception::PerceptionConfig& perception_config)
    : core_(std::make_unique<SupervisorCore>(plan, config, perception_config)),
      safety_(std::make_unique<SafetyLayer>(perception_config, config.safety)) {}
Supervisor::~Supervisor() = default;
Supervisor::Supervisor(Supervisor&&) noexcept = default;
Supervisor& Supervisor::operator=(Supervisor&&) noexcept = default;

bool Supervisor::groundBelowExpected() const {
  const State s = core_->state();
  return s == State::kLand ||
         (s == State::kHop && takeOffOrLandingHop(core_->plan(), core_->currentLeg()));
}

msg::VelocityCommand Supervisor::guarded(const msg::SensorFrame& frame,
                                         const msg::VelocityCommand& command) {
  return safety_->apply(command, frame, groundBelowExpected(), map_obstacles_);
}

msg::VelocityCommand Supervisor::step(const msg::SensorFrame& frame) {
  return guarded(frame, core_->step(frame));
}
msg::VelocityCommand Supervisor::stepWith(const msg::SensorFrame& frame,
                                          const perception::PerceptionResult& perceived) {
  return guarded(frame, core_->stepWith(frame, perceived));
}
void Supervisor::setMapObstacles(std::vector<MapObstacle> obstacles) {
  map_obstacles_ = std::move(obstacles);
}
int Supervisor::safetyInterventions() const { return safety_->interventions(); }
const std::vector<SafetyEvent>& Supervisor::safetyEvents() const { return safety_->events(); }
const SafetyStep& Supervisor::safetyStep() const { return safety_->last(); }
const SafetyLayer& Supervisor::safety() const { return *safety_; }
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
