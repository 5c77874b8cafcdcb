#include "autonomy/supervisor_core.hpp"

#include "autonomy/web_aim.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/input_error.hpp"

namespace bi::autonomy {
namespace {

using control::RoutineId;
using control::RoutineSpec;
using geometry::Vec3;

// A column face whose middle is this near the drone's line of sight is centred enough for
// perception to fix (its vertical scan plane cuts the face).
constexpr double kColumnCentred_m = 0.5;

static_assert(static_cast<int>(bridge::Routine::GR) == static_cast<int>(RoutineId::kGR) &&
                  static_cast<int>(bridge::Routine::GL) == static_cast<int>(RoutineId::kGL) &&
                  static_cast<int>(bridge::Routine::CU) == static_cast<int>(RoutineId::kCU) &&
                  static_cast<int>(bridge::Routine::CD) == static_cast<int>(RoutineId::kCD) &&
                  static_cast<int>(bridge::Routine::BR) == static_cast<int>(RoutineId::kBR) &&
                  static_cast<int>(bridge::Routine::BL) == static_cast<int>(RoutineId::kBL) &&
                  static_cast<int>(bridge::Routine::TR) == static_cast<int>(RoutineId::kTR) &&
                  static_cast<int>(bridge::Routine::TL) == static_cast<int>(RoutineId::kTL),
              "control::RoutineId mirrors bridge::Routine");

std::string num(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", value);
  return buffer;
}

Vec3 nominalDirection(const RoutineSpec& spec) {
  Vec3 d = Vec3::Zero();
  d[control::axisIndex(spec.nominal_axis)] = spec.nominal_sign;
  return d;
}

Vec3 yawRotate(const Vec3& v, double yaw) { return Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * v; }

bool isGirder(RoutineId id) { return id == RoutineId::kGR || id == RoutineId::kGL; }

ClearanceConfig clearanceConfig(const SupervisorConfig& c) {
  ClearanceConfig out;
  out.min_clearance_m = c.min_clearance_m;
  out.soft_clearance_m = c.soft_clearance_m;
  out.min_close_returns = c.min_close_returns;
  out.reaction_time_s = c.reaction_time_s;
  out.closing_speed_floor_mps = c.closing_speed_floor_mps;
  return out;
}

void checkInputs(const planning::Plan& plan, const SupervisorConfig& config,
                 const perception::PerceptionConfig& perception_config) {
  if (auto problem = validate(config)) {
    throw InputError({}, "supervisor", "supervisor configuration: " + *problem);
  }
  if (const std::string problem = perception::checkConfig(perception_config); !problem.empty()) {
    throw InputError({}, "perception", "perception configuration: " + problem);
  }
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    const planning::Leg& leg = plan.legs[i];
    const std::string where = "plan leg " + std::to_string(i) + ": ";
    if (leg.kind != planning::LegKind::Hop && !leg.routine) {
      throw InputError({}, "legs", where + "a " + std::string(planning::toString(leg.kind)) +
                                       " leg needs a routine");
    }
    bool finite = leg.entry.position.allFinite() && leg.exit.position.allFinite() &&
                  std::isfinite(leg.length_m);
    for (const Vec3& w : leg.waypoints) finite = finite && w.allFinite();
    if (!finite) throw InputError({}, "legs", where + "positions and length must be finite");
    if (!std::isfinite(leg.standoff_m) || leg.standoff_m < 0.0) {
      throw InputError({}, "legs", where + "standoff_m must be finite and not negative");
    }
    if (leg.kind != planning::LegKind::Hop && leg.standoff_m > 0.0 &&
        leg.standoff_m <= config.min_clearance_m + config.clearance_margin_m) {
      throw InputError({}, "legs",
                       where + "standoff_m " + std::to_string(leg.standoff_m) +
                           " m is inside the clearance band (min_clearance_m + "
                           "clearance_margin_m): the drone would back away from its own line");
    }
  }
}

}  // namespace

SupervisorCore::SupervisorCore(const planning::Plan& plan, const SupervisorConfig& config,
                               const perception::PerceptionConfig& perception_config,
                               std::shared_ptr<const localization::StructureMap> map)
    : plan_((checkInputs(plan, config, perception_config), plan)),
      config_(config),
      perception_(perception_config),
      follower_(config.control),
      clearance_(perception_config, clearanceConfig(config)),
      odometry_(config.odometry, perception_config.horizontal_mount,
                perception_config.vertical_mount),
      yaw_estimate_(config.initial_yaw_rad) {
  events_.reserve(64 + 16 * plan_.legs.size());
  switches_.reserve(8 + 2 * plan_.legs.size());
  hop_points_.reserve(8);
  if (plan_.legs.empty()) state_ = State::kFinished;
  if (map && config.localization.enabled) {
    localizer_.emplace(std::move(map), config.localization, perception_config.horizontal_mount,
                       perception_config.vertical_mount);
  }
}

const localization::PoseEstimate* SupervisorCore::healthyPose() const {
  if (!config_.fly_on_localization || !localizer_ || !localizer_->estimate().healthy) return nullptr;
  return &localizer_->estimate();
}

double SupervisorCore::hopYaw() const {
  const localization::PoseEstimate* pose = healthyPose();
  return pose ? pose->yaw : yaw_estimate_;
}

std::optional<RoutineId> SupervisorCore::routineOf(int leg) const {
  if (leg < 0 || leg >= static_cast<int>(plan_.legs.size())) return std::nullopt;
  const planning::Leg& l = plan_.legs[static_cast<std::size_t>(leg)];
  if (l.kind == planning::LegKind::Hop || !l.routine) return std::nullopt;
  return static_cast<RoutineId>(static_cast<int>(*l.routine));
}

// The world yaw at which the drone faces a horizontal sweep's surface: the routine's nominal
// body direction (±y) must map onto the sweep's direction in the world.
std::optional<double> SupervisorCore::facingYaw(int leg) const {
  const auto routine = routineOf(leg);
  if (!routine) return std::nullopt;
  const RoutineSpec& spec = control::routineSpec(*routine);
  const planning::Leg& l = plan_.legs[static_cast<std::size_t>(leg)];
  if (spec.surface == perception::SurfaceKind::kColumn) {
    // A column sweep is vertical: its direction says nothing about the face. The plan's nodes
    // stand off a side face across the bridge axis (world x, docs/conventions.md), so the
    // drone looks back across the axis.
    const double y = 0.5 * (l.entry.position.y() + l.exit.position.y());
    if (std::abs(y) < 0.5) return std::nullopt;
    return y < 0.0 ? 0.5 * geometry::kPi : -0.5 * geometry::kPi;
  }
  if (spec.nominal_axis != control::BodyAxis::kY) return std::nullopt;
  const Vec3 d = l.exit.position - l.entry.position;
  const double horizontal = std::hypot(d.x(), d.y());
  if (horizontal < 0.5) return std::nullopt;
  const double s = spec.nominal_sign;
  return std::atan2(-s * d.x() / horizontal, s * d.y() / horizontal);
}

// Far enough along for the leg's end cue to count (before that it is most likely the
// previous surface's). Sweeps that continue one another along one line (the deck over its
// piers) count as one: after a few hundred metres, dead reckoning may be 10 % short, more
// than half of the last span.
bool SupervisorCore::farEnough() const {
  const planning::Leg& l = plan_.legs[static_cast<std::size_t>(leg_)];
  return chain_done_m_ + progress_m_ >=
         config_.min_progress_fraction * (chain_done_m_ + l.length_m);
}

// A soffit or deck sweep holds its distance from the slab's edge behind the drone (its near,
// −x end in the vertical scan); the plan says how far its line is from either edge. Which one
// is behind follows from the way the drone faces the sweep.
std::optional<double> SupervisorCore::slabEdgeOffset(int leg) const {
  const planning::Leg& l = plan_.legs[static_cast<std::size_t>(leg)];
  if (!l.slab_edges) return std::nullopt;
  const auto facing = facingYaw(leg);
  if (!facing) return std::nullopt;
  // Behind is −(cos yaw, sin yaw): the +y (left) edge when its y component is positive.
  const bool left_behind = -std::sin(*facing) > 0.0;
  return left_behind ? l.slab_edges->left_m : l.slab_edges->right_m;
}

bool SupervisorCore::continuesOnto(int next) const {
  if (next <= 0 || next >= static_cast<int>(plan_.legs.size())) return false;
  const planning::Leg& a = plan_.legs[static_cast<std::size_t>(next - 1)];
  const planning::Leg& b = plan_.legs[static_cast<std::size_t>(next)];
  constexpr double kSameNode_m = 1.0;
  return a.routine && b.routine && *a.routine == *b.routine &&
         b.kind != planning::LegKind::Hop && (b.entry.position - a.exit.position).norm() < kSameNode_m;
}

// Without a compass the yaw estimate is the integrated gyro, which drifts with its bias (about
// 10 °/h for a calibrated MEMS gyro: degrees over a long mission, and a 100 m hop misses its
// surface by metres). A face whose world orientation the plan knows (a girder web along the
// axis, a column's side face across it) and whose heading error the LiDAR measures pins it
// down again; `gain` blends the measurement in so that one noisy scan cannot jerk it.
void SupervisorCore::anchorYaw(double gain) {
  if (!fix_.valid || !fix_.heading_valid || !std::isfinite(fix_.heading_error_rad) ||
      std::abs(fix_.heading_error_rad) >= geometry::degToRad(3.0)) {
    return;
  }
  const auto facing = facingYaw(leg_);
  if (!facing) return;
  const double measured = geometry::wrapAngle(*facing - fix_.heading_error_rad);
  const double g = std::clamp(gain, 0.0, 1.0);
  yaw_estimate_ = geometry::wrapAngle(yaw_estimate_ +
                                      g * geometry::wrapAngle(measured - yaw_estimate_));
}

bool SupervisorCore::endsNearGround() const {
  if (plan_.legs.empty()) return false;
  const int last = static_cast<int>(plan_.legs.size()) - 1;
  const auto routine = routineOf(last);
  return (routine && *routine == RoutineId::kCD) || (!routine && takeOffOrLanding(last));
}

bool SupervisorCore::takeOffOrLanding(int leg) const {
  if (leg < 0 || leg >= static_cast<int>(plan_.legs.size())) return false;
  const planning::Leg& l = plan_.legs[static_cast<std::size_t>(leg)];
  if (l.kind != planning::LegKind::Hop) return false;
  constexpr double kSamePoint_m = 0.5;
  const bool take_off =
      leg == 0 && plan_.launch && (l.entry.position - *plan_.launch).norm() < kSamePoint_m;
  const bool landing = leg + 1 == static_cast<int>(plan_.legs.size()) && plan_.landing &&
                       (l.exit.position - *plan_.landing).norm() < kSamePoint_m;
  return take_off || landing;
}

std::string SupervisorCore::label(int leg) const {
  if (leg < 0 || leg >= static_cast<int>(plan_.legs.size())) return "end";
  const planning::Leg& l = plan_.legs[static_cast<std::size_t>(leg)];
  if (l.kind == planning::LegKind::Hop) return l.surface.empty() ? "hop" : "hop to " + l.surface;
  return std::string(control::toString(*routineOf(leg))) + " " + l.surface;
}

perception::SurfaceKind SupervisorCore::expectedSurface() const {
  const State s = (state_ == State::kStale || state_ == State::kBackAway) ? resume_ : state_;
  if (s == State::kPassColumn && transition_routine_) {
    return control::routineSpec(*transition_routine_).surface;
  }
  if (s == State::kDescend) return perception::SurfaceKind::kColumn;
  if (const auto r = routineOf(leg_)) return control::routineSpec(*r).surface;
  if (const auto r = routineOf(leg_ + 1)) return control::routineSpec(*r).surface;
  return perception::SurfaceKind::kGirder;
}

void SupervisorCore::snapshot(CueSnapshot& out) const {
  out.horizontal_points = cues_.horizontal_points;
  out.vertical_points = cues_.vertical_points;
  out.horizontal_longest_m = cues_.horizontal_longest_m;
  out.girder_in_horizontal = cues_.girder_in_horizontal.detected;
  out.column_below = cues_.column_below.detected;
  out.column_below_m = cues_.column_below.value;
  out.ground_below_m = cues_.ground_near.value;
  out.surface_end_left = cues_.surface_end_left.detected;
  out.surface_end_right = cues_.surface_end_right.detected;
  out.surface_end_top = cues_.surface_end_top.detected;
  out.surface_end_bottom = cues_.surface_end_bottom.detected;
  out.min_range_m = clearance_.last().min_range_m;
  out.fix_valid = fix_.valid;
  out.standoff_m = fix_.valid ? fix_.standoff_m : perception::kNaN;
}

void SupervisorCore::enter(State next, std::string_view decision, const std::string& reason) {
  state_ = next;
  state_t_ = t_;
  settle_count_ = 0;
  valid_count_ = 0;
  cue_count_ = 0;
  pending_cue_ = nullptr;
  logEvent(decision, reason);
}

void SupervisorCore::logEvent(std::string_view decision, std::string reason) {
  SupervisorEvent event;
  event.t_s = t_;
  event.state = state_;
  event.leg = leg_;
  event.decision = std::string(decision);
  event.reason = std::move(reason);
  snapshot(event.cues);
  events_.push_back(std::move(event));
}

void SupervisorCore::abort(const std::string& reason) {
  enter(State::kAborted, "abort", reason + "; holding position, mission aborted");
}

State SupervisorCore::resumeState() const {
  switch (state_) {
    case State::kPassColumn:
    case State::kDescend:
    case State::kHop:
    case State::kLand: return state_;
    case State::kStale:
    case State::kBackAway: return resume_;
    default: return State::kAcquire;
  }
}

// A climb ends where the horizontal scan first holds the girder: at the pier's head, which
// the plan puts metres below the column's top node (that node is at the girder's sweep height,
// where a girder sweep would begin). A blind hop to the soffit or the deck must start from
// where the drone really is. Every other end cue fires at the planned exit (a column below,
// the ground at the foot's height, a slab's end), where dead reckoning would only add its own
// drift.
geometry::Vec3 SupervisorCore::hopStartOffset(std::string_view cue) const {
  const planning::Leg& l = plan_.legs[static_cast<std::size_t>(leg_)];
  const auto routine = routineOf(leg_);
  const Vec3 along = l.exit.position - l.entry.position;
  if (cue != "girder_in_horizontal" || !routine || *routine != RoutineId::kCU ||
      !l.surface_beyond_exit_m || *l.surface_beyond_exit_m >= 0.0 || along.norm() < 1e-9) {
    return Vec3::Zero();
  }
  return along.normalized() * *l.surface_beyond_exit_m;
}

void SupervisorCore::startHop() {
  const planning::Leg& l = plan_.legs[static_cast<std::size_t>(leg_)];
  // A girder routine after the hop finds its height from the web, better than the cue's
  // position and the hop's drift would put it (the cue fires up to a metre past the pier's
  // head, and the girder's top edge is then within reach of the scan plane's tilt).
  const auto arriving = routineOf(leg_ + 1);
  const Vec3 offset = arriving && isGirder(*arriving) ? Vec3::Zero() : hop_start_offset_;
  hop_start_offset_ = Vec3::Zero();
  hop_points_.clear();
  // Short of the exit, the rest of the leg comes first: the hop's planned way was checked
  // clear of the structure from the exit, a straight line from elsewhere was not.
  if (!offset.isZero()) hop_points_.push_back(l.entry.position + offset);
  hop_points_.push_back(l.entry.position);
  for (const Vec3& w : l.waypoints) hop_points_.push_back(w);
  hop_points_.push_back(l.exit.position);
  hop_segment_ = 0;
  hop_travelled_m_ = 0.0;
  hop_position_ = hop_points_.front();
  hop_corrected_ = Vec3::Zero();
  hop_blind_ = false;
  // Face the next surface on arrival: the first horizontal sweep before the next hop says how.
  // A way through another surface's node is several hops in a row: look past them, or the last
  // one (VTTI: 0.5 m) would have to turn the drone round on its own.
  hop_yaw_.reset();
  bool past_hops = false;
  for (int i = leg_ + 1; i < static_cast<int>(plan_.legs.size()); ++i) {
    if (!routineOf(i)) {
      if (past_hops) break;
      continue;
    }
    past_hops = true;
    if ((hop_yaw_ = facingYaw(i))) break;
  }
  const Vec3 d = l.exit.position - hop_points_.front();
  const bool ground = takeOffOrLanding(leg_);
  const char* what = !ground ? "hop" : leg_ == 0 ? "take_off" : "land";
  enter(State::kHop, what,
        std::string(ground ? "ground below ignored by the clearance check; " : "") + "leg " +
            std::to_string(leg_) + " is a hop of " + num(l.length_m) + " m (" +
            std::to_string(l.waypoints.size()) + " corners, net " + num(d.x()) + ", " +
            num(d.y()) + ", " + num(d.z()) + " m) flown " +
            (healthyPose() ? "on the localized position (1σ " + num(healthyPose()->worst_sigma_m) +
                                 " m) while it stays healthy"
                           : std::string("by dead reckoning")) +
            (offset.isZero() ? std::string()
                             : ", after the last " + num(offset.norm()) +
                                   " m of the last leg (its cue fired that far short of its exit)"));
}

void SupervisorCore::startCurrentLeg(std::string_view why, bool new_leg) {
  if (new_leg) {
    searched_m_ = 0.0;
    // Only slab sweeps run on without a cue between them; a girder's next span starts with
    // the column below that ended the last one still in view.
    const auto routine = routineOf(leg_);
    const bool slab = routine && control::routineSpec(*routine).end_cue == control::EndCue::kObstacleAhead;
    chain_done_m_ = slab && continuesOnto(leg_)
                        ? chain_done_m_ + plan_.legs[static_cast<std::size_t>(leg_ - 1)].length_m
                        : 0.0;
    progress_m_ = 0.0;
    edge_waived_ = false;
    slab_seen_ = false;
    followed_leg_ = false;
  }
  if (leg_ >= static_cast<int>(plan_.legs.size())) {
    const std::string flown = "all " + std::to_string(plan_.legs.size()) + " legs flown";
    if (config_.land_at_end && endsNearGround()) {
      enter(State::kLand, "land",
            flown + ": descend at " + num(config_.land_speed_mps) +
                " m/s until the ground is within " + num(config_.land_height_m) +
                " m (ground below ignored by the clearance check)");
    } else {
      enter(State::kFinished, "finish",
            flown + (config_.land_at_end ? "; the last leg ends neither at a column's foot nor at "
                                           "a landing point: hover there (nothing says the "
                                           "surface below is the ground)"
                                         : ""));
    }
    return;
  }
  if (!routineOf(leg_)) {
    startHop();
    return;
  }
  if (new_leg && *routineOf(leg_) == RoutineId::kCD && !descended_) {
    // A column's top node is at the girder sweep's height, where the horizontal scan sees the
    // web, not the column: go down until it is fixed, as from a girder (after a hop, or first).
    column_fixed_ = false;
    descend_search_s_ = 0.0;
    searching_column_ = false;
    enter(State::kDescend, "descend",
          std::string(why) + ": descend at " + num(config_.descend_speed_mps) +
              " m/s until the horizontal scan fixes the column of " + label(leg_));
    return;
  }
  descended_ = false;
  selectLeg();
  enter(State::kAcquire, "acquire",
        std::string(why) + ": acquire " + label(leg_) + " (standoff " +
            num(follower_.standoffTarget()) + " m, no nominal motion until settled)");
}

void SupervisorCore::finishLeg(std::string_view cue, const std::string& reason) {
  const std::optional<RoutineId> current =
      state_ == State::kPassColumn ? transition_routine_ : routineOf(leg_);
  // Re-anchor the yaw estimate: a converged girder sweep faces its surface.
  if (current && isGirder(*current)) anchorYaw(1.0);
  RoutineSwitch sw;
  sw.t_s = t_;
  sw.from = label(leg_);
  sw.to = label(leg_ + 1);
  sw.cue = std::string(cue);
  switches_.push_back(sw);
  logEvent("leg_done", sw.from + " done on " + sw.cue + ": " + reason);

  hop_start_offset_ = hopStartOffset(cue);
  ++leg_;
  reset_cues_ = true;
  const std::optional<RoutineId> next = routineOf(leg_);
  if (current && next && isGirder(*current) && *next == RoutineId::kCD) {
    transition_routine_ = current;
    progress_m_ = 0.0;
    pass_m_ = 0.0;
    enter(State::kPassColumn, "pass_column",
          "girder to column: on " + num(config_.column_pass_m) +
              " m to the column's centre line, then descend for " + label(leg_));
    return;
  }
  transition_routine_.reset();
  startCurrentLeg(sw.from + " done", true);
}

Vec3 SupervisorCore::deadReckonedVelocity() const {
  if (config_.dead_reckoning == DeadReckoning::kVelocityEstimate && frame_ &&
      frame_->velocity.valid && frame_->velocity.velocity_body.allFinite()) {
    return frame_->velocity.velocity_body;
  }
  return last_command_.linear_body;
}

const char* SupervisorCore::endCue(const RoutineSpec& spec, const perception::Cues& cues) const {
  switch (spec.end_cue) {
    case control::EndCue::kColumnBelowOrSurfaceEnd: {
      // The girder ending ahead is the stronger statement: over the last support a column
      // (or abutment) is below as well.
      if (spec.nominal_sign < 0.0 && cues.surface_end_right.detected) return "surface_end_right";
      if (spec.nominal_sign > 0.0 && cues.surface_end_left.detected) return "surface_end_left";
      // A sweep planned to stop short of the face's end (clear of an abutment seat) ends when
      // the horizontal scan sees that end as far ahead as the plan says, not by dead reckoning.
      const auto& beyond = plan_.legs[static_cast<std::size_t>(leg_)].surface_beyond_exit_m;
      if (beyond && *beyond > 0.0 && fix_.valid) {
        const perception::EdgeFeature& end = spec.nominal_sign < 0.0 ? fix_.right : fix_.left;
        if (end.valid && std::isfinite(end.offset_m) && std::abs(end.offset_m) <= *beyond) {
          return spec.nominal_sign < 0.0 ? "surface_end_right" : "surface_end_left";
        }
      }
      return cues.column_below.detected ? "column_below" : nullptr;
    }
    case control::EndCue::kGirderInHorizontal:
      return cues.girder_in_horizontal.detected ? "girder_in_horizontal" : nullptr;
    case control::EndCue::kGroundNear:
      return std::isfinite(cues.ground_near.value) &&
                     cues.ground_near.value < config_.column_foot_height_m
                 ? "ground_near"
                 : nullptr;
    case control::EndCue::kObstacleAhead:
      if (clearance_.returnsAhead(nominalDirection(spec), config_.obstacle_ahead_m) >=
          config_.min_close_returns) {
        return "obstacle_ahead";
      }
      // Past the slab's end nothing is straight above (soffit) or below (deck) any more — once
      // the leg has seen it there.
      if (slab_seen_ && spec.surface == perception::SurfaceKind::kTop &&
          !cues.deck_below.detected) {
        return "deck_ended";
      }
      if (slab_seen_ && spec.surface == perception::SurfaceKind::kBottom &&
          !cues.soffit_above.detected) {
        return "soffit_ended";
      }
      return nullptr;
  }
  return nullptr;
}

msg::VelocityCommand SupervisorCore::step(const msg::SensorFrame& frame) {
  if (reset_cues_) {
    perception_.resetCues();
    reset_cues_ = false;
  }
  return stepWith(frame, perception_.step(frame, expectedSurface()));
}

msg::VelocityCommand SupervisorCore::stepWith(const msg::SensorFrame& frame,
                                              const perception::PerceptionResult& perceived) {
  msg::VelocityCommand hold;
  hold.stamp_s = frame.stamp_s;
  if (state_ == State::kFinished || state_ == State::kAborted) {
    fillStatus(hold);
    return hold;
  }
  if (!std::isfinite(frame.stamp_s)) {
    fillStatus(hold);  // no time, no decision: hover
    return hold;
  }
  const bool first = !started_;
  const double dt = first ? 0.0 : frame.stamp_s - t_;
  if (!first && dt <= 0.0) {
    // A repeated or backward stamp is not news: the stream is stuck.
    fillStatus(hold);
    return hold;
  }
  t_ = frame.stamp_s;
  frame_ = &frame;
  const bool fresh = frame.horizontal_fresh || frame.vertical_fresh;
  if (first && localizer_) {
    // Where the operator put the drone down, facing the way the configuration says: the
    // localizer's prior (its configured uncertainty says how well that is known).
    const Vec3 launch = plan_.launch ? *plan_.launch
                        : plan_.legs.empty() ? Vec3::Zero()
                                             : plan_.legs.front().entry.position;
    localizer_->reset(launch, config_.initial_yaw_rad, t_);
  }
  if (localizer_) localizer_->step(frame);
  if (first) {
    started_ = true;
    last_fresh_t_ = t_;
    state_t_ = t_;
    if (state_ != State::kFinished) {
      startCurrentLeg("plan of " + std::to_string(plan_.legs.size()) + " legs starts", true);
    }
  }
  if (fresh) last_fresh_t_ = t_;
  // The autopilot's integrated heading carries every gyro sample; one yaw-rate sample per
  // frame would add its sampling noise as a random walk. Use the rate only without it.
  const double integrated = frame.imu.yaw_integrated;
  if (!first && std::isfinite(integrated) && std::isfinite(last_imu_yaw_)) {
    yaw_estimate_ = geometry::wrapAngle(yaw_estimate_ + geometry::wrapAngle(integrated - last_imu_yaw_));
  } else if (!first && !std::isfinite(integrated) && std::isfinite(frame.imu.yaw_rate) &&
             dt <= config_.max_dt_s) {
    yaw_estimate_ = geometry::wrapAngle(yaw_estimate_ + frame.imu.yaw_rate * dt);
  }
  last_imu_yaw_ = integrated;

  msg::VelocityCommand command = hold;
  if (t_ - last_fresh_t_ > config_.scan_timeout_s || dt > config_.max_dt_s) {
    if (state_ != State::kStale) {
      resume_ = resumeState();
      follower_.reset();
      enter(State::kStale, "hold",
            "no fresh scan for " + num(t_ - last_fresh_t_) + " s (timeout " +
                num(config_.scan_timeout_s) + " s) or a " + num(dt) +
                " s gap between frames: zero velocity");
    }
  } else if (!fresh) {
    command = last_command_;  // the last setpoint stands until new data (within the timeout)
    command.stamp_s = t_;
  } else {
    // The loops and the progress estimate run at the scan rate, which may be below the frame
    // rate: their step is the time since the last decision.
    const double decide_dt = has_decided_ ? std::min(t_ - last_decide_t_, config_.max_dt_s) : 0.0;
    has_decided_ = true;
    last_decide_t_ = t_;
    command = decide(frame, perceived, decide_dt);
  }
  frame_ = nullptr;
  last_command_ = command;
  fillStatus(command);
  return command;
}

msg::VelocityCommand SupervisorCore::decide(const msg::SensorFrame& frame,
                                            const perception::PerceptionResult& perceived,
                                            double dt) {
  msg::VelocityCommand hold;
  hold.stamp_s = t_;
  fix_ = perceived.fix;
  cues_ = perceived.cues;
  imu_roll_ = frame.imu.roll;
  imu_pitch_ = frame.imu.pitch;
  follower_.setAttitude(imu_roll_, imu_pitch_);
  follow_out_ = control::FollowerOutput{};
  // The hop's position estimate runs in every state (a back-away in a hop moves the drone too,
  // and landmarks seen before the hop are still in view at its start). The velocity at this
  // decision and at the last one, averaged over the time between: at the LiDAR's 2 Hz the one
  // at this end alone overstates the motion while speeding up.
  const Vec3 world_velocity = yawRotate(deadReckonedVelocity(), yaw_estimate_);
  step_motion_ = odometry_.predict(0.5 * (world_velocity + last_world_velocity_), dt);
  last_world_velocity_ = world_velocity;
  step_correction_ = Vec3::Zero();
  // A scan taken while turning is smeared along its sweep; the next one is not.
  const bool turning = std::isfinite(frame.imu.yaw_rate) &&
                       std::abs(frame.imu.yaw_rate) > config_.odometry.max_yaw_rate_rad_s;
  if (frame.horizontal_fresh && !turning) {
    step_correction_ += odometry_.correct(perception::ScanRole::kHorizontal, frame.horizontal,
                                          yaw_estimate_, t_);
  }
  if (frame.vertical_fresh && !turning) {
    step_correction_ += odometry_.correct(perception::ScanRole::kVertical, frame.vertical,
                                          yaw_estimate_, t_);
  }

  if (state_ == State::kStale) {
    const State back = resume_;
    state_ = back;  // enter() below logs the resumption with the right state
    if (back == State::kAcquire) {
      startCurrentLeg("scans are back after " + num(t_ - state_t_) + " s", false);
    } else {
      enter(back, "resume", "scans are back after " + num(t_ - state_t_) + " s");
    }
  }

  const State flying = state_ == State::kBackAway ? resume_ : state_;
  const bool ground_leg =
      flying == State::kLand || (flying == State::kHop && takeOffOrLanding(leg_));
  Clearance clear = clearance_.update(frame, config_.clearance_margin_m, ground_leg);
  // Standing on (or just over) the ground, everything near is ground and landing gear: the
  // launch and landing points are planned clear of structure.
  if (std::isfinite(cues_.ground_near.value)) {
    last_ground_m_ = cues_.ground_near.value;
    last_ground_t_ = t_;
  }
  const double height = groundHeight();
  const bool on_ground =
      ground_leg && ((std::isfinite(height) && height < config_.ground_ignore_height_m) ||
                     (leg_ == 0 && state_ == State::kHop && hop_segment_ == 0 &&
                      hop_travelled_m_ < config_.ground_ignore_height_m));
  if (on_ground) {
    clear.close_returns = 0;
    clear.near_returns = 0;
  }
  if (state_ == State::kBackAway) {
    if (clear.near_returns < config_.min_close_returns) {
      const State back = resume_;
      if (back == State::kAcquire) {
        startCurrentLeg("clear again (nearest " + num(clear.min_range_m) + " m)", false);
      } else {
        enter(back, "resume", "clear again (nearest " + num(clear.min_range_m) + " m)");
      }
    }
  } else if (clear.close_returns >= config_.min_close_returns) {
    resume_ = resumeState();
    follower_.reset();
    enter(State::kBackAway, "back_away",
          std::to_string(clear.close_returns) + " returns nearer than " +
              num(config_.min_clearance_m + clear.lead_m) + " m (nearest " +
              num(clear.min_range_m) + " m, closing at " + num(clear.closing_speed_mps) +
              " m/s): back away before anything else");
  }
  if (state_ == State::kBackAway) {
    // Backing away during a hop moves the drone too: the hop's position estimate goes with it.
    if (resume_ == State::kHop) trackHop();
    if (clear.coherence >= config_.back_away_coherence) {
      // Closing in fast (a gust), the vehicle must first cancel that speed, then back away.
      hold.linear_body = clear.away_body * std::min(4.0 * config_.back_away_speed_mps,
                                                    config_.back_away_speed_mps +
                                                        clear.closing_speed_mps);
    }  // returns all around (noise, a cage of clutter): moving anywhere is a guess, hover
    return hold;
  }

  if (state_ == State::kHop || state_ == State::kDescend || state_ == State::kLand) {
    return withRepulsion(decideState(perceived, dt), on_ground);
  }
  return decideState(perceived, dt);
}

msg::VelocityCommand SupervisorCore::withRepulsion(msg::VelocityCommand command,
                                                   bool on_ground) const {
  const Clearance& clear = clearance_.last();
  if (on_ground || clear.soft_returns < config_.min_close_returns ||
      !std::isfinite(clear.soft_min_range_m)) {
    return command;
  }
  const double push = std::min(config_.back_away_speed_mps,
                               config_.control.standoff.kp *
                                   (config_.soft_clearance_m - clear.soft_min_range_m));
  command.linear_body += clear.soft_away_body * push;
  return command;
}

msg::VelocityCommand SupervisorCore::decideState(const perception::PerceptionResult& perceived,
                                                 double dt) {
  msg::VelocityCommand hold;
  hold.stamp_s = t_;
  switch (state_) {
    case State::kAcquire: return acquire(perceived, dt);
    case State::kFollow: return follow(perceived, dt);
    case State::kLost: return lost(perceived, dt);
    case State::kPassColumn: return passColumn(perceived, dt);
    case State::kDescend: return descend(perceived, dt);
    case State::kHop: return hop();
    case State::kLand: return land();
    default: return hold;
  }
}

void SupervisorCore::selectLeg() {
  follower_.select(*routineOf(leg_));
  const planning::Leg& l = plan_.legs[static_cast<std::size_t>(leg_)];
  follower_.setStandoff(l.standoff_m > 0.0 ? l.standoff_m : config_.control.standoff_m);
  follower_.setSlabEdgeOffset(slabEdgeOffset(leg_));
  follower_.setGirderBelowTop(l.below_top_m);
}

msg::VelocityCommand SupervisorCore::acquire(const perception::PerceptionResult&, double dt) {
  selectLeg();
  follow_out_ = follower_.step(fix_, dt, false);
  msg::VelocityCommand command = follow_out_.command;
  command.stamp_s = t_;
  const double waited = t_ - state_t_;
  if (!follow_out_.fix_valid) {
    settle_count_ = 0;
    if (waited > config_.acquire_timeout_s) {
      abort("no valid fix of " + label(leg_) + " within " + num(config_.acquire_timeout_s) +
            " s (" + std::string(perception::toString(fix_.status)) + ")");
      return command;
    }
    const RoutineSpec& spec = control::routineSpec(*routineOf(leg_));
    return spec.end_cue == control::EndCue::kObstacleAhead ? searchSlab(spec, dt)
                                                            : searchFace(spec, dt);
  }
  if (!follow_out_.edge_valid && !edge_waived_ && waited > 0.5 * config_.acquire_timeout_s) {
    edge_waived_ = true;
    logEvent("waive_edge",
             "edge feature of " + label(leg_) + " not seen for " + num(waited) +
             " s: follow on standoff and heading only");
  }
  const bool standoff_ok =
      std::abs(follow_out_.standoff_error_m) < config_.acquire_standoff_tolerance_m;
  const bool edge_ok = follow_out_.edge_valid
                           ? std::abs(follow_out_.edge_error_m) < config_.acquire_edge_tolerance_m
                           : edge_waived_;
  settle_count_ = standoff_ok && edge_ok ? settle_count_ + 1 : 0;
  if (settle_count_ >= config_.settle_steps) {
    enter(State::kFollow, "follow",
          label(leg_) + " acquired: standoff error " + num(follow_out_.standoff_error_m) +
              " m, edge error " + num(follow_out_.edge_error_m) + " m for " +
              std::to_string(config_.settle_steps) + " steps");
    return command;
  }
  // A slab search that has begun goes on through fixes that come and go without settling: at
  // a deck's end the scans flick between the deck and what lies past it (an abutment's seat),
  // and the steady slab is further along the sweep.
  const RoutineSpec& spec = control::routineSpec(*routineOf(leg_));
  if (spec.end_cue == control::EndCue::kObstacleAhead && searched_m_ > 0.0) {
    command.linear_body += searchSlab(spec, dt).linear_body;
  }
  return command;
}

msg::VelocityCommand SupervisorCore::follow(const perception::PerceptionResult&, double dt) {
  const RoutineSpec& spec = control::routineSpec(*routineOf(leg_));
  const planning::Leg& l = plan_.legs[static_cast<std::size_t>(leg_)];
  progress_m_ += std::max(0.0, deadReckonedVelocity().dot(nominalDirection(spec))) * dt;
  followed_leg_ = true;
  slab_seen_ = slab_seen_ ||
               (spec.surface == perception::SurfaceKind::kTop && cues_.deck_below.detected) ||
               (spec.surface == perception::SurfaceKind::kBottom && cues_.soffit_above.detected);

  const char* cue = farEnough() ? endCue(spec, cues_) : nullptr;
  cue_count_ = cue ? cue_count_ + 1 : 0;
  if (cue && cue_count_ >= config_.cue_confirm_steps) {
    finishLeg(cue, "confirmed " + std::to_string(cue_count_) + " steps after " +
                       num(progress_m_) + " of " + num(l.length_m) + " m (dead reckoned)");
    return msg::VelocityCommand{t_, Vec3::Zero(), 0.0};
  }
  // The deck runs on over a pier: no cue marks where one span's sweep becomes the next one's,
  // so a sweep the next leg continues ends at its planned length (the error only moves where
  // the label changes; the last sweep of the run ends on the slab's real end).
  if (spec.end_cue == control::EndCue::kObstacleAhead && continuesOnto(leg_ + 1) &&
      progress_m_ >= l.length_m) {
    finishLeg("planned_length", "the next sweep continues along the same line: " +
                                    num(progress_m_) + " of " + num(l.length_m) +
                                    " m flown (dead reckoned)");
    return msg::VelocityCommand{t_, Vec3::Zero(), 0.0};
  }
  // A B*/T* sweep whose slab was seen ends where the slab ends (deck_ended / soffit_ended) or
  // at structure ahead; the drifting dead-reckoned length only bounds it, like every other
  // routine's cue. Without the slab nothing but the distance can end it.
  const double overrun =
      spec.end_cue == control::EndCue::kObstacleAhead && !slab_seen_ ? 1.0
                                                                     : config_.overrun_fraction;
  if (l.length_m > 0.0 && progress_m_ >= overrun * l.length_m) {
    finishLeg("dead_reckoning", "no end cue by " + num(progress_m_) + " m of " +
                                    num(l.length_m) + " m planned");
    return msg::VelocityCommand{t_, Vec3::Zero(), 0.0};
  }

  follow_out_ = follower_.step(fix_, dt, true);
  anchorYaw(config_.yaw_anchor_gain);
  if (!follow_out_.fix_valid) {
    lost_since_t_ = t_;
    enter(State::kLost, "hold",
          "reference lost (" + std::string(perception::toString(fix_.status)) +
              "): hold, re-acquire within " + num(config_.lost_timeout_s) + " s");
    return msg::VelocityCommand{t_, Vec3::Zero(), 0.0};
  }
  msg::VelocityCommand command = follow_out_.command;
  command.stamp_s = t_;
  return command;
}

msg::VelocityCommand SupervisorCore::lost(const perception::PerceptionResult&, double dt) {
  msg::VelocityCommand hold{t_, Vec3::Zero(), 0.0};
  const RoutineSpec& spec = control::routineSpec(*routineOf(leg_));
  const planning::Leg& l = plan_.legs[static_cast<std::size_t>(leg_)];
  // A column climbed to its top loses its face where the girder begins, and a scan plane
  // tilted by the wind sees only part of the web: climb on by dead reckoning until the girder
  // fills the horizontal scan, as far as the leg's overrun allows.
  const bool climb_on = spec.end_cue == control::EndCue::kGirderInHorizontal &&
                        progress_m_ >= config_.min_progress_fraction * l.length_m;
  if (climb_on) {
    progress_m_ += std::max(0.0, deadReckonedVelocity().dot(nominalDirection(spec))) * dt;
    if (progress_m_ >= config_.overrun_fraction * l.length_m) {
      finishLeg("dead_reckoning", "column face lost near its top and no girder by " +
                                      num(progress_m_) + " of " + num(l.length_m) + " m");
      return hold;
    }
    hold.linear_body = nominalDirection(spec) * config_.control.nominal_speed_mps;
  }
  // The surface may have ended under us: its end cue still counts.
  if (farEnough()) {
    const char* cue = endCue(spec, cues_);
    cue_count_ = cue ? cue_count_ + 1 : 0;
    if (cue && cue_count_ >= config_.cue_confirm_steps) {
      finishLeg(cue, "seen while the reference was lost, after " + num(progress_m_) + " m");
      return hold;
    }
  }
  const bool valid = fix_.valid && fix_.kind == spec.surface && std::isfinite(fix_.standoff_m);
  valid_count_ = valid ? valid_count_ + 1 : 0;
  if (valid_count_ >= config_.reacquire_steps) {
    const double lost_s = t_ - lost_since_t_;
    startCurrentLeg("reference back after " + num(lost_s) + " s", false);
    return hold;
  }
  if (t_ - lost_since_t_ > config_.lost_timeout_s) {
    abort("reference of " + label(leg_) + " lost for " + num(t_ - lost_since_t_) +
          " s (timeout " + num(config_.lost_timeout_s) + " s)");
    return hold;
  }
  // A scanner that went quiet is a fault to sit out (hold), not a slab to look for.
  if (!climb_on && !farEnough() && cues_.vertical_points >= config_.hop_min_returns) {
    return searchSlab(spec, dt);
  }
  return hold;
}

// A slab sweep starts where a hop flown blind put the drone, which may be a couple of metres
// past the deck's end (VTTI: 2.4 m). The slab lies along the sweep, so creep that way, slowly
// and a bounded distance, rather than hover until the timeout; anything else (no slab
// routine, the search used up) holds. The clearance failsafe still acts first.
msg::VelocityCommand SupervisorCore::searchSlab(const RoutineSpec& spec, double dt) {
  if (spec.end_cue != control::EndCue::kObstacleAhead) {
    return msg::VelocityCommand{t_, Vec3::Zero(), 0.0};
  }
  return creep(nominalDirection(spec), config_.slab_search_m, dt);
}

// At half the nominal speed along `direction` (body), while the leg's search has flown less
// than `budget_m` that way; a hold once it has.
msg::VelocityCommand SupervisorCore::creep(const Vec3& direction, double budget_m, double dt) {
  msg::VelocityCommand command{t_, Vec3::Zero(), 0.0};
  if (searched_m_ >= budget_m) return command;
  searched_m_ += std::max(0.0, deadReckonedVelocity().dot(direction)) * dt;
  command.linear_body = direction * (0.5 * config_.control.nominal_speed_mps);
  return command;
}

// A side face not in view at the start of its leg: a blind hop drifts about a tenth of its
// length (VTTI: 6.6 m out over a 32 m climb), which can put the face beyond the region of
// interest. The face lies ahead (the hop arrived facing it), so creep that way, slowly and a
// bounded distance, while nothing is seen there; the clearance failsafe still acts first. An
// ambiguous face is in view: nearer would not tell which one it is.
msg::VelocityCommand SupervisorCore::searchFace(const RoutineSpec& spec, double dt) {
  const bool unseen = fix_.status == perception::FixStatus::kNoPoints ||
                      fix_.status == perception::FixStatus::kNoSurface;
  if (!unseen || followed_leg_) return msg::VelocityCommand{t_, Vec3::Zero(), 0.0};
  const bool over_structure = cues_.deck_below.detected && std::isfinite(cues_.deck_below.value) &&
                              cues_.deck_below.value < config_.face_search_floor_m;
  if (over_structure) return msg::VelocityCommand{t_, Vec3::Zero(), 0.0};
  Vec3 towards = Vec3::Zero();
  towards[control::axisIndex(spec.standoff_axis)] = spec.surface_sign;
  return creep(towards, config_.face_search_m, dt);
}

msg::VelocityCommand SupervisorCore::passColumn(const perception::PerceptionResult&, double dt) {
  follower_.select(*transition_routine_);
  const RoutineSpec& spec = control::routineSpec(*transition_routine_);
  pass_m_ += std::max(0.0, deadReckonedVelocity().dot(nominalDirection(spec))) * dt;
  if (pass_m_ >= config_.column_pass_m) {
    column_fixed_ = false;
    descend_search_s_ = 0.0;
    searching_column_ = false;
    searched_m_ = 0.0;
    enter(State::kDescend, "descend",
          "at the column's centre line (" + num(pass_m_) + " m past the cue): descend at " +
              num(config_.descend_speed_mps) + " m/s until the column is fixed");
    return msg::VelocityCommand{t_, Vec3::Zero(), 0.0};
  }
  follow_out_ = follower_.step(fix_, dt, true);
  if (!follow_out_.fix_valid && t_ - state_t_ > config_.lost_timeout_s) {
    abort("girder lost for " + num(t_ - state_t_) + " s while passing on to the column");
  }
  msg::VelocityCommand command = follow_out_.command;
  command.stamp_s = t_;
  return command;
}

// Where a column's face is beside the drone in the horizontal scan: the middle (body y) of the
// nearest line facing it, no longer than a column's face can be, within perception's column
// range and no farther aside than a face's width (farther, it is another face, a pier's
// neighbour or the far side of a set-back). A descent whose vertical scan plane misses the
// column (a hop or the pass ended off its centre line) sees the face off to one side there and
// gets no fix: perception needs both scans on it.
std::optional<geometry::Vec2> SupervisorCore::columnAside(
    const perception::PerceptionResult& perceived) const {
  const perception::SurfaceExpectation& column =
      perception_.config().expectation(perception::SurfaceKind::kColumn);
  const double max_length = column.max_extent_m + 1.0;
  const perception::LineSegment* best = nullptr;
  for (const perception::LineSegment& line : perceived.horizontal.lines) {
    const bool facing = std::abs(geometry::wrapAngle(line.line.theta)) < column.angle_tolerance_rad;
    const bool in_range =
        line.line.rho >= column.min_standoff_m && line.line.rho <= column.max_standoff_m;
    const double length = (line.end - line.start).norm();
    const double aside = 0.5 * (line.start.y() + line.end.y());
    if (facing && in_range && length >= 1.0 && length <= max_length &&
        std::abs(aside) <= column.max_extent_m &&
        (best == nullptr || line.line.rho < best->line.rho)) {
      best = &line;
    }
  }
  if (best == nullptr) return std::nullopt;
  return geometry::Vec2(best->line.rho, 0.5 * (best->start.y() + best->end.y()));
}

msg::VelocityCommand SupervisorCore::descend(const perception::PerceptionResult& perceived,
                                             double dt) {
  msg::VelocityCommand command{t_, Vec3::Zero(), 0.0};
  const bool column = fix_.valid && fix_.kind == perception::SurfaceKind::kColumn &&
                      std::isfinite(fix_.standoff_m);
  valid_count_ = column ? valid_count_ + 1 : 0;
  if (!column_fixed_ && valid_count_ >= config_.reacquire_steps) {
    column_fixed_ = true;
    pass_m_ = 0.0;
  }
  if (column_fixed_) {
    // Just under the web a wind-tilted horizontal scan still catches the girder: go on down
    // before acquiring, so that drifting while settling cannot lose the column again.
    pass_m_ += std::max(0.0, -deadReckonedVelocity().z()) * dt;
    if (pass_m_ >= config_.descend_past_m) {
      descended_ = true;
      startCurrentLeg("column fixed in the horizontal scan (" + num(fix_.standoff_m) +
                          " m), then " + num(pass_m_) + " m lower",
                      true);
      return command;
    }
  }
  if (t_ - state_t_ - descend_search_s_ > config_.descend_timeout_s) {
    abort("no column fix within " + num(config_.descend_timeout_s) + " s of descending" +
          (searched_m_ > 0.0 ? ", after searching " + num(searched_m_) + " m sideways" : ""));
    return command;
  }
  // Down to the column's foot height and still no column: it is not here. Going on down would
  // only meet the ground.
  if (!column_fixed_ && std::isfinite(cues_.ground_near.value) &&
      cues_.ground_near.value < config_.column_foot_height_m) {
    abort("ground " + num(cues_.ground_near.value) + " m below and still no column fix");
    return command;
  }
  // Below the web, a column's face off to one side and no fix: stop the descent and creep
  // sideways towards the face's middle (within column_search_m), holding its distance; the
  // time spent searching does not count towards the timeout.
  if (!column_fixed_ && valid_count_ == 0 && config_.column_search_m > 0.0) {
    if (const auto aside = columnAside(perceived); aside && std::abs(aside->y()) > kColumnCentred_m) {
      const msg::VelocityCommand sideways =
          creep(Vec3(0.0, aside->y() > 0.0 ? 1.0 : -1.0, 0.0), config_.column_search_m, dt);
      if (!sideways.linear_body.isZero()) {
        if (!searching_column_) {
          searching_column_ = true;
          logEvent("search_column",
                   "a column face " + num(std::abs(aside->y())) + " m to the " +
                   (aside->y() > 0.0 ? "left" : "right") + ", " + num(aside->x()) +
                   " m ahead in the horizontal scan and no column fix: creep towards it (at "
                   "most " + num(config_.column_search_m) + " m)");
        }
        descend_search_s_ += dt;
        command.linear_body = sideways.linear_body;
        command.linear_body.x() = standoffCorrection(aside->x());
        return command;
      }
    }
  }
  command.linear_body.z() = -config_.descend_speed_mps;
  // Hold the distance to the column face the vertical scan sees below the web.
  if (cues_.column_below.detected && std::isfinite(cues_.column_below.value)) {
    command.linear_body.x() = standoffCorrection(cues_.column_below.value);
  }
  return command;
}

// Towards the leg's standoff from a face `distance_m` ahead, on loop 1's proportional gain.
double SupervisorCore::standoffCorrection(double distance_m) const {
  const control::PidGains& g = config_.control.standoff;
  const double planned = plan_.legs[static_cast<std::size_t>(leg_)].standoff_m;
  const double target = planned > 0.0 ? planned : config_.control.standoff_m;
  return std::clamp(g.kp * (distance_m - target), -g.output_limit, g.output_limit);
}

// The hop's position, dead reckoned in the world through the yaw estimate and corrected by
// the odometry, and its progress along the current segment. The dead-reckoned part of the
// progress only grows: a push back off the way (the repulsion from ground near the hop's end)
// must not hold the drone there, hovering, for ever. The odometry's correction counts either
// way: it says where the drone really is, and a climb the velocity estimate overstates must
// go on.
void SupervisorCore::trackHop() {
  // Localized: the hop's position is the estimate's, and its progress along each segment the
  // estimate's projection on it. Otherwise dead reckoned and corrected by the odometry.
  const localization::PoseEstimate* pose = healthyPose();
  if (pose) {
    hop_position_ = pose->position;
  } else {
    hop_position_ += step_motion_ + step_correction_;
    hop_corrected_ += step_correction_;
  }
  while (hop_segment_ + 1 < hop_points_.size()) {
    const Vec3 d = hop_points_[hop_segment_ + 1] - hop_points_[hop_segment_];
    const double length = d.norm();
    if (pose && length >= 1e-6) {
      hop_travelled_m_ = std::max(0.0, (hop_position_ - hop_points_[hop_segment_]).dot(d / length));
      if (hop_travelled_m_ < length) return;
      hop_travelled_m_ = 0.0;
      ++hop_segment_;
      continue;
    }
    if (length < 1e-6 || hop_travelled_m_ >= length) {
      hop_travelled_m_ = std::max(0.0, hop_travelled_m_ - length);
      ++hop_segment_;
      continue;
    }
    const Vec3 u = d / length;
    hop_travelled_m_ = std::max(
        0.0, hop_travelled_m_ + std::max(0.0, step_motion_.dot(u)) + step_correction_.dot(u));
    return;
  }
}

msg::VelocityCommand SupervisorCore::hop() {
  msg::VelocityCommand command{t_, Vec3::Zero(), 0.0};
  trackHop();
  const Clearance& clear = clearance_.last();
  if (clear.returns < config_.hop_min_returns) {
    if (!hop_blind_) {
      hop_blind_ = true;
      hop_blind_since_t_ = t_;
      logEvent("hold",
               "structure out of LiDAR view during the hop (" + std::to_string(clear.returns) +
               " returns): hold");
    } else if (t_ - hop_blind_since_t_ > config_.lost_timeout_s) {
      abort("structure out of view for " + num(t_ - hop_blind_since_t_) + " s during the hop");
    }
    return command;
  }
  hop_blind_ = false;

  if (hop_segment_ + 1 < hop_points_.size()) {
    const Vec3& a = hop_points_[hop_segment_];
    const Vec3 u = (hop_points_[hop_segment_ + 1] - a).normalized();
    Vec3 world = u * config_.hop_speed_mps;
    // Back onto the planned line (checked clear of the structure) once nothing is near: a push
    // off it near a pier's corner would otherwise carry on to the hop's end, metres beside the
    // surface the next leg looks for.
    if (clear.soft_returns < config_.min_close_returns) {
      const Vec3 off = (hop_position_ - a) - (hop_position_ - a).dot(u) * u;
      Vec3 back = -config_.hop_track_gain * off;
      if (back.norm() > config_.hop_speed_mps) back *= config_.hop_speed_mps / back.norm();
      world += back;
    }
    const double yaw = hopYaw();
    command.linear_body = yawRotate(world, -yaw);
    if (hop_yaw_) {
      const double error = geometry::wrapAngle(*hop_yaw_ - yaw);
      const control::PidGains& g = config_.control.heading;
      command.yaw_rate = std::clamp(g.kp * error, -config_.control.max_yaw_rate_rad_s,
                                    config_.control.max_yaw_rate_rad_s);
    }
    return command;
  }
  const localization::PoseEstimate* pose = healthyPose();
  finishLeg(pose ? "localized" : "dead_reckoning",
            "hop flown: " + std::to_string(hop_points_.size() - 1) +
                (pose ? " segments, ended on the localized position (1σ " +
                            num(pose->worst_sigma_m) + " m)"
                      : std::string(" segments by dead reckoning")) +
                (hop_corrected_.isZero()
                     ? std::string()
                     : ", corrected by " + num(hop_corrected_.x()) + ", " +
                           num(hop_corrected_.y()) + ", " + num(hop_corrected_.z()) +
                           " m from the structure in view"));
  return command;
}

double SupervisorCore::groundHeight() const {
  if (std::isfinite(cues_.ground_near.value)) return cues_.ground_near.value;
  // Just over the ground the downward cone loses its returns (too few left beyond the
  // LiDAR's minimum range, the rest hitting the gear): a ground seen low a moment ago is still
  // there, lower.
  constexpr double kGroundMemory_s = 1.5;
  if (std::isfinite(last_ground_m_) && t_ - last_ground_t_ <= kGroundMemory_s &&
      last_ground_m_ < config_.ground_ignore_height_m) {
    return std::max(0.0, last_ground_m_ - config_.land_speed_mps * (t_ - last_ground_t_));
  }
  return perception::kNaN;
}

msg::VelocityCommand SupervisorCore::land() {
  msg::VelocityCommand command{t_, Vec3::Zero(), 0.0};
  const double below = groundHeight();
  const bool down = std::isfinite(below) && below < config_.land_height_m;
  cue_count_ = down ? cue_count_ + 1 : 0;
  if (cue_count_ >= config_.cue_confirm_steps) {
    enter(State::kFinished, "landed", "ground " + num(below) + " m below: landed");
    return command;
  }
  if (t_ - state_t_ > config_.land_timeout_s) {
    enter(State::kFinished, "finish",
          "no ground within " + num(config_.land_height_m) + " m after " +
              num(config_.land_timeout_s) + " s of descending: hover here");
    return command;
  }
  // Near the ground, and while its cue is being confirmed, sink slowly: at full speed the
  // confirming step alone would carry the drone a quarter metre further down at a 2 Hz scan
  // rate, and the step before the cue fires as much again.
  constexpr double kSlowSpeedFraction = 0.3;
  const bool near = down || (std::isfinite(below) && below < config_.land_slow_height_m);
  command.linear_body.z() = -config_.land_speed_mps * (near ? kSlowSpeedFraction : 1.0);
  return command;
}

// The camera looks where the leg's surface is: ahead at a web or a column face, straight up at
// the soffit, straight down at the deck. Up or down, the gimbal turns a quarter so that the
// image's wide axis spans the slab across the sweep (the drone faces across the bridge and
// flies sideways along it). On a girder it tilts to frame the web when the vertical scan sees
// both its edges (from 2.5 m below the top of a 4 m web, level, the top of the web falls
// outside the frame), alternating between its top and its bottom where the web is deeper
// than the frame (web_aim.hpp). During a hop it already points for the next surface.
void SupervisorCore::aimGimbal() {
  gimbal_.stamp_s = t_;
  std::optional<RoutineId> routine = routineOf(leg_);
  for (int i = leg_ + 1; !routine && i < static_cast<int>(plan_.legs.size()); ++i) {
    routine = routineOf(i);
  }
  if (!routine) return;  // after the last leg: keep looking where it looked
  const RoutineSpec& spec = control::routineSpec(*routine);
  constexpr double kQuarter = 0.5 * geometry::kPi;
  switch (spec.surface) {
    case perception::SurfaceKind::kBottom:
      gimbal_.pitch_rad = kQuarter;
      gimbal_.yaw_rad = kQuarter;
      return;
    case perception::SurfaceKind::kTop:
      gimbal_.pitch_rad = -kQuarter;
      gimbal_.yaw_rad = kQuarter;
      return;
    case perception::SurfaceKind::kColumn:
      gimbal_.pitch_rad = 0.0;
      gimbal_.yaw_rad = 0.0;
      return;
    case perception::SurfaceKind::kGirder:
      break;
  }
  gimbal_.yaw_rad = 0.0;
  if (!routineOf(leg_) || !fix_.valid || fix_.kind != perception::SurfaceKind::kGirder ||
      !std::isfinite(fix_.standoff_m) || fix_.standoff_m <= 0.0) {
    if (!routineOf(leg_)) gimbal_.pitch_rad = 0.0;
    return;  // no fresh view of the web: hold the last tilt
  }
  const double top = control::edgeHeight(fix_, fix_.top, imu_roll_, imu_pitch_);
  const double bottom = control::edgeHeight(fix_, fix_.bottom, imu_roll_, imu_pitch_);
  const double pitch = webAimPitch(top, bottom, fix_.standoff_m, t_, config_.web_aim);
  if (std::isfinite(pitch)) gimbal_.pitch_rad = pitch;
}

void SupervisorCore::fillStatus(const msg::VelocityCommand& command) {
  aimGimbal();
  SupervisorStatus& s = status_;
  s.t_s = t_;
  s.state = state_;
  s.leg = leg_;
  s.routine.reset();
  if (state_ == State::kPassColumn && transition_routine_) {
    s.routine = static_cast<bridge::Routine>(static_cast<int>(*transition_routine_));
  } else if (leg_ < static_cast<int>(plan_.legs.size())) {
    s.routine = plan_.legs[static_cast<std::size_t>(leg_)].routine;
  }
  s.surface = expectedSurface();
  s.fix_valid = fix_.valid;
  s.standoff_m = fix_.valid ? fix_.standoff_m : perception::kNaN;
  s.standoff_target_m = follower_.standoffTarget();
  s.standoff_error_m = follow_out_.standoff_error_m;
  s.edge_valid = follow_out_.edge_valid;
  s.edge_error_m = follow_out_.edge_error_m;
  s.heading_error_rad = follow_out_.heading_error_rad;
  s.correction_body = follow_out_.correction_body;
  s.yaw_correction = follow_out_.yaw_correction;
  s.nominal_body = follow_out_.nominal_body;
  s.progress_m = state_ == State::kHop ? hop_travelled_m_ : progress_m_;
  s.min_range_m = clearance_.last().min_range_m;
  if (localizer_) {
    const localization::PoseEstimate& e = localizer_->estimate();
    s.localized_position = e.position;
    s.localized_yaw = e.yaw;
    s.localized_sigma_m = e.worst_sigma_m;
    s.localized_healthy = e.healthy;
  }
  s.command = command;
}

}  // namespace bi::autonomy
