// Closed loop of each routine's law against a kinematic plant: it converges on the standoff and
// the edge target and moves the way docs/conventions.md says, at the paper's 2 Hz and at 10 Hz.

#include "control/surface_follower.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kinematic_plant.hpp"

namespace bi::control {
namespace {

using geometry::Vec3;
using perception::SurfaceKind;

struct Case {
  RoutineId routine;
  bool left_face;
  Vec3 start;
  double yaw_offset;      // start yaw − facing yaw
  Vec3 expected_motion;   // unit, world
  Vec3 target;            // the converged position, NaN along the motion axis
};

constexpr double kNaN = perception::kNaN;
constexpr double kFacingRight = 0.5 * geometry::kPi;  // right face: the drone faces +y

// Scene defaults (kinematic_plant.hpp): girder top 20 → hold z = 17.5; column centre x = 30;
// soffit at 20 → z = 15.5; deck at 22 → z = 26.5; slab near edge y = −3 → y = −1.
const Case kCases[] = {
    {RoutineId::kGR, false, {0, -5.5, 16.6}, 0.15, {1, 0, 0}, {kNaN, -4.5, 17.5}},
    {RoutineId::kGL, false, {0, -3.8, 18.2}, -0.15, {-1, 0, 0}, {kNaN, -4.5, 17.5}},
    {RoutineId::kGR, true, {0, 5.4, 16.8}, 0.1, {-1, 0, 0}, {kNaN, 4.5, 17.5}},
    {RoutineId::kGL, true, {0, 3.9, 18.0}, -0.1, {1, 0, 0}, {kNaN, 4.5, 17.5}},
    {RoutineId::kCU, false, {28.9, -5.3, 3.0}, 0.12, {0, 0, 1}, {30.0, -4.5, kNaN}},
    {RoutineId::kCD, false, {31.0, -3.9, 16.0}, -0.12, {0, 0, -1}, {30.0, -4.5, kNaN}},
    {RoutineId::kCU, true, {31.1, 5.2, 3.0}, 0.1, {0, 0, 1}, {30.0, 4.5, kNaN}},
    {RoutineId::kBR, false, {0, 0.2, 14.6}, 0.0, {1, 0, 0}, {kNaN, -1.0, 15.5}},
    {RoutineId::kBL, false, {0, -2.0, 16.2}, 0.0, {-1, 0, 0}, {kNaN, -1.0, 15.5}},
    {RoutineId::kTR, false, {0, 0.3, 27.3}, 0.0, {1, 0, 0}, {kNaN, -1.0, 26.5}},
    {RoutineId::kTL, false, {0, -1.8, 25.9}, 0.0, {-1, 0, 0}, {kNaN, -1.0, 26.5}},
};

class FollowerClosedLoop : public ::testing::TestWithParam<std::tuple<Case, double>> {};

TEST_P(FollowerClosedLoop, ConvergesAndMovesTheRightWay) {
  const auto& [c, rate_hz] = GetParam();
  const RoutineSpec& spec = routineSpec(c.routine);
  test::Scene scene;
  scene.left_face = c.left_face;
  const double facing = c.left_face ? -kFacingRight : kFacingRight;
  test::KinematicPlant plant(scene, {c.start, facing + c.yaw_offset, Vec3::Zero()});

  SurfaceFollower follower;
  follower.select(c.routine);
  const double dt = 1.0 / rate_hz;
  const double duration_s = 60.0;
  const int steps = static_cast<int>(duration_s * rate_hz);
  double moving_s = 0.0;
  for (int i = 0; i < steps; ++i) {
    const FollowerOutput& out = follower.step(plant.fix(spec.surface), dt, true);
    ASSERT_TRUE(out.fix_valid);
    if (out.moving) moving_s += dt;
    plant.apply(out.command, dt);
  }

  const Vec3 end = plant.state().position;
  const Vec3 travelled = end - c.start;
  const double along = travelled.dot(c.expected_motion);
  const double speed = follower.config().nominal_speed_mps;
  EXPECT_GT(moving_s, 0.8 * duration_s) << "the nominal motion was gated most of the time";
  EXPECT_GT(along, 0.9 * speed * moving_s) << "moved " << travelled.transpose();
  for (int axis = 0; axis < 3; ++axis) {
    if (std::isnan(c.target[axis])) continue;
    EXPECT_NEAR(end[axis], c.target[axis], 0.05) << "axis " << axis;
  }
  EXPECT_NEAR(geometry::wrapAngle(plant.state().yaw - facing), 0.0, spec.heading_loop ? 0.01 : 1e-12);
  const FollowerOutput& out = follower.output();
  EXPECT_NEAR(out.standoff_error_m, 0.0, 0.05);
  ASSERT_TRUE(out.edge_valid);
  EXPECT_NEAR(out.edge_error_m, 0.0, 0.05);
}

std::string caseName(const ::testing::TestParamInfo<std::tuple<Case, double>>& info) {
  const Case& c = std::get<0>(info.param);
  return std::string(toString(c.routine)) + (c.left_face ? "_leftface_" : "_") +
         std::to_string(static_cast<int>(std::get<1>(info.param))) + "Hz_" +
         std::to_string(info.index);
}

INSTANTIATE_TEST_SUITE_P(AllRoutines, FollowerClosedLoop,
                         ::testing::Combine(::testing::ValuesIn(kCases),
                                            ::testing::Values(2.0, 10.0)),
                         caseName);

TEST(FollowerClosedLoopNoise, HoldsTheStandoffWithinAFewCentimetresRms) {
  test::Scene scene;
  test::KinematicPlant plant(scene, {{0, -4.5, 17.5}, kFacingRight, Vec3::Zero()}, 0.3, 0.03, 7);
  SurfaceFollower follower;
  follower.select(RoutineId::kGR);
  const double dt = 0.2;
  double sum_sq = 0.0;
  int n = 0;
  for (int i = 0; i < 600; ++i) {
    const FollowerOutput& out = follower.step(plant.fix(SurfaceKind::kGirder), dt, true);
    plant.apply(out.command, dt);
    if (i > 100) {
      const double e = -plant.state().position.y() - 4.5;
      sum_sq += e * e;
      ++n;
    }
  }
  EXPECT_LT(std::sqrt(sum_sq / n), 0.05);
}

TEST(FollowerHold, InvalidFixMeansNoMotionAndNoStaleHistory) {
  test::Scene scene;
  test::KinematicPlant plant(scene, {{0, -6.0, 17.5}, kFacingRight, Vec3::Zero()});
  SurfaceFollower follower;
  follower.select(RoutineId::kGR);
  for (int i = 0; i < 5; ++i) follower.step(plant.fix(SurfaceKind::kGirder), 0.2, true);
  EXPECT_GT(follower.output().command.linear_body.x(), 0.0);

  perception::SurfaceFix lost = plant.fix(SurfaceKind::kGirder);
  lost.valid = false;  // the numbers may still be there: none of them may be used
  const FollowerOutput& held = follower.step(lost, 0.2, true);
  EXPECT_FALSE(held.fix_valid);
  EXPECT_FALSE(held.moving);
  EXPECT_EQ(held.command.linear_body, Vec3::Zero());
  EXPECT_EQ(held.command.yaw_rate, 0.0);

  // A fix of another kind is not the routine's surface either.
  perception::SurfaceFix column = plant.fix(SurfaceKind::kColumn);
  EXPECT_FALSE(follower.step(column, 0.2, true).fix_valid);

  // The first good fix after a hold: a fresh integral of one step and no derivative spike.
  perception::SurfaceFix back = plant.fix(SurfaceKind::kGirder);
  back.standoff_m = 5.0;
  back.top.offset_m = 2.5;
  back.heading_error_rad = 0.0;
  const FollowerOutput& out = follower.step(back, 0.2, true);
  const ControlConfig& config = follower.config();
  EXPECT_NEAR(out.correction_body.x(), config.standoff.kp * 0.5 + config.standoff.ki * 0.5 * 0.2,
              1e-12);
  EXPECT_NEAR(out.correction_body.z(), 0.0, 1e-12);
  EXPECT_TRUE(out.moving);
  EXPECT_NEAR(out.command.linear_body.y(), -config.nominal_speed_mps, 1e-12);
}

TEST(FollowerHold, NaNFieldsAreNotUsed) {
  SurfaceFollower follower;
  follower.select(RoutineId::kCU);
  perception::SurfaceFix fix;
  fix.valid = true;
  fix.kind = SurfaceKind::kColumn;
  fix.standoff_m = std::nan("");
  EXPECT_FALSE(follower.step(fix, 0.2, true).fix_valid);
  EXPECT_EQ(follower.output().command.linear_body, Vec3::Zero());

  fix.standoff_m = 4.5;
  fix.centre = {true, std::nan("")};
  fix.heading_valid = true;
  fix.heading_error_rad = std::nan("");
  const FollowerOutput& out = follower.step(fix, 0.2, true);
  EXPECT_TRUE(out.fix_valid);
  EXPECT_FALSE(out.edge_valid);
  EXPECT_FALSE(out.heading_valid);
  EXPECT_TRUE(out.command.linear_body.allFinite());
  EXPECT_EQ(out.command.linear_body.y(), 0.0);
  EXPECT_EQ(out.command.yaw_rate, 0.0);
  EXPECT_NEAR(out.command.linear_body.z(), follower.config().nominal_speed_mps, 1e-12);
}

TEST(FollowerLimits, FarOffTheLineCorrectsFirstWithinTheSpeedLimit) {
  SurfaceFollower follower;
  follower.select(RoutineId::kGL);
  perception::SurfaceFix fix;
  fix.valid = true;
  fix.kind = SurfaceKind::kGirder;
  fix.standoff_m = 12.0;
  fix.top = {true, 15.0};
  const FollowerOutput& out = follower.step(fix, 0.2, true);
  EXPECT_FALSE(out.moving);  // 7.5 m off: beyond nominal_gate_m
  EXPECT_LE(out.command.linear_body.cwiseAbs().maxCoeff(), follower.config().max_speed_mps);
  EXPECT_GT(out.command.linear_body.x(), 0.0);
  EXPECT_GT(out.command.linear_body.z(), 0.0);
}

TEST(ControlConfigValidation, RejectsOutOfRangeValues) {
  EXPECT_FALSE(validate(defaultControlConfig()).has_value());
  ControlConfig c = defaultControlConfig();
  c.standoff_m = std::nan("");
  EXPECT_TRUE(validate(c).has_value());
  c = defaultControlConfig();
  c.nominal_speed_mps = -0.5;
  EXPECT_TRUE(validate(c).has_value());
  c = defaultControlConfig();
  c.edge.kp = -1.0;
  ASSERT_TRUE(validate(c).has_value());
  EXPECT_NE(validate(c)->find("edge"), std::string::npos);
  c = defaultControlConfig();
  c.max_speed_mps = 0.2;
  EXPECT_TRUE(validate(c).has_value());
}

}  // namespace
}  // namespace bi::control
