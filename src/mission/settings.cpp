#include "mission/settings.hpp"

#include "core/yaml_reader.hpp"
#ifdef BI_HAVE_SUPERVISOR
#include "mission/autonomy_setup.hpp"
#endif
#include "mission/sim_sections.hpp"
#include "planning/mission_planning.hpp"

namespace bi::mission {
namespace {

using yaml::MapReader;
using yaml::Range;

void readLoop(const MapReader& section, LoopConfig& loop) {
  section.allowKeys({"control_rate_hz", "log_rate_hz", "time_limit_factor",
                     "time_limit_margin_s", "max_sim_time_s", "progress_interval_s"});
  loop.control_rate_hz =
      section.number("control_rate_hz", loop.control_rate_hz, Range::between(0.5, 50.0));
  loop.log_rate_hz = section.number("log_rate_hz", loop.log_rate_hz, Range::between(0.1, 100.0));
  loop.time_limit_factor =
      section.number("time_limit_factor", loop.time_limit_factor, Range::between(1.0, 100.0));
  loop.time_limit_margin_s = section.number("time_limit_margin_s", loop.time_limit_margin_s,
                                            Range::nonNegative(1e5));
  loop.max_sim_time_s =
      section.number("max_sim_time_s", loop.max_sim_time_s, Range::positive(1e6));
  loop.progress_interval_s = section.number("progress_interval_s", loop.progress_interval_s,
                                            Range::nonNegative(1e5));
}

void requireRange(double value, double lo, double hi, const char* field,
                  const SourceLocation& where) {
  if (!(value >= lo && value <= hi)) {
    throw InputError(where, field,
                     std::string(field) + " = " + yaml::formatNumber(value) + " is outside [" +
                         yaml::formatNumber(lo) + ", " + yaml::formatNumber(hi) + "]");
  }
}

}  // namespace

void validate(const LoopConfig& loop, const SourceLocation& where) {
  requireRange(loop.control_rate_hz, 0.5, 50.0, "mission.control_rate_hz", where);
  requireRange(loop.log_rate_hz, 0.1, 100.0, "mission.log_rate_hz", where);
  requireRange(loop.time_limit_factor, 1.0, 100.0, "mission.time_limit_factor", where);
  requireRange(loop.time_limit_margin_s, 0.0, 1e5, "mission.time_limit_margin_s", where);
  requireRange(loop.max_sim_time_s, 1e-3, 1e6, "mission.max_sim_time_s", where);
  requireRange(loop.progress_interval_s, 0.0, 1e5, "mission.progress_interval_s", where);
}

MissionSettings parseMissionSettings(const std::string& yaml_text,
                                     const std::string& path_for_messages) {
  MissionSettings settings;
  settings.path = path_for_messages;
  settings.text = yaml_text;
  const auto root = MapReader::root(yaml::parseText(yaml_text, path_for_messages),
                                    path_for_messages);
  root.allowKeys({"mission", "vehicle", "lidars", "camera", "wind", "clutter", "sim",
                  "planning", "control", "supervisor", "safety", "perception", "faults", "as_built"});
  if (const auto section = root.optionalMap("mission")) readLoop(*section, settings.loop);
  auto& simulator = settings.simulator;
  if (const auto section = root.optionalMap("vehicle")) readVehicle(*section, simulator.vehicle);
  if (const auto lidars = root.optionalMap("lidars")) {
    lidars->allowKeys({"horizontal", "vertical"});
    if (const auto section = lidars->optionalMap("horizontal")) {
      readLidar(*section, simulator.horizontal);
    }
    if (const auto section = lidars->optionalMap("vertical")) {
      readLidar(*section, simulator.vertical);
    }
  }
  if (const auto section = root.optionalMap("camera")) readCamera(*section, simulator.camera);
  if (const auto section = root.optionalMap("wind")) readWind(*section, simulator.wind);
  if (const auto section = root.optionalMap("clutter")) readClutter(*section, settings.clutter);
  if (const auto section = root.optionalMap("sim")) readSim(*section, simulator.sim);
  if (const auto list = root.optionalSequence("faults", 0, 100)) readFaults(*list, simulator.faults);
  if (const auto section = root.optionalMap("as_built")) readAsBuilt(*section, settings.as_built);
#ifdef BI_HAVE_SUPERVISOR
  checkAutonomySections(root);
#else
  // Without the autonomy nothing reads these: refusing them beats ignoring a user's gains.
  for (const char* key : {"control", "supervisor", "perception"}) {
    if (const auto section = root.optionalMap(key); section && !section->keys().empty()) {
      root.fail(key, "is not read by this build (it has no autonomy); remove the section");
    }
  }
#endif
  // The planning section is checked now so that a typo there fails before anything flies.
  planning::PlannerOptions scratch;
  planning::applyMissionPlanningText(yaml_text, path_for_messages, scratch);
  return settings;
}

MissionSettings loadMissionSettings(const std::string& path) {
  return parseMissionSettings(yaml::readFileText(path), path);
}

}  // namespace bi::mission
