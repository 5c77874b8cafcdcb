// g++ 12's -Wrestrict false positive on std::string concatenation (GCC bug 105329) fires in
// core/input_error.hpp's inline formatter when inlined here.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include "planning/throw_input_error.hpp"

#include "core/input_error.hpp"

namespace bi::planning {

void throwInputError(const std::string& file, int line, int column, const std::string& field,
                     const std::string& message) {
  throw InputError({file, line, column}, field, message);
}

}  // namespace bi::planning
