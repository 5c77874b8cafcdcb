#include "mission/tracking.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "geometry/mesh.hpp"

namespace bi::mission {
namespace {

using geometry::Vec3;

// A soffit sweep 4.5 m under a slab whose polygon lies at z = 10 but whose underside steps up to
// z = 11 for x > 5: the face a haunched soffit really has, off the polygon's plane.
struct SteppedSoffit {
  bridge::Surfaces surfaces;
  std::unique_ptr<sim::World> world;
  planning::Plan plan;

  SteppedSoffit() {
    bridge::Surface soffit;
    soffit.id = "S";
    soffit.kind = bridge::SurfaceKind::Bottom;
    soffit.outward_normal = -Vec3::UnitZ();
    soffit.polygon.vertices = {{0, -3, 10}, {0, 3, 10}, {10, 3, 10}, {10, -3, 10}};
    surfaces.surfaces.push_back(soffit);
    bridge::Solids solids;
    solids.parts.push_back({bridge::SolidKind::Girder, "girder"});
    geometry::appendBox(solids.mesh, {0, -3, 10}, {5, 3, 12}, 0);
    geometry::appendBox(solids.mesh, {5, -3, 11}, {10, 3, 12}, 0);
    world = std::make_unique<sim::World>(std::move(solids));
    planning::Leg leg;
    leg.kind = planning::LegKind::Inspect;
    leg.surface = "S";
    leg.routine = bridge::Routine::BR;
    leg.entry.position = Vec3(0.5, 0, 5.5);
    leg.exit.position = Vec3(9.5, 0, 5.5);
    leg.standoff_m = 4.5;
    plan.legs.push_back(leg);
  }
};

TEST(LegTracker, TheStandoffErrorIsMeasuredToTheFaceWhereItReallyIs) {
  const SteppedSoffit s;
  const LegTracker tracker(s.plan, s.surfaces, s.world.get());
  // Under the polygon's plane: on the standoff.
  EXPECT_NEAR(tracker.error(0, {2, 0, 5.5})->standoff_m, 0.0, 1e-9);
  // Under the higher face: a metre too far, although the sweep line says on target.
  EXPECT_NEAR(tracker.error(0, {7, 0, 5.5})->standoff_m, 1.0, 1e-9);
  EXPECT_NEAR(tracker.error(0, {7, 0, 6.5})->standoff_m, 0.0, 1e-9);
  // The edge error stays the offset across the sweep (its sign is the tracker's convention).
  EXPECT_NEAR(std::abs(tracker.error(0, {7, 0.4, 5.5})->edge_m), 0.4, 1e-9);
}

TEST(LegTracker, WithoutAFaceAlongTheNormalTheSweepLineMeasures) {
  const SteppedSoffit s;
  const LegTracker tracker(s.plan, s.surfaces, s.world.get());
  // Beyond the slab's end nothing is above: the distance from the sweep line.
  EXPECT_NEAR(tracker.error(0, {12, 0, 5.2})->standoff_m, 0.3, 1e-9);
  // Without a world, the sweep line everywhere.
  const LegTracker plain(s.plan, s.surfaces);
  EXPECT_NEAR(plain.error(0, {7, 0, 5.5})->standoff_m, 0.0, 1e-9);
}

}  // namespace
}  // namespace bi::mission
