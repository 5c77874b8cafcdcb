// The as-built world (sim/as_built.hpp): nothing moves without sigmas, the same seed gives the
// same bridge, the draws have the sigmas asked for, and whatever the sigmas the perturbed model
// stays possible geometry with the girder on its supports.

#include "sim/as_built.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "bridge/generate.hpp"
#include "bridge/load.hpp"

namespace bi::sim {
namespace {

#ifdef BI_SANITIZED_BUILD
constexpr std::uint64_t kBridges = 20;
#else
constexpr std::uint64_t kBridges = 150;
#endif

bridge::Model generated(std::uint64_t seed) {
  const auto g = bridge::generateBridge(seed);
  return *bridge::parseBridge(g.yaml, g.name).model;
}

AsBuiltSigmas sigmas(double m) {
  AsBuiltConfig config;
  config.error_m = m;
  return resolveSigmas(config, generated(1));
}

bool sameVertices(const bridge::Solids& a, const bridge::Solids& b) {
  return a.mesh.vertices.size() == b.mesh.vertices.size() &&
         std::memcmp(a.mesh.vertices.data(), b.mesh.vertices.data(),
                     a.mesh.vertices.size() * sizeof(geometry::Vec3)) == 0;
}

TEST(AsBuilt, SigmasFollowTheErrorAsDocumented) {
  const bridge::Model model = generated(3);
  AsBuiltConfig config;
  config.error_m = 0.3;
  config.size_m = 0.05;
  const auto s = resolveSigmas(config, model);
  EXPECT_DOUBLE_EQ(s.pier_along_m, 0.3);
  EXPECT_DOUBLE_EQ(s.pier_across_m, 0.3);
  EXPECT_DOUBLE_EQ(s.deck_elevation_m, 0.3);
  EXPECT_DOUBLE_EQ(s.size_m, 0.05);  // given: kept
  EXPECT_DOUBLE_EQ(s.grade_pct, 100.0 * 0.3 / (model.girderEndX() - model.girderStartX()));
  EXPECT_TRUE(resolveSigmas(AsBuiltConfig{}, model).zero());
  config.has_seed = true;
  config.seed = 77;
  EXPECT_EQ(asBuiltSeed(config, 5), 77u);
  config.has_seed = false;
  EXPECT_EQ(asBuiltSeed(config, 5), asBuiltSeed(config, 5));
  EXPECT_NE(asBuiltSeed(config, 5), asBuiltSeed(config, 6));
  EXPECT_NE(asBuiltSeed(config, 5), 5u);
  config.error_m = -1.0;
  EXPECT_THROW(validate(config), InputError);
}

TEST(AsBuilt, ZeroSigmasBuildTheDescriptionBitForBit) {
  const bridge::Model model = generated(4);
  const auto b = perturb(model, AsBuiltSigmas{}, 9);
  EXPECT_TRUE(sameVertices(asBuiltSolids(b), bridge::buildSolids(model)));
}

TEST(AsBuilt, TheSameSeedTheSameBridgeAnotherSeedAnother) {
  const bridge::Model model = generated(5);
  const auto a = perturb(model, sigmas(0.3), 11);
  const auto b = perturb(model, sigmas(0.3), 11);
  const auto c = perturb(model, sigmas(0.3), 12);
  EXPECT_TRUE(sameVertices(asBuiltSolids(a), asBuiltSolids(b)));
  EXPECT_FALSE(sameVertices(asBuiltSolids(a), asBuiltSolids(c)));
  EXPECT_FALSE(sameVertices(asBuiltSolids(a), bridge::buildSolids(model)));
}

// Over many generated bridges: the moves have the sigma asked for (clamped at 3 sigma and by
// the neighbours' room, so a little less), the deck and grade too.
TEST(AsBuilt, TheDrawsHaveTheirSigmas) {
  const double sigma = 0.3;
  double along = 0.0, across = 0.0, deck = 0.0;
  int supports = 0, columns = 0, bridges = 0;
  for (std::uint64_t seed = 1; seed <= kBridges; ++seed) {
    const bridge::Model model = generated(seed);
    const auto b = perturb(model, sigmas(sigma), seed);
    if (b.scale < 1.0) continue;
    ++bridges;
    deck += std::pow(b.model.profile.start_z_m - model.profile.start_z_m, 2);
    for (std::size_t i = 0; i < model.supports.size(); ++i) {
      along += std::pow(b.model.supports[i].x_m - model.supports[i].x_m, 2);
      ++supports;
      if (model.supports[i].kind != bridge::SupportKind::Column) continue;
      across += std::pow(b.support_y_m[i], 2);
      ++columns;
    }
  }
  ASSERT_GT(bridges, static_cast<int>(kBridges) / 2);
  EXPECT_NEAR(std::sqrt(along / supports), sigma, 0.15 * sigma);
  EXPECT_NEAR(std::sqrt(across / columns), sigma, 0.15 * sigma);
  EXPECT_NEAR(std::sqrt(deck / bridges), sigma, 0.3 * sigma);
}

// Even at 3 m of error every bridge stays possible: supports in order and apart, the girder's
// soffit clear of the ground, every column reaching up into the girder as built.
TEST(AsBuilt, TheGeometryStaysPossibleAndTheGirderRestsOnItsSupports) {
  for (const double sigma : {0.3, 3.0}) {
    for (std::uint64_t seed = 1; seed <= kBridges; ++seed) {
      const bridge::Model model = generated(seed);
      const auto b = perturb(model, sigmas(sigma), 1000 + seed);
      SCOPED_TRACE(testing::Message() << "bridge " << seed << " sigma " << sigma);
      ASSERT_EQ(geometryProblem(b.model), "");
      for (std::size_t i = 0; i < model.supports.size(); ++i) {
        const auto& s = b.model.supports[i];
        EXPECT_LE(std::abs(s.x_m - model.supports[i].x_m), 3.0 * sigma + 1e-9);
        const auto box = b.model.columnBox(i);
        // A column reaches into the soffit as built over its whole width; an abutment is a
        // seat that touches it where it is lowest.
        double lowest = 1e300;
        for (const double x : {box.min.x(), s.x_m, box.max.x()}) {
          lowest = std::min(lowest, b.model.girderBottomZ(x));
          if (s.kind == bridge::SupportKind::Column) {
            EXPECT_GE(box.max.z() + 1e-9, b.model.girderBottomZ(x)) << "support " << i;
          }
        }
        EXPECT_GE(box.max.z() + 1e-9, lowest) << "support " << i;
        EXPECT_LE(std::abs(b.support_y_m[i]), 0.25 * std::min(model.supports[i].depth_m,
                                                               model.girder.bottom_width_m) + 1e-9);
        if (i > 0) {
          const auto& p = b.model.supports[i - 1];
          const auto& np = model.supports[i - 1];
          const auto& n = model.supports[i];
          const double gap = (s.x_m - 0.5 * s.width_m) - (p.x_m + 0.5 * p.width_m);
          const double nominal_gap = (n.x_m - 0.5 * n.width_m) - (np.x_m + 0.5 * np.width_m);
          EXPECT_GE(gap, 0.6 * nominal_gap - 1e-9);
        }
      }
    }
  }
}

TEST(AsBuilt, ColumnsMoveAcrossInTheSolidsAndTheirFaces) {
  const bridge::Model model = generated(2);
  const auto b = perturb(model, sigmas(0.5), 3);
  const auto solids = asBuiltSolids(b);
  std::size_t k = 0;
  for (std::uint32_t p = 0; p < solids.parts.size(); ++p) {
    const auto kind = solids.parts[p].kind;
    if (kind != bridge::SolidKind::Column && kind != bridge::SolidKind::Abutment) continue;
    double y_min = 1e9, y_max = -1e9;
    for (std::size_t t = 0; t < solids.mesh.triangles.size(); ++t) {
      if (solids.mesh.tags[t] != p) continue;
      const auto& tri = solids.mesh.triangles[t];
      for (const auto v : {tri.a, tri.b, tri.c}) {
        y_min = std::min(y_min, solids.mesh.vertices[v].y());
        y_max = std::max(y_max, solids.mesh.vertices[v].y());
      }
    }
    const auto box = b.model.columnBox(k);
    EXPECT_NEAR(y_min, box.min.y() + b.support_y_m[k], 1e-9) << solids.parts[p].name;
    EXPECT_NEAR(y_max, box.max.y() + b.support_y_m[k], 1e-9) << solids.parts[p].name;
    ++k;
  }
  EXPECT_EQ(k, model.supports.size());
  const auto surfaces = asBuiltSurfaces(b);
  const auto nominal = bridge::buildSurfaces(model);
  ASSERT_EQ(surfaces.surfaces.size(), nominal.surfaces.size());
  for (std::size_t i = 0; i < surfaces.surfaces.size(); ++i) {
    EXPECT_EQ(surfaces.surfaces[i].id, nominal.surfaces[i].id);
  }
}

}  // namespace
}  // namespace bi::sim
