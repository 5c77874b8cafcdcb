#include "mission/autonomy_setup.hpp"

#include "autonomy/safety_layer_config.hpp"
#include "autonomy/supervisor_config_yaml.hpp"
#include "control/control_config_yaml.hpp"
#include "geometry/types.hpp"

namespace bi::mission {
namespace {

using perception::SurfaceKind;
using yaml::MapReader;
using yaml::Range;

// The ground cue is a median of noisy returns: end CD this little above the foot node rather
// than below it.
constexpr double kFootCueMargin_m = 0.2;

void readExpectation(const MapReader& section, perception::SurfaceExpectation& e) {
  section.allowKeys({"min_extent_m", "max_extent_m", "min_standoff_m", "max_standoff_m",
                     "angle_tolerance_deg", "min_support"});
  e.min_extent_m = section.number("min_extent_m", e.min_extent_m, Range::nonNegative(1000.0));
  e.max_extent_m = section.number("max_extent_m", e.max_extent_m, Range::positive(1000.0));
  e.min_standoff_m =
      section.number("min_standoff_m", e.min_standoff_m, Range::nonNegative(100.0));
  e.max_standoff_m = section.number("max_standoff_m", e.max_standoff_m, Range::positive(100.0));
  if (section.has("angle_tolerance_deg")) {
    e.angle_tolerance_rad = geometry::degToRad(
        section.number("angle_tolerance_deg", Range::between(1.0, 45.0)));
  }
  e.min_support = static_cast<int>(section.integer("min_support", e.min_support, 2, 1000));
}

void readCues(const MapReader& section, perception::CueConfig& c) {
  section.allowKeys({"girder_min_length_m", "column_min_length_m", "surface_end_distance_m"});
  c.girder_min_length_m =
      section.number("girder_min_length_m", c.girder_min_length_m, Range::positive(1000.0));
  c.column_min_length_m =
      section.number("column_min_length_m", c.column_min_length_m, Range::positive(1000.0));
  c.surface_end_distance_m = section.number("surface_end_distance_m", c.surface_end_distance_m,
                                            Range::positive(100.0));
}

// Angles in degrees at this edge (`_deg`), SI inside; the ranges are checkHeadingFilterConfig's.
void readHeadingFilter(const MapReader& section, perception::HeadingFilterConfig& h) {
  section.allowKeys({"enabled", "range_sigma_m", "min_measurement_sigma_deg",
                     "process_noise_deg_per_sqrt_s", "gate_sigmas", "gate_floor_deg",
                     "max_rejections", "max_gap_s", "standoff_jump_m", "approach_speed_mps",
                     "max_scan_age_s"});
  h.enabled = section.boolean("enabled", h.enabled);
  h.range_sigma_m = section.number("range_sigma_m", h.range_sigma_m, Range::between(1e-4, 0.5));
  const auto degrees = [&](std::string_view key, double& radians, double max_deg) {
    if (section.has(key)) {
      radians = geometry::degToRad(section.number(key, Range::between(0.0, max_deg)));
    }
  };
  degrees("min_measurement_sigma_deg", h.min_measurement_sigma_rad, 1.0);
  degrees("process_noise_deg_per_sqrt_s", h.process_noise_rad_per_sqrt_s, 1.0);
  degrees("gate_floor_deg", h.gate_floor_rad, 10.0);
  h.gate_sigmas = section.number("gate_sigmas", h.gate_sigmas, Range::between(2.0, 10.0));
  h.max_rejections = static_cast<int>(section.integer("max_rejections", h.max_rejections, 2, 10));
  h.max_gap_s = section.number("max_gap_s", h.max_gap_s, Range::between(0.05, 10.0));
  h.standoff_jump_m =
      section.number("standoff_jump_m", h.standoff_jump_m, Range::between(0.05, 5.0));
  h.approach_speed_mps =
      section.number("approach_speed_mps", h.approach_speed_mps, Range::between(0.0, 10.0));
  h.max_scan_age_s = section.number("max_scan_age_s", h.max_scan_age_s, Range::between(0.0, 10.0));
}

// The safety layer brakes and bounds its speeds by the vehicle flown (the autonomy cannot read
// the simulator's settings: they are copied here) and holds each command one loop period.
void copyVehicleLimits(const MissionSettings& settings, autonomy::SafetyConfig& safety) {
  const sim::VehicleConfig& v = settings.simulator.vehicle;
  autonomy::VehicleLimits& limits = safety.vehicle;
  limits.max_speed_horizontal_mps = v.max_speed_horizontal_mps;
  limits.max_speed_up_mps = v.max_speed_up_mps;
  limits.max_speed_down_mps = v.max_speed_down_mps;
  limits.max_yaw_rate_rad_s = geometry::degToRad(v.max_yaw_rate_deg_s);
  limits.tilt_max_rad = geometry::degToRad(v.tilt_max_deg);
  limits.max_thrust_to_weight = v.max_thrust_to_weight;
  limits.horizontal_velocity_gain = v.horizontal_p;
  limits.attitude_time_constant_s = v.attitude_time_constant_s;
  safety.control_period_s = 1.0 / settings.loop.control_rate_hz;
}

}  // namespace

perception::PerceptionConfig readPerceptionSection(const MapReader* section,
                                                   const bridge::Model* model) {
  PerceptionTolerance tolerance;
  if (section != nullptr) {
    section->allowKeys({"extent_tolerance", "extent_tolerance_min_m", "girder", "column",
                        "bottom", "top", "cues", "heading_filter"});
    tolerance.fraction =
        section->number("extent_tolerance", tolerance.fraction, Range::nonNegative(1.0));
    tolerance.min_m =
        section->number("extent_tolerance_min_m", tolerance.min_m, Range::nonNegative(100.0));
  }
  perception::PerceptionConfig config =
      model != nullptr
          ? perceptionConfigFor(*model, perception::defaultPerceptionConfig(), tolerance)
          : perception::defaultPerceptionConfig();
  if (section == nullptr) return config;
  const std::pair<const char*, SurfaceKind> kinds[] = {{"girder", SurfaceKind::kGirder},
                                                       {"column", SurfaceKind::kColumn},
                                                       {"bottom", SurfaceKind::kBottom},
                                                       {"top", SurfaceKind::kTop}};
  for (const auto& [key, kind] : kinds) {
    if (const auto sub = section->optionalMap(key)) readExpectation(*sub, config.expectation(kind));
  }
  if (const auto cues = section->optionalMap("cues")) readCues(*cues, config.cues);
  if (const auto heading = section->optionalMap("heading_filter")) {
    readHeadingFilter(*heading, config.heading_filter);
  }
  if (const std::string problem = perception::checkConfig(config); !problem.empty()) {
    section->failHere(problem);
  }
  return config;
}

AutonomySetup autonomySetup(const MissionSettings& settings, const bridge::Model* model) {
  AutonomySetup setup;
  // A simulated mission ends on the ground, as a flight does (the camera records the way down).
  setup.supervisor.land_at_end = true;
  if (model != nullptr) {
    // CD ends where the plan put the column's foot node: the ground that far below.
    setup.supervisor.column_foot_height_m =
        model->inspection.column_foot_clearance_m + kFootCueMargin_m;
    // The side sweeps fly where the planner put their nodes.
    setup.supervisor.control.girder_below_top_m = model->inspection.sweep_below_top_m;
  }
  copyVehicleLimits(settings, setup.supervisor.safety);
  if (settings.text.empty()) {
    setup.perception = readPerceptionSection(nullptr, model);
    return setup;
  }
  const auto root = MapReader::root(yaml::parseText(settings.text, settings.path), settings.path);
  if (const auto section = root.optionalMap("control")) {
    control::readControlConfig(*section, setup.supervisor.control);
  }
  if (const auto section = root.optionalMap("supervisor")) {
    autonomy::readSupervisorConfig(*section, setup.supervisor);
  }
  if (const auto section = root.optionalMap("safety")) {
    autonomy::readSafetyConfig(*section, setup.supervisor.safety);
  }
  const auto section = root.optionalMap("perception");
  setup.perception = readPerceptionSection(section ? &*section : nullptr, model);
  return setup;
}

void checkAutonomySections(const MapReader& root) {
  AutonomySetup scratch;
  if (const auto section = root.optionalMap("control")) {
    control::readControlConfig(*section, scratch.supervisor.control);
  }
  if (const auto section = root.optionalMap("supervisor")) {
    autonomy::readSupervisorConfig(*section, scratch.supervisor);
  }
  if (const auto section = root.optionalMap("safety")) {
    autonomy::readSafetyConfig(*section, scratch.supervisor.safety);
  }
  if (const auto section = root.optionalMap("perception")) {
    readPerceptionSection(&*section, nullptr);
  }
}

}  // namespace bi::mission
