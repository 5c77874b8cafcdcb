#pragma once
// What the supervisor reports: its state, one status record per step (for the trajectory log
// and the control plots), decisions with reasons (events.csv) and routine switches.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "bridge/surfaces.hpp"
#include "core/messages.hpp"
#include "geometry/types.hpp"
#include "perception/types.hpp"

namespace bi::autonomy {

enum class State : std::uint8_t {
  kAcquire,        // the leg's surface: converge on standoff and edge, no nominal motion
  kFollow,         // the routine's law with nominal motion until the end cue
  kPassColumn,     // girder → column: on along the girder to the column's centre line
  kDescend,        // girder → column: down until the horizontal scan fixes the column
  kHop,            // a straight flight by dead reckoning, structure kept in view
  kLost,           // reference lost: hold, re-acquire, abort after lost_timeout_s
  kStale,          // no fresh scan: hold (zero velocity) until scans come back
  kBackAway,       // too close: move away from the nearest returns first
  kLand,           // every leg flown: straight down until the ground is just below
  kFinished,
  kAborted,
};
std::string_view toString(State state);

// The cue values behind a decision (NaN where not measured).
struct CueSnapshot {
  int horizontal_points = 0;
  int vertical_points = 0;
  double horizontal_longest_m = perception::kNaN;
  bool girder_in_horizontal = false;
  bool column_below = false;
  double column_below_m = perception::kNaN;
  double ground_below_m = perception::kNaN;
  bool surface_end_left = false;
  bool surface_end_right = false;
  bool surface_end_top = false;
  bool surface_end_bottom = false;
  double min_range_m = perception::kNaN;  // nearest return of either scan
  bool fix_valid = false;
  double standoff_m = perception::kNaN;
};

struct SupervisorEvent {
  double t_s = 0.0;
  State state = State::kAcquire;  // the state entered (or kept) by the decision
  int leg = 0;                    // index into Plan::legs
  std::string decision;           // short verb: "acquire", "follow", "switch", "hold", ...
  std::string reason;             // why, in words with the numbers
  CueSnapshot cues;
};

struct RoutineSwitch {
  double t_s = 0.0;
  std::string from;  // "GL J" (routine and surface), "hop", "launch"
  std::string to;    // "CD I", "hop", "end"
  std::string cue;   // the cue that triggered it ("column_below", "ground_near", ...)
};

// One step, for the trajectory log and the report's control plots.
struct SupervisorStatus {
  double t_s = 0.0;
  State state = State::kAcquire;
  int leg = 0;
  std::optional<bridge::Routine> routine;
  perception::SurfaceKind surface = perception::SurfaceKind::kGirder;
  bool fix_valid = false;
  double standoff_m = perception::kNaN;
  double standoff_target_m = perception::kNaN;
  double standoff_error_m = perception::kNaN;
  bool edge_valid = false;
  double edge_error_m = perception::kNaN;
  double heading_error_rad = perception::kNaN;
  geometry::Vec3 correction_body = geometry::Vec3::Zero();
  double yaw_correction = 0.0;
  geometry::Vec3 nominal_body = geometry::Vec3::Zero();
  double progress_m = 0.0;       // dead-reckoned along the current leg
  double min_range_m = perception::kNaN;
  // The pose against the map (NaN without one): what the hops fly on while healthy.
  geometry::Vec3 localized_position = geometry::Vec3::Constant(perception::kNaN);
  double localized_yaw = perception::kNaN;
  double localized_sigma_m = perception::kNaN;  // 1σ of the least-constrained direction
  bool localized_healthy = false;
  msg::VelocityCommand command;
};

}  // namespace bi::autonomy
