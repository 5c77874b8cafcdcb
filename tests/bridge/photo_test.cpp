// The photo form: same surfaces as the model up to the photo's scale error.

#include <gtest/gtest.h>

#include "bridge/photo.hpp"
#include "bridge/test_support.hpp"

namespace {

using bi::bridge::Face;
using bi::bridge::parseBridge;
using bi::bridge::SurfaceKind;
using bi::geometry::Vec3;
using bi::test::loadExample;

// Corners were rounded to whole pixels: each moves by at most half a pixel in u and in v.
double roundingTolerance(double m_per_px) { return 0.5 * m_per_px * std::sqrt(2.0) + 1e-9; }

TEST(Photo, PaperPhotoGivesTheModelsSurfacesWithinThePixelRounding) {
  const auto model = loadExample("paper-five-span.yaml");
  const auto photo = loadExample("paper-five-span-photo.yaml");
  ASSERT_TRUE(photo.photo_m_per_px.has_value());
  EXPECT_NEAR(*photo.photo_m_per_px, 0.12, 1e-12);
  EXPECT_FALSE(photo.solids.has_value());
  EXPECT_FALSE(photo.surfaces.from_model);
  const double tolerance = roundingTolerance(*photo.photo_m_per_px);
  const auto& a = model.surfaces.surfaces;
  const auto& b = photo.surfaces.surfaces;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    SCOPED_TRACE(a[k].id);
    EXPECT_EQ(a[k].id, b[k].id);
    EXPECT_EQ(a[k].kind, b[k].kind);
    EXPECT_EQ(a[k].face, b[k].face);
    EXPECT_EQ(a[k].routines, b[k].routines);
    EXPECT_NEAR((a[k].outward_normal - b[k].outward_normal).norm(), 0.0, 1e-12);
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_EQ(a[k].nodes[i].id, b[k].nodes[i].id);
      EXPECT_LT((a[k].nodes[i].position - b[k].nodes[i].position).norm(), tolerance)
          << "node " << a[k].nodes[i].id;
    }
    // Every model corner has a photo corner within the rounding, and the other way round.
    for (const auto* pair : {&a[k], &b[k]}) {
      const auto& other = pair == &a[k] ? b[k] : a[k];
      for (const Vec3& v : pair->polygon.vertices) {
        double nearest = 1e9;
        for (const Vec3& w : other.polygon.vertices) nearest = std::min(nearest, (v - w).norm());
        EXPECT_LT(nearest, tolerance);
      }
    }
    EXPECT_NEAR(a[k].polygon.area(), b[k].polygon.area(), 0.05 * a[k].polygon.area());
  }
  ASSERT_TRUE(photo.launch.has_value());
  EXPECT_NEAR((*photo.launch - *model.launch).norm(), 0.0, 1e-12);
}

const char* kSmallPhoto =
    "format: photo\n"
    "photo:\n"
    "  origin_px: [100, 400]\n"
    "  FACE_AND_SCALE\n"
    "surfaces:\n"
    "  - {kind: girder, polygon_px: [[90, 250], [500, 250], [500, 200], [90, 200]]}\n"
    "  - {kind: column, polygon_px: [[90, 400], [110, 400], [110, 250], [90, 250]]}\n"
    "  - {kind: column, polygon_px: [[490, 400], [510, 400], [510, 250], [490, 250]]}\n";

std::string smallPhoto(const std::string& face_and_scale) {
  std::string text = kSmallPhoto;
  text.replace(text.find("FACE_AND_SCALE"), 14, face_and_scale);
  return text;
}

TEST(Photo, IdsFollowPositionNotListOrder) {
  const auto bridge = parseBridge(smallPhoto("m_per_px: 0.1"), "small.yaml");
  const auto& s = bridge.surfaces.surfaces;
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].id, "A");
  EXPECT_EQ(s[0].kind, SurfaceKind::Column);
  EXPECT_EQ(s[1].id, "B");
  EXPECT_EQ(s[1].kind, SurfaceKind::Girder);
  EXPECT_EQ(s[2].id, "C");
  // Scale and origin: pixel (100, 400) is x = 0, z = 0; 10 px = 1 m.
  EXPECT_NEAR(s[0].nodes[0].position.x(), 0.0, 1e-12);
  EXPECT_NEAR(s[0].nodes[0].position.z(), 3.0, 1e-12);  // default foot clearance
  EXPECT_NEAR(s[2].nodes[0].position.x(), 40.0, 1e-12);
  // The girder's top edge is v = 200 -> z = 20 m; the sweep flies 2.5 m below it.
  EXPECT_NEAR(s[1].nodes[0].position.z(), 17.5, 1e-12);
  EXPECT_NEAR(s[1].nodes[0].position.x(), 0.0, 1e-12);  // over column A's centre
  EXPECT_NEAR(s[1].nodes[1].position.x(), 40.0, 1e-12);
  EXPECT_NEAR(s[0].nodes[1].position.z(), 17.5, 1e-12);
  EXPECT_NEAR(s[0].nodes[0].position.y(), -4.5, 1e-12);  // face_y_m 0, right face
}

TEST(Photo, KnownLengthScaleEqualsTheDirectScale) {
  const auto direct = parseBridge(smallPhoto("m_per_px: 0.1"), "a.yaml");
  const auto known = parseBridge(
      smallPhoto("known_length: {from_px: [100, 400], to_px: [500, 400], length_m: 40}"), "b.yaml");
  ASSERT_EQ(direct.surfaces.surfaces.size(), known.surfaces.surfaces.size());
  for (std::size_t k = 0; k < direct.surfaces.surfaces.size(); ++k) {
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_NEAR((direct.surfaces.surfaces[k].nodes[i].position -
                   known.surfaces.surfaces[k].nodes[i].position)
                      .norm(),
                  0.0, 1e-9);
    }
  }
}

TEST(Photo, LeftFacePhotoIsMirrored) {
  // Seen from +y the bridge's +x runs to the left of the photo.
  const auto bridge = parseBridge(smallPhoto("m_per_px: 0.1\n  face: left"), "left.yaml");
  const auto& s = bridge.surfaces.surfaces;
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].id, "L-A");
  EXPECT_EQ(s[0].face, Face::Left);
  EXPECT_NEAR(s[0].nodes[0].position.x(), -40.0, 1e-12);  // the column at u = 500
  EXPECT_NEAR(s[0].nodes[0].position.y(), 4.5, 1e-12);
  EXPECT_GT(s[0].outward_normal.y(), 0.99);
  EXPECT_GT(s[0].polygon.normal().y(), 0.99);
  EXPECT_EQ(s[1].routines[0], bi::bridge::Routine::GL);  // +x on the left face is GL
  EXPECT_LT(s[1].nodes[0].position.x(), s[1].nodes[1].position.x());
}

}  // namespace
