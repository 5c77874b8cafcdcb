// The branch-free order statistics give exactly what a sort gives: on random data, on heavy
// ties (quantised ranges), on sorted and reversed runs, at every size around the counting
// threshold, and for repeated ranks; the cone's median and quartiles therefore did not move.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "perception/cues.hpp"
#include "perception/order_statistics.hpp"

namespace bi::perception {
namespace {

std::vector<double> sortedCopy(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v;
}

void expectAsSorted(const std::vector<double>& values, std::vector<std::size_t> ranks) {
  const std::vector<double> sorted = sortedCopy(values);
  std::vector<double> v = values;
  std::vector<double> scratch(values.size());
  std::vector<double> out(ranks.size(), std::numeric_limits<double>::quiet_NaN());
  orderStatistics(v.data(), scratch.data(), v.size(), ranks.data(), ranks.size(), out.data());
  for (std::size_t k = 0; k < ranks.size(); ++k) {
    ASSERT_EQ(out[k], sorted[ranks[k]]) << "n " << values.size() << " rank " << ranks[k];
  }
}

TEST(OrderStatistics, MatchesASortOnRandomTiedAndOrderedData) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 4000; ++trial) {
    const std::size_t n = 1 + rng() % 260;
    const int kind = trial % 5;
    std::vector<double> v(n);
    std::normal_distribution<double> noise(9.0, 0.01);
    for (std::size_t i = 0; i < n; ++i) {
      switch (kind) {
        case 0: v[i] = noise(rng); break;                                      // a flat floor
        case 1: v[i] = std::round(noise(rng) * 100.0) / 100.0; break;         // 1 cm steps
        case 2: v[i] = static_cast<double>(rng() % 3); break;                 // three values
        case 3: v[i] = static_cast<double>(i) * 0.01; break;                  // sorted
        default: v[i] = -static_cast<double>(i) + (i % 7 == 0 ? 40.0 : 0.0);  // reversed
      }
    }
    expectAsSorted(v, {n / 4, n / 2, (3 * n) / 4});
    expectAsSorted(v, {0, n - 1});
    expectAsSorted(v, {n / 2, n / 2});
  }
}

TEST(OrderStatistics, AllEqualAndSingleValues) {
  expectAsSorted({4.0}, {0, 0, 0});
  expectAsSorted(std::vector<double>(100, -2.5), {25, 50, 75});
  std::vector<double> v(300, 1.0);
  v[17] = 0.5;
  expectAsSorted(v, {0, 1, 299});
}

TEST(OrderStatistics, TheConeStatisticsAreTheSortedOnes) {
  // A vertical scan of a noisy floor 9 m below and some clutter: the cone's median and
  // interquartile range are those of the sorted distances.
  ScanPoints points;
  const int rays = 720;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<double> distances;
  const geometry::Vec2 axis(std::cos(-0.5 * geometry::kPi), std::sin(-0.5 * geometry::kPi));
  for (int i = 0; i < rays; ++i) {
    const double bearing = -geometry::kPi + (i + 0.5) * 2.0 * geometry::kPi / rays;
    const geometry::Vec2 dir(std::cos(bearing), std::sin(bearing));
    points.ray_dir.push_back(dir);
    points.bearing.push_back(bearing);
    points.state.push_back(RayState::kReturn);
    const bool down = !(dir.dot(axis) < std::cos(geometry::degToRad(15.0)));
    const auto r = static_cast<float>(down ? (i % 11 == 0 ? 3.0 : 9.0 / -dir.y() + noise(rng)) : 5.0);
    points.range.push_back(r);
    if (down) distances.push_back((points.origin + static_cast<double>(r) * dir).dot(axis));
  }
  points.bearing_step = 2.0 * geometry::kPi / rays;
  points.full_circle = true;
  CueTracker tracker(CueConfig{});
  const ConeStats stats = tracker.cone(points, -0.5 * geometry::kPi, geometry::degToRad(15.0));
  const std::vector<double> sorted = sortedCopy(distances);
  const std::size_t n = sorted.size();
  ASSERT_EQ(stats.count, static_cast<int>(n));
  EXPECT_EQ(stats.median_m, sorted[n / 2]);
  EXPECT_EQ(stats.spread_m, sorted[(3 * n) / 4] - sorted[n / 4]);
  // The same again (the cone's geometry is cached now) and with the other cone in between.
  tracker.cone(points, 0.5 * geometry::kPi, geometry::degToRad(15.0));
  const ConeStats again = tracker.cone(points, -0.5 * geometry::kPi, geometry::degToRad(15.0));
  EXPECT_EQ(again.median_m, stats.median_m);
  EXPECT_EQ(again.count, stats.count);
}

}  // namespace
}  // namespace bi::perception
