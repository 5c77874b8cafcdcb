#include "mission/localization_figures.hpp"

#include <algorithm>
#include <cmath>

namespace bi::mission {
namespace {

// The sample nearest in time to t (the log is in time order).
const TrajectorySample* sampleAt(const std::vector<TrajectorySample>& trajectory, double t) {
  if (trajectory.empty() || !std::isfinite(t)) return nullptr;
  auto it = std::lower_bound(trajectory.begin(), trajectory.end(), t,
                             [](const TrajectorySample& s, double time) { return s.t_s < time; });
  if (it == trajectory.end()) return &trajectory.back();
  if (it != trajectory.begin() && std::abs(std::prev(it)->t_s - t) < std::abs(it->t_s - t)) --it;
  return &*it;
}

// Linear interpolation between order statistics (the type 7 quantile of R and NumPy).
double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const double h = q * static_cast<double>(values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

}  // namespace

void measureLocalization(const MissionLog& log, const planning::Plan& plan, MissionResult& result) {
  double sum2 = 0.0;
  double max = 0.0;
  std::size_t n = 0;
  for (const TrajectorySample& s : log.trajectory) {
    if (!s.localized_position.allFinite()) continue;
    const double e = (s.localized_position - s.position).norm();
    sum2 += e * e;
    max = std::max(max, e);
    ++n;
  }
  if (n > 0) {
    result.localization_rms_m = std::sqrt(sum2 / static_cast<double>(n));
    result.localization_max_m = max;
  }
  result.hop_arrival_errors_m.clear();
  const std::size_t legs = std::min(result.legs.size(), plan.legs.size());
  for (std::size_t i = 0; i < legs; ++i) {
    if (plan.legs[i].kind != planning::LegKind::Hop) continue;
    const TrajectorySample* end = sampleAt(log.trajectory, result.legs[i].end_s);
    if (!end) continue;
    result.hop_arrival_errors_m.push_back((end->position - plan.legs[i].exit.position).norm());
  }
  if (!result.hop_arrival_errors_m.empty()) {
    result.hop_arrival_median_m = quantile(result.hop_arrival_errors_m, 0.5);
    result.hop_arrival_p90_m = quantile(result.hop_arrival_errors_m, 0.9);
  }
}

}  // namespace bi::mission
