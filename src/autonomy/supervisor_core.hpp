#pragma once
// The supervisor's state machine behind the Supervisor facade (supervisor.hpp has the contract).

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "autonomy/clearance.hpp"
#include "autonomy/line_odometry.hpp"
#include "autonomy/supervisor_config.hpp"
#include "autonomy/supervisor_types.hpp"
#include "control/surface_follower.hpp"
#include "core/messages.hpp"
#include "localization/localizer.hpp"
#include "perception/perception.hpp"
#include "planning/plan.hpp"

namespace bi::autonomy {

class SupervisorCore {
 public:
  // `map`: the bridge as the drone knows it (none: no localization, hops by dead reckoning).
  SupervisorCore(const planning::Plan& plan, const SupervisorConfig& config,
                 const perception::PerceptionConfig& perception_config,
                 std::shared_ptr<const localization::StructureMap> map = nullptr);

  msg::VelocityCommand step(const msg::SensorFrame& frame);
  msg::VelocityCommand stepWith(const msg::SensorFrame& frame,
                                const perception::PerceptionResult& perceived);
  perception::SurfaceKind expectedSurface() const;

  State state() const { return state_; }
  int currentLeg() const { return leg_; }
  const SupervisorStatus& status() const { return status_; }
  // Where the inspection camera should look now (the gimbal manager's set point).
  const msg::GimbalCommand& gimbal() const { return gimbal_; }
  const std::vector<SupervisorEvent>& events() const { return events_; }
  const std::vector<RoutineSwitch>& switches() const { return switches_; }
  const planning::Plan& plan() const { return plan_; }
  const SupervisorConfig& config() const { return config_; }
  // The hop off the launch point or down to the landing point: the ground below is expected.
  bool takeOffOrLanding(int leg) const;
  // The pose against the map (none without a map).
  const localization::PoseEstimate* localized() const {
    return localizer_ ? &localizer_->estimate() : nullptr;
  }
  const localization::StructureMap* map() const {
    return localizer_ ? &localizer_->map() : nullptr;
  }

 private:
  // The localized pose when every direction of it is known well enough to fly on, else none.
  const localization::PoseEstimate* healthyPose() const;
  // The heading a hop flies on: the localized one while healthy, else the IMU-carried estimate.
  double hopYaw() const;
  msg::VelocityCommand decide(const msg::SensorFrame& frame,
                              const perception::PerceptionResult& perceived, double dt);
  msg::VelocityCommand decideState(const perception::PerceptionResult& perceived, double dt);
  // Hops, descents and landing fly without a surface fix: near structure pushes them away.
  msg::VelocityCommand withRepulsion(msg::VelocityCommand command, bool on_ground) const;
  msg::VelocityCommand acquire(const perception::PerceptionResult& perceived, double dt);
  msg::VelocityCommand follow(const perception::PerceptionResult& perceived, double dt);
  msg::VelocityCommand lost(const perception::PerceptionResult& perceived, double dt);
  msg::VelocityCommand passColumn(const perception::PerceptionResult& perceived, double dt);
  msg::VelocityCommand descend(const perception::PerceptionResult& perceived, double dt);
  std::optional<geometry::Vec2> columnAside(const perception::PerceptionResult& perceived) const;
  double standoffCorrection(double distance_m) const;
  msg::VelocityCommand hop();
  // Moves the hop's position and progress on by this decision's motion (odometry_).
  void trackHop();
  msg::VelocityCommand land();
  // The ground's height below (vertical scan), bridging the last metre where its cue fails.
  double groundHeight() const;

  void enter(State next, std::string_view decision, const std::string& reason);
  // Records a decision in the current state (with the cues of the moment) without changing it.
  void logEvent(std::string_view decision, std::string reason);
  void finishLeg(std::string_view cue, const std::string& reason);
  // How far short of its planned exit the leg just finished on `cue` left the drone.
  geometry::Vec3 hopStartOffset(std::string_view cue) const;
  // new_leg: reset the progress estimate (false when re-acquiring the same leg).
  void startCurrentLeg(std::string_view why, bool new_leg);
  void startHop();
  // The current leg's routine and standoff (the plan's, else the configured default).
  void selectLeg();
  State resumeState() const;
  void abort(const std::string& reason);

  std::optional<control::RoutineId> routineOf(int leg) const;
  std::optional<double> facingYaw(int leg) const;
  std::string label(int leg) const;
  // The plan ends low: at a column's foot (CD) or with a hop to the landing point. Only then
  // is what lies straight below the ground to land on (after a deck sweep it is the deck).
  bool endsNearGround() const;
  void anchorYaw(double gain);
  // Leg `next` sweeps on from where leg next − 1 ends, with the same routine.
  bool continuesOnto(int next) const;
  bool farEnough() const;
  msg::VelocityCommand searchFace(const control::RoutineSpec& spec, double dt);
  msg::VelocityCommand creep(const geometry::Vec3& direction, double budget_m, double dt);
  msg::VelocityCommand searchSlab(const control::RoutineSpec& spec, double dt);
  std::optional<double> slabEdgeOffset(int leg) const;
  void aimGimbal();
  const char* endCue(const control::RoutineSpec& spec, const perception::Cues& cues) const;
  // Velocity along `direction_body` the progress estimate integrates (estimate or own command).
  geometry::Vec3 deadReckonedVelocity() const;
  void snapshot(CueSnapshot& out) const;
  void fillStatus(const msg::VelocityCommand& command);

  planning::Plan plan_;
  SupervisorConfig config_;
  perception::Perception perception_;
  control::SurfaceFollower follower_;
  ClearanceMonitor clearance_;
  LineOdometry odometry_;
  std::optional<localization::Localizer> localizer_;
  // This decision's dead-reckoned motion and the odometry's correction to it (world, m).
  geometry::Vec3 step_motion_ = geometry::Vec3::Zero();
  geometry::Vec3 step_correction_ = geometry::Vec3::Zero();
  geometry::Vec3 last_world_velocity_ = geometry::Vec3::Zero();  // at the last decision

  State state_ = State::kAcquire;
  State resume_ = State::kAcquire;
  int leg_ = 0;
  bool started_ = false;
  bool reset_cues_ = false;
  double t_ = 0.0;
  double last_fresh_t_ = 0.0;
  double last_decide_t_ = 0.0;
  bool has_decided_ = false;
  double state_t_ = 0.0;      // when the current state was entered
  double lost_since_t_ = 0.0;
  double yaw_estimate_ = 0.0;
  double last_imu_yaw_ = perception::kNaN;  // the previous frame's Imu::yaw_integrated
  double progress_m_ = 0.0;
  double chain_done_m_ = 0.0;
  double searched_m_ = 0.0;  // crept along a slab sweep looking for its slab, this leg
  msg::GimbalCommand gimbal_;
  double imu_roll_ = 0.0;  // rad, at the last decision
  double imu_pitch_ = 0.0;  // planned length of the sweeps this one continues
  double last_ground_m_ = perception::kNaN;  // the last finite ground cue, and when
  double last_ground_t_ = 0.0;
  double pass_m_ = 0.0;
  int settle_count_ = 0;
  int valid_count_ = 0;
  int cue_count_ = 0;
  const char* pending_cue_ = nullptr;
  bool edge_waived_ = false;
  bool column_fixed_ = false;  // descending: the column has been fixed
  bool searching_column_ = false;   // descending: creeping sideways towards a column's face
  double descend_search_s_ = 0.0;   // of this descent, spent searching (not timed out)
  bool descended_ = false;     // the descent to the current CD leg's column is done
  bool slab_seen_ = false;     // B*/T*: the soffit or deck straight above or below this leg
  std::optional<control::RoutineId> transition_routine_;

  std::vector<geometry::Vec3> hop_points_;
  std::size_t hop_segment_ = 0;
  double hop_travelled_m_ = 0.0;  // along the current segment
  geometry::Vec3 hop_position_ = geometry::Vec3::Zero();  // dead reckoned, world
  geometry::Vec3 hop_corrected_ = geometry::Vec3::Zero();  // by the odometry, this hop
  std::optional<double> hop_yaw_;
  bool hop_blind_ = false;
  // Where the finished leg left the drone, from its planned exit (hopStartOffset): the next
  // hop starts there rather than at the exit node.
  geometry::Vec3 hop_start_offset_ = geometry::Vec3::Zero();
  bool followed_leg_ = false;  // the current leg has followed its surface (searchFace)
  double hop_blind_since_t_ = 0.0;

  msg::SensorFrame const* frame_ = nullptr;  // the frame being decided on (valid during step)
  perception::Cues cues_;
  perception::SurfaceFix fix_;
  msg::VelocityCommand last_command_;
  control::FollowerOutput follow_out_;
  SupervisorStatus status_;
  std::vector<SupervisorEvent> events_;
  std::vector<RoutineSwitch> switches_;
};

}  // namespace bi::autonomy
