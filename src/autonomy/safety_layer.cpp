#include "autonomy/safety_layer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "autonomy/clearance.hpp"
#include "core/input_error.hpp"

namespace bi::autonomy {
namespace {

using geometry::Vec3;

constexpr double kGravity = 9.80665;  // m/s²
// A change smaller than this is rounding, not an intervention (m/s, rad/s).
constexpr double kNegligible = 1e-3;
constexpr int kProjectionPasses = 10;

std::string num(double value, const char* format = "%.2f") {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

// Appends every part: GCC 12 warns falsely (-Wrestrict) on long operator+ chains of strings.
template <typename... Parts>
std::string cat(const Parts&... parts) {
  std::string out;
  (out.append(std::string_view(parts)), ...);
  return out;
}

std::string vec(const Vec3& v) {
  return cat("(", num(v.x()), ", ", num(v.y()), ", ", num(v.z()), ")");
}

double horizontal(const Vec3& v) { return std::hypot(v.x(), v.y()); }

}  // namespace

std::string_view toString(SafetyRule rule) {
  switch (rule) {
    case SafetyRule::kStale: return "stale";
    case SafetyRule::kEnvelope: return "envelope";
    case SafetyRule::kClearance: return "clearance";
  }
  return "?";
}

std::string_view toString(ObstacleSource source) {
  switch (source) {
    case ObstacleSource::kHorizontalScan: return "horizontal scan";
    case ObstacleSource::kVerticalScan: return "vertical scan";
    case ObstacleSource::kMap: return "map";
  }
  return "?";
}

SafetyLayer::SafetyLayer(const perception::PerceptionConfig& perception,
                         const SafetyConfig& config)
    : config_(config),
      horizontal_(perception::ScanRole::kHorizontal, perception.horizontal_mount),
      vertical_(perception::ScanRole::kVertical, perception.vertical_mount) {
  if (const auto problem = validate(config)) {
    throw InputError({}, "safety", "safety configuration: " + *problem);
  }
  const VehicleLimits& v = config.vehicle;
  envelope_ = {std::min(config.max_speed_mps, v.max_speed_horizontal_mps),
               std::min(config.max_climb_mps, v.max_speed_up_mps),
               std::min(config.max_sink_mps, v.max_speed_down_mps),
               std::min(config.max_yaw_rate_rad_s, v.max_yaw_rate_rad_s)};
  // Holding altitude at tilt θ takes thrust mg / cos θ: beyond acos(1 / (T/W)) it cannot.
  const double tilt = std::min(v.tilt_max_rad, std::acos(1.0 / v.max_thrust_to_weight));
  brake_accel_mps2_ = config.brake_fraction * kGravity * std::tan(tilt);
  response_s_ = v.attitude_time_constant_s + 1.0 / v.horizontal_velocity_gain;
  fastest_mps_ = std::hypot(envelope_.horizontal_mps,
                            std::max(envelope_.climb_mps, envelope_.sink_mps));
  roi_.min_range_m = config.airframe_m;
  candidates_.reserve(2048);
  obstacles_.reserve(256);
}

double SafetyLayer::allowedClosingSpeed(double distance_m, double closing_now_mps) const {
  const double room = distance_m - config_.min_clearance_m -
                      std::max(0.0, closing_now_mps) * response_s_;
  if (!(room > 0.0)) return 0.0;
  // v·T + v²/(2a) = room, solved for v ≥ 0.
  const double aT = brake_accel_mps2_ * config_.control_period_s;
  return -aT + std::sqrt(aT * aT + 2.0 * brake_accel_mps2_ * room);
}

bool SafetyLayer::stale(const msg::SensorFrame& frame, double t) {
  if (!std::isfinite(t)) return true;
  if (frame.horizontal_fresh) horizontal_fresh_s_ = t;
  if (frame.vertical_fresh) vertical_fresh_s_ = t;
  // The first frame starts the clock: a stream that never delivers times out from there.
  if (frame.horizontal_fresh || frame.vertical_fresh || std::isnan(last_fresh_s_)) {
    last_fresh_s_ = t;
  }
  return t - last_fresh_s_ > config_.scan_timeout_s;
}

void SafetyLayer::gather(const perception::ScanPoints& points, bool vertical,
                         ObstacleSource source, const Vec3& level_z) {
  const bool ground_filter = level_z.allFinite();
  for (const geometry::Vec2& p : points.plane) {
    const double r = p.norm();
    if (!std::isfinite(r) || r <= config_.airframe_m || r > reach_m_) continue;
    const Vec3 body = bodyPoint(p, vertical);
    if (ground_filter && level_z.dot(body) < -config_.ground_band_m) continue;
    candidates_.push_back({body, r, source});
  }
}

void SafetyLayer::gatherCandidates(const msg::SensorFrame& frame, double t,
                                   const Vec3& level_z) {
  candidates_.clear();
  // A scanner that has stopped delivering is not used: its last scan is where the drone was.
  if (t - horizontal_fresh_s_ <= config_.scan_timeout_s) {
    horizontal_.convert(frame.horizontal, roi_, horizontal_points_);
    gather(horizontal_points_, false, ObstacleSource::kHorizontalScan, level_z);
  }
  if (t - vertical_fresh_s_ <= config_.scan_timeout_s) {
    vertical_.convert(frame.vertical, roi_, vertical_points_);
    gather(vertical_points_, true, ObstacleSource::kVerticalScan, level_z);
  }
}

int SafetyLayer::support(const Candidate& c) const {
  const double r2 = config_.support_radius_m * config_.support_radius_m;
  int count = 0;
  for (const Candidate& other : candidates_) {
    if ((other.point - c.point).squaredNorm() <= r2 && ++count >= config_.min_returns) break;
  }
  return count;
}

void SafetyLayer::selectObstacles(const Vec3& moving) {
  std::sort(candidates_.begin(), candidates_.end(),
            [](const Candidate& a, const Candidate& b) { return a.range_m < b.range_m; });
  for (const Candidate& c : candidates_) {
    const bool behind = std::any_of(obstacles_.begin(), obstacles_.end(), [&](const Obstacle& o) {
      return c.point.dot(o.direction_body) >= o.distance_m - config_.plane_tolerance_m;
    });
    if (behind || support(c) < config_.min_returns) continue;
    const Vec3 u = c.point / c.range_m;
    obstacles_.push_back({c.source, u, c.range_m, allowedClosingSpeed(c.range_m, moving.dot(u))});
  }
}

void SafetyLayer::addMapObstacles(const std::vector<MapObstacle>& map, const Vec3& moving,
                                  const Vec3& level_z) {
  const bool ground_filter = level_z.allFinite();
  for (const MapObstacle& m : map) {
    const double length = m.direction_body.norm();
    if (!(std::isfinite(length) && length > 1e-9 && std::isfinite(m.distance_m) &&
          m.distance_m >= 0.0)) {
      ++last_.ignored_map_obstacles;
      continue;
    }
    if (m.distance_m > reach_m_) continue;
    const Vec3 u = m.direction_body / length;
    if (ground_filter && level_z.dot(u) * m.distance_m < -config_.ground_band_m) continue;
    obstacles_.push_back(
        {ObstacleSource::kMap, u, m.distance_m, allowedClosingSpeed(m.distance_m, moving.dot(u))});
  }
}

Vec3 SafetyLayer::clampEnvelope(const Vec3& v) const {
  Vec3 out = v;
  const double h = horizontal(v);
  if (h > envelope_.horizontal_mps) {
    out.x() *= envelope_.horizontal_mps / h;
    out.y() *= envelope_.horizontal_mps / h;
  }
  out.z() = std::clamp(v.z(), -envelope_.sink_mps, envelope_.climb_mps);
  return out;
}

Vec3 SafetyLayer::projectClear(const Vec3& v) const {
  Vec3 out = v;
  // Cyclic projection onto each obstacle's half-space; a few passes settle corners.
  for (int pass = 0; pass < kProjectionPasses; ++pass) {
    bool changed = false;
    for (const Obstacle& o : obstacles_) {
      const double excess = out.dot(o.direction_body) - o.allowed_mps;
      if (excess > 1e-9) {
        out -= excess * o.direction_body;
        changed = true;
      }
    }
    if (!changed) break;
  }
  return out;
}

Vec3 SafetyLayer::scaleClear(const Vec3& v) const {
  double scale = 1.0;
  for (const Obstacle& o : obstacles_) {
    const double towards = v.dot(o.direction_body);
    if (towards > o.allowed_mps + 1e-9) scale = std::min(scale, o.allowed_mps / towards);
  }
  return v * scale;
}

std::optional<Obstacle> SafetyLayer::mostExceeded(const Vec3& v) const {
  std::optional<Obstacle> worst;
  double most = kNegligible;
  for (const Obstacle& o : obstacles_) {
    const double excess = v.dot(o.direction_body) - o.allowed_mps;
    if (excess > most) {
      most = excess;
      worst = o;
    }
  }
  return worst;
}

msg::VelocityCommand SafetyLayer::apply(const msg::VelocityCommand& command,
                                        const msg::SensorFrame& frame, bool ground_below_ok,
                                        const std::vector<MapObstacle>& map) {
  const double t = frame.stamp_s;
  last_ = SafetyStep{};
  last_.t_s = t;
  last_.input = command;
  msg::VelocityCommand out = command;
  stale_now_ = stale(frame, t);
  non_finite_ = !command.linear_body.allFinite() || !std::isfinite(command.yaw_rate);
  if (stale_now_ || non_finite_) {
    out.linear_body = Vec3::Zero();
    out.yaw_rate = 0.0;
    const int rule = static_cast<int>(stale_now_ ? SafetyRule::kStale : SafetyRule::kEnvelope);
    last_.removed_mps[rule] = command.linear_body.norm();
    if (non_finite_) last_.removed_mps[rule] = std::numeric_limits<double>::infinity();
    last_.removed_yaw_rate = std::abs(command.yaw_rate);
    last_.output = out;
    previous_output_ = Vec3::Zero();
    account(t);
    return out;
  }
  // How the vehicle moves now: the autopilot's estimate, else what it was last told.
  const Vec3 moving = frame.velocity.valid && frame.velocity.velocity_body.allFinite()
                          ? Vec3(frame.velocity.velocity_body)
                          : previous_output_;
  // Beyond this the allowed closing speed exceeds anything the envelope lets through.
  reach_m_ = config_.min_clearance_m + fastest_mps_ * config_.control_period_s +
             fastest_mps_ * fastest_mps_ / (2.0 * brake_accel_mps2_) +
             std::max(fastest_mps_, moving.norm()) * response_s_ + config_.support_radius_m;
  roi_.max_range_m = reach_m_;
  obstacles_.clear();
  const Vec3 level_z = ground_below_ok ? levelUp(frame.imu) : Vec3::Constant(perception::kNaN);
  gatherCandidates(frame, t, level_z);
  selectObstacles(moving);
  addMapObstacles(map, moving, level_z);
  last_.obstacles = static_cast<int>(obstacles_.size());
  for (const Obstacle& o : obstacles_) {
    if (!(o.distance_m >= last_.nearest_m)) last_.nearest_m = o.distance_m;  // NaN at first
  }
  // Envelope, clearance, the envelope again (a projection can tilt the vector past a limit),
  // then a uniform scale that restores every clearance limit without leaving the envelope.
  const Vec3 v0 = command.linear_body;
  const Vec3 v1 = clampEnvelope(v0);
  last_.limiting = mostExceeded(v1);
  const Vec3 v2 = projectClear(v1);
  const Vec3 v3 = clampEnvelope(v2);
  const Vec3 v4 = scaleClear(v3);
  out.linear_body = v4;
  out.yaw_rate = std::clamp(command.yaw_rate, -envelope_.yaw_rate_rad_s, envelope_.yaw_rate_rad_s);
  last_.removed_mps[static_cast<int>(SafetyRule::kEnvelope)] =
      (v0 - v1).norm() + (v2 - v3).norm();
  last_.removed_mps[static_cast<int>(SafetyRule::kClearance)] =
      (v1 - v2).norm() + (v3 - v4).norm();
  last_.removed_yaw_rate = std::abs(command.yaw_rate - out.yaw_rate);
  last_.output = out;
  previous_output_ = out.linear_body;
  account(t);
  return out;
}

void SafetyLayer::account(double t) {
  const double now = std::isfinite(t) ? t : last_fresh_s_;
  for (int i = 0; i < kSafetyRules; ++i) {
    const auto rule = static_cast<SafetyRule>(i);
    Episode& e = episodes_[static_cast<std::size_t>(i)];
    const double removed = last_.removed_mps[static_cast<std::size_t>(i)];
    const bool yaw = rule != SafetyRule::kClearance && last_.removed_yaw_rate > kNegligible &&
                     (rule == SafetyRule::kStale) == stale_now_;
    const bool changed = removed > kNegligible || yaw;
    // An episode is over after release_s without a change: at a step that changes nothing,
    // or at one that changes the command again after a longer gap (a new episode then).
    const double quiet = now - e.last_s;
    if (e.active && (changed ? quiet > config_.release_s : !(quiet < config_.release_s))) {
      e.active = false;
      events_.push_back({now, rule, false, "safety_release",
                         cat(toString(rule), ": no change for ", num(quiet), " s, over after ",
                             num(e.last_s - e.began_s), " s (largest removal ",
                             num(e.largest_mps), " m/s)"),
                         e.largest_mps});
    }
    if (!changed) continue;
    if (!e.active) {
      e = Episode{true, now, now, 0.0};
      ++interventions_;
      events_.push_back({now, rule, true, "safety_limit", describe(rule), removed});
    }
    e.last_s = now;
    e.largest_mps = std::max(e.largest_mps, removed);
  }
}

std::string SafetyLayer::describe(SafetyRule rule) const {
  const std::string removed = num(last_.removed_mps[static_cast<std::size_t>(rule)]);
  const std::string yaw = num(last_.removed_yaw_rate);
  switch (rule) {
    case SafetyRule::kStale:
      return cat("stale: no fresh scan for ", num(last_.t_s - last_fresh_s_), " s (timeout ",
                 num(config_.scan_timeout_s), " s): zero velocity, removed ", removed,
                 " m/s and ", yaw, " rad/s");
    case SafetyRule::kEnvelope:
      if (non_finite_) return "envelope: a non-finite command: zero velocity";
      return cat("envelope: command ", vec(last_.input.linear_body), " m/s, yaw rate ",
                 num(last_.input.yaw_rate), " rad/s against horizontal ",
                 num(envelope_.horizontal_mps), ", climb ", num(envelope_.climb_mps), ", sink ",
                 num(envelope_.sink_mps), " m/s, yaw rate ", num(envelope_.yaw_rate_rad_s),
                 " rad/s: removed ", removed, " m/s and ", yaw, " rad/s");
    case SafetyRule::kClearance: {
      std::string text = cat("clearance: removed ", removed, " m/s");
      if (const auto& o = last_.limiting) {
        text.append(cat(" towards an obstacle ", num(o->distance_m), " m away in body direction ",
                        vec(o->direction_body), " (", toString(o->source), "): at most ",
                        num(o->allowed_mps), " m/s closing there"));
      }
      text.append(cat(" (stops by ", num(config_.min_clearance_m), " m: held ",
                      num(config_.control_period_s), " s, response ", num(response_s_),
                      " s per m/s, margin at ", num(brake_accel_mps2_), " m/s²); ",
                      std::to_string(last_.obstacles), " obstacles in reach"));
      return text;
    }
  }
  return std::string(toString(rule));
}

}  // namespace bi::autonomy
