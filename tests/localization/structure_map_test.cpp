// The map's constant-time lookup against a brute-force search over every triangle.
#include <gtest/gtest.h>

#include <random>

#include "bridge/load.hpp"
#include "bridge/model.hpp"
#include "geometry/distance.hpp"
#include "localization/structure_map.hpp"

namespace bi::localization {
namespace {

using geometry::Vec3;

double bruteForce(const geometry::TriangleMesh& mesh, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles)
    best = std::min(best, geometry::distanceToTriangle(p, mesh.vertices[t.a], mesh.vertices[t.b],
                                                       mesh.vertices[t.c]));
  return best;
}

TEST(StructureMap, NearestAgreesWithBruteForceOnTheBridge) {
  const bridge::LoadedBridge loaded = bridge::loadBridge("examples/paper-five-span.yaml");
  ASSERT_TRUE(loaded.solids);
  const StructureMap map = StructureMap::fromSolids(*loaded.solids);
  const geometry::Aabb box = loaded.model->bounds();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(box.min.x() - 5, box.max.x() + 5);
  std::uniform_real_distribution<double> uy(box.min.y() - 8, box.max.y() + 8);
  std::uniform_real_distribution<double> uz(box.min.z() - 2, box.max.z() + 5);
  int found = 0;
  int equal = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 p(ux(rng), uy(rng), uz(rng));
    const double truth = bruteForce(loaded.solids->mesh, p);
    const auto m = map.nearest(p);
    // The map drops faces no LiDAR can see (caps between solids): it is never nearer than the
    // whole mesh, and equal to it wherever the nearest face is one a point outside can see.
    if (m) {
      EXPECT_GE(m->distance_m, truth - 1e-9);
    }
    if (truth <= map.config().band_m) {
      if (!m) continue;
      EXPECT_NEAR((m->closest - p).norm(), m->distance_m, 1e-9);
      ++found;
      if (std::abs(m->distance_m - truth) < 1e-9) ++equal;
    } else {
      EXPECT_FALSE(m) << "point " << p.transpose() << " is " << truth << " m from every face";
    }
  }
  EXPECT_GT(equal, 0.95 * found);
  EXPECT_GT(found, 300);  // the sample really exercised the near band
}

TEST(StructureMap, OnFaceAndNormalOfABox) {
  geometry::TriangleMesh mesh;
  geometry::appendBox(mesh, Vec3(0, 0, 0), Vec3(10, 2, 4), 0);
  const StructureMap map(mesh, {false});
  const auto front = map.nearest(Vec3(5, -1.5, 2));
  ASSERT_TRUE(front);
  EXPECT_TRUE(front->on_face);
  EXPECT_NEAR(front->distance_m, 1.5, 1e-12);
  EXPECT_NEAR(std::abs(front->normal.y()), 1.0, 1e-12);
  const auto corner = map.nearest(Vec3(-1, -1, 2));
  ASSERT_TRUE(corner);
  EXPECT_FALSE(corner->on_face);
  EXPECT_NEAR(corner->distance_m, std::sqrt(2.0), 1e-12);
  EXPECT_FALSE(map.nearest(Vec3(5, -10, 2)));
  EXPECT_FALSE(map.nearest(Vec3(1e6, 0, 0)));
  EXPECT_FALSE(map.nearest(Vec3(std::nan(""), 0, 0)));
  std::vector<MapMatch> near;
  map.near(Vec3(-1, -1, 2), 2.0, near);
  EXPECT_GE(near.size(), 2u);  // both faces at the corner
}

TEST(StructureMap, RefusesBadGridAndNonFiniteVertices) {
  geometry::TriangleMesh mesh;
  geometry::appendBox(mesh, Vec3(0, 0, 0), Vec3(1, 1, 1), 0);
  MapGridConfig bad;
  bad.cell_m = 0.0;
  EXPECT_THROW(StructureMap(mesh, {false}, bad), std::invalid_argument);
  mesh.vertices[0].x() = std::nan("");
  EXPECT_THROW(StructureMap(mesh, {false}), std::invalid_argument);
  const StructureMap empty(geometry::TriangleMesh{}, {});
  EXPECT_FALSE(empty.nearest(Vec3::Zero()));
}

}  // namespace
}  // namespace bi::localization
