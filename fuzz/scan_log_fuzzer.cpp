// libFuzzer target: any text given to the real-scan log readers (CARMEN FLASER logs, YDLIDAR
// X4 text; perception/scan_readers.hpp) must give scans or a bi::InputError, never a crash, a
// hang, undefined behaviour or another exception. The scans they return must be well formed.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/input_error.hpp"
#include "perception/scan_readers.hpp"

namespace {

void checkScan(const bi::msg::LaserScan& scan) {
  if (scan.ranges.empty() || !std::isfinite(scan.angle_min) ||
      !std::isfinite(scan.angle_increment) || !(scan.range_max > scan.range_min)) {
    std::abort();
  }
  if (!scan.intensities.empty() && scan.intensities.size() != scan.ranges.size()) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    for (const auto& scan : bi::perception::parseCarmenLog(text, "fuzz.log")) checkScan(scan.scan);
  } catch (const bi::InputError&) {
    // Bad input, reported properly: what we want.
  }
  try {
    for (const auto& scan : bi::perception::parseYdlidarLog(text, "fuzz.dat")) checkScan(scan.scan);
  } catch (const bi::InputError&) {
  }
  return 0;
}
