// The clearance check on take-off and landing: the ground below is not structure there, even
// with the horizontal scan tilted onto it; structure beside the drone still counts, and the
// soft band sees it before the back-away band does.

#include <gtest/gtest.h>

#include "autonomy/clearance.hpp"
#include "box_world.hpp"
#include "perception/config.hpp"

namespace bi::autonomy {
namespace {

msg::SensorFrame frameAt(const std::vector<test::Box>& world, const geometry::Vec3& position,
                         double yaw, double roll = 0.0) {
  msg::SensorFrame frame;
  frame.stamp_s = 1.0;
  frame.horizontal = test::castScan(world, position, yaw, false, 1.0);
  frame.vertical = test::castScan(world, position, yaw, true, 1.0);
  frame.horizontal_fresh = frame.vertical_fresh = true;
  frame.imu.roll = roll;
  return frame;
}

ClearanceMonitor monitor() {
  return ClearanceMonitor(perception::defaultPerceptionConfig(), ClearanceConfig{});
}

TEST(Clearance, GroundBelowIsNotTooCloseOnTakeOffButEverywhereElse) {
  const std::vector<test::Box> ground = {{{-60.0, -60.0, -1.0}, {60.0, 60.0, 0.0}}};
  auto m = monitor();
  const auto frame = frameAt(ground, geometry::Vec3(0.0, 0.0, 0.4), 0.0);
  EXPECT_GE(m.update(frame, 0.5, false).close_returns, 3);  // the ground, 0.4 m below
  const Clearance& taking_off = m.update(frame, 0.5, true);
  EXPECT_EQ(taking_off.close_returns, 0);
  EXPECT_EQ(taking_off.soft_returns, 0);
}

TEST(Clearance, TiltedHorizontalScanHittingTheGroundIsLevelledOut) {
  // The horizontal scan's plane rolled 15°: its rays to one side reach the ground 0.4 m below
  // within about 1.5 m. The IMU's roll says those returns lie below the drone.
  const std::vector<test::Box> ground = {{{-60.0, -60.0, -1.0}, {60.0, 60.0, 0.0}}};
  msg::SensorFrame frame;
  frame.stamp_s = 1.0;
  const double roll = geometry::degToRad(15.0);
  // Cast in a rolled body: rotate the world instead (a ground tilted by −roll about x).
  msg::LaserScan scan = test::castScan(ground, geometry::Vec3(0.0, 0.0, 0.4), 0.0, false, 1.0);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double b = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const double drop = std::sin(b) * std::sin(roll);  // body +y tilted down by the roll
    scan.ranges[i] = drop > 1e-6 ? static_cast<float>(0.4 / drop)
                                 : std::numeric_limits<float>::infinity();
  }
  frame.horizontal = scan;
  frame.vertical = test::castScan({}, geometry::Vec3::Zero(), 0.0, true, 1.0);
  frame.horizontal_fresh = frame.vertical_fresh = true;
  frame.imu.roll = -roll;  // right-handed about x: body +y goes down
  auto m = monitor();
  EXPECT_GE(m.update(frame, 0.5, false).close_returns, 3);
  EXPECT_EQ(m.update(frame, 0.5, true).close_returns, 0);
}

TEST(Clearance, StructureBesideTheDroneCountsOnTakeOffAndTheSoftBandSeesItFirst) {
  // A wall 2 m ahead, 3 m ahead: too close, then only within the soft band.
  const std::vector<test::Box> wall = {{{2.0, -5.0, -1.0}, {3.0, 5.0, 10.0}},
                                       {{-60.0, -60.0, -1.0}, {60.0, 60.0, 0.0}}};
  auto m = monitor();
  const Clearance& near = m.update(frameAt(wall, geometry::Vec3(0.0, 0.0, 0.4), 0.0), 0.5, true);
  EXPECT_GE(near.close_returns, 3);
  EXPECT_LT(near.away_body.x(), -0.9);  // back away from the wall
  const Clearance& soft = m.update(frameAt(wall, geometry::Vec3(-1.0, 0.0, 5.0), 0.0), 0.5, false);
  EXPECT_EQ(soft.close_returns, 0);
  EXPECT_GE(soft.soft_returns, 3);
  EXPECT_NEAR(soft.soft_min_range_m, 3.0, 0.05);
  EXPECT_LT(soft.soft_away_body.x(), -0.9);
}

}  // namespace
}  // namespace bi::autonomy
