#include <gtest/gtest.h>

#include "paper_bridge.hpp"
#include "planning/structure_view.hpp"

namespace bi::planning {
namespace {

using geometry::Vec3;

TEST(StructureView, DistanceToSurfacesIsToThePolygonNotItsPlane) {
  const auto bridge = test::paperSideFace();
  const StructureView view(bridge.surfaces, &bridge.solids, {});
  EXPECT_NEAR(view.distanceToSurfaces(Vec3(100.0, -7.5, 17.5)), 4.5, 1e-9);  // beside girder
  // Below the girder mid-span, 2 m above the ground: nearest is the girder's bottom edge.
  EXPECT_NEAR(view.distanceToSurfaces(Vec3(112.5, -3.0, 2.0)), 14.0, 1e-9);
}

TEST(StructureView, AFlightBeyondLidarRangeIsPruned) {
  const auto bridge = test::paperSideFace();
  ReferenceRules rules;
  rules.lidar_range_m = 12.0;
  const StructureView view(bridge.surfaces, &bridge.solids, rules);
  const auto loss = view.checkFlight(Vec3(90.0, -7.5, 2.0), Vec3(135.0, -7.5, 2.0));
  ASSERT_TRUE(loss);
  EXPECT_EQ(loss->reason, LossReason::OutOfRange);
  EXPECT_GT(loss->distance_m, 12.0);
  EXPECT_FALSE(view.checkFlight(Vec3(90.0, -7.5, 17.5), Vec3(135.0, -7.5, 17.5)));
}

TEST(StructureView, AFlightThroughASolidIsPruned) {
  const auto bridge = test::paperSideFace();
  const StructureView view(bridge.surfaces, &bridge.solids, {});
  const auto loss = view.checkFlight(Vec3(100.0, -7.5, 17.5), Vec3(100.0, 7.5, 17.5));
  ASSERT_TRUE(loss);
  EXPECT_EQ(loss->reason, LossReason::ThroughSurface);  // the right girder face first
  const StructureView solids_only(bridge::Surfaces{}, &bridge.solids, {});
  // Without surfaces nothing is in range; with a huge range only the solid test decides.
  ReferenceRules far;
  far.lidar_range_m = 1e9;
  const StructureView far_view(test::paperSideFace().surfaces, &bridge.solids, far);
  const auto through_column = far_view.checkFlight(Vec3(45.0, -9.0, 8.0), Vec3(45.0, 9.0, 8.0));
  ASSERT_TRUE(through_column);
  // The right column face C is crossed first; behind it lies the solid of column C.
  EXPECT_NE(through_column->reason, LossReason::None);
}

// hop_clearance_m (3 m by default): a hop may not pass nearer any solid than this, nor, near
// its own ends, nearer than they are.
TEST(StructureView, AHopPassingCloseToAColumnIsPruned) {
  const auto bridge = test::paperSideFace();
  const double off_face = -test::PaperBridge::kHalfDepth - 1.5;  // 1.5 m off column E's face
  const Vec3 a(80.0, off_face, 8.0);
  const Vec3 b(100.0, off_face, 8.0);
  ReferenceRules no_clearance;
  no_clearance.hop_clearance_m = 0.0;
  EXPECT_FALSE(StructureView(bridge.surfaces, &bridge.solids, no_clearance).checkFlight(a, b));
  const StructureView view(bridge.surfaces, &bridge.solids, {});
  const auto loss = view.checkFlight(a, b);
  ASSERT_TRUE(loss);
  EXPECT_EQ(loss->reason, LossReason::TooClose);
  EXPECT_EQ(loss->what, "column E");
  EXPECT_LT(loss->distance_m, loss->allowed_m);
  EXPECT_LE(loss->allowed_m, 3.0);
  // Starting 1.5 m off the face and moving away is fine: never nearer than its start.
  EXPECT_FALSE(view.checkFlight(Vec3(90.0, off_face, 8.0), Vec3(90.0, off_face - 6.0, 8.0)));
  // support_clearance_m is stricter for supports alone: 5 m prunes a pass 4 m off the column.
  const double four_off = -test::PaperBridge::kHalfDepth - 4.0;
  EXPECT_FALSE(view.checkFlight(Vec3(80.0, four_off, 8.0), Vec3(100.0, four_off, 8.0)));
  ReferenceRules supports;
  supports.support_clearance_m = 5.0;
  const auto near_support = StructureView(bridge.surfaces, &bridge.solids, supports)
                                .checkFlight(Vec3(80.0, four_off, 8.0), Vec3(100.0, four_off, 8.0));
  ASSERT_TRUE(near_support);
  EXPECT_EQ(near_support->what, "column E");
  EXPECT_NEAR(near_support->distance_m, 4.0, 0.1);
}

TEST(StructureView, SolidCrossingNamesThePart) {
  auto bridge = test::paperSideFace();
  bridge::Surfaces only_a;
  only_a.surfaces.push_back(bridge.surfaces.surfaces[0]);  // column A's right face at x = 0
  ReferenceRules far;
  far.lidar_range_m = 1e9;
  const StructureView view(only_a, &bridge.solids, far);
  const auto loss = view.checkFlight(Vec3(90.0, 9.0, 8.0), Vec3(90.0, -9.0, 8.0));
  ASSERT_TRUE(loss);
  EXPECT_EQ(loss->reason, LossReason::ThroughSolid);
  EXPECT_EQ(loss->what, "column E");
}

TEST(StructureView, CoplanarFlightAcrossAPhotoOutlineIsPruned) {
  // Photo form: polygons and nodes all in the y = 0 plane, no solids.
  bridge::Surfaces photo;
  photo.from_model = false;
  bridge::Surface column;
  column.id = "C";
  column.polygon.vertices = {Vec3(0, 0, 0), Vec3(3, 0, 0), Vec3(3, 0, 16), Vec3(0, 0, 16)};
  photo.surfaces.push_back(column);
  const StructureView view(photo, nullptr, {});
  const auto across = view.checkFlight(Vec3(-5, 0, 8), Vec3(8, 0, 8));
  ASSERT_TRUE(across);
  EXPECT_EQ(across->reason, LossReason::ThroughSurface);
  // Along its outline (the node positions of a photo sit on it) is not "through".
  EXPECT_FALSE(view.checkFlight(Vec3(0, 0, 0), Vec3(0, 0, 16)));
  EXPECT_FALSE(view.checkFlight(Vec3(-5, 0, 8), Vec3(0, 0, 8)));
  EXPECT_EQ(view.containingStructure(Vec3(1.5, 0, 8)), std::optional<std::string>("surface C"));
  EXPECT_FALSE(view.containingStructure(Vec3(-1.5, 0, 8)));
}

TEST(StructureView, InsideSolidByParity) {
  const auto bridge = test::paperSideFace();
  const StructureView view(bridge.surfaces, &bridge.solids, {});
  EXPECT_EQ(view.containingStructure(Vec3(180.0, 0.0, 5.0)), std::optional<std::string>("column I"));
  EXPECT_EQ(view.containingStructure(Vec3(10.0, 0.0, -1.0)), std::optional<std::string>("terrain"));
  EXPECT_FALSE(view.containingStructure(Vec3(225.0, -7.5, 0.0)));  // on the ground: outside
  EXPECT_FALSE(view.containingStructure(Vec3(100.0, -7.5, 17.5)));
}

TEST(StructureView, NonFiniteFlightsLoseTheReference) {
  const auto bridge = test::paperSideFace();
  const StructureView view(bridge.surfaces, &bridge.solids, {});
  EXPECT_TRUE(view.checkFlight(Vec3(std::nan(""), 0, 0), Vec3(0, -7.5, 2)));
}

}  // namespace
}  // namespace bi::planning
