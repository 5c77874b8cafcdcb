#pragma once
// The last stage before the autopilot: every command the supervisor produces passes here, and
// nothing here knows the plan or the supervisor's state. Three rules, in this order:
//   stale     no fresh scan from either LiDAR for scan_timeout_s → zero velocity (hold);
//   envelope  horizontal speed, climb, sink and yaw rate within the vehicle's limits (or the
//             autonomy's own maximum where lower); a non-finite command → zero;
//   clearance the velocity towards each obstacle either LiDAR sees or the map holds is limited
//             so that the vehicle can still stop before min_clearance_m: the command is held
//             for a control period, and the speed the vehicle already has towards it (the
//             autopilot's velocity estimate) carries it on while the autopilot responds;
//             inside min_clearance_m nothing moves towards it. Motion along an obstacle or
//             away from it passes untouched.
// Obstacles from the scans are the nearest points of what the drone sees: the nearest return,
// then the nearest return not on or behind that one's tangent plane, and so on (for a convex
// solid the nearest point's tangent plane has the whole solid behind it, so limiting the
// motion towards that point limits the approach to all of it), each with min_returns returns
// around it (a speck is noise). Every change a rule makes is an intervention: counted once per
// episode (from the step the rule first changes a command until it has changed none for
// release_s) and logged with the rule, the obstacle and how much was removed.
//
//   bi::autonomy::SafetyLayer safety(perception_config, bi::autonomy::SafetyConfig{});
//   const msg::VelocityCommand out = safety.apply(command, frame, /*ground_below_ok=*/false);
//
// Converts the scans with perception's ScanConverter: it never allocates once warmed up.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "autonomy/safety_layer_config.hpp"
#include "core/messages.hpp"
#include "geometry/types.hpp"
#include "perception/config.hpp"
#include "perception/scan_points.hpp"

namespace bi::autonomy {

// A solid of the bridge model near the drone, from the localized pose (the caller finds it):
// the direction to its nearest point in the body frame (unit; normalised here) and the
// distance to that point (m). Entries with a non-finite or zero direction or a non-finite or
// negative distance are ignored (and counted in SafetyStep::ignored_map_obstacles).
struct MapObstacle {
  geometry::Vec3 direction_body = geometry::Vec3::UnitX();
  double distance_m = 0.0;
};

enum class SafetyRule : std::uint8_t { kStale, kEnvelope, kClearance };
inline constexpr int kSafetyRules = 3;
std::string_view toString(SafetyRule rule);  // "stale", "envelope", "clearance"

enum class ObstacleSource : std::uint8_t { kHorizontalScan, kVerticalScan, kMap };
std::string_view toString(ObstacleSource source);  // "horizontal scan", "vertical scan", "map"

struct Obstacle {
  ObstacleSource source = ObstacleSource::kHorizontalScan;
  geometry::Vec3 direction_body = geometry::Vec3::UnitX();  // unit
  double distance_m = 0.0;
  double allowed_mps = 0.0;  // the largest velocity towards it that can still stop in time
};

// One intervention episode's beginning (counted) or end.
struct SafetyEvent {
  double t_s = 0.0;
  SafetyRule rule = SafetyRule::kStale;
  bool begins = true;
  std::string decision;  // "safety_limit" (begins) or "safety_release"
  std::string reason;    // the rule, the obstacle or limit, and how much was removed
  // m/s of linear velocity removed: at the step the episode began; at its end, its largest.
  double removed_mps = 0.0;
};

// What the last apply() did.
struct SafetyStep {
  double t_s = 0.0;
  msg::VelocityCommand input;
  msg::VelocityCommand output;
  std::array<double, kSafetyRules> removed_mps{};  // |linear change| by rule, m/s
  double removed_yaw_rate = 0.0;                   // rad/s, by the envelope or a hold
  int obstacles = 0;                               // considered this step (scans and map)
  int ignored_map_obstacles = 0;
  double nearest_m = perception::kNaN;             // of the obstacles considered
  std::optional<Obstacle> limiting;                // the one whose limit was exceeded most
};

class SafetyLayer {
 public:
  // Throws bi::InputError (naming the field) when the configuration is unusable.
  SafetyLayer(const perception::PerceptionConfig& perception, const SafetyConfig& config);

  // The command that may leave for the autopilot. `ground_below_ok`: taking off or landing
  // (returns, and map obstacles, below the drone's level plane are the ground it is meant to
  // approach). `map`:
  // the nearest solids of the bridge model from the localized pose, if any. Never throws.
  msg::VelocityCommand apply(const msg::VelocityCommand& command, const msg::SensorFrame& frame,
                             bool ground_below_ok, const std::vector<MapObstacle>& map = {});

  // The braking margin the clearance rule plans with (m/s²): brake_fraction of g·tan of the
  // tilt the vehicle may use (its tilt limit, or the tilt at which its thrust still holds
  // altitude).
  double brakeAccelMps2() const { return brake_accel_mps2_; }
  // How long a command is held before the next one can change it (s).
  double holdS() const { return config_.control_period_s; }
  // How far the vehicle's present velocity carries it once a new command stops it, per m/s
  // (s): the attitude's lag, then the velocity loop's time constant (a first-order response
  // covers v / gain after the command changes).
  double responseS() const { return response_s_; }
  // The largest closing speed that may be commanded at `distance_m` from an obstacle when the
  // vehicle closes on it at `closing_now_mps` (m/s): held for the period, then stopped,
  //   v·T_hold + v²/(2a) + max(0, closing_now)·T_response ≤ d − min_clearance_m,
  // where v²/(2a) is a margin the linear velocity loop does not need (0 when nothing is left).
  double allowedClosingSpeed(double distance_m, double closing_now_mps) const;

  struct Envelope {
    double horizontal_mps, climb_mps, sink_mps, yaw_rate_rad_s;
  };
  const Envelope& envelope() const { return envelope_; }

  int interventions() const { return interventions_; }
  const std::vector<SafetyEvent>& events() const { return events_; }
  const SafetyStep& last() const { return last_; }
  const SafetyConfig& config() const { return config_; }

 private:
  struct Candidate {
    geometry::Vec3 point;
    double range_m;
    ObstacleSource source;
  };
  struct Episode {
    bool active = false;
    double began_s = 0.0;
    double last_s = 0.0;
    double largest_mps = 0.0;
  };

  // Rule 3; also keeps when each scan was last fresh.
  bool stale(const msg::SensorFrame& frame, double t);
  // `level_z`: levelUp() of the IMU taking off and landing (ground below filtered), else NaN.
  void gatherCandidates(const msg::SensorFrame& frame, double t, const geometry::Vec3& level_z);
  void gather(const perception::ScanPoints& points, bool vertical, ObstacleSource source,
              const geometry::Vec3& level_z);
  void selectObstacles(const geometry::Vec3& moving);
  int support(const Candidate& candidate) const;
  void addMapObstacles(const std::vector<MapObstacle>& map, const geometry::Vec3& moving,
                       const geometry::Vec3& level_z);
  geometry::Vec3 clampEnvelope(const geometry::Vec3& v) const;
  // Removes the excess of the velocity towards each obstacle (tangential motion is kept).
  geometry::Vec3 projectClear(const geometry::Vec3& v) const;
  // Scales v down until no obstacle's limit is exceeded (keeps the envelope: both hold 0).
  geometry::Vec3 scaleClear(const geometry::Vec3& v) const;
  std::optional<Obstacle> mostExceeded(const geometry::Vec3& v) const;
  // Counts and logs the episodes' beginnings and ends for this step.
  void account(double t);
  std::string describe(SafetyRule rule) const;

  SafetyConfig config_;
  Envelope envelope_{};
  double brake_accel_mps2_ = 0.0;
  double response_s_ = 0.0;
  double fastest_mps_ = 0.0;  // the envelope's largest speed
  double reach_m_ = 0.0;      // this step: farther obstacles cannot bind
  perception::ScanConverter horizontal_;
  perception::ScanConverter vertical_;
  perception::ScanPoints horizontal_points_;
  perception::ScanPoints vertical_points_;
  perception::RegionOfInterest roi_;
  std::vector<Candidate> candidates_;
  std::vector<Obstacle> obstacles_;
  double last_fresh_s_ = perception::kNaN;  // either scan
  double horizontal_fresh_s_ = perception::kNaN;
  double vertical_fresh_s_ = perception::kNaN;
  geometry::Vec3 previous_output_ = geometry::Vec3::Zero();
  bool stale_now_ = false;
  bool non_finite_ = false;
  SafetyStep last_;
  std::array<Episode, kSafetyRules> episodes_{};
  int interventions_ = 0;
  std::vector<SafetyEvent> events_;
};

}  // namespace bi::autonomy
