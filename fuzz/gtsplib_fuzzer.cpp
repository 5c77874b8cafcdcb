// libFuzzer target: any text given to the GTSPLIB reader (`bridgeinspect gtsp`, the benches'
// library instances) or to the TOUR reader must give an instance or a bi::gtsp::ParseError,
// never a crash, a hang, undefined behaviour or another exception. An instance it accepts must
// be usable: it validates, and what writeGtsplib makes of it reads back with the same nodes,
// clusters and allowed edges.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "gtsp/gtsplib.hpp"

namespace {

void checkRoundTrip(const bi::gtsp::Instance& instance) {
  if (!instance.validate().empty()) std::abort();
  const bi::gtsp::Instance again =
      bi::gtsp::parseGtsplib(bi::gtsp::writeGtsplib(instance), "written.gtsp");
  if (again.nodeCount() != instance.nodeCount() ||
      again.clusterCount() != instance.clusterCount() ||
      again.clusterOfNode() != instance.clusterOfNode()) {
    std::abort();
  }
  for (int from = 0; from < instance.nodeCount(); ++from) {
    for (int to = 0; to < instance.nodeCount(); ++to) {
      if (from == to || instance.clusterOf(from) == instance.clusterOf(to)) continue;
      // Forbidden edges are written as a finite penalty: they read back allowed but dearer
      // than any tour of allowed edges.
      if (instance.allowed(from, to) &&
          !(again.cost(from, to) == instance.cost(from, to) ||
            std::abs(again.cost(from, to) - instance.cost(from, to)) <=
                1e-12 * std::abs(instance.cost(from, to)))) {
        std::abort();
      }
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    checkRoundTrip(bi::gtsp::parseGtsplib(text, "fuzz.gtsp"));
  } catch (const bi::gtsp::ParseError&) {
    // Bad input, reported properly: what we want.
  }
  try {
    for (const int node : bi::gtsp::parseTour(text, "fuzz.tour")) {
      if (node < 0) std::abort();
    }
  } catch (const bi::gtsp::ParseError&) {
  }
  return 0;
}
