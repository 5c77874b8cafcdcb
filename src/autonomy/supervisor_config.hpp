#pragma once
// The supervisor's thresholds and timeouts (docs/control.md lists each with unit, default and
// allowed range). All SI.

#include <optional>
#include <string>

#include "autonomy/line_odometry.hpp"
#include "autonomy/safety_layer_config.hpp"
#include "autonomy/web_aim.hpp"
#include "control/control_config.hpp"
#include "geometry/types.hpp"
#include "localization/localizer.hpp"

namespace bi::autonomy {

// What the coarse progress estimate integrates. Neither is a position reference: both drift.
enum class DeadReckoning { kOwnCommands, kVelocityEstimate };

struct SupervisorConfig {
  control::ControlConfig control = control::defaultControlConfig();

  // Failsafes.
  double scan_timeout_s = 1.0;       // no fresh scan for this long → hold (PX4's setpoint timeout)
  double lost_timeout_s = 10.0;      // reference lost this long → abort the leg (and the mission)
  double acquire_timeout_s = 40.0;   // a leg's surface not acquired within this → abort
  // A soffit or deck sweep whose slab is not in view (a blind hop ended past the deck's end)
  // creeps along its sweep at half the nominal speed, at most this far, looking for it.
  double slab_search_m = 6.0;
  // A girder or column sweep whose face is not in view when it starts (a long blind hop drifted
  // out of the face's region of interest) creeps towards where the face should be, at half the
  // nominal speed, at most this far. Not once the leg has followed its face: a face lost then
  // is ambiguous or gone, and nearer is not safer.
  double face_search_m = 8.0;
  // ...but not while structure is straight below nearer than this (the vertical scan's
  // deck_below cue): the drone is then over the deck's edge or a seat, not beside a face, and
  // creeping on would fly it over the structure. VTTI: a hop that ended 3.5 m high beside the
  // deck crept 9 m in over the deck looking for the web below it.
  double face_search_floor_m = 6.0;
  double min_clearance_m = 2.5;      // any return closer → back away first
  double clearance_margin_m = 0.5;   // back away until every return is beyond min + margin
  // Without a surface fix (hops, descents, landing) returns nearer than this push the drone
  // away at standoff.kp per metre inside (at most back_away_speed_mps): wind cannot carry it in.
  double soft_clearance_m = 3.5;
  int min_close_returns = 3;         // returns needed under the minimum (one speck is noise)
  // The structure closing in faster than closing_speed_floor_mps (the nearest return's range
  // rate between scans, faster than the supervisor's own sweeps) widens the back-away band by
  // closing speed × reaction_time_s: a gust is stopped before it carries the drone inside.
  double reaction_time_s = 1.5;
  double closing_speed_floor_mps = 1.0;
  double back_away_speed_mps = 0.5;
  double back_away_coherence = 0.3;  // |mean direction| of the close returns below this → hold

  // Acquisition: the law without nominal motion until both errors are small for a while.
  double acquire_standoff_tolerance_m = 0.3;
  double acquire_edge_tolerance_m = 0.3;
  int settle_steps = 3;
  int reacquire_steps = 2;           // valid fixes in a row before a lost reference counts again

  // Ending a leg.
  int cue_confirm_steps = 2;          // a cue must hold this many steps in a row
  double min_progress_fraction = 0.5; // of the leg's planned length before its end cue counts
  double overrun_fraction = 1.3;      // past this fraction with no cue: end by dead reckoning
  double column_pass_m = 1.0;         // from the column_below cue on to the column's centre line
  double column_foot_height_m = 3.0;  // CD ends with the ground below closer than this
  double descend_speed_mps = 0.5;     // girder → column: descend until the column is fixed
  double descend_timeout_s = 20.0;
  double descend_past_m = 1.5;        // on down once the column is fixed, before acquiring it
  // A descent that sees a column's face off to one side in the horizontal scan, below the web,
  // but gets no fix creeps sideways towards its middle at half the nominal speed, at most this
  // far (its time does not count towards descend_timeout_s).
  double column_search_m = 4.0;
  double obstacle_ahead_m = 4.0;      // B*/T*: structure this close along the motion axis

  // Hops.
  double hop_speed_mps = 0.5;
  // A hop dead-reckons its whole displacement, not only its progress along the way: whatever
  // pushed the drone off the planned line (the soft repulsion near a pier's corner, a back-away)
  // is flown back at this gain per metre off the line (at most hop_speed_mps), once no
  // structure is within soft_clearance_m. 0: the line's offset is not corrected.
  double hop_track_gain = 0.3;        // (m/s)/m
  int hop_min_returns = 5;            // returns in either scan: the structure still in view
  DeadReckoning dead_reckoning = DeadReckoning::kVelocityEstimate;

  // Within this of the ground (the vertical scan's height, or climbed off the launch point)
  // on a take-off or landing, no return counts as too close: it is all ground and gear.
  double ground_ignore_height_m = 1.0;

  // Landing after the last leg (off: finished as soon as the last leg is flown, hovering). The
  // camera keeps recording on the way down: the last column's foot gets imaged too.
  bool land_at_end = false;
  double land_speed_mps = 0.5;
  double land_height_m = 0.6;     // landed with the ground (vertical scan, straight below) nearer
  // With the ground this near the descent slows to 0.3 × land_speed_mps: at 2 Hz a full-speed
  // step is a quarter metre, and the cue needs cue_confirm_steps scans, so at full speed the
  // drone reaches the ground before the cue is confirmed. Not below land_height_m.
  double land_slow_height_m = 2.0;
  double land_timeout_s = 120.0;  // no ground within this: stop and hover (finished)

  // The drone's yaw in the world frame at the first step (operators know which way it faces
  // at launch: towards +y on the right face). Only hops use it; it is then carried by the IMU's
  // yaw rate and re-anchored on girder and column faces.
  double initial_yaw_rad = 0.5 * geometry::kPi;
  // Per control step while following a girder or column face, this fraction of the gap between
  // the yaw estimate and the face's LiDAR-measured heading is closed (0: gyro only; 1: trust
  // each scan). A girder sweep's end also sets it outright.
  double yaw_anchor_gain = 0.2;
  double max_dt_s = 1.0;              // a longer gap between frames is a stale stream

  // A hop's position from the structure in view (line_odometry.hpp) where the scans see any;
  // off: the velocity estimate alone.
  LineOdometryConfig odometry;

  // The pose against the bridge's map (localization/localizer.hpp), when the mission gives the
  // supervisor a map: estimated at every step and reported (SupervisorStatus). With
  // fly_on_localization, hops fly their planned path on the localized position and heading
  // while every direction of it is known within localization.healthy_sigma_m (by dead
  // reckoning corrected by the odometry otherwise), and the safety layer also keeps clear of
  // the map's solids near the localized pose. Off by default: along a long web the estimate
  // can drift beyond its own covariance (docs/localization.md), and a hop flown on a confident
  // wrong position is worse than one flown by dead reckoning.
  localization::LocalizationConfig localization;
  bool fly_on_localization = false;

  // Where the inspection camera looks on a girder's web (its field of view, and the two
  // alternating aims of a web deeper than the frame).
  WebAimConfig web_aim;

  // The safety layer every command passes through on its way out (safety_layer.hpp); checked
  // by its own validate() and read from the mission file's `safety:` section.
  SafetyConfig safety;
};

SupervisorConfig defaultSupervisorConfig();

// Empty when usable, else what is wrong (one sentence naming the field).
std::optional<std::string> validate(const SupervisorConfig& config);

}  // namespace bi::autonomy
