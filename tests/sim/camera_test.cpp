#include "sim/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_world.hpp"

namespace bi::sim {
namespace {

using geometry::Vec3;

// The camera sits at the body origin + (0.15, 0, −0.1): put the body so the camera is at
// (0.5, 0, 10), 4.5 m from a wall face at x = 5.
const geometry::Isometry3 kFacingWall = geometry::poseFromYaw({0.35, 0, 10.1}, 0.0);

double coverageOf(const CameraConfig& config, const bridge::Solids& solids,
                  const bridge::Surfaces& surfaces, const geometry::Isometry3& pose) {
  const World world(solids);
  CameraCoverage camera(config, surfaces);
  camera.capture(world, pose);
  return camera.coverage().at(0).coverage_pct;
}

TEST(CameraCoverage, AWallInsideTheFrustumIsFullyCoveredInOneFrame) {
  const auto solids = test::wallSolids(5.0, -2, 2, 8, 12);
  const auto surfaces = test::wallFace(5.0, -2, 2, 8, 12);
  CameraCoverage camera(CameraConfig{}, surfaces);
  EXPECT_EQ(camera.totalCells(), 64u);  // 4 m × 4 m in 0.5 m cells
  const World world(solids);
  EXPECT_EQ(camera.capture(world, kFacingWall), 64u);
  EXPECT_EQ(camera.capture(world, kFacingWall), 0u);  // already covered
  EXPECT_DOUBLE_EQ(camera.coverage()[0].coverage_pct, 100.0);
  EXPECT_EQ(camera.coverage()[0].id, "A");
}

TEST(CameraCoverage, TheHorizontalFieldOfViewBoundsALongWall) {
  CameraConfig config;
  config.max_gsd_mm = 100.0;  // no GSD limit here
  config.max_incidence_deg = 60.0;
  // Half-width of the view at 4.5 m: 4.5 · tan(42.9°) = 4.18 m → cell columns centred within
  // ±4.18 m: 16 of the 60 across 30 m.
  const double pct = coverageOf(config, test::wallSolids(5.0, -15, 15, 8, 12),
                                test::wallFace(5.0, -15, 15, 8, 12), kFacingWall);
  EXPECT_NEAR(pct, 100.0 * 16.0 / 60.0, 1e-9);
}

TEST(CameraCoverage, TheIncidenceLimitCutsACircleAroundTheFootPoint) {
  CameraConfig config;
  config.max_gsd_mm = 100.0;
  config.max_incidence_deg = 30.0;
  // Cells within 4.5 · tan 30° = 2.598 m of the foot point (y = 0, z = 10).
  int expected = 0;
  for (int i = 0; i < 60; ++i) {
    for (int j = 0; j < 8; ++j) {
      const double y = -15 + 0.25 + 0.5 * i;
      const double z = 8 + 0.25 + 0.5 * j - 10.0;
      if (y * y + z * z < 4.5 * 4.5 * std::pow(std::tan(geometry::degToRad(30.0)), 2)) ++expected;
    }
  }
  const double pct = coverageOf(config, test::wallSolids(5.0, -15, 15, 8, 12),
                                test::wallFace(5.0, -15, 15, 8, 12), kFacingWall);
  EXPECT_NEAR(pct * 480.0 / 100.0, expected, 2.0);  // the cell lift shifts borderline cells
}

TEST(CameraCoverage, LookingStraightAtAWallTheGsdIsTheSameAcrossTheFrame) {
  // A linear lens maps a parallel plane uniformly: GSD = ifov · 4.5 m everywhere, with
  // ifov = 2 tan(42.9°) / 3840. Just above that requirement the frame is covered as far as the
  // field of view and the incidence limit allow; just below it, nothing is.
  const double ifov = 2.0 * std::tan(geometry::degToRad(85.8 / 2)) / 3840.0;
  const double gsd_mm = 1e3 * ifov * (4.5 - 0.02);  // cells sit 2 cm in front of the face
  CameraConfig unlimited;
  unlimited.max_gsd_mm = 100.0;
  const auto solids = test::wallSolids(5.0, -15, 15, 8, 12);
  const auto surfaces = test::wallFace(5.0, -15, 15, 8, 12);
  const double everything = coverageOf(unlimited, solids, surfaces, kFacingWall);
  EXPECT_GT(everything, 20.0);
  CameraConfig loose;
  loose.max_gsd_mm = gsd_mm * 1.001;
  EXPECT_DOUBLE_EQ(coverageOf(loose, solids, surfaces, kFacingWall), everything);
  CameraConfig strict;
  strict.max_gsd_mm = gsd_mm * 0.999;
  EXPECT_EQ(coverageOf(strict, solids, surfaces, kFacingWall), 0.0);
}

TEST(CameraCoverage, FartherAwayTheGsdRequirementLeavesNothing) {
  CameraConfig config;  // 3 mm: 6.2 m head-on
  const geometry::Isometry3 far = geometry::poseFromYaw({-5.0, 0, 10.1}, 0.0);  // 9.5 m
  EXPECT_EQ(coverageOf(config, test::wallSolids(5.0, -15, 15, 8, 12),
                       test::wallFace(5.0, -15, 15, 8, 12), far),
            0.0);
}

// The footprint of one pixel, found the long way: the rays through the pixel's neighbours,
// intersected with the surface's plane.
double footprintByRays(const CameraFrame& frame, double ifov, const Vec3& point,
                       const Vec3& normal) {
  const Vec3 view = point - frame.position;
  const double depth = view.dot(frame.forward);
  const double u = view.dot(frame.right) / depth;
  const double v = view.dot(frame.down) / depth;
  const auto onPlane = [&](double du, double dv) -> Vec3 {
    const Vec3 ray = frame.forward + (u + du) * frame.right + (v + dv) * frame.down;
    return frame.position + ray * (normal.dot(point - frame.position) / normal.dot(ray));
  };
  const double h = 1e-3;  // a thousandth of a pixel: the map is smooth at that scale
  const double along_u = (onPlane(h * ifov, 0) - onPlane(-h * ifov, 0)).norm() / (2 * h);
  const double along_v = (onPlane(0, h * ifov) - onPlane(0, -h * ifov)).norm() / (2 * h);
  return std::max(along_u, along_v);
}

TEST(CameraCoverage, TheGsdOfAnObliqueFaceIsThePixelsFootprintThere) {
  const double ifov = 2.0 * std::tan(geometry::degToRad(85.8 / 2)) / 3840.0;
  CameraFrame frame;
  frame.position = Vec3(0.3, -0.2, 10.0);
  const double yaw = 0.3;
  const double pitch = -0.4;
  frame.forward = Vec3(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                       std::sin(pitch));
  frame.right = Vec3(std::sin(yaw), -std::cos(yaw), 0.0);
  frame.down = frame.forward.cross(frame.right);
  const struct {
    Vec3 point, normal;
  } cases[] = {
      {{5.0, 1.0, 9.0}, Vec3(-1.0, 0.0, 0.0)},                 // a wall, off-axis
      {{4.0, -2.0, 6.0}, Vec3(-0.3, 0.2, 1.0).normalized()},  // a sloping deck
      {{6.0, 2.5, 8.0}, Vec3(-1.0, -0.6, 0.4).normalized()},  // turned towards the ray
  };
  for (const auto& c : cases) {
    const double expected = footprintByRays(frame, ifov, c.point, c.normal);
    EXPECT_NEAR(groundSampleDistance(frame, ifov, c.point, c.normal), expected, 1e-6 * expected);
    // At least the centre pixel's figure times cos^1.5 of the angle off the axis (the bound
    // the coverage grid uses to skip cells).
    const Vec3 view = c.point - frame.position;
    const double off_axis_cos = view.normalized().dot(frame.forward);
    EXPECT_GE(expected, ifov * view.norm() * std::pow(off_axis_cos, 1.5));
  }
  // Behind the camera or edge-on: no footprint.
  EXPECT_TRUE(std::isinf(groundSampleDistance(frame, ifov, frame.position - frame.forward,
                                              Vec3::UnitX())));
}

TEST(CameraCoverage, AnOccluderCastsAShadowOfUncoveredCells) {
  auto solids = test::wallSolids(5.0, -2, 2, 8, 12);
  // A post 1.5–2 m in front of the camera, ±0.2 m wide: its shadow on the wall spans
  // |y| < 0.2 · 4.5 / 1.5 = 0.6 m, i.e. the two cell columns centred at ±0.25 m.
  geometry::appendBox(solids.mesh, {2.0, -0.2, 0}, {2.5, 0.2, 20}, 0);
  const double pct =
      coverageOf(CameraConfig{}, solids, test::wallFace(5.0, -2, 2, 8, 12), kFacingWall);
  EXPECT_NEAR(pct, 75.0, 1e-9);
}

TEST(CameraCoverage, NothingIsCoveredFacingAwayOrFromBehindTheSurface) {
  const auto solids = test::wallSolids(5.0, -2, 2, 8, 12);
  const auto surfaces = test::wallFace(5.0, -2, 2, 8, 12);
  EXPECT_EQ(coverageOf(CameraConfig{}, solids, surfaces,
                       geometry::poseFromYaw({0.35, 0, 10.1}, geometry::kPi)),
            0.0);
  EXPECT_EQ(coverageOf(CameraConfig{}, solids, surfaces,
                       geometry::poseFromYaw({9.0, 0, 10.1}, geometry::kPi)),
            0.0);
}

TEST(CameraCoverage, TheGimbalKeepsTheCameraLevelAndCanLookUp) {
  // A soffit 4 m above the camera, facing down.
  const auto solids = test::slabSolids(-2, 2, -2, 2, 14);
  const auto surfaces = test::soffitFace(-2, 2, -2, 2, 14);
  CameraConfig up;
  up.gimbal = GimbalMode::Up;
  // Pitched 20° nose-down: the stabilised camera still looks straight up.
  const auto tilted = geometry::poseFromYawPitchRoll({-0.15, 0, 10.1}, 0.3, 0.35, 0.0);
  const auto frame = cameraFrame(up, tilted);
  EXPECT_NEAR(frame.forward.z(), 1.0, 1e-12);
  EXPECT_NEAR(frame.right.z(), 0.0, 1e-12);
  EXPECT_GT(coverageOf(up, solids, surfaces, tilted), 90.0);
  EXPECT_EQ(coverageOf(CameraConfig{}, solids, surfaces, tilted), 0.0);  // looking forward
}

// A soffit that is not flat (a haunched girder's: its polygon follows the curve, metres off its
// best plane): here a step, 1 m deeper over x < 0. On the polygon's plane, which is the
// shallow half's, that half's cells lie inside the girder and no camera sees them; lifted onto
// the structure's face, they are imaged like the rest.
TEST(CameraCoverage, CellsOfASurfaceThatIsNotFlatLieOnTheStructuresFace) {
  bridge::Solids solids;
  solids.parts.push_back({bridge::SolidKind::Girder, "girder"});
  geometry::appendBox(solids.mesh, {-2, -2, 14}, {0, 2, 16}, 0);  // the deep half
  geometry::appendBox(solids.mesh, {0, -2, 15}, {2, 2, 16}, 0);
  bridge::Surfaces surfaces;
  bridge::Surface soffit;
  soffit.id = "S";
  soffit.kind = bridge::SurfaceKind::Bottom;
  soffit.outward_normal = -Vec3::UnitZ();
  // Counter-clockwise seen from below, starting on the shallow half (the plane's reference).
  soffit.polygon.vertices = {{2, -2, 15}, {2, 2, 15},  {0, 2, 15},   {0, 2, 14},
                             {-2, 2, 14}, {-2, -2, 14}, {0, -2, 14}, {0, -2, 15}};
  surfaces.surfaces.push_back(soffit);
  CameraConfig up;
  up.gimbal = GimbalMode::Up;
  up.max_gsd_mm = 100.0;  // no GSD limit: only where the cells are matters
  const auto below = geometry::poseFromYaw({-0.15, 0, 9.1}, 0.0);  // the camera at (0, 0, 9)
  const World world(solids);

  CameraCoverage on_plane(up, surfaces);
  on_plane.capture(world, below);
  EXPECT_NEAR(on_plane.coverage()[0].coverage_pct, 50.0, 5.0);

  CameraCoverage on_face(up, surfaces, &world);
  EXPECT_EQ(on_face.totalCells(), on_plane.totalCells());
  on_face.capture(world, below);
  EXPECT_GT(on_face.coverage()[0].coverage_pct, 95.0);
}

TEST(CameraCoverage, AbsurdCellCountsAreRefused) {
  CameraConfig config;
  config.cell_size_m = 0.05;
  EXPECT_THROW(CameraCoverage(config, test::wallFace(5.0, -5000, 5000, 0, 1000)), InputError);
  config.cell_size_m = 0.0;
  EXPECT_THROW(CameraCoverage(config, test::wallFace(5.0, -2, 2, 8, 12)), InputError);
}

}  // namespace
}  // namespace bi::sim
