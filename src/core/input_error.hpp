#pragma once
// The one exception type for bad input (DESIGN.md "Errors and results"). Parsing and I/O
// throw it; the CLI prints what() as one line and exits 2. Hot paths never throw it.

#include <stdexcept>
#include <string>
#include <utility>

namespace bi {

// Where a problem is: a file and, when known, a 1-based line and column. A zero line means
// "the whole file"; a zero column means "the whole line".
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

// Formats "FILE:LINE:COL: message" (omitting parts that are unknown), the compiler style that
// editors and terminals turn into links.
inline std::string formatLocated(const SourceLocation& where, const std::string& message) {
  std::string out = where.file.empty() ? std::string("<input>") : where.file;
  // Appends piece by piece: `":" + std::to_string(...)` trips GCC 12's -Wrestrict false positive.
  if (where.line > 0) {
    out.append(":").append(std::to_string(where.line));
    if (where.column > 0) out.append(":").append(std::to_string(where.column));
  }
  out.append(": ").append(message);
  return out;
}

class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, std::string field, const std::string& message)
      : std::runtime_error(formatLocated(where, message)),
        where_(std::move(where)),
        field_(std::move(field)),
        message_(message) {}
  InputError(SourceLocation where, const std::string& message)
      : InputError(std::move(where), std::string(), message) {}

  const SourceLocation& where() const noexcept { return where_; }
  // The offending field's dotted path ("supports[2].width_m"), empty when not a field.
  const std::string& field() const noexcept { return field_; }
  // The message without the location prefix.
  const std::string& message() const noexcept { return message_; }

 private:
  SourceLocation where_;
  std::string field_;
  std::string message_;
};

}  // namespace bi
