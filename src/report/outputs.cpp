#include "report/outputs.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/input_error.hpp"
#include "report/as_built_report.hpp"
#include "report/csv.hpp"
#include "report/mission_json.hpp"

namespace bi::report {
namespace {

// Written to a temporary name first, so a reader never sees half a file.
void writeFile(const std::string& path, const std::string& content) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) throw InputError({path, 0, 0}, "--out", "cannot write this file");
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) throw InputError({path, 0, 0}, "--out", "cannot write this file: " + error.message());
}

}  // namespace

OutputPaths writeMissionOutputs(const std::string& directory, const ReportInputs& inputs) {
  if (inputs.run == nullptr) throw std::invalid_argument("writeMissionOutputs: no run");
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error || !std::filesystem::is_directory(directory)) {
    throw InputError({directory, 0, 0}, "--out",
                     "cannot create the output directory" +
                         (error ? ": " + error.message() : std::string()));
  }
  const std::filesystem::path dir(directory);
  OutputPaths paths{(dir / "mission.json").string(), (dir / "trajectory.csv").string(),
                    (dir / "events.csv").string(), (dir / "report.html").string(), std::string()};
  writeFile(paths.mission_json, missionJson(inputs.run->result).dump(2) + "\n");
  std::ostringstream trajectory;
  writeTrajectoryCsv(trajectory, inputs.run->log);
  writeFile(paths.trajectory_csv, trajectory.str());
  std::ostringstream events;
  writeEventsCsv(events, inputs.run->log);
  writeFile(paths.events_csv, events.str());
  writeFile(paths.report_html, reportHtml(inputs));
  if (inputs.as_built != nullptr) {
    paths.as_built_json = (dir / "as-built.json").string();
    writeFile(paths.as_built_json, asBuiltJson(*inputs.as_built).dump(2) + "\n");
  }
  return paths;
}

}  // namespace bi::report
