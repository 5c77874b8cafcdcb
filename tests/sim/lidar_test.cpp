#include "sim/lidar.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "test_world.hpp"

namespace bi::sim {
namespace {

using geometry::Vec3;
using test::exactLidar;

geometry::Isometry3 hoverAt(const Vec3& position, double yaw = 0.0) {
  return geometry::poseFromYaw(position, yaw);
}

double angleOf(const msg::LaserScan& scan, std::size_t i) {
  return scan.angle_min + static_cast<double>(i) * scan.angle_increment;
}

TEST(Lidar, ScanMetadataFollowsTheSettings) {
  const World world(test::wallSolids(5.0, -20, 20, 0, 20));
  Lidar lidar(horizontalLidarDefaults(), 1);
  const auto pose = hoverAt({0, 0, 10});
  const auto scan = lidar.scanOnce(world, 3.0, [&](double) { return pose; });
  EXPECT_EQ(scan.ranges.size(), 500u);  // 1,000 samples/s at 2 Hz
  EXPECT_DOUBLE_EQ(scan.stamp_s, 3.0);
  EXPECT_NEAR(scan.angle_min, -geometry::kPi, 1e-12);
  EXPECT_NEAR(scan.angle_increment * 500, 2 * geometry::kPi, 1e-12);
  EXPECT_NEAR(scan.time_increment, 1e-3, 1e-15);
  EXPECT_NEAR(scan.scan_time, 0.5, 1e-15);
  EXPECT_EQ(scan.range_min, 0.1);
  EXPECT_EQ(scan.range_max, 40.0);
  EXPECT_TRUE(scan.intensities.empty());
}

TEST(Lidar, HorizontalRangesToAWallAreExactIncludingItsEdges) {
  const World world(test::wallSolids(5.0, -20, 20, 0, 20));
  Lidar lidar(exactLidar(horizontalLidarDefaults()), 1);
  const auto pose = hoverAt({0, 0, 10});
  const auto scan = lidar.scanOnce(world, 0.0, [&](double) { return pose; });
  int hits = 0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double theta = angleOf(scan, i);
    const double c = std::cos(theta);
    const double edge_tan = 20.0 / 5.0;
    const bool near_edge = std::abs(std::abs(std::tan(theta)) - edge_tan) < 0.05;
    if (near_edge) continue;
    const bool hit = c > 0 && std::abs(std::tan(theta)) < edge_tan && 5.0 / c <= 40.0;
    if (hit) {
      ++hits;
      EXPECT_NEAR(scan.ranges[i], 5.0 / c, 1e-5) << "angle " << theta;
    } else {
      EXPECT_TRUE(std::isinf(scan.ranges[i]) && scan.ranges[i] > 0) << "angle " << theta;
    }
  }
  EXPECT_GT(hits, 200);
}

TEST(Lidar, RangesAtTheWallsEdgeSwitchFromHitToNoReturn) {
  // Just inside and just outside the wall's end at y = 2: aim samples there by the yaw.
  const World world(test::wallSolids(5.0, -2.0, 2.0, 0, 20));
  Lidar lidar(exactLidar(horizontalLidarDefaults()), 1);
  const double edge = std::atan2(2.0, 5.0);
  const double increment = 2 * geometry::kPi / 500;
  // Sample 250 looks along body x; rotate the body so it looks 0.1 increments inside the edge.
  for (const double offset : {-0.1, 0.1}) {
    const auto pose = hoverAt({0, 0, 10}, edge + offset * increment);
    const float range = lidar.measure(world, pose, 250);
    if (offset < 0) {
      EXPECT_NEAR(range, 5.0 / std::cos(edge + offset * increment), 1e-5);
    } else {
      EXPECT_TRUE(std::isinf(range));
    }
  }
}

TEST(Lidar, CornerOfTwoWallsGivesTheNearerWallOnEachSide) {
  bridge::Solids solids;
  solids.parts.push_back({bridge::SolidKind::Abutment, "walls"});
  geometry::appendBox(solids.mesh, {5, -20, 0}, {6, 5, 20}, 0);   // face x = 5
  geometry::appendBox(solids.mesh, {-20, 5, 0}, {6, 6, 20}, 0);   // face y = 5
  const World world(std::move(solids));
  Lidar lidar(exactLidar(horizontalLidarDefaults()), 1);
  const auto pose = hoverAt({0, 0, 10});
  const auto scan = lidar.scanOnce(world, 0.0, [&](double) { return pose; });
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double theta = angleOf(scan, i);
    if (theta < 0.01 || theta > geometry::kPi / 2 - 0.01) continue;
    const double expected = std::min(5.0 / std::cos(theta), 5.0 / std::sin(theta));
    EXPECT_NEAR(scan.ranges[i], expected, 1e-5) << "angle " << theta;
  }
  // Exactly at 45° (sample 250 with the body turned 45°) the ray meets the corner itself.
  EXPECT_NEAR(lidar.measure(world, hoverAt({0, 0, 10}, geometry::kPi / 4), 250),
              5.0 * std::sqrt(2.0), 1e-5);
}

TEST(Lidar, TheSeamBehindTheSensorIsContinuous) {
  const World world(test::wallSolids(-6.0, -20, 20, 0, 20));  // face at x = -5
  Lidar lidar(exactLidar(horizontalLidarDefaults()), 1);
  const auto pose = hoverAt({0, 0, 10});
  const auto scan = lidar.scanOnce(world, 0.0, [&](double) { return pose; });
  const std::size_t n = scan.ranges.size();
  EXPECT_NEAR(scan.ranges[0], 5.0, 1e-5);  // angle_min = −180°: straight back
  EXPECT_NEAR(scan.ranges[1], scan.ranges[n - 1], 1e-5);
  EXPECT_NEAR(scan.ranges[2], scan.ranges[n - 2], 1e-5);
  EXPECT_NEAR(scan.ranges[n - 1], 5.0 / std::cos(scan.angle_increment), 1e-5);
}

TEST(Lidar, ANearerObjectOccludesTheWall) {
  bridge::Solids solids = test::wallSolids(5.0, -20, 20, 0, 20);
  geometry::appendBox(solids.mesh, {2.0, -0.5, 0}, {2.5, 0.5, 20}, 0);
  const World world(std::move(solids));
  Lidar lidar(exactLidar(horizontalLidarDefaults()), 1);
  const auto pose = hoverAt({0, 0, 10});
  const auto scan = lidar.scanOnce(world, 0.0, [&](double) { return pose; });
  int occluded = 0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double theta = angleOf(scan, i);
    if (std::cos(theta) <= 0.3) continue;  // beyond the wall's ends
    const double t = std::abs(std::tan(theta));
    if (std::abs(t - 0.25) < 0.01) continue;
    const double expected = t < 0.25 ? 2.0 / std::cos(theta) : 5.0 / std::cos(theta);
    if (t < 0.25) ++occluded;
    EXPECT_NEAR(scan.ranges[i], expected, 1e-5) << "angle " << theta;
  }
  EXPECT_GT(occluded, 10);
}

TEST(Lidar, VerticalScannerSeesTheGroundBelowAndTheWallAhead) {
  bridge::Solids solids = test::wallSolids(5.0, -20, 20, 0, 20);
  solids.parts.push_back({bridge::SolidKind::Terrain, "ground"});
  geometry::appendBox(solids.mesh, {-50, -50, -1}, {50, 50, 0}, 1);
  const World world(std::move(solids));
  Lidar lidar(exactLidar(verticalLidarDefaults()), 1);
  const auto pose = hoverAt({0, 0, 3});
  const auto scan = lidar.scanOnce(world, 0.0, [&](double) { return pose; });
  // Index 250 is 0° (forward), 125 is −90° (down), 375 is +90° (up).
  EXPECT_NEAR(scan.ranges[250], 4.9, 1e-5);  // mounted 0.1 m forward
  EXPECT_NEAR(scan.ranges[125], 3.0, 1e-5);
  EXPECT_TRUE(std::isinf(scan.ranges[375]));  // open sky
  // 30° up: the wall at 4.9 m forward, 3 m + 2.83 m high (below its 20 m top).
  const std::size_t up30 = 250 + 500 / 12;
  EXPECT_NEAR(scan.ranges[up30], 4.9 / std::cos(angleOf(scan, up30)), 1e-5);
}

TEST(Lidar, NoiseQuantisationAndDropoutsHaveTheConfiguredStatistics) {
  const World world(test::wallSolids(5.0, -20, 20, 0, 20));
  Lidar lidar(horizontalLidarDefaults(), 99);
  const auto pose = hoverAt({0, 0, 10});
  double sum = 0.0;
  double sum_squared = 0.0;
  int count = 0;
  int dropouts = 0;
  int total = 0;
  for (int k = 0; k < 200; ++k) {
    const auto scan = lidar.scanOnce(world, 0.5 * k, [&](double) { return pose; });
    for (std::size_t i = 230; i < 270; ++i) {  // near 0°, where the true range is ~5 m
      ++total;
      const double r = static_cast<double>(scan.ranges[i]);
      if (std::isnan(r)) {
        ++dropouts;
        continue;
      }
      const double error = r - 5.0 / std::cos(angleOf(scan, i));
      EXPECT_NEAR(r * 100.0, std::round(r * 100.0), 1e-3);  // on the 1 cm grid
      sum += error;
      sum_squared += error * error;
      ++count;
    }
  }
  const double mean = sum / count;
  const double sigma = std::sqrt(sum_squared / count - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.002);
  // σ of 1 cm plus the 1 cm quantisation's uniform error (1/√12 cm).
  EXPECT_NEAR(sigma, std::sqrt(1e-4 + 1e-4 / 12.0), 0.001);
  const double dropout_rate = static_cast<double>(dropouts) / total;
  EXPECT_NEAR(dropout_rate, 0.01, 0.004);
}

TEST(Lidar, NoisyRangesAreClampedToTheLimitsAndTooCloseIsNoReturn) {
  LidarConfig config = horizontalLidarDefaults();
  config.noise_sigma_m = 0.05;
  config.dropout_probability = 0.0;
  Lidar lidar(config, 5);
  const World far(test::wallSolids(39.98, -20, 20, 0, 20));
  const auto pose = hoverAt({0, 0, 10});
  int at_limit = 0;
  for (int k = 0; k < 200; ++k) {
    const float r = lidar.measure(far, pose, 250);
    if (std::isinf(r)) continue;
    EXPECT_LE(r, 40.0f);
    if (r == 40.0f) ++at_limit;
  }
  EXPECT_GT(at_limit, 10);
  const World touching(test::wallSolids(0.05, -20, 20, 0, 20));
  EXPECT_TRUE(std::isinf(lidar.measure(touching, pose, 250)));
  EXPECT_LT(lidar.measure(touching, pose, 250), 0.0f);
  const World near(test::wallSolids(0.12, -20, 20, 0, 20));
  for (int k = 0; k < 100; ++k) EXPECT_GE(lidar.measure(near, pose, 250), 0.1f);
}

TEST(Lidar, EachSampleIsTakenFromThePoseAtItsOwnTime) {
  const World world(test::wallSolids(5.0, -20, 20, 0, 20));
  Lidar lidar(exactLidar(horizontalLidarDefaults()), 1);
  // Flying towards the wall at 2 m/s during the half-second rotation.
  const auto pose_at = [](double t) { return hoverAt({2.0 * t, 0, 10}); };
  const auto scan = lidar.scanOnce(world, 0.0, pose_at);
  // Sample 250 (0°) is taken at t = 0.25 s, 0.5 m closer.
  EXPECT_NEAR(scan.ranges[250], 4.5, 1e-5);
  // ±20°, taken 55.6 samples apart in time: each from its own position.
  for (const std::size_t i : {std::size_t{222}, std::size_t{278}}) {
    const double t = static_cast<double>(i) * scan.time_increment;
    EXPECT_NEAR(scan.ranges[i], (5.0 - 2.0 * t) / std::cos(angleOf(scan, i)), 1e-5);
  }
}

TEST(Lidar, IncrementalAdvanceEqualsOneWholeScan) {
  const World world(test::wallSolids(5.0, -20, 20, 0, 20));
  Lidar whole(horizontalLidarDefaults(), 3);
  Lidar pieces(horizontalLidarDefaults(), 3);
  const auto pose_at = [](double t) { return hoverAt({t, 0.3 * t, 10}, 0.2 * t); };
  const auto expected = whole.scanOnce(world, 0.0, pose_at);
  pieces.start(0.0);
  int completed = 0;
  for (int k = 1; k <= 125; ++k) completed += pieces.advanceTo(world, k * 0.004, pose_at);
  EXPECT_EQ(completed, 1);
  ASSERT_EQ(pieces.latest().ranges.size(), expected.ranges.size());
  for (std::size_t i = 0; i < expected.ranges.size(); ++i) {
    const float a = expected.ranges[i];
    const float b = pieces.latest().ranges[i];
    EXPECT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << i;
  }
}

TEST(Lidar, StepwiseInterpolationMatchesSlerpBetweenTheStepsEnds) {
  // Flying, climbing, turning at 40 deg/s and rocking in roll and pitch, in 2 ms physics steps:
  // advanceBetween() against the same step ends interpolated exactly (slerp, linear position)
  // at each sample's own time.
  const World world(test::wallSolids(5.0, -20, 20, -5, 25));
  const auto path = [](double t) {
    return geometry::poseFromYawPitchRoll({1.5 * t, 0.5 * t, 10 + 0.3 * t}, 0.7 * t - 0.2,
                                          0.15 * std::sin(9.0 * t), 0.1 * std::cos(7.0 * t));
  };
  constexpr double kStep = 0.002;
  for (const auto& defaults : {horizontalLidarDefaults(), verticalLidarDefaults()}) {
    Lidar exact(exactLidar(defaults), 5);
    Lidar stepped(exactLidar(defaults), 5);
    exact.start(0.0);
    stepped.start(0.0);
    int completed = 0;
    for (int k = 0; k < 250; ++k) {
      const double t0 = k * kStep;
      const double t1 = (k + 1) * kStep;
      const geometry::Isometry3 pose0 = path(t0);
      const geometry::Isometry3 pose1 = path(t1);
      const Eigen::Quaterniond q0(pose0.linear());
      const Eigen::Quaterniond q1(pose1.linear());
      exact.advanceTo(world, t1, [&](double t) {
        const double s = (t - t0) / kStep;
        geometry::Isometry3 pose = geometry::Isometry3::Identity();
        pose.linear() = q0.slerp(s, q1).toRotationMatrix();
        pose.translation() = (1.0 - s) * pose0.translation() + s * pose1.translation();
        return pose;
      });
      completed += stepped.advanceBetween(world, t1, t0, pose0, t1, pose1);
    }
    EXPECT_EQ(completed, 1);
    ASSERT_EQ(stepped.latest().ranges.size(), exact.latest().ranges.size());
    int returns = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < exact.latest().ranges.size(); ++i) {
      const float a = exact.latest().ranges[i];
      const float b = stepped.latest().ranges[i];
      EXPECT_EQ(std::isfinite(a), std::isfinite(b)) << i;  // no ray here grazes an edge
      if (!std::isfinite(a) || !std::isfinite(b)) continue;
      ++returns;
      worst = std::max(worst, std::abs(static_cast<double>(a) - static_cast<double>(b)));
    }
    EXPECT_GT(returns, 100);
    // Measured ~1e-5 m, at 20-40 m ranges grazing the wall (where a 1e-8 rad difference in
    // direction moves the hit by microns) plus float rounding; the LiDAR quantises to 1 cm.
    EXPECT_LT(worst, 5e-5);
  }
}

TEST(Lidar, ScansDoNotDependOnTheReachGuessedFromThePreviousRotation) {
  // Batches are first cast a little farther than the same samples reached a rotation ago. A
  // rotation in a near world, then one in a far one: every guess is too short, and the scan
  // must still be exactly a fresh LiDAR's; and the other way round (guesses far too long).
  const World near(test::wallSolids(3.0, -20, 20, 0, 20));
  const World far(test::wallSolids(12.0, -30, 30, 0, 20));
  LidarConfig config = exactLidar(horizontalLidarDefaults());
  config.rotation_rate_hz = 10.0;
  config.sample_rate_hz = 10000.0;
  const auto pose_at = [](double t) { return hoverAt({0.5 * t, 0, 10}, 0.3 * t); };
  for (const auto& [first, second] : {std::pair{&near, &far}, std::pair{&far, &near}}) {
    Lidar guessing(config, 1);
    Lidar fresh(config, 1);
    guessing.scanOnce(*first, 0.0, pose_at);
    const auto expected = fresh.scanOnce(*second, 0.1, pose_at);
    const auto scan = guessing.scanOnce(*second, 0.1, pose_at);
    ASSERT_EQ(scan.ranges.size(), expected.ranges.size());
    int returns = 0;
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      const float a = expected.ranges[i];
      const float b = scan.ranges[i];
      EXPECT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << i;
      returns += std::isfinite(a) ? 1 : 0;
    }
    EXPECT_GT(returns, 300);
  }
}

TEST(Lidar, BadSettingsAreInputErrorsNamingTheField) {
  LidarConfig config = horizontalLidarDefaults();
  config.rotation_rate_hz = std::numeric_limits<double>::quiet_NaN();
  try {
    Lidar lidar(config, 1);
    FAIL() << "accepted NaN rotation rate";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "lidars.horizontal.rotation_rate_hz");
  }
  config = horizontalLidarDefaults();
  config.range_max_m = 0.05;
  EXPECT_THROW(Lidar(config, 1), InputError);
}

}  // namespace
}  // namespace bi::sim
