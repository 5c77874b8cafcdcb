// Its own binary: replaces the global operator new to count allocations, proving that a
// warmed-up perception step allocates nothing.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>

#include "perception/perception.hpp"
#include "scenes.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// The replacements pair malloc with free throughout. GCC 12 at -O1 inlines the replaced new
// into gtest's factories and then misreports the matching delete as mismatched.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace {

using bi::perception::SurfaceKind;

TEST(Allocation, GivenWarmedUpPerceptionWhenSteppingThenNoAllocation) {
  std::mt19937_64 rng(7);
  bi::test::Clutter clutter;
  clutter.ground = clutter.vegetation = clutter.column_behind = true;
  std::vector<bi::msg::SensorFrame> frames;
  for (int i = 0; i < 6; ++i) {
    bi::test::GirderTruth truth;
    truth.standoff_m = 3.0 + i;
    const auto girder = bi::test::makeGirderScene(truth, clutter, rng);
    const auto column = bi::test::makeColumnScene({}, clutter, rng);
    bi::test::ScanSpec spec;
    spec.rays = i % 2 == 0 ? 1000 : 360;
    spec.dropout = 0.1;
    bi::msg::SensorFrame frame;
    frame.horizontal = bi::test::renderScan(i < 3 ? girder.horizontal : column.horizontal, spec, rng);
    frame.vertical = bi::test::renderScan(i < 3 ? girder.vertical : column.vertical, spec, rng);
    frame.horizontal_fresh = frame.vertical_fresh = true;
    frames.push_back(frame);
  }
  bi::perception::Perception perception;
  // Warm up: every kind on the largest scans.
  for (const auto& frame : frames) {
    for (int k = 0; k < bi::perception::kSurfaceKindCount; ++k) {
      perception.step(frame, static_cast<SurfaceKind>(k));
    }
  }
  const long before = g_allocations.load();
  int valid = 0;
  for (int round = 0; round < 3; ++round) {
    for (const auto& frame : frames) {
      for (int k = 0; k < bi::perception::kSurfaceKindCount; ++k) {
        valid += perception.step(frame, static_cast<SurfaceKind>(k)).fix.valid ? 1 : 0;
      }
      valid += perception.processSingle(frame.vertical, SurfaceKind::kGirder).fix.valid ? 1 : 0;
    }
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(valid, 0);  // it did real work
}

// In flight each frame carries the gyro's heading and the attitude stream: the deskew and the
// heading filter run too, and must not allocate either.
TEST(Allocation, GivenFlightFramesWithTheAttitudeStreamWhenSteppingThenNoAllocation) {
  std::mt19937_64 rng(11);
  std::vector<bi::msg::SensorFrame> frames;
  for (int i = 0; i < 12; ++i) {
    bi::test::GirderTruth truth;
    truth.standoff_m = 4.5 + 0.05 * i;
    const auto girder = bi::test::makeGirderScene(truth, {}, rng);
    bi::test::ScanSpec spec;
    spec.rays = i % 2 == 0 ? 1000 : 360;
    const double t = 0.5 * (i + 1);
    bi::msg::SensorFrame frame;
    frame.stamp_s = t;
    frame.horizontal = bi::test::renderScan(girder.horizontal, spec, rng);
    frame.vertical = bi::test::renderScan(girder.vertical, spec, rng);
    for (bi::msg::LaserScan* scan : {&frame.horizontal, &frame.vertical}) {
      scan->stamp_s = t - 0.5;
      scan->time_increment = 0.5 / static_cast<double>(scan->ranges.size());
    }
    frame.horizontal_fresh = frame.vertical_fresh = true;
    frame.imu.stamp_s = t;
    frame.imu.yaw_integrated = 0.01 * t;
    bi::msg::AttitudeHistory& history = frame.attitude;
    for (int k = 0; k < 60; ++k) {
      bi::msg::AttitudeSample& sample = history.samples[static_cast<std::size_t>(k)];
      sample.stamp_s = t - 1.18 + 0.02 * k;
      sample.pitch = 0.02 * std::sin(3.0 * sample.stamp_s);
      sample.yaw = 0.01 * sample.stamp_s;
    }
    history.count = 60;
    frames.push_back(frame);
  }
  bi::perception::Perception perception;
  for (const auto& frame : frames) perception.step(frame, SurfaceKind::kGirder);  // warm up
  const long before = g_allocations.load();
  int valid = 0;
  int deskewed = 0;
  for (int round = 0; round < 3; ++round) {
    for (const auto& frame : frames) {
      valid += perception.step(frame, SurfaceKind::kGirder).fix.valid ? 1 : 0;
      // A deskewed scan's bearings are no longer an even grid.
      deskewed += std::isnan(perception.verticalPoints().bearing_step) ? 1 : 0;
    }
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(valid, 0);
  EXPECT_EQ(deskewed, 3 * static_cast<int>(frames.size()));
}

}  // namespace
