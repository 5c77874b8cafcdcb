#pragma once
// Exact order statistics of a small array (the cues' cone medians and quartiles) without
// comparison branches: std::nth_element's partitions branch on every comparison, and on noisy
// distances half of those branches are mispredicted (measured: ≈ 95 per perception step at 360
// rays, the largest share of the step's mispredictions). Here each partition step is a
// branch-free three-way split into a second buffer, and a few returns are ranked by counting.
// The values are those any exact selection gives (the k-th smallest is unique as a value).
// Never allocates.

#include <cstddef>

namespace bi::perception {

// Writes the k-th smallest (0-based) of v[0..n) to out[i] for each k = ranks[i]; `ranks` must
// be ascending and < n (n ≥ 1), at most kMaxOrderRanks of them. `v` and `scratch` (n entries
// each) are overwritten. The values must not be NaN.
constexpr std::size_t kMaxOrderRanks = 8;
void orderStatistics(double* v, double* scratch, std::size_t n, const std::size_t* ranks,
                     std::size_t count, double* out);

}  // namespace bi::perception
