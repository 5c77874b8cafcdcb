#pragma once
// Throws bi::InputError from one out-of-line place. g++ 12 at -O3 reports a false -Wrestrict
// inside core's inline formatLocated() wherever it gets inlined into a large function; keeping
// the construction here keeps that to one translation unit.

#include <string>

namespace bi::planning {

[[noreturn]] void throwInputError(const std::string& file, int line, int column,
                                  const std::string& field, const std::string& message);
[[noreturn]] inline void throwInputError(const std::string& file, const std::string& message) {
  throwInputError(file, 0, 0, std::string(), message);
}

}  // namespace bi::planning
