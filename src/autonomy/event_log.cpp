#include "autonomy/event_log.hpp"

#include <cmath>
#include <cstdio>

namespace bi::autonomy {
namespace {

std::string number(double value) {
  if (!std::isfinite(value)) return "";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", value);
  return buffer;
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  out += '"';
  return out;
}

const char* flag(bool value) { return value ? "1" : "0"; }

}  // namespace

std::string eventsCsvHeader() {
  return "t_s,state,leg,decision,reason,fix_valid,standoff_m,min_range_m,horizontal_points,"
         "vertical_points,horizontal_longest_m,girder_in_horizontal,column_below,column_below_m,"
         "ground_below_m,surface_end_left,surface_end_right,surface_end_top,surface_end_bottom";
}

std::string eventCsvRow(const SupervisorEvent& e) {
  const CueSnapshot& c = e.cues;
  std::string row;
  row.append(number(e.t_s)).append(",").append(toString(e.state)).append(",");
  row.append(std::to_string(e.leg)).append(",").append(e.decision).append(",");
  row.append(quoted(e.reason)).append(",").append(flag(c.fix_valid)).append(",");
  row.append(number(c.standoff_m)).append(",").append(number(c.min_range_m)).append(",");
  row.append(std::to_string(c.horizontal_points)).append(",");
  row.append(std::to_string(c.vertical_points)).append(",");
  row.append(number(c.horizontal_longest_m)).append(",").append(flag(c.girder_in_horizontal));
  row.append(",").append(flag(c.column_below)).append(",").append(number(c.column_below_m));
  row.append(",").append(number(c.ground_below_m)).append(",").append(flag(c.surface_end_left));
  row.append(",").append(flag(c.surface_end_right)).append(",").append(flag(c.surface_end_top));
  row.append(",").append(flag(c.surface_end_bottom));
  return row;
}

void writeEventsCsv(std::ostream& out, const std::vector<SupervisorEvent>& events) {
  out << eventsCsvHeader() << '\n';
  for (const SupervisorEvent& e : events) out << eventCsvRow(e) << '\n';
}

}  // namespace bi::autonomy
