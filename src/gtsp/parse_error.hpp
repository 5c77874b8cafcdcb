#pragma once
// The gtsp module's one exception for malformed files. It depends on nothing else in the project
// (DESIGN.md: gtsp is a leaf), so it carries its own file/line/column; what() is one line,
// "FILE:LINE:COL: problem", which the CLI prints and maps to exit code 2.

#include <stdexcept>
#include <string>

namespace bi::gtsp {

class ParseError : public std::runtime_error {
 public:
  // line/column are 1-based; 0 means unknown (then omitted from what()).
  ParseError(std::string file, int line, int column, const std::string& message);

  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }
  int column() const noexcept { return column_; }
  // The problem without the location prefix.
  const std::string& message() const noexcept { return message_; }

 private:
  std::string file_;
  int line_ = 0;
  int column_ = 0;
  std::string message_;
};

}  // namespace bi::gtsp
