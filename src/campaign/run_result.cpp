#include "campaign/run_result.hpp"

#include <fmt/core.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace bi::campaign {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string trim(std::string text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  std::size_t start = 0;
  while (start < text.size() && std::isspace(static_cast<unsigned char>(text[start]))) ++start;
  return text.substr(start);
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    line = trim(line);
    if (!line.empty()) out.push_back(line);
  }
  return out;
}

// The line of a child's stderr that says what went wrong: its first "error: ..." line (the CLI's
// one-line errors, without the prefix), else the first line a sanitizer or the runtime marks as
// an error, else its last line.
std::string errorLine(const std::string& stderr_text) {
  const auto all = lines(stderr_text);
  for (const auto& line : all) {
    if (line.rfind("error: ", 0) == 0) return line.substr(7);
  }
  for (const auto& line : all) {
    if (line.find("ERROR") != std::string::npos || line.find("terminate") != std::string::npos) {
      return line;
    }
  }
  return all.empty() ? std::string() : all.back();
}

double number(const nlohmann::json& object, const char* key) {
  const auto found = object.find(key);
  return found != object.end() && found->is_number() ? found->get<double>() : kUnknown;
}

// One CSV record split into fields (RFC 4180 quoting, as report/csv.cpp writes it).
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

// The supervisor's last "abort" decision in events.csv (t_s,leg,state,decision,reason).
std::string abortReason(const std::string& events_csv) {
  std::string reason;
  std::istringstream in(events_csv);
  for (std::string line; std::getline(in, line);) {
    const auto fields = csvFields(line);
    if (fields.size() >= 5 && fields[3] == "abort") reason = fields[4];
  }
  return reason;
}

std::string text(const nlohmann::json& value) {
  return value.is_string() ? value.get<std::string>() : std::string();
}

// "leg 3 of 7 (inspect GL B)": the last leg the autopilot began.
std::string legReached(const nlohmann::json& mission) {
  const auto legs = mission.find("legs");
  if (legs == mission.end() || !legs->is_array() || legs->empty()) return {};
  std::size_t reached = legs->size();
  for (std::size_t i = 0; i < legs->size(); ++i) {
    if ((*legs)[i].value("start_s", nlohmann::json()).is_number()) reached = i;
  }
  if (reached == legs->size()) return "before its first leg";
  const auto& leg = (*legs)[reached];
  std::string what = text(leg.value("kind", nlohmann::json()));
  for (const char* key : {"routine", "surface"}) {
    const std::string part = text(leg.value(key, nlohmann::json()));
    if (!part.empty()) what += " " + part;
  }
  return fmt::format("on leg {} of {} ({})", reached + 1, legs->size(), what);
}

}  // namespace

std::string missionFailure(const nlohmann::json& mission, const std::string& events_csv) {
  if (mission.value("completed", false)) return {};
  const std::string outcome = text(mission.value("outcome", nlohmann::json()));
  const double t = number(mission, "sim_time_s");
  std::string where = legReached(mission);
  if (std::isfinite(t)) where += fmt::format(" at {:.0f} s", t);
  if (outcome == "aborted") {
    const std::string reason = abortReason(events_csv);
    return "aborted " + where + (reason.empty() ? std::string() : ": " + reason);
  }
  if (outcome == "collision") return "touched the structure " + where;
  if (outcome == "ground_collision") return "hit the terrain " + where;
  if (outcome == "timeout") {
    const double limit = number(mission, "time_limit_s");
    return "the watchdog's limit" +
           (std::isfinite(limit) ? fmt::format(" of {:.0f} s simulated", limit) : std::string()) +
           " passed " + legReached(mission);
  }
  return (outcome.empty() ? std::string("did not complete") : outcome) + " " + where;
}

std::vector<std::string> simulateArguments(const SimulateCall& call, const RunSpec& run,
                                           const std::string& run_directory) {
  std::vector<std::string> argv = {call.executable, "simulate",        run.bridge.path,
                                   "--out",         run_directory,     "--seed",
                                   std::to_string(run.sim_seed)};
  if (call.wind_mps) {
    argv.push_back("--wind");
    argv.push_back(fmt::format("{}", *call.wind_mps));
  }
  if (call.as_built_error_m) {
    argv.push_back("--as-built-error");
    argv.push_back(fmt::format("{}", *call.as_built_error_m));
  }
  for (const auto& fault : call.faults) {
    argv.push_back("--fault");
    argv.push_back(fault);
  }
  if (!call.mission_path.empty()) {
    argv.push_back("--mission");
    argv.push_back(call.mission_path);
  }
  argv.push_back("--json");
  argv.push_back("--quiet");
  return argv;
}

namespace {

RunResult emptyResult(const RunSpec& run) {
  RunResult result;
  result.index = run.index;
  result.bridge = run.bridge.name;
  result.bridge_seed = run.bridge.bridge_seed;
  result.sim_seed = run.sim_seed;
  return result;
}

// simulate --json prints mission.json's object (plus "outputs"); mission.json is the fallback.
std::optional<nlohmann::json> missionObject(const fs::path& directory) {
  for (const char* name : {kChildStdout, "mission.json"}) {
    const auto parsed = nlohmann::json::parse(readText(directory / name), nullptr, false);
    if (!parsed.is_discarded() && parsed.is_object() && parsed.contains("outcome")) return parsed;
  }
  return std::nullopt;
}

}  // namespace

RunResult unstartedRun(const RunSpec& run, const std::string& why) {
  RunResult result = emptyResult(run);
  result.outcome = kError;
  result.failure = why;
  return result;
}

RunResult readRunResult(const RunSpec& run, const ChildExit& exit,
                        const std::string& campaign_directory, const std::string& run_directory,
                        double watchdog_s) {
  RunResult result = emptyResult(run);
  result.wall_time_s = exit.wall_time_s;
  const fs::path directory(run_directory);
  const std::string problem = errorLine(readText(directory / kChildStderr));
  const auto withStderr = [&](std::string what) {
    return problem.empty() ? what : what + "; its last words: " + problem;
  };
  if (exit.kind == ChildExit::KilledByWatchdog) {
    result.outcome = kHung;
    result.failure = withStderr(fmt::format(
        "no result after {:.0f} s of wall time (--run-timeout): the run's process was killed",
        watchdog_s));
    return result;
  }
  if (exit.kind == ChildExit::Signalled) {
    result.outcome = kCrashed;
    result.failure = withStderr("the run's process crashed: " + exit.describe());
    return result;
  }
  const auto mission = (exit.code == 0 || exit.code == 1) ? missionObject(directory) : std::nullopt;
  if (mission) {
    result.planned = true;
    result.outcome = text(mission->value("outcome", nlohmann::json()));
    result.completed = mission->value("completed", false) && exit.code == 0;
    result.coverage_min_pct = number(*mission, "coverage_min_pct");
    result.coverage_mean_pct = number(*mission, "coverage_mean_pct");
    result.min_clearance_m = number(*mission, "min_clearance_m");
    result.sim_time_s = number(*mission, "sim_time_s");
    if (!result.completed) {
      result.failure = missionFailure(*mission, readText(directory / "events.csv"));
    }
    if (fs::exists(directory / "report.html")) {
      result.report =
          fs::relative(directory / "report.html", fs::path(campaign_directory)).generic_string();
    }
    return result;
  }
  // No mission: simulate refused the bridge. Exit 1 is "no plan: <the planner's reason>"; exit 2
  // is bad input, which for a bridge and mission the campaign checked up front is the planner
  // refusing it (an unreachable surface) or, for a generated bridge, the loader.
  static const std::string kNoPlan = "no plan: ";
  const auto no_plan = problem.find(kNoPlan);
  if (exit.code == 1 && no_plan != std::string::npos) {
    result.planned = false;
    result.outcome = kNotPlanned;
    result.refusal = problem.substr(no_plan + kNoPlan.size());
  } else if (exit.code == 2) {
    result.planned = false;
    result.outcome = kNotPlanned;
    result.refusal = problem.empty() ? "refused as bad input (exit code 2)" : problem;
  } else {
    result.outcome = kError;
    result.failure = withStderr("the run's process ended with " + exit.describe() +
                                " and left no mission.json");
    return result;
  }
  return result;
}

}  // namespace bi::campaign
