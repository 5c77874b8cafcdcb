#pragma once
// Writes a mission's four outputs into a directory (created if missing): mission.json,
// trajectory.csv, events.csv and report.html. Throws bi::InputError when the directory or a
// file cannot be written.

#include <string>

#include "report/html_report.hpp"

namespace bi::report {

struct OutputPaths {
  std::string mission_json;
  std::string trajectory_csv;
  std::string events_csv;
  std::string report_html;
  std::string as_built_json;  // empty when the world was the description
};

OutputPaths writeMissionOutputs(const std::string& directory, const ReportInputs& inputs);

}  // namespace bi::report
