#pragma once
// Two doubles in the lanes of one register (the GCC and Clang vector extension): the hot passes
// handle two returns at a time, each lane doing exactly the scalar operations, so the results
// are the same to the bit. Unlike Eigen's packets, this stays cheap unoptimised and under the
// sanitizers (the tests' build), where Eigen's expression temporaries each cost a call.

#include <bit>
#include <cstdint>

namespace bi::perception {

using Lanes = double __attribute__((vector_size(16)));

// std::max lane by lane: b where a < b, else a.
inline Lanes lanesMax(Lanes a, Lanes b) { return a < b ? b : a; }

// std::abs lane by lane: the sign bit cleared.
inline Lanes lanesAbs(Lanes a) {
  using Bits = std::uint64_t __attribute__((vector_size(16)));
  constexpr std::uint64_t kMagnitude = ~(std::uint64_t{1} << 63);
  const Bits magnitude = {kMagnitude, kMagnitude};
  return std::bit_cast<Lanes>(std::bit_cast<Bits>(a) & magnitude);
}

}  // namespace bi::perception
