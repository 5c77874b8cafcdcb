#include "autonomy/supervisor.hpp"

#include "autonomy/supervisor_core.hpp"

namespace bi::autonomy {

Supervisor::Supervisor(const planning::Plan& plan, const SupervisorConfig& config,
                       const perception::PerceptionConfig& perception_config,
                       std::shared_ptr<const localization::StructureMap> map)
    : core_(std::make_unique<SupervisorCore>(plan, config, perception_config, std::move(map))),
      safety_(std::make_unique<SafetyLayer>(perception_config, config.safety)) {}
Supervisor::~Supervisor() = default;
Supervisor::Supervisor(Supervisor&&) noexcept = default;
Supervisor& Supervisor::operator=(Supervisor&&) noexcept = default;

bool Supervisor::groundBelowExpected() const {
  const State s = core_->state();
  return s == State::kLand ||
         (s == State::kHop && core_->takeOffOrLanding(core_->currentLeg()));
}

msg::VelocityCommand Supervisor::guarded(const msg::SensorFrame& frame,
                                         const msg::VelocityCommand& command) {
  step_obstacles_ = map_obstacles_;
  addLocalizedObstacles(step_obstacles_);
  return safety_->apply(command, frame, groundBelowExpected(), step_obstacles_);
}

void Supervisor::addLocalizedObstacles(std::vector<MapObstacle>& out) const {
  const localization::PoseEstimate* pose = core_->localized();
  const localization::StructureMap* map = core_->map();
  // Only a pose the autonomy flies on: a wrong one would put solids where none are.
  if (!core_->config().fly_on_localization || !pose || !map || !pose->healthy) return;
  thread_local std::vector<localization::MapMatch> near;
  map->near(pose->position, map->config().band_m, near);
  const Eigen::Matrix3d world_to_body =
      Eigen::AngleAxisd(-pose->yaw, geometry::Vec3::UnitZ()).toRotationMatrix();
  for (const localization::MapMatch& m : near) {
    if (m.distance_m < 1e-6) continue;
    out.push_back({world_to_body * (m.closest - pose->position) / m.distance_m, m.distance_m});
  }
}

const localization::PoseEstimate* Supervisor::localized() const { return core_->localized(); }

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
