// The batched ray cast against the single-ray one: the same distances bit for bit on thousands
// of LiDAR-like batches, including rays aimed exactly at edges and corners, grazing rays,
// degenerate batches and bad rays.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "geometry/mesh.hpp"
#include "sim/bvh.hpp"
#include "sim/lidar.hpp"
#include "sim/world.hpp"
#include "test_world.hpp"

namespace bi::sim {
namespace {

using geometry::Vec3;

// Boxes sharing faces and edges on a grid (edges and corners everywhere), a floor, and loose
// triangles of all shapes.
geometry::TriangleMesh blockyScene(std::mt19937_64& rng) {
  geometry::TriangleMesh mesh;
  std::uniform_int_distribution<int> cell(-6, 6);
  std::uniform_int_distribution<int> height(1, 4);
  for (std::uint32_t i = 0; i < 50; ++i) {
    const Vec3 lo(2.0 * cell(rng), 2.0 * cell(rng), 0.0);
    geometry::appendBox(mesh, lo, lo + Vec3(2.0, 2.0, 2.0 * height(rng)), i);
  }
  geometry::appendBox(mesh, {-20, -20, -1}, {20, 20, 0}, 50);
  std::uniform_real_distribution<double> pos(-15.0, 15.0);
  std::uniform_real_distribution<double> jitter(-4.0, 4.0);
  for (std::uint32_t i = 0; i < 150; ++i) {
    const Vec3 a(pos(rng), pos(rng), pos(rng) * 0.5 + 5.0);
    mesh.addTriangle(a, a + Vec3(jitter(rng), jitter(rng), jitter(rng)),
                     a + Vec3(jitter(rng), jitter(rng), 0.01 * jitter(rng)), 100 + i);
  }
  return mesh;
}

// A batch as a spinning LiDAR casts it: the sensor moves and turns a little between samples, the
// directions sweep a (slightly wobbling) plane; some rays aimed exactly at mesh vertices.
std::vector<geometry::Ray> lidarBatch(std::mt19937_64& rng, const geometry::TriangleMesh& mesh,
                                      int count) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> pos(-14.0, 14.0);
  const Vec3 origin(pos(rng), pos(rng), 0.5 + 8.0 * unit(rng));
  const Vec3 velocity = 0.2 * Vec3(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
  const double tilt = unit(rng) < 0.5 ? 0.0 : (unit(rng) - 0.5) * 3.0;  // rad, plane tilt
  const double step = unit(rng) < 0.2 ? 1e-9 : 0.0063 * (0.2 + 2.0 * unit(rng));
  const double start = 2.0 * geometry::kPi * unit(rng);
  const bool aim_at_vertices = unit(rng) < 0.3;
  std::vector<geometry::Ray> rays(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    const double a = start + k * step;
    const double wobble = tilt + 1e-3 * std::sin(0.7 * k);
    geometry::Ray& ray = rays[static_cast<std::size_t>(k)];
    ray.origin = origin + k * velocity;
    ray.direction = Vec3(std::cos(a), std::sin(a) * std::cos(wobble), std::sin(a) * std::sin(wobble));
    if (aim_at_vertices && k % 3 == 0) {
      // Exactly at a corner or along an edge of the blocks: grazing hits.
      const auto& v = mesh.vertices[static_cast<std::size_t>(rng() % mesh.vertices.size())];
      ray.direction = (v - ray.origin).normalized();
    }
    if (k % 17 == 5 && unit(rng) < 0.3) ray.direction = Vec3::Unit(k % 3);  // axis-aligned
  }
  return rays;
}

void expectSameHits(const geometry::TriangleMesh& mesh, const Bvh& bvh,
                    const std::vector<geometry::Ray>& rays, double max_distance, int& hits) {
  std::vector<std::optional<BvhHit>> batched(rays.size());
  bvh.intersectBatch(rays.data(), rays.size(), max_distance, batched.data());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const auto single = bvh.intersect(rays[i], max_distance);
    ASSERT_EQ(single.has_value(), batched[i].has_value()) << "ray " << i;
    if (!single) continue;
    ++hits;
    ASSERT_EQ(single->distance, batched[i]->distance) << "ray " << i;  // bit for bit
    if (single->triangle != batched[i]->triangle) {
      // Only when both triangles lie at exactly this distance (a shared edge or corner).
      const auto& t = mesh.triangles[batched[i]->triangle];
      const auto again = geometry::intersectTriangle(rays[i], mesh.vertices[t.a],
                                                     mesh.vertices[t.b], mesh.vertices[t.c]);
      ASSERT_TRUE(again.has_value());
      EXPECT_NEAR(*again, single->distance, 1e-9);
    }
  }
}

TEST(BvhBatch, EqualsSingleRaysOnThousandsOfLidarLikeBatches) {
  // Both vector paths: four candidates per AVX2 register where the CPU has it, two per SSE2.
  for (const bool wide : {true, false}) {
    Bvh::allowWideVectors(wide);
    std::mt19937_64 rng(2024);
    const auto mesh = blockyScene(rng);
    const Bvh bvh(mesh);
    std::uniform_int_distribution<int> size(1, 70);  // past one internal chunk
    int hits = 0;
    int rays = 0;
    for (int b = 0; b < 2000; ++b) {
      const auto batch = lidarBatch(rng, mesh, size(rng));
      const double max_distance = b % 5 == 0 ? 3.0 : 40.0;
      expectSameHits(mesh, bvh, batch, max_distance, hits);
      rays += static_cast<int>(batch.size());
    }
    EXPECT_GT(hits, rays / 2) << wide;  // mostly hits: the test is about them
  }
  Bvh::allowWideVectors(true);
  EXPECT_FALSE(!Bvh::wideVectors() && __builtin_cpu_supports("avx2"));
}

TEST(BvhBatch, BadRaysInABatchHaveNoHitAndDoNotDisturbTheOthers) {
  std::mt19937_64 rng(5);
  const auto mesh = blockyScene(rng);
  const Bvh bvh(mesh);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  int hits = 0;
  for (int b = 0; b < 300; ++b) {
    auto batch = lidarBatch(rng, mesh, 24);
    batch[static_cast<std::size_t>(b % 24)].origin.x() = nan;
    batch[static_cast<std::size_t>((b + 5) % 24)].direction = Vec3::Zero();
    batch[static_cast<std::size_t>((b + 11) % 24)].direction.y() = inf;
    batch[static_cast<std::size_t>((b + 13) % 24)].origin.z() = 1e300;
    expectSameHits(mesh, bvh, batch, 40.0, hits);
  }
  EXPECT_GT(hits, 1000);
  // Whole batches with nothing usable, or no range to search.
  std::vector<geometry::Ray> bad(8, geometry::Ray{Vec3(nan, 0, 0), Vec3::UnitX()});
  expectSameHits(mesh, bvh, bad, 40.0, hits);
  const auto good = lidarBatch(rng, mesh, 8);
  for (const double max_distance : {0.0, -1.0, nan, inf, 1e-12}) {
    expectSameHits(mesh, bvh, good, max_distance, hits);
  }
  std::vector<std::optional<BvhHit>> none(good.size());
  Bvh().intersectBatch(good.data(), good.size(), 40.0, none.data());
  for (const auto& hit : none) EXPECT_FALSE(hit.has_value());
}

TEST(BvhBatch, WorldCastRaysNamesThePartLikeCastRay) {
  bridge::Solids solids;
  solids.parts = {{bridge::SolidKind::Terrain, "terrain"}, {bridge::SolidKind::Column, "column"}};
  geometry::appendBox(solids.mesh, {-50, -50, -1}, {50, 50, 0}, 0);
  geometry::appendBox(solids.mesh, {10, -1, 0}, {12, 1, 30}, 1);
  const World world(std::move(solids));
  std::vector<geometry::Ray> rays;
  for (int k = 0; k < 100; ++k) {  // a vertical fan sweeping from the column down to the ground
    const double a = -0.02 * k;
    rays.push_back({Vec3(0, 0, 5), Vec3(std::cos(a), 0.0, std::sin(a))});
  }
  std::vector<std::optional<WorldHit>> hits(rays.size());
  world.castRays(rays.data(), rays.size(), 100.0, hits.data());
  int column = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const auto single = world.castRay(rays[i], 100.0);
    ASSERT_EQ(single.has_value(), hits[i].has_value());
    if (!single) continue;
    EXPECT_EQ(single->distance, hits[i]->distance);
    EXPECT_EQ(single->part, hits[i]->part);
    column += world.kindOf(hits[i]->part) == bridge::SolidKind::Column ? 1 : 0;
  }
  EXPECT_GT(column, 5);
  EXPECT_LT(column, 95);
}

// The LiDAR casting in batches gives exactly the scan it gives sample by sample, with noise and
// dropouts, while flying and turning.
TEST(BvhBatch, LidarScansDoNotDependOnTheBatchSize) {
  std::mt19937_64 rng(9);
  const World world(bridge::Solids{blockyScene(rng), {}});
  const auto pose_at = [](double t) {
    geometry::Isometry3 pose = geometry::poseFromYawPitchRoll(Vec3(-3.0 + 2.0 * t, 1.0, 4.0 + t),
                                                              0.8 * t, 0.1 * t, -0.05 * t);
    return pose;
  };
  for (const bool vertical : {false, true}) {
    LidarConfig config = vertical ? verticalLidarDefaults() : horizontalLidarDefaults();
    config.sample_rate_hz = 10000.0;
    config.rotation_rate_hz = 10.0;
    config.dropout_probability = 0.05;
    Lidar one(config, 77);
    one.setBatchSize(1);
    Lidar batched(config, 77);
    ASSERT_GT(batched.batchSize(), 8);
    int samples = 0;
    for (int k = 1; k <= 60; ++k) {  // 250 Hz steps, uneven batches at the step ends
      one.advanceTo(world, k * 0.004, pose_at);
      batched.advanceTo(world, k * 0.004, pose_at);
      if (k % 25 != 0) continue;
      const auto& a = one.latest().ranges;
      const auto& b = batched.latest().ranges;
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_TRUE((std::isnan(a[i]) && std::isnan(b[i])) || a[i] == b[i]) << i;
        samples += std::isfinite(a[i]) ? 1 : 0;
      }
    }
    EXPECT_GT(samples, 500);
    EXPECT_EQ(one.samplesTaken(), batched.samplesTaken());
  }
}

}  // namespace
}  // namespace bi::sim
