#include "report/csv.hpp"

#include <fmt/core.h>

#include <cmath>
#include <string>

namespace bi::report {
namespace {

std::string field(double value) {
  return std::isfinite(value) ? fmt::format("{:.6g}", value) : std::string();
}

// RFC 4180: quote when the text holds a comma, a quote or a line break.
std::string quoted(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

void writeTrajectoryCsv(std::ostream& out, const mission::MissionLog& log) {
  out << "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,roll_rad,pitch_rad,yaw_rad,wind_x_mps,"
         "wind_y_mps,wind_z_mps,holding,clearance_m,cmd_vx_mps,cmd_vy_mps,cmd_vz_mps,"
         "cmd_yaw_rate_rad_s,leg,phase,following,standoff_error_m,edge_error_m,"
         "standoff_measured_m,standoff_target_m,edge_error_measured_m,correction_x_mps,"
         "correction_y_mps,correction_z_mps,covered_pct,gimbal_pitch_rad,gimbal_yaw_rad,"
         "localized_x_m,localized_y_m,localized_z_m,localized_sigma_m\n";
  for (const auto& s : log.trajectory) {
    out << fmt::format(
        "{:.3f},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},"
        "{},{},{},{},{},{},{},{},{}\n",
        s.t_s, field(s.position.x()), field(s.position.y()), field(s.position.z()),
        field(s.velocity.x()), field(s.velocity.y()), field(s.velocity.z()), field(s.roll),
        field(s.pitch), field(s.yaw), field(s.wind.x()), field(s.wind.y()), field(s.wind.z()),
        s.holding ? 1 : 0, field(s.clearance_m), field(s.command.linear_body.x()),
        field(s.command.linear_body.y()), field(s.command.linear_body.z()),
        field(s.command.yaw_rate), s.leg, quoted(s.phase), s.following ? 1 : 0,
        field(s.standoff_error_m), field(s.edge_error_m), field(s.standoff_measured_m),
        field(s.standoff_target_m), field(s.edge_error_measured_m), field(s.correction_body.x()),
        field(s.correction_body.y()), field(s.correction_body.z()), field(s.covered_pct),
        field(s.gimbal_pitch_rad), field(s.gimbal_yaw_rad), field(s.localized_position.x()),
        field(s.localized_position.y()), field(s.localized_position.z()),
        field(s.localized_sigma_m));
  }
}

void writeEventsCsv(std::ostream& out, const mission::MissionLog& log) {
  out << "t_s,leg,state,decision,reason\n";
  for (const auto& e : log.events) {
    out << fmt::format("{:.3f},{},{},{},{}\n", e.t_s, e.leg, quoted(e.state),
                       quoted(e.decision), quoted(e.reason));
  }
}

}  // namespace bi::report
