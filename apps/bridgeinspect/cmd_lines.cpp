// `bridgeinspect lines SCAN.json [--expect girder|column|bottom|top] [--json]`: the lines and
// the surface fix perception finds in one LaserScan of the user's own.

#include <fmt/core.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "command_registry.hpp"
#include "core/exit_codes.hpp"
#include "core/input_error.hpp"
#include "perception/perception.hpp"

namespace {

using bi::InputError;
using bi::SourceLocation;
using bi::perception::SurfaceKind;

constexpr std::size_t kMaxRays = 100000;

struct LinesOptions {
  std::string file;
  std::string expect;
  bool json = false;
  bool pretty = false;
};

// 1-based line and column of a byte offset.
SourceLocation locate(const std::string& file, const std::string& text, std::size_t offset) {
  SourceLocation where{file, 1, 1};
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++where.line;
      where.column = 1;
    } else {
      ++where.column;
    }
  }
  return where;
}

// Byte offset of top-level key `key`, or of element `index` of the array it holds; npos when
// not found. A small scanner (strings, nesting) on already validated JSON, only for messages.
std::size_t findInJson(const std::string& text, const std::string& key, long index = -1) {
  int depth = 0;
  bool in_string = false;
  std::size_t string_start = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
        if (depth == 1 && text.compare(string_start + 1, i - string_start - 1, key) == 0 &&
            text.find_first_not_of(" \t\r\n", i + 1) != std::string::npos &&
            text[text.find_first_not_of(" \t\r\n", i + 1)] == ':') {
          if (index < 0) return string_start;
          std::size_t j = text.find('[', i);
          if (j == std::string::npos) return string_start;
          long element = 0;
          int inner = 0;
          std::size_t element_start = text.find_first_not_of(" \t\r\n", j + 1);
          for (std::size_t k = j + 1; k < text.size(); ++k) {
            const char d = text[k];
            if (d == '[' || d == '{') ++inner;
            if ((d == ']' || d == '}') && inner-- == 0) break;
            if (d == ',' && inner == 0) {
              if (element == index) return element_start;
              ++element;
              element_start = text.find_first_not_of(" \t\r\n", k + 1);
            }
          }
          return element == index ? element_start : string_start;
        }
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
      string_start = i;
    } else if (c == '{' || c == '[') {
      ++depth;
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
  return std::string::npos;
}

[[noreturn]] void fail(const std::string& file, const std::string& text, const std::string& key,
                       long index, const std::string& message) {
  const std::size_t at = findInJson(text, key, index);
  SourceLocation where = at == std::string::npos ? SourceLocation{file, 0, 0} : locate(file, text, at);
  const std::string field = index >= 0 ? key + "[" + std::to_string(index) + "]" : key;
  throw InputError(where, field, message);
}

double number(const nlohmann::json& doc, const std::string& file, const std::string& text,
              const std::string& key) {
  if (!doc.contains(key)) fail(file, text, key, -1, "missing field '" + key + "' (a number)");
  const auto& value = doc.at(key);
  if (!value.is_number()) fail(file, text, key, -1, "'" + key + "' must be a number");
  const double v = value.get<double>();
  if (!std::isfinite(v)) fail(file, text, key, -1, "'" + key + "' must be finite");
  return v;
}

// A range: a number, null, or a string spelling a non-finite value ("nan", "inf", "-inf").
std::optional<float> rangeValue(const nlohmann::json& value) {
  if (value.is_null()) return std::numeric_limits<float>::quiet_NaN();
  if (value.is_number()) {
    const double v = value.get<double>();
    if (!std::isfinite(v) || std::abs(v) > 1e30) return static_cast<float>(v > 0 ? INFINITY : -INFINITY);
    return static_cast<float>(v);
  }
  if (value.is_string()) {
    std::string s = value.get<std::string>();
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (s == "nan") return std::numeric_limits<float>::quiet_NaN();
    if (s == "inf" || s == "+inf" || s == "infinity") return std::numeric_limits<float>::infinity();
    if (s == "-inf" || s == "-infinity") return -std::numeric_limits<float>::infinity();
  }
  return std::nullopt;
}

bi::msg::LaserScan readScan(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError({file, 0, 0}, "cannot open the scan file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    const std::size_t at = error.byte > 0 ? error.byte - 1 : 0;
    std::string what = error.what();
    const auto cut = what.find("parse error");
    throw InputError(locate(file, text, at),
                     "not valid JSON (" + (cut == std::string::npos ? what : what.substr(cut)) + ")");
  } catch (const nlohmann::json::out_of_range& error) {
    // A number beyond a double's range ("1e400"): the parser names the number, not its place.
    const std::string what = error.what();
    const auto open = what.find('\''), close = what.rfind('\'');
    const std::size_t at =
        open < close ? text.find(what.substr(open + 1, close - open - 1)) : std::string::npos;
    throw InputError(at == std::string::npos ? SourceLocation{file, 0, 0} : locate(file, text, at),
                     "a number beyond the range of a double");
  }
  if (!doc.is_object()) throw InputError({file, 1, 1}, "the scan must be a JSON object");

  bi::msg::LaserScan scan;
  scan.angle_min = number(doc, file, text, "angle_min");
  scan.angle_increment = number(doc, file, text, "angle_increment");
  scan.range_min = number(doc, file, text, "range_min");
  scan.range_max = number(doc, file, text, "range_max");
  if (scan.angle_increment == 0.0 || std::abs(scan.angle_increment) > bi::geometry::kPi) {
    fail(file, text, "angle_increment", -1, "'angle_increment' must be non-zero and at most pi (rad)");
  }
  if (scan.range_min < 0.0) fail(file, text, "range_min", -1, "'range_min' must be >= 0 (m)");
  if (scan.range_max <= scan.range_min) {
    fail(file, text, "range_max", -1, "'range_max' must be greater than 'range_min' (m)");
  }
  if (!doc.contains("ranges")) fail(file, text, "ranges", -1, "missing field 'ranges' (an array)");
  const auto& ranges = doc.at("ranges");
  if (!ranges.is_array()) fail(file, text, "ranges", -1, "'ranges' must be an array of numbers or null");
  if (ranges.empty()) fail(file, text, "ranges", -1, "'ranges' is empty");
  if (ranges.size() > kMaxRays) fail(file, text, "ranges", -1, "'ranges' has more than 100000 values");
  if (static_cast<double>(ranges.size()) * std::abs(scan.angle_increment) > 2.0 * bi::geometry::kPi + 1e-6) {
    fail(file, text, "angle_increment", -1,
         "'ranges' times 'angle_increment' exceeds a full turn (2 pi rad)");
  }
  scan.ranges.reserve(ranges.size());
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const auto value = rangeValue(ranges[i]);
    if (!value) {
      fail(file, text, "ranges", static_cast<long>(i),
           "ranges[" + std::to_string(i) + "] must be a number (m) or null");
    }
    scan.ranges.push_back(*value);
  }
  if (doc.contains("intensities") && !doc.at("intensities").is_null()) {
    const auto& intensities = doc.at("intensities");
    if (!intensities.is_array() || intensities.size() != ranges.size()) {
      fail(file, text, "intensities", -1, "'intensities' must be an array as long as 'ranges'");
    }
    for (std::size_t i = 0; i < intensities.size(); ++i) {
      if (!intensities[i].is_number()) {
        fail(file, text, "intensities", static_cast<long>(i),
             "intensities[" + std::to_string(i) + "] must be a number");
      }
      scan.intensities.push_back(intensities[i].get<float>());
    }
  }
  return scan;
}

std::optional<SurfaceKind> parseKind(const std::string& text) {
  if (text.empty()) return std::nullopt;
  for (int k = 0; k < bi::perception::kSurfaceKindCount; ++k) {
    const auto kind = static_cast<SurfaceKind>(k);
    if (bi::perception::toString(kind) == text) return kind;
  }
  throw InputError({"--expect", 0, 0}, "--expect must be girder, column, bottom or top, not '" + text + "'");
}

nlohmann::json point(const bi::geometry::Vec2& p) { return {p.x(), p.y()}; }

nlohmann::json resultJson(const bi::perception::PerceptionResult& result, bool vertical) {
  const auto& lines = vertical ? result.vertical.lines : result.horizontal.lines;
  nlohmann::json out_lines = nlohmann::json::array();
  for (const auto& s : lines) {
    out_lines.push_back({{"rho_m", s.line.rho},
                         {"theta_rad", s.line.theta},
                         {"start", point(s.start)},
                         {"end", point(s.end)},
                         {"support", s.support}});
  }
  const auto& fix = result.fix;
  nlohmann::json edges = nlohmann::json::object();
  auto edge = [&](const char* name, const bi::perception::EdgeFeature& e) {
    if (fix.valid && e.valid) edges[name] = e.offset_m;
  };
  if (vertical) {
    edge("top_m", fix.top);
    edge("bottom_m", fix.bottom);
  } else {
    edge("left_m", fix.left);
    edge("right_m", fix.right);
    edge("centre_m", fix.centre);
  }
  nlohmann::json out_fix = {{"valid", fix.valid}, {"status", bi::perception::toString(fix.status)}};
  // null when unknown: no fix, or no orientation (a girder web seen by the vertical scan alone)
  out_fix["standoff_m"] = fix.valid ? nlohmann::json(fix.standoff_m) : nlohmann::json(nullptr);
  out_fix["heading_error_rad"] = fix.valid && fix.heading_valid
                                     ? nlohmann::json(fix.heading_error_rad)
                                     : nlohmann::json(nullptr);
  out_fix["edges"] = edges;
  // A girder web with a column flush under it: the line runs on down the column.
  if (fix.valid && fix.continuation_below.seen) {
    out_fix["continuation_below"] = {{"length_m", fix.continuation_below.length_m},
                                     {"support", fix.continuation_below.support},
                                     {"rho_m", fix.continuation_below.rho_m}};
  }
  return {{"lines", out_lines}, {"fix", out_fix}};
}

void printSummary(const std::string& file, const bi::perception::PerceptionResult& result,
                  bool vertical, std::optional<SurfaceKind> kind) {
  const auto& scan = vertical ? result.vertical : result.horizontal;
  fmt::print("{}: {} rays, {} returns used ({} no return, {} too near, {} beyond region, {} outside window)\n",
             file, scan.counts.rays, scan.counts.returns, scan.counts.no_return,
             scan.counts.too_near, scan.counts.beyond_region, scan.counts.outside_window);
  fmt::print("{} line(s) in the {} scan plane (first axis x, second axis {}):\n", scan.lines.count,
             vertical ? "vertical" : "horizontal", vertical ? "z" : "y");
  for (const auto& s : scan.lines) {
    fmt::print("  rho {:7.3f} m  theta {:7.2f} deg  from ({:.3f}, {:.3f}) to ({:.3f}, {:.3f}) m  "
               "{:.2f} m long  {} returns\n",
               s.line.rho, bi::geometry::radToDeg(s.line.theta), s.start.x(), s.start.y(),
               s.end.x(), s.end.y(), s.length(), s.support);
  }
  const auto& fix = result.fix;
  const std::string what = kind ? std::string(bi::perception::toString(*kind)) : "best line";
  if (!fix.valid) {
    fmt::print("fix ({}): none ({})\n", what, bi::perception::toString(fix.status));
    return;
  }
  fmt::print("fix ({}): standoff {:.3f} m", what, fix.standoff_m);
  if (fix.heading_valid) fmt::print(", heading error {:.2f} deg", bi::geometry::radToDeg(fix.heading_error_rad));
  fmt::print("\n");
  auto edge = [](const char* name, const bi::perception::EdgeFeature& e) {
    if (e.valid) fmt::print("  {} edge at {:+.3f} m along the surface\n", name, e.offset_m);
  };
  if (vertical) {
    edge("top", fix.top);
    edge("bottom", fix.bottom);
  } else {
    edge("left", fix.left);
    edge("right", fix.right);
    edge("centre", fix.centre);
  }
  if (fix.continuation_below.seen) {
    fmt::print("  the line runs on {:.2f} m below the surface ({} returns, rho {:.3f} m): a column "
               "flush under it\n",
               fix.continuation_below.length_m, fix.continuation_below.support,
               fix.continuation_below.rho_m);
  }
}

bi::cli::CommandRunner setupLines(CLI::App& parent) {
  auto options = std::make_shared<LinesOptions>();
  CLI::App* command = parent.add_subcommand(
      "lines",
      "Find the lines and the surface fix in one 2D LiDAR scan of your own.\n"
      "Input: SCAN.json, {\"angle_min\", \"angle_increment\", \"range_min\", \"range_max\", "
      "\"ranges\":[...], \"intensities\":[...]?} with sensor_msgs/LaserScan meaning: angles in "
      "rad counter-clockwise from the sensor's x axis (for the vertical scanner, from x towards "
      "+z), ranges in m; null, a non-finite value (\"nan\", \"inf\") or a range outside "
      "[range_min, range_max] is no return. At most 100000 rays, at most one full turn.\n"
      "--expect picks the surface and the scanner: girder (the web in the vertical scan, about "
      "90 deg and 3-5 m tall), column (its face in the horizontal scan, 1.5-2.5 m wide), bottom "
      "(the soffit above, vertical scan), top (the deck below, vertical scan). Without it the "
      "scan is read as a horizontal scan, lines are searched in every direction and the fix is "
      "the best-supported line, unclassified.\n"
      "Output: the lines (Hough normal form x cos(theta) + y sin(theta) = rho, rho >= 0, in the "
      "scan plane: x forward, second axis y (horizontal) or z (vertical); segment ends in m; "
      "support = returns on the segment) and the fix: standoff (m), heading error (rad, the "
      "surface normal's angle from the expected direction) and edges, each a signed offset (m) "
      "along the surface line from the foot of the perpendicular from the sensor, positive "
      "towards the second axis (towards +x for near-horizontal lines such as the soffit), "
      "present only when seen: top_m/bottom_m for the vertical scan, left_m/right_m/centre_m "
      "for the horizontal. With --json: {\"lines\":[{\"rho_m\",\"theta_rad\",\"start\":[a,b],"
      "\"end\":[a,b],\"support\"}],\"fix\":{\"valid\",\"status\",\"standoff_m\","
      "\"heading_error_rad\",\"edges\":{...},\"continuation_below\"?}}: continuation_below "
      "{\"length_m\",\"support\",\"rho_m\"} is present when a girder web's line runs on down a "
      "column flush under it (the web's bottom edge is then not reported).\n"
      "Exit codes: 0 success (also when no valid fix is found: see fix.valid), 2 bad input "
      "(the message says FILE:LINE:COL: what is wrong).");
  command->add_option("SCAN", options->file, "the scan (JSON, LaserScan fields)")->required();
  command->add_option("--expect", options->expect, "girder, column, bottom or top");
  command->add_flag("--json", options->json, "print JSON instead of a summary");
  command->add_flag("--pretty", options->pretty, "indent the JSON output");
  return [options]() {
    const std::optional<SurfaceKind> kind = parseKind(options->expect);
    const bi::msg::LaserScan scan = readScan(options->file);
    bi::perception::Perception perception;
    const auto& result = perception.processSingle(scan, kind);
    const bool vertical = kind && perception.config().expectation(*kind).primary ==
                                      bi::perception::ScanRole::kVertical;
    if (options->json) {
      fmt::print("{}\n", resultJson(result, vertical).dump(options->pretty ? 2 : -1));
    } else {
      printSummary(options->file, result, vertical, kind);
    }
    return static_cast<int>(bi::kExitSuccess);
  };
}

const bool registered = bi::cli::registerCommand({"lines", 55, &setupLines});

}  // namespace
