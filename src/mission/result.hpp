#pragma once
// What a flown mission produced: the summary figures of mission.json and the logs behind
// trajectory.csv and events.csv (docs/missions.md describes every field).

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "core/messages.hpp"
#include "geometry/types.hpp"
#include "mission/autopilot.hpp"
#include "sim/camera.hpp"

namespace bi::mission {

inline constexpr double kNotReached = std::numeric_limits<double>::quiet_NaN();

enum class Outcome {
  Completed,  // the autopilot flew every leg
  Aborted,    // the autopilot gave up (safely)
  Collision,  // the vehicle touched the structure
  GroundCollision,  // the vehicle hit the terrain (a crash, not a touchdown: sim/simulator.hpp)
  Timeout,    // the watchdog's sim-time limit passed first
};
std::string_view toString(Outcome outcome);

// One sample of trajectory.csv: truth and the command in force at time t.
struct TrajectorySample {
  double t_s = 0.0;
  geometry::Vec3 position = geometry::Vec3::Zero();  // world, m
  geometry::Vec3 velocity = geometry::Vec3::Zero();  // world, m/s
  double roll = 0.0, pitch = 0.0, yaw = 0.0;         // rad
  geometry::Vec3 wind = geometry::Vec3::Zero();      // world, m/s
  bool holding = false;                              // PX4 hold (no fresh setpoint)
  double clearance_m = 0.0;                          // to the nearest structure
  msg::VelocityCommand command;                      // body frame
  int leg = -1;                                      // the autopilot's current leg
  bool following = false;
  double standoff_error_m = kNotReached;  // NaN off an inspect or transit leg's sweep
  double edge_error_m = kNotReached;
  double covered_pct = 0.0;  // all surfaces' cells covered so far
  double gimbal_pitch_rad = 0.0;  // where the camera pointed (sim::GimbalState)
  double gimbal_yaw_rad = 0.0;
  // The autopilot's own view (AutopilotStatus), NaN where it has none.
  std::string phase;
  double standoff_measured_m = kNotReached;
  double standoff_target_m = kNotReached;
  double edge_error_measured_m = kNotReached;
  geometry::Vec3 correction_body = geometry::Vec3::Zero();
  geometry::Vec3 localized_position = geometry::Vec3::Constant(kNotReached);  // the autonomy's
  double localized_sigma_m = kNotReached;  // its 1σ in the least-constrained direction
};

struct LegResult {
  std::string kind;     // inspect | transit | hop
  std::string surface;  // empty for a hop to the landing point
  std::string routine;  // empty for a hop
  double start_s = kNotReached;  // when the autopilot began it; NaN if never
  double end_s = kNotReached;
  double coverage_pct = kNotReached;  // the surface's coverage when the leg ended
};

// A fault the simulator injected (sim/faults.hpp): what, when, and what should happen.
struct FaultRecord {
  std::string kind;         // lidar_blackout, lidar_dead, velocity_bias, gyro_bias, gust, command_loss
  std::string description;  // the spec in its own words ("lidar_blackout lidar=both ...")
  std::string expected;     // the documented expected behaviour
  double start_s = kNotReached;
  double end_s = kNotReached;  // NaN: lasts to the end
  bool reached = false;        // the flight lasted until start_s
};

struct MissionResult {
  bool completed = false;
  Outcome outcome = Outcome::Timeout;
  bool in_planned_order = true;  // the legs began in the plan's order, none skipped
  std::vector<LegResult> legs;
  std::vector<sim::SurfaceCoverage> surfaces;  // final coverage of every surface
  double coverage_min_pct = 0.0;
  double coverage_mean_pct = 0.0;
  double min_clearance_m = std::numeric_limits<double>::infinity();
  double standoff_rms_m = kNotReached;  // inspect legs, while following
  double edge_rms_m = kNotReached;      // girder inspect legs, while following: altitude
  double column_edge_rms_m = kNotReached;  // column inspect legs, while following
  std::size_t tracking_samples = 0;
  std::vector<FaultRecord> faults;  // injected, in the order given
  double as_built_error_m = 0.0;    // sigma of the as-built world's positional error (0: as described)
  std::vector<SwitchRecord> switches;
  double sim_time_s = 0.0;
  double time_limit_s = 0.0;
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;  // sim time / wall time
  std::uint64_t seed = 0;
  double wind_mean_mps = 0.0;
  // Episodes in which the autonomy's safety layer changed a command (Autopilot::
  // safetyInterventions: each counted once, from the step it began).
  int safety_interventions = 0;
  // The localized position against truth (trajectory samples where the autonomy had one),
  // and where each hop really ended against its planned end (localization_figures.hpp).
  double localization_rms_m = kNotReached;
  double localization_max_m = kNotReached;
  std::vector<double> hop_arrival_errors_m;
  double hop_arrival_median_m = kNotReached;
  double hop_arrival_p90_m = kNotReached;
};

struct MissionLog {
  std::vector<TrajectorySample> trajectory;
  std::vector<AutopilotEvent> events;
};

struct MissionRun {
  MissionResult result;
  MissionLog log;
};

}  // namespace bi::mission
