#include "perception/order_statistics.hpp"

#include <algorithm>

namespace bi::perception {
namespace {

// Up to this many values are ranked by counting (m² branch-free comparisons) instead of split.
constexpr std::size_t kCountingSize = 16;

// The ranks ranks[k0..k1) of v[0..m) by counting: v[i] is the r-th smallest when fewer than r+1
// values lie below it and more than r lie at or below it.
void rankByCounting(const double* v, std::size_t m, const std::size_t* ranks, std::size_t k0,
                    std::size_t k1, std::size_t base, double* out) {
  for (std::size_t k = k0; k < k1; ++k) out[k] = v[0];
  for (std::size_t i = 0; i < m; ++i) {
    std::size_t below = 0;
    std::size_t at_or_below = 0;
    for (std::size_t j = 0; j < m; ++j) {
      below += v[j] < v[i] ? 1 : 0;
      at_or_below += v[j] <= v[i] ? 1 : 0;
    }
    for (std::size_t k = k0; k < k1; ++k) {
      const std::size_t r = ranks[k] - base;
      out[k] = below <= r && r < at_or_below ? v[i] : out[k];
    }
  }
}

}  // namespace

void orderStatistics(double* v, double* scratch, std::size_t n, const std::size_t* ranks,
                     std::size_t count, double* out) {
  if (n == 0 || count == 0) return;
  count = std::min(count, kMaxOrderRanks);
  struct Task {
    double* values;  // [lo, hi) of this buffer
    double* other;
    std::size_t lo, hi;
    std::size_t k0, k1;  // the ranks ranks[k0..k1) lie in [lo, hi)
  };
  // Every task holds at least one rank and the ranks are split, so at most `count` are open.
  Task stack[kMaxOrderRanks + 1];
  std::size_t open = 0;
  stack[open++] = {v, scratch, 0, n, 0, count};
  // Each split removes at least its pivot; past this many values visited (a run of bad pivots)
  // the rest is left to std::nth_element.
  std::size_t budget = 8 * n + 64;
  while (open > 0) {
    const Task t = stack[--open];
    double* values = t.values;
    const std::size_t m = t.hi - t.lo;
    if (m <= kCountingSize) {
      rankByCounting(values + t.lo, m, ranks, t.k0, t.k1, t.lo, out);
      continue;
    }
    if (budget < m) {
      for (std::size_t k = t.k0; k < t.k1; ++k) {
        std::nth_element(values + t.lo, values + ranks[k], values + t.hi);
        out[k] = values[ranks[k]];
      }
      continue;
    }
    budget -= m;
    const double a = values[t.lo];
    const double b = values[t.lo + m / 2];
    const double c = values[t.hi - 1];
    const double pivot = std::max(std::min(a, b), std::min(std::max(a, b), c));
    // Below the pivot to the front, above it to the back; each value is written to both ends
    // and only one of them advances (the other slot is written again later).
    double* split = t.other;
    std::size_t below = t.lo;
    std::size_t above = t.hi;
    for (std::size_t i = t.lo; i < t.hi; ++i) {
      const double x = values[i];
      split[below] = x;
      split[above - 1] = x;
      below += x < pivot ? 1 : 0;
      above -= pivot < x ? 1 : 0;
    }
    // [t.lo, below): below the pivot; [below, above): equal to it; [above, t.hi): above.
    std::size_t k = t.k0;
    while (k < t.k1 && ranks[k] < below) ++k;
    const std::size_t first_equal = k;
    while (k < t.k1 && ranks[k] < above) out[k++] = pivot;
    if (k < t.k1) stack[open++] = {split, values, above, t.hi, k, t.k1};
    if (first_equal > t.k0) stack[open++] = {split, values, t.lo, below, t.k0, first_equal};
  }
}

}  // namespace bi::perception
