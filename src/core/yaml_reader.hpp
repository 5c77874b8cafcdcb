#pragma once
// Reading YAML input files with errors that point at the offending line and column.
//
// Every description file in the project (bridges, missions) is read through these helpers so
// that every problem reads the same way: `FILE:LINE:COL: field.path what is wrong`, thrown as
// bi::InputError. They cover the mistakes users make: syntax errors, typos in keys (with a
// "did you mean" suggestion), missing required fields, wrong types, NaN/inf, out-of-range and
// absurd values, over-long lists, and files that are missing, empty or huge.
//
//   const auto root = bi::yaml::MapReader::root(bi::yaml::loadFile(path), path);
//   root.allowKeys({"name", "supports", "girder"});
//   const double depth = root.map("girder").number("depth_m", bi::yaml::Range::positive(100));
//   const auto supports = root.sequence("supports", 2, 200);
//   for (std::size_t i = 0; i < supports.size(); ++i) {
//     const auto support = supports.map(i);  // errors name the field "supports[2].x_m"
//   }

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/input_error.hpp"

namespace bi::yaml {

// Input files larger than this are refused before parsing (a description is a few kB).
constexpr std::size_t kDefaultMaxFileBytes = std::size_t{4} << 20;

// Reads a whole file; throws InputError when it is missing, unreadable, a directory, larger
// than `max_bytes` or empty (only whitespace/comments counts as empty after parsing).
std::string readFileText(const std::string& path, std::size_t max_bytes = kDefaultMaxFileBytes);

// Parses YAML text; a syntax error becomes an InputError at the parser's line and column. An
// empty document (nothing but whitespace or comments) is an error too.
YAML::Node parseText(const std::string& text, const std::string& path);

// readFileText + parseText.
YAML::Node loadFile(const std::string& path, std::size_t max_bytes = kDefaultMaxFileBytes);

// 1-based location of a node (line 0 when the node has no mark, e.g. it does not exist).
SourceLocation locationOf(const YAML::Node& node, const std::string& file);

// Levenshtein distance, for "did you mean" suggestions.
std::size_t editDistance(std::string_view a, std::string_view b);

// The known key closest to `key`, when it is close enough to be a plausible typo.
std::optional<std::string> nearestKey(std::string_view key,
                                      const std::vector<std::string_view>& known);

// An allowed closed interval for a number, optionally open at the lower end (for "> 0").
// Every number is also required to be finite.
struct Range {
  double min = -std::numeric_limits<double>::max();
  double max = std::numeric_limits<double>::max();
  bool min_exclusive = false;

  static Range positive(double max_value) { return {0.0, max_value, true}; }        // (0, max]
  static Range nonNegative(double max_value) { return {0.0, max_value, false}; }    // [0, max]
  static Range between(double lo, double hi) { return {lo, hi, false}; }            // [lo, hi]
  static Range magnitude(double max_abs) { return {-max_abs, max_abs, false}; }     // |v| <= max
  bool contains(double value) const;
  std::string describe(std::string_view unit) const;  // "> 0 m and <= 1000 m"
};

// The unit a field's name announces by its suffix: "_m" → "m", "_deg" → "deg", "_pct" → "%",
// "_s" → "s", "_px" → "px", "_mps" → "m/s"; empty otherwise. Used in messages.
std::string_view unitOfKey(std::string_view key);

class SequenceReader;

// A YAML mapping being read, with its file and dotted field path for messages.
class MapReader {
 public:
  // Throws when `node` is not a mapping (e.g. the file's top level is a list or a scalar).
  MapReader(YAML::Node node, std::string file, std::string path);
  static MapReader root(const YAML::Node& node, const std::string& file) {
    return MapReader(node, file, "");
  }

  // Every key must be one of `known` (else "unknown key 'x' in girder; did you mean 'y'?"),
  // keys must be plain scalars and appear once.
  void allowKeys(std::initializer_list<std::string_view> known) const;
  void allowKeys(const std::vector<std::string_view>& known) const;

  bool has(std::string_view key) const;
  std::vector<std::string> keys() const;

  // Required number in `range` (missing → "missing required field").
  double number(std::string_view key, const Range& range) const;
  // Optional number with a default (the default is not range-checked).
  double number(std::string_view key, double fallback, const Range& range) const;
  std::optional<double> optionalNumber(std::string_view key, const Range& range) const;

  long long integer(std::string_view key, long long min, long long max) const;
  long long integer(std::string_view key, long long fallback, long long min, long long max) const;

  std::string string(std::string_view key) const;
  std::string string(std::string_view key, std::string_view fallback) const;
  // A string that must be one of `options` (else a message listing them, with a suggestion).
  std::string choice(std::string_view key, std::initializer_list<std::string_view> options) const;
  std::string choice(std::string_view key, std::string_view fallback,
                     std::initializer_list<std::string_view> options) const;

  bool boolean(std::string_view key, bool fallback) const;

  MapReader map(std::string_view key) const;
  std::optional<MapReader> optionalMap(std::string_view key) const;
  SequenceReader sequence(std::string_view key, std::size_t min_items,
                          std::size_t max_items) const;
  std::optional<SequenceReader> optionalSequence(std::string_view key, std::size_t min_items,
                                                 std::size_t max_items) const;
  // A list of numbers, each in `range`.
  std::vector<double> numbers(std::string_view key, std::size_t min_items, std::size_t max_items,
                              const Range& range) const;

  // The raw node (undefined when absent).
  YAML::Node node(std::string_view key) const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  std::string fieldPath(std::string_view key) const;
  SourceLocation location() const { return bi::yaml::locationOf(node_, file_); }
  // Where the value of `key` is (the map itself when the key is absent).
  SourceLocation locationOf(std::string_view key) const;

  // Throws InputError at `key`'s value: "FILE:L:C: girder.depth_m <message>".
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  // Throws InputError at the map itself: "FILE:L:C: <path> <message>" (or just the message).
  [[noreturn]] void failHere(const std::string& message) const;

 private:
  YAML::Node require(std::string_view key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
};

// A YAML sequence being read.
class SequenceReader {
 public:
  SequenceReader(YAML::Node node, std::string file, std::string path);

  std::size_t size() const { return node_.size(); }
  YAML::Node node(std::size_t index) const { return node_[index]; }
  MapReader map(std::size_t index) const;
  SequenceReader sequence(std::size_t index, std::size_t min_items, std::size_t max_items) const;
  double number(std::size_t index, const Range& range, std::string_view unit = "") const;
  std::string fieldPath(std::size_t index) const;
  SourceLocation location() const { return bi::yaml::locationOf(node_, file_); }
  SourceLocation locationOf(std::size_t index) const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(std::size_t index, const std::string& message) const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

// A scalar node as a finite number within `range`; `field` and `unit` name it in messages.
double toNumber(const YAML::Node& node, const std::string& file, const std::string& field,
                const Range& range, std::string_view unit);

// "12.5" for 12.5, "1e+12" for 1e12: short, exact enough for messages.
std::string formatNumber(double value);

// One optional numeric field of a section: its key, where it goes, and its allowed range. A
// settings reader lists its fields once and reads them with readNumbers.
struct NumberField {
  std::string_view key;
  double* value;
  Range range;
};

// Each present field, range-checked, into its target; absent fields keep their defaults.
inline void readNumbers(const MapReader& section, const std::vector<NumberField>& fields) {
  for (const auto& field : fields) {
    if (section.has(field.key)) *field.value = section.number(field.key, field.range);
  }
}

}  // namespace bi::yaml
