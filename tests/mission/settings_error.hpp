#pragma once
// The message a mission file's text is refused with ("" when it parses), for tests of the
// settings' errors.

#include <string>

#include "core/input_error.hpp"
#include "mission/settings.hpp"

namespace bi::test {

inline std::string settingsErrorOf(const std::string& text) {
  try {
    mission::parseMissionSettings(text, "m.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace bi::test
