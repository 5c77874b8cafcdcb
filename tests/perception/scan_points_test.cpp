#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "perception/scan_points.hpp"

namespace {

using bi::perception::MountPose;
using bi::perception::RayState;
using bi::perception::RegionOfInterest;
using bi::perception::ScanConverter;
using bi::perception::ScanPoints;
using bi::perception::ScanRole;

bi::msg::LaserScan fourRays() {
  bi::msg::LaserScan scan;
  scan.angle_min = 0.0;
  scan.angle_increment = 0.5 * M_PI;
  scan.range_min = 0.2;
  scan.range_max = 30.0;
  scan.ranges = {2.0F, 3.0F, 4.0F, 5.0F};
  return scan;
}

TEST(ScanPoints, GivenInvalidReturnsWhenConvertedThenEachIsDroppedAndCounted) {
  bi::msg::LaserScan scan;
  scan.angle_min = -1.0;
  scan.angle_increment = 0.1;
  scan.range_min = 0.2;
  scan.range_max = 30.0;
  const float inf = std::numeric_limits<float>::infinity();
  scan.ranges = {std::numeric_limits<float>::quiet_NaN(), inf, -inf, 0.0F, 1e-39F, 0.1F,
                 31.0F, 5.0F, 6.0F};
  ScanConverter converter(ScanRole::kHorizontal, MountPose::horizontal());
  ScanPoints points;
  RegionOfInterest roi;
  roi.min_range_m = 0.0;
  roi.max_range_m = 100.0;
  converter.convert(scan, roi, points);
  EXPECT_EQ(points.counts.rays, 9);
  EXPECT_EQ(points.counts.returns, 2);
  EXPECT_EQ(points.counts.no_return, 5);  // NaN, +inf, 0, denormal, beyond range_max
  EXPECT_EQ(points.counts.too_near, 2);   // -inf, below range_min
  ASSERT_EQ(points.plane.size(), 2U);
  EXPECT_EQ(points.index[0], 7);
  for (const auto& p : points.plane) EXPECT_TRUE(p.allFinite());
  EXPECT_EQ(points.state[2], RayState::kTooNear);
  EXPECT_EQ(points.state[3], RayState::kNoReturn);
}

TEST(ScanPoints, GivenRegionWhenConvertedThenRangeAndBearingLimitsApply) {
  ScanConverter converter(ScanRole::kHorizontal, MountPose::horizontal());
  ScanPoints points;
  RegionOfInterest roi;
  roi.min_range_m = 2.5;
  roi.max_range_m = 4.5;
  roi.min_bearing_rad = -0.1;
  roi.max_bearing_rad = 2.0;
  converter.convert(fourRays(), roi, points);
  EXPECT_EQ(points.counts.too_near, 1);        // 2 m
  EXPECT_EQ(points.counts.returns, 1);         // 3 m at 90°
  EXPECT_EQ(points.counts.outside_window, 1);  // 4 m at 180°
  EXPECT_EQ(points.counts.beyond_region, 1);   // 5 m
}

TEST(ScanPoints, GivenVerticalMountWhenConvertedThenAnglesRunFromXTowardsZ) {
  const MountPose mount = MountPose::vertical({0.1, 0.0, -0.2});
  ScanConverter converter(ScanRole::kVertical, mount);
  ScanPoints points;
  RegionOfInterest roi;
  roi.min_range_m = 0.0;
  converter.convert(fourRays(), roi, points);
  ASSERT_EQ(points.plane.size(), 4U);
  EXPECT_NEAR(points.plane[0].x(), 2.1, 1e-9);   // 0 rad: forward
  EXPECT_NEAR(points.plane[0].y(), -0.2, 1e-9);
  EXPECT_NEAR(points.plane[1].x(), 0.1, 1e-9);   // +90°: up
  EXPECT_NEAR(points.plane[1].y(), 2.8, 1e-9);
  const auto body = bi::perception::bodyPoints(fourRays(), mount);
  ASSERT_EQ(body.size(), 4U);
  EXPECT_NEAR(body[1].z(), 2.8, 1e-9);
  EXPECT_NEAR(body[1].y(), 0.0, 1e-9);
  EXPECT_NEAR(body[3].z(), -5.2, 1e-9);  // 270°: down
}

TEST(ScanPoints, GivenMalformedGeometryWhenConvertedThenNoReturnsAndNoCrash) {
  ScanConverter converter(ScanRole::kHorizontal, MountPose::horizontal());
  ScanPoints points;
  for (double increment : {0.0, std::nan(""), 1e300}) {
    auto scan = fourRays();
    scan.angle_increment = increment;
    converter.convert(scan, {}, points);
    EXPECT_EQ(points.counts.returns, 0);
    EXPECT_EQ(points.counts.no_return, 4);
  }
  auto scan = fourRays();
  scan.range_max = std::nan("");
  converter.convert(scan, {}, points);
  EXPECT_EQ(points.counts.returns, 0);
  scan = fourRays();
  scan.ranges.clear();
  converter.convert(scan, {}, points);
  EXPECT_EQ(points.counts.rays, 0);
}

TEST(ScanPoints, GivenFullCircleWhenConvertedThenFlaggedSoWrapAroundIsContinuity) {
  bi::msg::LaserScan scan;
  scan.angle_min = -M_PI;
  scan.angle_increment = 2.0 * M_PI / 360.0;
  scan.range_min = 0.1;
  scan.range_max = 40.0;
  scan.ranges.assign(360, 5.0F);
  ScanConverter converter(ScanRole::kHorizontal, MountPose::horizontal());
  ScanPoints points;
  converter.convert(scan, {}, points);
  EXPECT_TRUE(points.full_circle);
  scan.ranges.resize(180);
  converter.convert(scan, {}, points);
  EXPECT_FALSE(points.full_circle);
}

}  // namespace
