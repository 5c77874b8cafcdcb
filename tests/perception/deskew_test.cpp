// Deskewing a scan with the autopilot's attitude stream: a body turning at a steady rate while
// the scanner spins sees a straight surface bent; turned back ray by ray, the returns lie on
// the surface as the body of the newest attitude sample sees it.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "perception/deskew.hpp"
#include "perception/scan_points.hpp"

namespace {

using bi::geometry::Vec2;
using bi::perception::ScanRole;

constexpr int kRays = 720;
constexpr double kScanTime = 0.5;    // s, a 2 Hz rotation
constexpr double kStreamHz = 50.0;   // the simulator's attitude stream

// A scan of `rays` rays starting at t = 0 whose rays have plane angles (in the body frame at
// their own time) angle_i and whose ranges come from `range_at(world_angle)`; the body's plane
// orientation at time t is `turn(t)`.
bi::msg::LaserScan spinScan(const std::function<double(double)>& turn,
                            const std::function<double(double)>& range_at) {
  bi::msg::LaserScan scan;
  scan.stamp_s = 0.0;
  scan.angle_min = -M_PI;
  scan.angle_increment = 2.0 * M_PI / kRays;
  scan.time_increment = kScanTime / kRays;
  scan.scan_time = kScanTime;
  scan.range_min = 0.1;
  scan.range_max = 40.0;
  for (int i = 0; i < kRays; ++i) {
    const double t = i * scan.time_increment;
    const double body_angle = scan.angle_min + i * scan.angle_increment;
    scan.ranges.push_back(static_cast<float>(range_at(body_angle + turn(t))));
  }
  return scan;
}

// The stream from before the scan until `until`: yaw for the horizontal scanner, pitch
// (nose-down positive, so against the vertical plane's angles) for the vertical one.
bi::msg::AttitudeHistory stream(ScanRole role, const std::function<double(double)>& turn, double until) {
  bi::msg::AttitudeHistory history;
  for (double t = -0.3; t <= until + 1e-9 && history.count < bi::msg::AttitudeHistory::kCapacity;
       t += 1.0 / kStreamHz) {
    bi::msg::AttitudeSample& s = history.samples[static_cast<std::size_t>(history.count++)];
    s.stamp_s = t;
    if (role == ScanRole::kHorizontal) {
      s.yaw = bi::geometry::wrapAngle(turn(t));
    } else {
      s.pitch = -turn(t);
    }
  }
  return history;
}

// The largest distance of the returns from the line y = offset (plane frame).
double worstOff(const bi::perception::ScanPoints& points, double offset) {
  double worst = 0.0;
  for (const Vec2& p : points.plane) worst = std::max(worst, std::abs(p.y() - offset));
  return worst;
}

// A wall 3 m to the left (horizontal scan) or a deck 5 m below (vertical scan), seen while the
// body turns at `rate` rad/s; the newest attitude sample is at the scan's end, where the turn
// is zero, so the deskewed returns must lie on the surface as seen from there.
struct Case {
  ScanRole role;
  double offset;  // the surface: y = offset in the plane frame
};

class Deskew : public ::testing::TestWithParam<Case> {};

TEST_P(Deskew, GivenABodyTurningDuringTheScanWhenDeskewedThenTheSurfaceIsStraightAgain) {
  const Case c = GetParam();
  const double rate = 0.2;  // rad/s: 5.7° over the scan
  auto turn = [&](double t) { return rate * (t - kScanTime); };
  auto range_at = [&](double world_angle) {
    const double s = std::sin(world_angle);
    return s * c.offset > 0.1 * std::abs(c.offset) ? c.offset / s : std::nan("");
  };
  const bi::msg::LaserScan scan = spinScan(turn, range_at);
  const auto mount = c.role == ScanRole::kHorizontal ? bi::perception::MountPose::horizontal()
                                                     : bi::perception::MountPose::vertical();
  bi::perception::ScanConverter converter(c.role, mount);
  bi::perception::RegionOfInterest roi;
  roi.max_range_m = 40.0;
  bi::perception::ScanPoints points;
  converter.convert(scan, roi, points);
  ASSERT_GT(points.counts.returns, 300);
  const double skewed = worstOff(points, c.offset);
  EXPECT_GT(skewed, 0.3) << "the turn must bend the raw scan for this test to mean anything";

  bi::perception::ScanDeskew deskew;
  ASSERT_TRUE(deskew.apply(scan, c.role, stream(c.role, turn, kScanTime), points));
  EXPECT_LT(worstOff(points, c.offset), 0.01);
  // Every ray turned with its return: the reconstruction from range and direction agrees.
  for (std::size_t k = 0; k < points.plane.size(); ++k) {
    const auto ray = static_cast<std::size_t>(points.index[k]);
    const Vec2 again = points.origin + static_cast<double>(points.range[ray]) * points.ray_dir[ray];
    ASSERT_LT((again - points.plane[k]).norm(), 1e-9);
  }
  EXPECT_TRUE(std::isnan(points.bearing_step));

  // The plain table is put back before the next conversion (not rebuilt): no leftover turn.
  auto still = [](double) { return 0.0; };
  const bi::msg::LaserScan level = spinScan(still, range_at);
  deskew.restore(points);
  EXPECT_FALSE(std::isnan(points.bearing_step));
  converter.convert(level, roi, points);
  EXPECT_LT(worstOff(points, c.offset), 1e-5);  // float ranges
  // A still body leaves the points as they are, and says they are in the body of now.
  const auto before = points.plane;
  ASSERT_TRUE(deskew.apply(level, c.role, stream(c.role, still, kScanTime), points));
  EXPECT_EQ(points.plane, before);
}

INSTANTIATE_TEST_SUITE_P(BothScanners, Deskew,
                         ::testing::Values(Case{ScanRole::kHorizontal, 3.0},
                                           Case{ScanRole::kVertical, -5.0}));

TEST(DeskewRefusal, GivenNoStreamOrAStreamThatDoesNotCoverTheScanWhenDeskewedThenPointsStayAsTheyWere) {
  auto turn = [](double t) { return 0.2 * t; };
  auto range_at = [](double a) { return std::sin(a) > 0.1 ? 3.0 / std::sin(a) : std::nan(""); };
  const bi::msg::LaserScan scan = spinScan(turn, range_at);
  bi::perception::ScanConverter converter(ScanRole::kHorizontal, bi::perception::MountPose::horizontal());
  bi::perception::ScanPoints points;
  converter.convert(scan, {}, points);
  const auto before = points.plane;

  bi::perception::ScanDeskew deskew;
  EXPECT_FALSE(deskew.apply(scan, ScanRole::kHorizontal, {}, points));
  // The stream ends 0.2 s before the scan does.
  EXPECT_FALSE(deskew.apply(scan, ScanRole::kHorizontal,
                            stream(ScanRole::kHorizontal, turn, kScanTime - 0.2), points));
  // A scan without timing cannot be placed in the stream.
  bi::msg::LaserScan untimed = scan;
  untimed.time_increment = 0.0;
  EXPECT_FALSE(deskew.apply(untimed, ScanRole::kHorizontal,
                            stream(ScanRole::kHorizontal, turn, kScanTime), points));
  untimed.time_increment = std::nan("");
  EXPECT_FALSE(deskew.apply(untimed, ScanRole::kHorizontal,
                            stream(ScanRole::kHorizontal, turn, kScanTime), points));
  // A corrupt sample in the stream: a NaN angle, or a NaN stamp.
  for (const bool bad_stamp : {false, true}) {
    auto corrupt = stream(ScanRole::kHorizontal, turn, kScanTime);
    auto& sample = corrupt.samples[static_cast<std::size_t>(corrupt.count / 2)];
    (bad_stamp ? sample.stamp_s : sample.yaw) = std::nan("");
    EXPECT_FALSE(deskew.apply(scan, ScanRole::kHorizontal, corrupt, points)) << bad_stamp;
  }
  deskew.restore(points);  // nothing was turned: nothing to put back
  EXPECT_EQ(points.plane, before);
}

TEST(DeskewWrap, GivenAYawStreamCrossingPiWhenDeskewedThenTheTurnIsTheShortWayRound) {
  // The body turns through ±π during the scan: the stream's yaw jumps by 2π, the turn does not.
  auto turn = [](double t) { return M_PI - 0.05 + 0.2 * t; };
  auto range_at = [](double a) { return std::sin(a) > 0.1 ? 3.0 / std::sin(a) : std::nan(""); };
  auto body_turn = [&](double t) { return turn(t) - turn(kScanTime); };
  const bi::msg::LaserScan scan = spinScan(body_turn, range_at);
  bi::perception::ScanConverter converter(ScanRole::kHorizontal, bi::perception::MountPose::horizontal());
  bi::perception::RegionOfInterest roi;
  roi.max_range_m = 40.0;
  bi::perception::ScanPoints points;
  converter.convert(scan, roi, points);
  bi::perception::ScanDeskew deskew;
  ASSERT_TRUE(deskew.apply(scan, ScanRole::kHorizontal,
                           stream(ScanRole::kHorizontal, turn, kScanTime), points));
  EXPECT_LT(worstOff(points, 3.0), 0.01);
}

}  // namespace
