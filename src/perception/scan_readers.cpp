#include "perception/scan_readers.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>

#include "core/input_error.hpp"
#include "geometry/types.hpp"

namespace bi::perception {
namespace {

constexpr std::size_t kMaxRays = 100000;

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot open the file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Splits one line into tokens at spaces, tabs and commas, remembering 1-based columns.
class Tokens {
 public:
  Tokens(std::string_view line, const std::string& name, int line_number)
      : line_(line), name_(name), line_number_(line_number) {}

  bool next(std::string_view& token, int& column) {
    while (pos_ < line_.size() && isSeparator(line_[pos_])) ++pos_;
    if (pos_ >= line_.size()) return false;
    const std::size_t start = pos_;
    while (pos_ < line_.size() && !isSeparator(line_[pos_])) ++pos_;
    token = line_.substr(start, pos_ - start);
    column = static_cast<int>(start) + 1;
    return true;
  }

  double number(const char* what) {
    std::string_view token;
    int column = 0;
    if (!next(token, column)) {
      throw InputError({name_, line_number_, static_cast<int>(line_.size()) + 1},
                       std::string("line ends before ") + what);
    }
    double value = 0.0;
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (error != std::errc() || end != token.data() + token.size()) {
      // from_chars refuses denormals as out of range; they are zeros for our purposes.
      if (error == std::errc::result_out_of_range) return 0.0;
      throw InputError({name_, line_number_, column},
                       std::string("expected a number for ") + what + ", found '" +
                           std::string(token) + "'");
    }
    return value;
  }

  bool atEnd() {
    while (pos_ < line_.size() && isSeparator(line_[pos_])) ++pos_;
    return pos_ >= line_.size();
  }
  int column() const { return static_cast<int>(pos_) + 1; }

 private:
  static bool isSeparator(char c) { return c == ' ' || c == '\t' || c == ',' || c == '\r'; }
  std::string_view line_;
  const std::string& name_;
  int line_number_;
  std::size_t pos_ = 0;
};

template <typename Visit>
void forEachLine(const std::string& text, Visit visit) {
  std::size_t start = 0;
  int number = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    ++number;
    visit(std::string_view(text).substr(start, end - start), number);
    start = end + 1;
  }
}

float toRange(double value) {
  if (!std::isfinite(value)) return std::numeric_limits<float>::quiet_NaN();
  if (std::abs(value) > 1e30) return std::numeric_limits<float>::infinity();
  return static_cast<float>(value);
}

}  // namespace

std::vector<CarmenScan> parseCarmenLog(const std::string& text, const std::string& name,
                                       double max_range_m) {
  std::vector<CarmenScan> scans;
  forEachLine(text, [&](std::string_view line, int number) {
    Tokens tokens(line, name, number);
    std::string_view word;
    int column = 0;
    if (!tokens.next(word, column) || word != "FLASER") return;  // #, PARAM, ODOM, NEFF, ...
    const double count = tokens.number("the number of readings");
    if (!(count >= 1.0 && count <= static_cast<double>(kMaxRays)) || count != std::floor(count)) {
      throw InputError({name, number, 8}, "FLASER reading count must be an integer in [1, 100000]");
    }
    CarmenScan out;
    out.line = number;
    const auto n = static_cast<std::size_t>(count);
    msg::LaserScan& scan = out.scan;
    scan.ranges.reserve(n);
    for (std::size_t i = 0; i < n; ++i) scan.ranges.push_back(toRange(tokens.number("a range")));
    out.x = tokens.number("the pose x");
    out.y = tokens.number("the pose y");
    out.theta = tokens.number("the pose theta");
    tokens.number("odom x");
    tokens.number("odom y");
    tokens.number("odom theta");
    scan.stamp_s = tokens.number("the timestamp");
    scan.angle_min = -0.5 * geometry::kPi;
    scan.angle_increment = n > 1 ? geometry::kPi / static_cast<double>(n - 1) : 0.0;
    scan.range_min = 0.0;
    scan.range_max = max_range_m - 0.005;  // readings of max_range_m itself are no return
    scans.push_back(std::move(out));
  });
  return scans;
}

std::vector<YdlidarScan> parseYdlidarLog(const std::string& text, const std::string& name) {
  std::vector<YdlidarScan> scans;
  forEachLine(text, [&](std::string_view line, int number) {
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) return;
    Tokens tokens(line, name, number);
    YdlidarScan out;
    out.line = number;
    out.distance = tokens.number("the distance travelled");
    out.angle_change = tokens.number("the angle change");
    out.elapsed_s = tokens.number("the elapsed time");
    msg::LaserScan& scan = out.scan;
    while (!tokens.atEnd()) {
      if (scan.ranges.size() >= kMaxRays) {
        throw InputError({name, number, tokens.column()}, "more than 100000 samples in one scan");
      }
      scan.ranges.push_back(toRange(tokens.number("a range")));
    }
    if (scan.ranges.empty()) throw InputError({name, number, 0}, "a scan without samples");
    scan.angle_min = 0.0;
    scan.angle_increment = 2.0 * geometry::kPi / static_cast<double>(scan.ranges.size());
    scan.range_min = 0.12;
    scan.range_max = 10.0;
    scan.scan_time = out.elapsed_s;
    scans.push_back(std::move(out));
  });
  return scans;
}

std::vector<CarmenScan> readCarmenLog(const std::string& path, double max_range_m) {
  return parseCarmenLog(readText(path), path, max_range_m);
}

std::vector<YdlidarScan> readYdlidarLog(const std::string& path) {
  return parseYdlidarLog(readText(path), path);
}

}  // namespace bi::perception
