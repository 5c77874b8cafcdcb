#pragma once
// Random, valid model-form bridge descriptions, one per seed: the unit of testing for "any
// bridge the format accepts" (docs/bridge-format.md, "Generated bridges", gives the
// distribution). The same seed gives the same file on every machine: the draws use a
// portable generator (std::mt19937_64) and our own transforms, never the standard library's
// distributions, whose output is implementation-defined.

#include <cstdint>
#include <string>

namespace bi::bridge {

struct GeneratedBridge {
  std::string name;  // "gen-<seed>"
  std::string yaml;  // the description, commented with the values drawn
};

// A description that parseBridge() accepts, for any seed.
GeneratedBridge generateBridge(std::uint64_t seed);

}  // namespace bi::bridge
