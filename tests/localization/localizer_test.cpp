// The localizer against scans ray-cast on the bridge it localizes on: from the launch prior's
// worst errors it converges on the structure in view, its covariance covers its error, and a
// direction the scans cannot see (along a bare wall) is reported as unconstrained.
#include <gtest/gtest.h>

#include <random>

#include "bridge/load.hpp"
#include "localization/localizer.hpp"
#include "sim/lidar.hpp"
#include "sim/world.hpp"

namespace bi::localization {
namespace {

using geometry::Vec3;

// sim::verticalLidarDefaults() mounts the vertical scanner 0.1 m ahead of the body's origin.
const Vec3 kVerticalOffset(0.1, 0.0, 0.0);

struct Rig {
  explicit Rig(bridge::Solids solids, std::uint64_t seed = 1)
      : map(std::make_shared<StructureMap>(StructureMap::fromSolids(solids))),
        world(std::move(solids)),
        horizontal(sim::horizontalLidarDefaults(), seed),
        vertical(sim::verticalLidarDefaults(), seed + 1) {}

  // A frame at `t` of a drone hovering still at `position`, `yaw` (the autopilot's heading
  // origin is arbitrary: `heading_offset`).
  msg::SensorFrame frame(double t, const Vec3& position, double yaw, double heading_offset = 0.4) {
    const geometry::Isometry3 pose = geometry::poseFromYaw(position, yaw);
    auto at = [&](double) { return pose; };
    msg::SensorFrame f;
    f.stamp_s = t + 0.5;
    f.horizontal = horizontal.scanOnce(world, t, at);
    f.vertical = vertical.scanOnce(world, t, at);
    f.horizontal_fresh = f.vertical_fresh = true;
    f.imu.stamp_s = f.stamp_s;
    f.imu.yaw_integrated = geometry::wrapAngle(yaw + heading_offset);
    f.velocity.stamp_s = f.stamp_s;
    f.velocity.valid = true;
    return f;
  }

  std::shared_ptr<StructureMap> map;
  sim::World world;
  sim::Lidar horizontal;
  sim::Lidar vertical;
};

struct Case {
  const char* where;
  Vec3 position;
  double yaw;
  bool along_web = false;
};

// The paper bridge: beside a girder web, beside a column, under the girder between columns,
// and on the ground at the launch point.
std::vector<Case> paperCases() {
  return {{"girder web", Vec3(60.0, -7.5, 17.5), geometry::kPi / 2, true},
          {"column face", Vec3(90.0, -7.5, 8.0), geometry::kPi / 2},
          {"launch", Vec3(225.0, -7.5, 0.3), geometry::kPi / 2},
          {"column side, turned", Vec3(133.0, -9.0, 10.0), geometry::degToRad(60.0)}};
}

TEST(Localizer, ConvergesFromTheLaunchPriorsWorstErrors) {
  const bridge::LoadedBridge bridge = bridge::loadBridge("examples/paper-five-span.yaml");
  Rig rig(*bridge.solids);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> sign(-1.0, 1.0);
  for (const Case& c : paperCases()) {
    for (int trial = 0; trial < 3; ++trial) {
      // The prior's 1σ in each direction, with a random sign: errors at the edge of what an
      // operator's launch guess gives.
      const Vec3 error(2.0 * (sign(rng) < 0 ? -1 : 1), 2.0 * (sign(rng) < 0 ? -1 : 1),
                       0.5 * sign(rng));
      const double yaw_error = geometry::degToRad(10.0) * (sign(rng) < 0 ? -1 : 1);
      Localizer loc(rig.map, LocalizationConfig{}, perception::MountPose::horizontal(),
                    perception::MountPose::vertical(kVerticalOffset));
      loc.reset(c.position + error, c.yaw + yaw_error, 0.0);
      for (int k = 0; k < 10; ++k) loc.step(rig.frame(0.5 * k, c.position, c.yaw));
      const PoseEstimate& e = loc.estimate();
      const double heading_error = std::abs(geometry::wrapAngle(e.yaw - c.yaw));
      // Beside a web no column is in view: the position along it is the prior's.
      const double position_error = c.along_web ? (e.position - c.position).tail<2>().norm()
                                                : (e.position - c.position).norm();
      if (c.along_web) {
        EXPECT_TRUE(e.degenerate) << c.where;
        EXPECT_GT(std::abs(e.worst_direction.x()), 0.99) << c.where;
      }
      EXPECT_LT(position_error, 0.15) << c.where << " trial " << trial << ": at "
                                      << e.position.transpose() << " σ " << e.worst_sigma_m;
      EXPECT_LT(heading_error, geometry::degToRad(1.0)) << c.where << " trial " << trial;
      EXPECT_GT(e.matched, 0) << c.where;
    }
  }
}

TEST(Localizer, CovarianceCoversTheError) {
  const bridge::LoadedBridge bridge = bridge::loadBridge("examples/paper-five-span.yaml");
  Rig rig(*bridge.solids, 5);
  const Case c = paperCases()[1];
  Localizer loc(rig.map, LocalizationConfig{}, perception::MountPose::horizontal(),
                perception::MountPose::vertical(kVerticalOffset));
  loc.reset(c.position + Vec3(1.0, -1.0, 0.3), c.yaw, 0.0);
  for (int k = 0; k < 20; ++k) loc.step(rig.frame(0.5 * k, c.position, c.yaw));
  const PoseEstimate& e = loc.estimate();
  const Vec3 d = e.position - c.position;
  for (int axis = 0; axis < 3; ++axis)
    EXPECT_LT(std::abs(d[axis]), 3.0 * std::sqrt(e.covariance(axis, axis)) + 0.02)
        << "axis " << axis << ": error " << d[axis];
  EXPECT_TRUE(e.healthy);
  EXPECT_FALSE(e.degenerate);
}

TEST(Localizer, AlongABareWallIsReportedUnconstrained) {
  // A 400 m wall and no ground: the scans fix the distance to the wall and its top and bottom
  // edges, never the position along it.
  bridge::Solids solids;
  geometry::appendBox(solids.mesh, Vec3(-200, 0, 0), Vec3(200, 2, 6), 0);
  solids.parts.push_back({bridge::SolidKind::Girder, "wall"});
  Rig rig(std::move(solids));
  const Vec3 truth(0.0, -4.5, 3.0);
  Localizer loc(rig.map, LocalizationConfig{}, perception::MountPose::horizontal(),
                perception::MountPose::vertical(kVerticalOffset));
  loc.reset(truth + Vec3(0.5, 0.8, 0.3), geometry::kPi / 2, 0.0);
  for (int k = 0; k < 20; ++k) loc.step(rig.frame(0.5 * k, truth, geometry::kPi / 2));
  const PoseEstimate& e = loc.estimate();
  EXPECT_TRUE(e.degenerate);
  EXPECT_GT(std::abs(e.worst_direction.x()), 0.99) << e.worst_direction.transpose();
  EXPECT_GT(e.worst_sigma_m, 1.0);
  EXPECT_NEAR(e.position.y(), truth.y(), 0.1);  // the constrained directions still converge
  EXPECT_NEAR(e.position.z(), truth.z(), 0.15);
  EXPECT_LT(std::sqrt(e.covariance(1, 1)), 0.1);
}

TEST(Localizer, EstimatesTheVelocityBiasWhileTheStructureHoldsThePosition) {
  const bridge::LoadedBridge bridge = bridge::loadBridge("examples/paper-five-span.yaml");
  Rig rig(*bridge.solids, 9);
  const Case c = paperCases()[1];
  Localizer loc(rig.map, LocalizationConfig{}, perception::MountPose::horizontal(),
                perception::MountPose::vertical(kVerticalOffset));
  loc.reset(c.position, c.yaw, 0.0);
  const Vec3 bias_world(0.06, -0.04, 0.0);
  for (int k = 0; k < 120; ++k) {
    msg::SensorFrame f = rig.frame(0.5 * k, c.position, c.yaw, 0.0);
    // Hovering still, the autopilot reports the bias as motion (body = world turned by −yaw).
    f.velocity.velocity_body = geometry::poseFromYaw(Vec3::Zero(), -c.yaw).linear() * bias_world;
    loc.step(f);
  }
  const PoseEstimate& e = loc.estimate();
  EXPECT_LT((e.position - c.position).norm(), 0.1);
  EXPECT_LT((e.velocity_bias - bias_world).head<2>().norm(), 0.02) << e.velocity_bias.transpose();
}

TEST(Localizer, ReLocalizesWhenAConfidentEstimateIsAtTheWrongPlace) {
  // Converged beside a column, then told it is 2.5 m along the bridge with its covariance as
  // small as before (what an along-web drift leaves): the column's returns land beside the
  // column it expects, are gated out, and the filter widens and searches again.
  const bridge::LoadedBridge bridge = bridge::loadBridge("examples/paper-five-span.yaml");
  Rig rig(*bridge.solids, 13);
  const Case c = paperCases()[1];
  Localizer loc(rig.map, LocalizationConfig{}, perception::MountPose::horizontal(),
                perception::MountPose::vertical(kVerticalOffset));
  loc.reset(c.position, c.yaw, 0.0);
  for (int k = 0; k < 6; ++k) loc.step(rig.frame(0.5 * k, c.position, c.yaw));
  ASSERT_TRUE(loc.estimate().healthy);
  // The same filter state, shifted: a fresh filter with a tight prior at the wrong place.
  LocalizationConfig tight;
  tight.initial_position_sigma_m = loc.estimate().worst_sigma_m;
  tight.initial_height_sigma_m = loc.estimate().worst_sigma_m;
  tight.initial_yaw_sigma_rad = geometry::degToRad(0.5);
  Localizer wrong(rig.map, tight, perception::MountPose::horizontal(),
                  perception::MountPose::vertical(kVerticalOffset));
  wrong.reset(c.position + Vec3(2.5, 0.0, 0.0), c.yaw, 0.0);
  for (int k = 0; k < 20; ++k) wrong.step(rig.frame(0.5 * k, c.position, c.yaw));
  EXPECT_GE(wrong.relocalisations(), 1);
  EXPECT_LT((wrong.estimate().position - c.position).norm(), 0.15)
      << wrong.estimate().position.transpose();
}

TEST(Localizer, IgnoresEmptyAndMalformedScans) {
  const bridge::LoadedBridge bridge = bridge::loadBridge("examples/paper-five-span.yaml");
  Rig rig(*bridge.solids);
  const Case c = paperCases()[0];
  Localizer loc(rig.map, LocalizationConfig{}, perception::MountPose::horizontal(),
                perception::MountPose::vertical(kVerticalOffset));
  loc.reset(c.position, c.yaw, 0.0);
  msg::SensorFrame f = rig.frame(0.0, c.position, c.yaw);
  for (float& r : f.horizontal.ranges) r = std::numeric_limits<float>::quiet_NaN();
  f.vertical.ranges.clear();
  f.vertical.angle_increment = std::nan("");
  loc.step(f);
  EXPECT_EQ(loc.estimate().matched, 0);
  EXPECT_TRUE(loc.estimate().position.allFinite());
  EXPECT_NEAR((loc.estimate().position - c.position).norm(), 0.0, 1e-9);
}

TEST(LocalizationConfig, ValidateNamesTheField) {
  LocalizationConfig c;
  EXPECT_FALSE(validate(c));
  c.point_sigma_m = -1.0;
  const auto problem = validate(c);
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("point_sigma_m"), std::string::npos);
}

}  // namespace
}  // namespace bi::localization
