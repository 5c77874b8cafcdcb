#pragma once
// The mission settings file (docs/missions.md lists every field with unit, default and range):
//
//   mission:    the closed loop itself (control rate, logging, watchdog, progress)
//   vehicle:    sim::VehicleConfig   (preset: s900 | iris, then any field overrides)
//   lidars:     {horizontal: sim::LidarConfig, vertical: sim::LidarConfig}
//   camera:     sim::CameraConfig
//   wind:       sim::WindConfig (with gusts: [...])
//   clutter:    sim::ClutterConfig (trees, structures, random trees)
//   sim:        sim::SimConfig (physics rate, seed)
//   planning:   read by planning::applyMissionPlanning (docs/planning.md)
//   control, supervisor, perception: read by the autonomy's own loaders (docs/autonomy.md)
//
// Every problem is a bi::InputError at the offending line and column.

#include <string>

#include "sim/as_built.hpp"
#include "sim/config.hpp"

namespace bi::mission {

struct LoopConfig {
  double control_rate_hz = 2.0;       // supervisor steps per second: the paper's LiDAR rate
  double log_rate_hz = 5.0;           // trajectory.csv samples per second of sim time
  double time_limit_factor = 2.0;     // watchdog: stop at factor · plan duration + margin
  double time_limit_margin_s = 300.0;
  double max_sim_time_s = 36000.0;    // and never later than this
  double progress_interval_s = 60.0;  // sim seconds between progress lines (0: none)
};

struct MissionSettings {
  LoopConfig loop;
  sim::SimulatorConfig simulator;
  sim::ClutterConfig clutter;
  sim::AsBuiltConfig as_built;  // the `as_built` section: the world as built (none: as described)
  // The file itself, for the sections other modules read (planning, control, supervisor,
  // perception). Empty when the defaults are used.
  std::string path;
  std::string text;
};

void validate(const LoopConfig& loop, const SourceLocation& where = {});

// Reads and checks a mission file; throws bi::InputError ("FILE:LINE:COL: field ...").
MissionSettings loadMissionSettings(const std::string& path);
MissionSettings parseMissionSettings(const std::string& yaml_text,
                                     const std::string& path_for_messages);

}  // namespace bi::mission
