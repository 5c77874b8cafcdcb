#include "gtsp/parse_error.hpp"

#include <utility>

namespace bi::gtsp {
namespace {

std::string locate(const std::string& file, int line, int column, const std::string& message) {
  std::string out = file.empty() ? std::string("<input>") : file;
  // Appended piecewise: g++ 12 warns (-Wrestrict, falsely) on "literal" + std::string&&.
  if (line > 0) {
    out += ':';
    out += std::to_string(line);
    if (column > 0) {
      out += ':';
      out += std::to_string(column);
    }
  }
  out += ": ";
  out += message;
  return out;
}

}  // namespace

ParseError::ParseError(std::string file, int line, int column, const std::string& message)
    : std::runtime_error(locate(file, line, column, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(message) {}

}  // namespace bi::gtsp
