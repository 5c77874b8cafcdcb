#include "core/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace bi::yaml {
namespace {

std::string quoteText(std::string_view text) {
  std::string out = "'";
  // Messages are one line: control characters from a hostile file must not break that.
  for (const char c : text.substr(0, 60)) out += (c >= 32 && c != 127) ? c : '?';
  if (text.size() > 60) out += "...";
  return out + "'";
}

std::string withPath(const std::string& path, const std::string& message) {
  return path.empty() ? message : path + " " + message;
}

std::string listOf(const std::vector<std::string_view>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += ", ";
    out += items[i];
  }
  return out;
}

std::string scalarText(const YAML::Node& node) {
  return node.IsScalar() ? node.Scalar() : std::string();
}

const char* typeName(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Null: return "empty";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Undefined: break;
  }
  return "missing";
}

}  // namespace

std::string readFileText(const std::string& path, std::size_t max_bytes) {
  const SourceLocation where{path, 0, 0};
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) {
    throw InputError(where, "no such file");
  }
  if (std::filesystem::is_directory(status)) throw InputError(where, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(where, "cannot open file for reading");
  std::string text;
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) {
      throw InputError(where, "file is larger than " + std::to_string(max_bytes >> 10) +
                                  " KiB; a description is a few kB, refusing to read it");
    }
  }
  return text;
}

YAML::Node parseText(const std::string& text, const std::string& path) {
  if (text.find('\0') != std::string::npos) {
    throw InputError({path, 1, 1}, "file contains NUL bytes: not a YAML text file");
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    const int line = error.mark.is_null() ? 0 : error.mark.line + 1;
    const int column = error.mark.is_null() ? 0 : error.mark.column + 1;
    throw InputError({path, line, column}, "YAML syntax error: " + error.msg);
  }
  if (!root.IsDefined() || root.IsNull()) {
    throw InputError({path, 1, 1}, "file is empty (no YAML content)");
  }
  return root;
}

YAML::Node loadFile(const std::string& path, std::size_t max_bytes) {
  return parseText(readFileText(path, max_bytes), path);
}

SourceLocation locationOf(const YAML::Node& node, const std::string& file) {
  if (!node.IsDefined()) return {file, 0, 0};
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return {file, 0, 0};
  return {file, mark.line + 1, mark.column + 1};
}

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitute});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::optional<std::string> nearestKey(std::string_view key,
                                      const std::vector<std::string_view>& known) {
  std::optional<std::string> best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const auto candidate : known) {
    const std::size_t distance = editDistance(key, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = std::string(candidate);
    }
  }
  // A suggestion further than about a third of the word away is noise, not help.
  const std::size_t limit = std::max<std::size_t>(2, (key.size() + 2) / 3);
  if (!best || best_distance > limit) return std::nullopt;
  return best;
}

bool Range::contains(double value) const {
  if (!std::isfinite(value)) return false;
  if (min_exclusive ? !(value > min) : !(value >= min)) return false;
  return value <= max;
}

std::string Range::describe(std::string_view unit) const {
  const std::string suffix = unit.empty() ? std::string() : " " + std::string(unit);
  const bool has_min = min > -std::numeric_limits<double>::max();
  const bool has_max = max < std::numeric_limits<double>::max();
  std::string out;
  if (has_min) out = std::string(min_exclusive ? "> " : ">= ") + formatNumber(min) + suffix;
  if (has_max) {
    if (!out.empty()) out += " and ";
    out += "<= " + formatNumber(max) + suffix;
  }
  return out.empty() ? std::string("finite") : out;
}

std::string_view unitOfKey(std::string_view key) {
  struct Suffix {
    std::string_view suffix;
    std::string_view unit;
  };
  static constexpr Suffix kSuffixes[] = {{"_mps", "m/s"}, {"_deg", "deg"}, {"_pct", "%"},
                                         {"_px", "px"},   {"_m", "m"},     {"_s", "s"}};
  for (const auto& [suffix, unit] : kSuffixes) {
    if (key.size() > suffix.size() && key.substr(key.size() - suffix.size()) == suffix) {
      return unit;
    }
  }
  return {};
}

std::string formatNumber(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

double toNumber(const YAML::Node& node, const std::string& file, const std::string& field,
                const Range& range, std::string_view unit) {
  const SourceLocation where = locationOf(node, file);
  if (!node.IsScalar()) {
    throw InputError(where, field, withPath(field, std::string("must be a number, got ") +
                                                       typeName(node)));
  }
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value)) {
    throw InputError(where, field,
                     withPath(field, "must be a number, got " + quoteText(scalarText(node))));
  }
  if (std::isnan(value)) throw InputError(where, field, withPath(field, "must not be NaN"));
  if (std::isinf(value)) throw InputError(where, field, withPath(field, "must be finite, got inf"));
  if (!range.contains(value)) {
    const std::string suffix = unit.empty() ? std::string() : " " + std::string(unit);
    throw InputError(where, field,
                     withPath(field, "must be " + range.describe(unit) + ", got " +
                                         formatNumber(value) + suffix));
  }
  return value;
}

// ---------------------------------------------------------------------------------------------
MapReader::MapReader(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    const std::string what = path_.empty() ? std::string("the file's top level") : path_;
    throw InputError(bi::yaml::locationOf(node_, file_), path_,
                     what + " must be a mapping of 'key: value' lines, got " + typeName(node_));
  }
}

void MapReader::allowKeys(std::initializer_list<std::string_view> known) const {
  allowKeys(std::vector<std::string_view>(known));
}

void MapReader::allowKeys(const std::vector<std::string_view>& known) const {
  std::vector<std::string> seen;
  for (const auto& entry : node_) {
    const YAML::Node& key = entry.first;
    const SourceLocation where = bi::yaml::locationOf(key, file_);
    if (!key.IsScalar()) {
      throw InputError(where, path_, withPath(path_, "has a key that is not a plain name"));
    }
    const std::string& name = key.Scalar();
    if (std::find(seen.begin(), seen.end(), name) != seen.end()) {
      throw InputError(where, fieldPath(name), "duplicate key " + quoteText(name) +
                                                   (path_.empty() ? "" : " in " + path_));
    }
    seen.push_back(name);
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    std::string message = "unknown key " + quoteText(name);
    if (!path_.empty()) message += " in " + path_;
    if (const auto suggestion = nearestKey(name, known)) {
      message += "; did you mean '" + *suggestion + "'?";
    } else {
      message += "; known keys: " + listOf(known);
    }
    throw InputError(where, fieldPath(name), message);
  }
}

bool MapReader::has(std::string_view key) const {
  const YAML::Node value = node_[std::string(key)];
  return value.IsDefined() && !value.IsNull();
}

std::vector<std::string> MapReader::keys() const {
  std::vector<std::string> out;
  for (const auto& entry : node_) out.push_back(entry.first.IsScalar() ? entry.first.Scalar() : "");
  return out;
}

YAML::Node MapReader::node(std::string_view key) const { return node_[std::string(key)]; }

std::string MapReader::fieldPath(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

SourceLocation MapReader::locationOf(std::string_view key) const {
  const YAML::Node value = node(key);
  if (value.IsDefined() && !value.IsNull()) {
    const SourceLocation where = bi::yaml::locationOf(value, file_);
    if (where.line > 0) return where;
  }
  // A null value (`key:` with nothing after it) has no useful mark; point at the key instead.
  for (const auto& entry : node_) {
    if (entry.first.IsScalar() && entry.first.Scalar() == key) {
      return bi::yaml::locationOf(entry.first, file_);
    }
  }
  return location();
}

void MapReader::fail(std::string_view key, const std::string& message) const {
  throw InputError(locationOf(key), fieldPath(key), fieldPath(key) + " " + message);
}

void MapReader::failHere(const std::string& message) const {
  throw InputError(location(), path_, withPath(path_, message));
}

YAML::Node MapReader::require(std::string_view key) const {
  const YAML::Node value = node(key);
  if (!value.IsDefined() || value.IsNull()) {
    std::string message = "missing required field '" + std::string(key) + "'";
    if (!path_.empty()) message += " in " + path_;
    throw InputError(value.IsDefined() ? locationOf(key) : location(), fieldPath(key), message);
  }
  return value;
}

double MapReader::number(std::string_view key, const Range& range) const {
  return toNumber(require(key), file_, fieldPath(key), range, unitOfKey(key));
}

double MapReader::number(std::string_view key, double fallback, const Range& range) const {
  return has(key) ? number(key, range) : fallback;
}

std::optional<double> MapReader::optionalNumber(std::string_view key, const Range& range) const {
  if (!has(key)) return std::nullopt;
  return number(key, range);
}

long long MapReader::integer(std::string_view key, long long min, long long max) const {
  const YAML::Node value = require(key);
  long long result = 0;
  if (!value.IsScalar() || !YAML::convert<long long>::decode(value, result)) {
    fail(key, "must be a whole number, got " +
                  (value.IsScalar() ? quoteText(value.Scalar()) : std::string(typeName(value))));
  }
  if (result < min || result > max) {
    fail(key, "must be between " + std::to_string(min) + " and " + std::to_string(max) +
                  ", got " + std::to_string(result));
  }
  return result;
}

long long MapReader::integer(std::string_view key, long long fallback, long long min,
                             long long max) const {
  return has(key) ? integer(key, min, max) : fallback;
}

std::string MapReader::string(std::string_view key) const {
  const YAML::Node value = require(key);
  if (!value.IsScalar()) fail(key, std::string("must be text, got ") + typeName(value));
  if (value.Scalar().size() > 4096) fail(key, "is longer than 4096 characters");
  return value.Scalar();
}

std::string MapReader::string(std::string_view key, std::string_view fallback) const {
  return has(key) ? string(key) : std::string(fallback);
}

std::string MapReader::choice(std::string_view key,
                              std::initializer_list<std::string_view> options) const {
  const std::string value = string(key);
  if (std::find(options.begin(), options.end(), value) != options.end()) return value;
  const std::vector<std::string_view> list(options);
  std::string message = "must be one of " + listOf(list) + ", got " + quoteText(value);
  if (const auto suggestion = nearestKey(value, list)) {
    message += "; did you mean '" + *suggestion + "'?";
  }
  fail(key, message);
}

std::string MapReader::choice(std::string_view key, std::string_view fallback,
                              std::initializer_list<std::string_view> options) const {
  return has(key) ? choice(key, options) : std::string(fallback);
}

bool MapReader::boolean(std::string_view key, bool fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node value = node(key);
  bool result = false;
  if (!value.IsScalar() || !YAML::convert<bool>::decode(value, result)) {
    fail(key, "must be true or false, got " +
                  (value.IsScalar() ? quoteText(value.Scalar()) : std::string(typeName(value))));
  }
  return result;
}

MapReader MapReader::map(std::string_view key) const {
  return MapReader(require(key), file_, fieldPath(key));
}

std::optional<MapReader> MapReader::optionalMap(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return map(key);
}

SequenceReader MapReader::sequence(std::string_view key, std::size_t min_items,
                                   std::size_t max_items) const {
  const YAML::Node value = require(key);
  if (!value.IsSequence()) fail(key, std::string("must be a list, got ") + typeName(value));
  if (value.size() < min_items) {
    fail(key, "needs at least " + std::to_string(min_items) + " item" +
                  (min_items == 1 ? "" : "s") + ", got " + std::to_string(value.size()));
  }
  if (value.size() > max_items) {
    fail(key, "has " + std::to_string(value.size()) + " items; the limit is " +
                  std::to_string(max_items));
  }
  return SequenceReader(value, file_, fieldPath(key));
}

std::optional<SequenceReader> MapReader::optionalSequence(std::string_view key,
                                                          std::size_t min_items,
                                                          std::size_t max_items) const {
  if (!has(key)) return std::nullopt;
  return sequence(key, min_items, max_items);
}

std::vector<double> MapReader::numbers(std::string_view key, std::size_t min_items,
                                       std::size_t max_items, const Range& range) const {
  const SequenceReader list = sequence(key, min_items, max_items);
  std::vector<double> out;
  out.reserve(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) out.push_back(list.number(i, range, unitOfKey(key)));
  return out;
}

// ---------------------------------------------------------------------------------------------
SequenceReader::SequenceReader(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsSequence()) {
    throw InputError(bi::yaml::locationOf(node_, file_), path_,
                     path_ + " must be a list, got " + typeName(node_));
  }
}

std::string SequenceReader::fieldPath(std::size_t index) const {
  return path_ + "[" + std::to_string(index) + "]";
}

SourceLocation SequenceReader::locationOf(std::size_t index) const {
  const SourceLocation where = bi::yaml::locationOf(node_[index], file_);
  return where.line > 0 ? where : location();
}

MapReader SequenceReader::map(std::size_t index) const {
  const YAML::Node item = node_[index];
  if (!item.IsMap()) fail(index, std::string("must be a mapping, got ") + typeName(item));
  return MapReader(item, file_, fieldPath(index));
}

SequenceReader SequenceReader::sequence(std::size_t index, std::size_t min_items,
                                        std::size_t max_items) const {
  const YAML::Node item = node_[index];
  if (!item.IsSequence()) fail(index, std::string("must be a list, got ") + typeName(item));
  if (item.size() < min_items || item.size() > max_items) {
    fail(index, "must have " +
                    (min_items == max_items
                         ? std::to_string(min_items)
                         : std::to_string(min_items) + " to " + std::to_string(max_items)) +
                    " items, got " + std::to_string(item.size()));
  }
  return SequenceReader(item, file_, fieldPath(index));
}

double SequenceReader::number(std::size_t index, const Range& range, std::string_view unit) const {
  return toNumber(node_[index], file_, fieldPath(index), range, unit);
}

void SequenceReader::fail(std::size_t index, const std::string& message) const {
  throw InputError(locationOf(index), fieldPath(index), fieldPath(index) + " " + message);
}

}  // namespace bi::yaml
