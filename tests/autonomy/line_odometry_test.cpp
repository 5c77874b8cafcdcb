// The hop's odometry: the structure in view corrects the drifting velocity estimate along the
// directions its lines constrain, and only there.

#include "autonomy/line_odometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "geometry/types.hpp"

namespace bi::autonomy {
namespace {

using geometry::Vec2;
using geometry::Vec3;
using perception::LineSegment;
using perception::LineSet;
using perception::ScanRole;

LineOdometry makeOdometry(const LineOdometryConfig& config = {}) {
  return LineOdometry(config, perception::MountPose::horizontal(),
                      perception::MountPose::vertical());
}

// A straight piece of surface in a scan plane at distance `rho` along direction `theta`,
// spanning offsets [from, to] along its direction; `end_edge` at `to` when given.
LineSegment segment(double rho, double theta, double from, double to, bool start_edge = false,
                    bool end_edge = false) {
  LineSegment s;
  s.line = {rho, theta};
  s.direction = s.line.direction();
  s.start_offset_m = from;
  s.end_offset_m = to;
  s.start = s.line.foot() + from * s.direction;
  s.end = s.line.foot() + to * s.direction;
  s.support = 40;
  s.start_edge_seen = start_edge;
  s.start_edge_m = start_edge ? from : perception::kNaN;
  s.end_edge_seen = end_edge;
  s.end_edge_m = end_edge ? to : perception::kNaN;
  return s;
}

LineSet lines(std::vector<LineSegment> segments) {
  LineSet set;
  for (const LineSegment& s : segments) set.lines[static_cast<std::size_t>(set.count++)] = s;
  return set;
}

// The drone really hovers 5 m from a wall ahead (+x, the world's x at yaw 0) while its
// velocity estimate says it moves towards the wall and along it at 0.1 m/s each.
TEST(LineOdometry, AWallInViewCancelsTheDriftAcrossItAndOnlyThat) {
  LineOdometry odometry = makeOdometry();
  const Vec3 biased(0.1, 0.1, 0.0);
  for (int k = 0; k <= 80; ++k) {  // 40 s at 2 Hz
    const double t = 0.5 * k;
    if (k > 0) odometry.predict(biased, 0.5);
    odometry.correct(ScanRole::kHorizontal, lines({segment(5.0, 0.0, -6.0, 6.0)}), 0.0, t);
  }
  EXPECT_NEAR(odometry.position().x(), 0.0, 0.05);  // would be 4 m by the estimate alone
  EXPECT_NEAR(odometry.position().y(), 4.0, 1e-9);  // along the wall: nothing to see
  EXPECT_EQ(odometry.landmarks(), 1);
  EXPECT_EQ(odometry.matched(), 1);
}

// The wall's end (a pier's corner) pins the drone along the wall too.
TEST(LineOdometry, ASeenEdgeCancelsTheDriftAlongTheSurface) {
  LineOdometry odometry = makeOdometry();
  for (int k = 0; k <= 80; ++k) {
    const double t = 0.5 * k;
    if (k > 0) odometry.predict(Vec3(0.0, 0.1, 0.0), 0.5);
    odometry.correct(ScanRole::kHorizontal, lines({segment(5.0, 0.0, -2.0, 1.5, true, true)}),
                     0.0, t);
  }
  // A constant bias leaves a lag of a few centimetres: the filter has no bias state.
  EXPECT_NEAR(odometry.position().y(), 0.0, 0.15);
}

// Moving for real, the distance changes as predicted: the estimate stands.
TEST(LineOdometry, TrueMotionTowardsAWallIsKept) {
  LineOdometry odometry = makeOdometry();
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.5 * k;
    if (k > 0) odometry.predict(Vec3(0.2, 0.0, 0.0), 0.5);
    odometry.correct(ScanRole::kHorizontal, lines({segment(8.0 - 0.1 * k, 0.0, -6.0, 6.0)}), 0.0,
                     t);
  }
  EXPECT_NEAR(odometry.position().x(), 2.0, 1e-6);
}

// The vertical scan's ground below (θ = −90° in its x–z plane) holds the height; the body's yaw
// does not matter for it.
TEST(LineOdometry, TheGroundBelowCancelsAVerticalDrift) {
  LineOdometry odometry = makeOdometry();
  const double yaw = geometry::degToRad(70.0);
  for (int k = 0; k <= 60; ++k) {
    const double t = 0.5 * k;
    if (k > 0) odometry.predict(Vec3(0.0, 0.0, 0.5 + 0.1), 0.5);  // climbs 0.5 m/s, thinks 0.6
    odometry.correct(ScanRole::kVertical,
                     lines({segment(3.0 + 0.25 * k, -0.5 * geometry::kPi, -8.0, 8.0)}), yaw, t);
  }
  EXPECT_NEAR(odometry.position().z(), 15.0, 0.1);  // 18 m by the estimate
}

// A line further from every landmark than the gate is another surface: it corrects nothing.
// Just beyond the gate it is most likely the same one, predicted wrong: it replaces it; far
// beyond, it is a landmark of its own.
TEST(LineOdometry, ALineBeyondTheGateCorrectsNothing) {
  LineOdometry odometry = makeOdometry();
  odometry.correct(ScanRole::kHorizontal, lines({segment(5.0, 0.0, -6.0, 6.0)}), 0.0, 0.0);
  odometry.predict(Vec3::Zero(), 0.5);
  Vec3 moved =
      odometry.correct(ScanRole::kHorizontal, lines({segment(5.5, 0.0, -6.0, 6.0)}), 0.0, 0.5);
  EXPECT_TRUE(moved.isZero());
  EXPECT_EQ(odometry.matched(), 0);
  EXPECT_EQ(odometry.landmarks(), 1);
  odometry.predict(Vec3::Zero(), 0.5);
  moved = odometry.correct(ScanRole::kHorizontal, lines({segment(7.0, 0.0, -6.0, 6.0)}), 0.0, 1.0);
  EXPECT_TRUE(moved.isZero());
  EXPECT_EQ(odometry.landmarks(), 2);
}

// Two known parallel surfaces both within the gate of a line: which one it is, is a guess.
TEST(LineOdometry, AnAmbiguousLineCorrectsNothing) {
  LineOdometry odometry = makeOdometry();
  odometry.correct(ScanRole::kHorizontal,
                   lines({segment(5.0, 0.0, -6.0, 0.0), segment(5.35, 0.0, 1.0, 6.0)}), 0.0, 0.0);
  EXPECT_EQ(odometry.landmarks(), 2);
  odometry.predict(Vec3::Zero(), 1.0);
  const Vec3 moved =
      odometry.correct(ScanRole::kHorizontal, lines({segment(5.17, 0.0, -6.0, 6.0)}), 0.0, 1.0);
  EXPECT_TRUE(moved.isZero());
  EXPECT_EQ(odometry.matched(), 0);
}

// The horizontal scan's lines are vertical planes: they say nothing about the height, and a
// vertical scan's line is not matched with a horizontal scan's landmark.
TEST(LineOdometry, EachScanMatchesItsOwnLandmarks) {
  LineOdometry odometry = makeOdometry();
  odometry.correct(ScanRole::kHorizontal, lines({segment(5.0, 0.0, -6.0, 6.0)}), 0.0, 0.0);
  odometry.predict(Vec3(0.1, 0.0, 0.1), 1.0);
  odometry.correct(ScanRole::kVertical, lines({segment(5.0, 0.0, -6.0, 6.0)}), 0.0, 1.0);
  EXPECT_EQ(odometry.matched(), 0);
  EXPECT_NEAR(odometry.position().z(), 0.1, 1e-12);
}

TEST(LineOdometry, LandmarksUnseenForTheForgetTimeAreDropped) {
  LineOdometryConfig config;
  config.forget_s = 2.0;
  LineOdometry odometry = makeOdometry(config);
  odometry.correct(ScanRole::kHorizontal, lines({segment(5.0, 0.0, -6.0, 6.0)}), 0.0, 0.0);
  EXPECT_EQ(odometry.landmarks(), 1);
  odometry.correct(ScanRole::kHorizontal, LineSet{}, 0.0, 1.5);
  EXPECT_EQ(odometry.landmarks(), 1);
  odometry.correct(ScanRole::kHorizontal, LineSet{}, 0.0, 2.5);
  EXPECT_EQ(odometry.landmarks(), 0);
}

// Short pieces and thinly supported lines are clutter, not landmarks.
TEST(LineOdometry, ShortOrThinLinesAreNotLandmarks) {
  LineOdometry odometry = makeOdometry();
  LineSegment thin = segment(5.0, 0.0, -6.0, 6.0);
  thin.support = 5;
  odometry.correct(ScanRole::kHorizontal, lines({segment(4.0, 1.0, 0.0, 0.5), thin}), 0.0, 0.0);
  EXPECT_EQ(odometry.landmarks(), 0);
}

TEST(LineOdometry, DisabledItOnlyDeadReckons) {
  LineOdometryConfig config;
  config.enabled = false;
  LineOdometry odometry = makeOdometry(config);
  for (int k = 0; k <= 10; ++k) {
    if (k > 0) odometry.predict(Vec3(0.1, 0.0, 0.0), 0.5);
    EXPECT_TRUE(odometry
                    .correct(ScanRole::kHorizontal, lines({segment(5.0, 0.0, -6.0, 6.0)}), 0.0,
                             0.5 * k)
                    .isZero());
  }
  EXPECT_NEAR(odometry.position().x(), 0.5, 1e-12);
}

// From a raw scan: a wall 6 m ahead of the horizontal scanner, the drone drifting towards it
// by its estimate alone.
msg::LaserScan wallScan(double distance_m) {
  msg::LaserScan scan;
  scan.angle_min = -geometry::kPi;
  scan.angle_increment = 2.0 * geometry::kPi / 360.0;
  scan.range_min = 0.1;
  scan.range_max = 40.0;
  for (int i = 0; i < 360; ++i) {
    const double a = scan.angle_min + i * scan.angle_increment;
    const double c = std::cos(a);
    const double r = distance_m / c;
    scan.ranges.push_back(c > 0.3 && r < 40.0 ? static_cast<float>(r)
                                              : std::numeric_limits<float>::infinity());
  }
  return scan;
}

TEST(LineOdometry, FindsItsOwnLinesInARawScan) {
  LineOdometry odometry = makeOdometry();
  const msg::LaserScan scan = wallScan(6.0);
  for (int k = 0; k <= 20; ++k) {
    if (k > 0) odometry.predict(Vec3(0.1, 0.0, 0.0), 0.5);
    odometry.correct(ScanRole::kHorizontal, scan, 0.0, 0.5 * k);
  }
  EXPECT_GE(odometry.matched(), 1);
  EXPECT_NEAR(odometry.position().x(), 0.0, 0.05);  // 1 m by the estimate
}

// The ground below a vertical scanner mounted upside down (its +y towards body −z), beside a
// horizontal one with the same scan geometry, climbing at 0.5 m/s while the estimate says 0.6:
// each converter keeps its own ray directions, or the ground would be seen above, coming closer.
msg::LaserScan groundBelowFlipped(double height_m) {
  msg::LaserScan scan = wallScan(6.0);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const double s = std::sin(a);  // sensor +y is body −z: the ground lies along it
    scan.ranges[i] =
        s > 0.3 ? static_cast<float>(height_m / s) : std::numeric_limits<float>::infinity();
  }
  return scan;
}

TEST(LineOdometry, EachScannerKeepsItsOwnMount) {
  perception::MountPose flipped;
  flipped.sensor_to_body.linear() =
      Eigen::AngleAxisd(-0.5 * geometry::kPi, Vec3::UnitX()).toRotationMatrix();
  LineOdometry odometry({}, perception::MountPose::horizontal(), flipped);
  const msg::LaserScan wall = wallScan(6.0);
  for (int k = 0; k <= 20; ++k) {
    if (k > 0) odometry.predict(Vec3(0.0, 0.0, 0.6), 0.5);
    odometry.correct(ScanRole::kHorizontal, wall, 0.0, 0.5 * k);
    odometry.correct(ScanRole::kVertical, groundBelowFlipped(3.0 + 0.25 * k), 0.0, 0.5 * k);
  }
  EXPECT_NEAR(odometry.position().z(), 5.0, 0.1);  // 6 m by the estimate
}

TEST(LineOdometry, ValidateNamesTheField) {
  LineOdometryConfig config;
  EXPECT_FALSE(validate(config).has_value());
  config.gate_m = 0.0;
  ASSERT_TRUE(validate(config).has_value());
  EXPECT_NE(validate(config)->find("odometry_gate_m"), std::string::npos);
  config = {};
  config.forget_s = std::nan("");
  EXPECT_NE(validate(config)->find("odometry_forget_s"), std::string::npos);
}

}  // namespace
}  // namespace bi::autonomy
