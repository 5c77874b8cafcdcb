#include "report/mission_json.hpp"

#include <cmath>

namespace bi::report {
namespace {

nlohmann::json number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json text(const std::string& value) {
  return value.empty() ? nlohmann::json(nullptr) : nlohmann::json(value);
}

}  // namespace

nlohmann::json missionJson(const mission::MissionResult& r) {
  nlohmann::json legs = nlohmann::json::array();
  for (const auto& leg : r.legs) {
    legs.push_back({{"kind", leg.kind},
                    {"surface", text(leg.surface)},
                    {"routine", text(leg.routine)},
                    {"start_s", number(leg.start_s)},
                    {"end_s", number(leg.end_s)},
                    {"coverage_pct", number(leg.coverage_pct)}});
  }
  nlohmann::json surfaces = nlohmann::json::array();
  for (const auto& s : r.surfaces) {
    surfaces.push_back({{"id", s.id},
                        {"cells", s.cells},
                        {"covered", s.covered},
                        {"coverage_pct", number(s.coverage_pct)}});
  }
  nlohmann::json faults = nlohmann::json::array();
  for (const auto& f : r.faults) {
    faults.push_back({{"kind", f.kind},
                      {"spec", f.description},
                      {"expected", f.expected},
                      {"start_s", number(f.start_s)},
                      {"end_s", number(f.end_s)},
                      {"reached", f.reached}});
  }
  nlohmann::json switches = nlohmann::json::array();
  for (const auto& s : r.switches) {
    switches.push_back({{"t_s", number(s.t_s)}, {"from", s.from}, {"to", s.to}, {"cue", s.cue}});
  }
  nlohmann::json hop_arrivals = nlohmann::json::array();
  for (double e : r.hop_arrival_errors_m) hop_arrivals.push_back(number(e));
  return {{"completed", r.completed},
          {"outcome", std::string(mission::toString(r.outcome))},
          {"in_planned_order", r.in_planned_order},
          {"legs", legs},
          {"surfaces", surfaces},
          {"coverage_min_pct", number(r.coverage_min_pct)},
          {"coverage_mean_pct", number(r.coverage_mean_pct)},
          {"min_clearance_m", number(r.min_clearance_m)},
          {"standoff_rms_m", number(r.standoff_rms_m)},
          {"edge_rms_m", number(r.edge_rms_m)},
          {"column_edge_rms_m", number(r.column_edge_rms_m)},
          {"tracking_samples", r.tracking_samples},
          {"faults", faults},
          {"as_built_error_m", number(r.as_built_error_m)},
          {"switches", switches},
          {"sim_time_s", number(r.sim_time_s)},
          {"time_limit_s", number(r.time_limit_s)},
          {"wall_time_s", number(r.wall_time_s)},
          {"real_time_factor", number(r.real_time_factor)},
          {"seed", r.seed},
          {"wind_mean_mps", number(r.wind_mean_mps)},
          {"safety_interventions", r.safety_interventions},
          {"localization_rms_m", number(r.localization_rms_m)},
          {"localization_max_m", number(r.localization_max_m)},
          {"hop_arrival_median_m", number(r.hop_arrival_median_m)},
          {"hop_arrival_p90_m", number(r.hop_arrival_p90_m)},
          {"hop_arrival_errors_m", hop_arrivals}};
}

}  // namespace bi::report
