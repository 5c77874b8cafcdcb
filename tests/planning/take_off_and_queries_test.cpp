// The planner's distance queries on their hierarchy of boxes (TriangleBvh) against brute force,
// and the take-off climb beside a tall pier that max_hop_m does not count (docs/planning.md,
// "Take-off and landing climbs are not blind").
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "bridge/generate.hpp"
#include "bridge/load.hpp"
#include "geometry/distance.hpp"
#include "geometry/ray.hpp"
#include "independent_clearance.hpp"
#include "planning/planner.hpp"
#include "planning/structure_view.hpp"
#include "planning/triangle_bvh.hpp"

namespace bi::planning {
namespace {

using geometry::Vec3;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The distance in the horizontal plane through p to the triangles that plane cuts, by brute
// force (each triangle's cut sampled densely).
double horizontalBruteForce(const bridge::Solids& solids, const Vec3& p) {
  double best = kInf;
  const auto& mesh = solids.mesh;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto kind = solids.parts[mesh.tags[t]].kind;
    if (kind == bridge::SolidKind::Terrain || kind == bridge::SolidKind::Clutter) continue;
    const auto& tri = mesh.triangles[t];
    const Vec3 v[3] = {mesh.vertices[tri.a], mesh.vertices[tri.b], mesh.vertices[tri.c]};
    std::vector<Vec3> cut;
    for (int i = 0; i < 3; ++i) {
      const Vec3& a = v[i];
      const Vec3& b = v[(i + 1) % 3];
      if ((a.z() - p.z()) * (b.z() - p.z()) > 0.0) continue;
      if (a.z() == b.z()) {
        if (a.z() == p.z()) {
          cut = {a, b};
          break;
        }
        continue;
      }
      cut.push_back(a + (b - a) * ((p.z() - a.z()) / (b.z() - a.z())));
    }
    if (cut.empty()) continue;
    const Vec3 from = cut.front(), to = cut.size() > 1 ? cut[1] : cut.front();
    for (int k = 0; k <= 200; ++k) {
      const Vec3 q = from + (to - from) * (k / 200.0);
      best = std::min(best, std::hypot(q.x() - p.x(), q.y() - p.y()));
    }
  }
  return best;
}

TEST(TriangleBvh, NearestDistanceAndCrossingsAgreeWithBruteForce) {
  const auto generated = bridge::generateBridge(8);
  const auto bridge = bridge::parseBridge(generated.yaml, generated.name + ".yaml");
  const auto& solids = *bridge.solids;
  const StructureView view(bridge.surfaces, &solids, {});
  const geometry::Aabb box = bridge.model->bounds();
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto somewhere = [&] {
    const Vec3 t(unit(random), unit(random), unit(random));
    return Vec3(box.min + (box.max - box.min + Vec3::Constant(20.0)).cwiseProduct(t) - Vec3::Constant(10.0));
  };
  for (int i = 0; i < 300; ++i) {
    const Vec3 p = somewhere();
    const double brute = independent::meshClearance(solids, {p});
    const double near = view.clearance(p);
    // The brute force looks 8 m round the point only: beyond that it says "farther".
    if (brute < 8.0) {
      EXPECT_NEAR(near, brute, 1e-9) << p.transpose();
    } else {
      EXPECT_GE(near, 8.0 - 1e-9);
    }
    EXPECT_NEAR(view.clearanceWithin(p, 2.0), std::min(near, 2.0), 1e-12);
  }
  // A flight the view passes meets no triangle (but within 5 cm of its ends); a segment
  // through one is never passed.
  int through = 0;
  for (int i = 0; i < 300; ++i) {
    const Vec3 a = somewhere();
    const Vec3 b = a + 30.0 * (somewhere() - a).normalized();
    const double length = (b - a).norm();
    const geometry::Ray ray{a, (b - a) / length};
    bool crosses = false;
    for (const auto& t : solids.mesh.triangles) {
      const auto hit = geometry::intersectTriangle(ray, solids.mesh.vertices[t.a],
                                                   solids.mesh.vertices[t.b], solids.mesh.vertices[t.c]);
      if (hit && *hit > 0.05 && *hit < length - 0.05) crosses = true;
    }
    through += crosses ? 1 : 0;
    if (crosses) {
      EXPECT_TRUE(view.checkFlight(a, b)) << a.transpose() << " -> " << b.transpose();
    }
  }
  EXPECT_GT(through, 10);
  for (int i = 0; i < 40; ++i) {
    const Vec3 p = somewhere();
    const double brute = horizontalBruteForce(solids, p);
    const double fast = view.horizontalDistanceInView(p);
    if (std::isfinite(brute)) {
      // The brute force samples each cut every 0.5 % of its length.
      EXPECT_LE(fast, brute + 1e-9) << p.transpose();
      EXPECT_GE(fast, brute - 0.2) << p.transpose();
    } else {
      EXPECT_EQ(fast, kInf) << p.transpose();
    }
  }
}

// Two 60 m spans on piers 55 m tall; only the deck is inspected, and the launch point stands on
// the ground beside the middle pier. Every deck node is more than 55 m from it: no hop of at
// most 40 m reaches one. Climbing beside the pier (its faces, then the girder's, in the
// horizontal scan all the way up) and flying on is the take-off.
constexpr const char* kTallPier = R"(format: model
name: tall-pier
supports:
  - {kind: abutment, x_m: 0, width_m: 4, depth_m: 10}
  - {kind: column, x_m: 60, width_m: 3, depth_m: 6}
  - {kind: abutment, x_m: 120, width_m: 4, depth_m: 10}
girder: {depth_m: 3, bottom_width_m: 5, web_inclination_deg: 0, deck_width_m: 8, deck_thickness_m: 0.3}
profile: {start_z_m: 58}
terrain: [{x_m: -60, z_m: 0}, {x_m: 180, z_m: 0}]
inspect: {faces: [top], standoff_m: 4.5, sweep_below_top_m: 1.5}
launch: {x_m: 61, y_m: -10, z_m: 0}
)";

TEST(TakeOff, AClimbBesideATallPierIsNotCountedAgainstTheHopLimit) {
  const auto bridge = bridge::parseBridge(kTallPier, "tall-pier.yaml");
  PlannerOptions options;
  options.launch = bridge.launch;
  const auto result = planInspection(bridge, options);
  ASSERT_TRUE(result.plan) << result.failure;
  const Plan& plan = *result.plan;
  ASSERT_FALSE(plan.legs.empty());
  const Leg& take_off = plan.legs.front();
  ASSERT_EQ(take_off.kind, LegKind::Hop);
  EXPECT_TRUE(take_off.entry.position.isApprox(*bridge.launch));
  ASSERT_FALSE(take_off.waypoints.empty());
  // The climb: straight up from the launch point to the deck's level (58 m), no higher.
  const Vec3& top = take_off.waypoints.front();
  EXPECT_NEAR(top.x(), bridge.launch->x(), 1e-9);
  EXPECT_NEAR(top.y(), bridge.launch->y(), 1e-9);
  EXPECT_GT(top.z(), 50.0);
  EXPECT_LE(top.z(), 58.0 + 1e-9);
  EXPECT_GT(take_off.length_m, options.reference.max_hop_m);
  // The flight on from the climb's top is an ordinary hop, within the limit.
  double on = 0.0;
  for (std::size_t i = 1; i + 1 < take_off.path.size(); ++i) {
    on += (take_off.path[i + 1] - take_off.path[i]).norm();
  }
  EXPECT_LE(on, options.reference.max_hop_m + 1e-9);
  // And the whole take-off keeps the hop rule by the test's own query.
  const auto check = independent::checkHopPath(*bridge.solids, independent::pathOf(take_off),
                                               options.reference.hop_clearance_m);
  EXPECT_GE(check.worst_slack, -independent::kHopTolerance_m);
}

}  // namespace
}  // namespace bi::planning
