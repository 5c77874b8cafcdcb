// The straight-down and straight-up cones of the cues: their median and interquartile range
// are those of the sorted distances, and stay so when the cone's axis and ray windows are
// reused from the last step (CueTracker keeps them per bearing and scan geometry).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "perception/cues.hpp"

namespace bi::perception {
namespace {

std::vector<double> sortedCopy(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v;
}

TEST(Cones, MedianAndQuartilesAreTheSortedDistancesAlsoOnceTheGeometryIsCached) {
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
  // The same again (the cone's geometry is kept now) and with the other cone in between.
  tracker.cone(points, 0.5 * geometry::kPi, geometry::degToRad(15.0));
  const ConeStats again = tracker.cone(points, -0.5 * geometry::kPi, geometry::degToRad(15.0));
  EXPECT_EQ(again.median_m, stats.median_m);
  EXPECT_EQ(again.count, stats.count);
  // A scan of another geometry (half the rays, shifted by half a step) is not read through
  // the old windows: its cone holds its own rays.
  ScanPoints coarse;
  for (int i = 0; i < rays / 2; ++i) {
    const double bearing = -geometry::kPi + (i + 0.25) * 4.0 * geometry::kPi / rays;
    coarse.ray_dir.emplace_back(std::cos(bearing), std::sin(bearing));
    coarse.bearing.push_back(bearing);
    coarse.state.push_back(RayState::kReturn);
    coarse.range.push_back(4.0F);
  }
  coarse.bearing_step = 4.0 * geometry::kPi / rays;
  coarse.full_circle = true;
  int in_cone = 0;
  for (const geometry::Vec2& dir : coarse.ray_dir) {
    in_cone += dir.dot(axis) < std::cos(geometry::degToRad(15.0)) ? 0 : 1;
  }
  const ConeStats other = tracker.cone(coarse, -0.5 * geometry::kPi, geometry::degToRad(15.0));
  EXPECT_EQ(other.rays, in_cone);
  EXPECT_EQ(other.count, in_cone);
}

}  // namespace
}  // namespace bi::perception
