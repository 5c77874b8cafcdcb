// g++ 12 -Wrestrict false positive in core/input_error.hpp's inline formatter (see
// throw_input_error.hpp); the YAML reader's header pulls it in here.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include "planning/mission_planning.hpp"

#include "core/yaml_reader.hpp"

namespace bi::planning {
namespace {

geometry::Vec3 readPoint(const yaml::MapReader& map) {
  map.allowKeys({"x_m", "y_m", "z_m"});
  const auto coordinate = yaml::Range::magnitude(50000.0);
  return {map.number("x_m", coordinate), map.number("y_m", coordinate),
          map.number("z_m", coordinate)};
}

void apply(const YAML::Node& root_node, const std::string& path, PlannerOptions& options) {
  const auto root = yaml::MapReader::root(root_node, path);
  const auto section = root.optionalMap("planning");
  if (!section) return;
  section->allowKeys({"nominal_speed_mps", "lidar_range_m", "min_sample_step_m", "max_hop_m",
                      "long_hop_m", "hop_clearance_m", "support_clearance_m", "sweep_clearance_m", "solver", "time_limit_s",
                      "seed", "transits", "launch", "landing"});
  options.nominal_speed_mps = section->number("nominal_speed_mps", options.nominal_speed_mps,
                                              yaml::Range::positive(20.0));
  options.reference.lidar_range_m = section->number(
      "lidar_range_m", options.reference.lidar_range_m, yaml::Range::positive(1000.0));
  options.reference.min_sample_step_m = section->number(
      "min_sample_step_m", options.reference.min_sample_step_m, yaml::Range::positive(100.0));
  options.reference.max_hop_m = section->number("max_hop_m", options.reference.max_hop_m,
                                                yaml::Range::nonNegative(100000.0));
  options.reference.long_hop_m = section->number("long_hop_m", options.reference.long_hop_m,
                                                 yaml::Range::nonNegative(100000.0));
  options.reference.hop_clearance_m =
      section->number("hop_clearance_m", options.reference.hop_clearance_m,
                      yaml::Range::nonNegative(100.0));
  options.reference.support_clearance_m =
      section->number("support_clearance_m", options.reference.support_clearance_m,
                      yaml::Range::nonNegative(100.0));
  options.sweeps.clearance_m = section->number("sweep_clearance_m", options.sweeps.clearance_m,
                                               yaml::Range::nonNegative(100.0));
  if (section->has("solver")) {
    options.solver = *gtsp::parseSolver(section->choice("solver", {"auto", "exact", "lns"}));
  }
  options.time_limit_s =
      section->number("time_limit_s", options.time_limit_s, yaml::Range::nonNegative(3600.0));
  options.seed = static_cast<std::uint64_t>(
      section->integer("seed", static_cast<long long>(options.seed), 0, 1LL << 62));
  options.transits = section->boolean("transits", options.transits);
  if (const auto launch = section->optionalMap("launch")) options.launch = readPoint(*launch);
  if (const auto landing = section->optionalMap("landing")) options.landing = readPoint(*landing);
}

}  // namespace

void applyMissionPlanning(const std::string& mission_path, PlannerOptions& options) {
  apply(yaml::loadFile(mission_path), mission_path, options);
}

void applyMissionPlanningText(const std::string& yaml_text, const std::string& path_for_messages,
                              PlannerOptions& options) {
  apply(yaml::parseText(yaml_text, path_for_messages), path_for_messages, options);
}

}  // namespace bi::planning
