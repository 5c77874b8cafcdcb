#pragma once
// What the mission loop flies with: anything that turns sensor frames into velocity commands.
// The real one is the autonomy's Supervisor (see supervisor_autopilot.hpp); tests plug in
// scripted ones. The interface carries only what a real drone's autonomy could report — its
// own belief about which leg it flies and why it switched — never ground truth.

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/messages.hpp"
#include "geometry/types.hpp"

namespace bi::mission {

// What the autonomy says it is doing, sampled after every control step.
struct AutopilotStatus {
  int leg = -1;            // index into plan.legs of the leg being flown; -1 before the first
  bool following = false;  // locked on the leg's surface (tracking errors are measured then)
  std::string phase;       // short name of the state ("follow", "transition", "hold", ...)
  // What the autonomy measured and commanded (NaN / zero where it has no fix): the report's
  // control plots put the correction velocities against these.
  double standoff_measured_m = std::numeric_limits<double>::quiet_NaN();
  double standoff_target_m = std::numeric_limits<double>::quiet_NaN();
  double edge_error_measured_m = std::numeric_limits<double>::quiet_NaN();
  geometry::Vec3 correction_body = geometry::Vec3::Zero();  // m/s, the PID axes' output
  geometry::Vec3 nominal_body = geometry::Vec3::Zero();     // m/s, the routine's drive
  // Where the autonomy believes it is against the bridge's map (NaN without localization):
  // logged beside truth for the report's localization error, never fed back.
  geometry::Vec3 localized_position =
      geometry::Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  double localized_sigma_m = std::numeric_limits<double>::quiet_NaN();
};

// One decision, with its reason: acquisitions, switches, failsafes ("hold", "back_away",
// "reacquire", "abort", ...).
struct AutopilotEvent {
  double t_s = 0.0;
  int leg = -1;        // the leg current after the decision
  std::string state;   // the state entered (or kept)
  std::string decision;
  std::string reason;  // why, in words with the numbers
};

// A change of routine: the report's switch points.
struct SwitchRecord {
  double t_s = 0.0;
  std::string from;  // "GL J" (routine and surface), "hop", "launch"
  std::string to;    // "CD I", "hop", "end"
  std::string cue;   // the cue that triggered it
};

class Autopilot {
 public:
  virtual ~Autopilot() = default;
  // One control step on the latest sensing; the command is held until the next step.
  virtual msg::VelocityCommand step(const msg::SensorFrame& frame) = 0;
  // Where the inspection camera should point after that step; none: leave the gimbal alone.
  virtual std::optional<msg::GimbalCommand> gimbal() const { return std::nullopt; }
  virtual AutopilotStatus status() const = 0;
  virtual bool finished() const = 0;  // every leg flown
  virtual bool aborted() const = 0;   // gave up safely (the mission failed)
  // Every decision so far, oldest first.
  virtual const std::vector<AutopilotEvent>& events() const = 0;
  virtual const std::vector<SwitchRecord>& switches() const = 0;
  // Episodes in which a safety layer between the decision and the vehicle changed a command
  // (0 for an autopilot without one).
  virtual int safetyInterventions() const { return 0; }
};

}  // namespace bi::mission
