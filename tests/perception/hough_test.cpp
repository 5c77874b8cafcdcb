#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "perception/hough.hpp"
#include "perception/line_fit.hpp"
#include "synthetic_scan.hpp"

namespace {

using bi::geometry::degToRad;
using bi::perception::LineExtractor;
using bi::perception::LineSearch;
using bi::perception::LineSet;
using bi::perception::MountPose;
using bi::perception::ScanConverter;
using bi::perception::ScanPoints;
using bi::perception::ScanRole;
using bi::test::Wall;

LineSearch allDirections() {
  LineSearch search;
  search.roi.max_range_m = 20.0;
  search.window_rad = M_PI;
  search.theta_step_rad = degToRad(1.0);
  search.max_lines = 8;
  return search;
}

struct Extracted {
  ScanPoints points;
  LineSet lines;
};

Extracted extract(const std::vector<Wall>& walls, const LineSearch& search, int rays = 720,
                  std::uint64_t seed = 1, double sigma = 0.01) {
  std::mt19937_64 rng(seed);
  bi::test::ScanSpec spec;
  spec.rays = rays;
  spec.sigma_m = sigma;
  const auto scan = bi::test::renderScan(walls, spec, rng);
  ScanConverter converter(ScanRole::kHorizontal, MountPose::horizontal());
  Extracted out;
  converter.convert(scan, search.roi, out.points);
  LineExtractor extractor(search);
  extractor.extract(out.points, out.lines);
  return out;
}

TEST(LineFit, GivenExactPointsWhenFittedThenLineIsExactInAnyOrientation) {
  for (double theta : {-3.0, -1.5707963, -0.3, 0.0, 0.7, 1.5707963, 3.1}) {
    const bi::geometry::Line2 truth{2.5, theta};
    std::vector<bi::geometry::Vec2> points;
    std::vector<int> indices;
    for (int i = 0; i < 10; ++i) {
      points.push_back(truth.foot() + (i - 4.5) * 0.3 * truth.direction());
      indices.push_back(i);
    }
    const auto fit = bi::perception::fitLineTls(points.data(), indices.data(), 10, theta);
    ASSERT_TRUE(fit);
    EXPECT_NEAR(fit->line.rho, 2.5, 1e-9);
    EXPECT_NEAR(std::remainder(fit->line.theta - theta, 2 * M_PI), 0.0, 1e-9);
    EXPECT_LT(fit->rms_m, 1e-7);
  }
  std::vector<bi::geometry::Vec2> same(3, bi::geometry::Vec2(1.0, 1.0));
  std::vector<int> idx{0, 1, 2};
  EXPECT_FALSE(bi::perception::fitLineTls(same.data(), idx.data(), 3, 0.0));
}

TEST(Hough, GivenOneWallWhenExtractedThenOneRefinedLineBetterThanTheGrid) {
  const auto out = extract({{{4.0, -3.0}, {4.0, 3.0}}}, allDirections());
  ASSERT_EQ(out.lines.count, 1);
  const auto& s = out.lines.lines[0];
  EXPECT_NEAR(s.line.rho, 4.0, 0.01);            // the ρ bin is 6 cm
  EXPECT_NEAR(s.line.theta, 0.0, degToRad(0.2));  // the θ bin is 1°
  EXPECT_GT(s.support, 50);
  EXPECT_TRUE(s.start_edge_seen);
  EXPECT_TRUE(s.end_edge_seen);
  EXPECT_NEAR(s.start_edge_m, -3.0, 0.05);
  EXPECT_NEAR(s.end_edge_m, 3.0, 0.05);
  EXPECT_GT(s.direction.y(), 0.0);
}

TEST(Hough, GivenRoomWhenExtractedThenEachWallOnceWithoutNearDuplicates) {
  std::vector<Wall> walls;
  bi::test::addBox(walls, -3.0, -4.0, 5.0, 2.5);
  const auto out = extract(walls, allDirections());
  ASSERT_EQ(out.lines.count, 4);
  for (int i = 0; i < out.lines.count; ++i) {
    for (int j = i + 1; j < out.lines.count; ++j) {
      const auto& a = out.lines.lines[static_cast<std::size_t>(i)].line;
      const auto& b = out.lines.lines[static_cast<std::size_t>(j)].line;
      const bool duplicate = std::abs(a.rho - b.rho) < 0.3 &&
                             std::abs(std::remainder(a.theta - b.theta, 2 * M_PI)) < 0.2;
      EXPECT_FALSE(duplicate) << i << " " << j;
    }
    EXPECT_GE(out.lines.lines[static_cast<std::size_t>(i)].line.rho, 0.0);
  }
}

TEST(Hough, GivenWallBehindAtTheScanSeamWhenExtractedThenOneSegment) {
  // The scan starts and ends at −π: a wall behind the sensor spans the seam.
  const auto out = extract({{{-4.0, -3.0}, {-4.0, 3.0}}}, allDirections());
  ASSERT_EQ(out.lines.count, 1);
  EXPECT_NEAR(std::abs(out.lines.lines[0].line.theta), M_PI, degToRad(0.3));
  EXPECT_NEAR(out.lines.lines[0].length(), 6.0, 0.1);
}

TEST(Hough, GivenCollinearWallsWithGapWhenExtractedThenSplitAtTheGap) {
  const auto out = extract({{{4.0, -4.0}, {4.0, -1.0}}, {{4.0, 1.0}, {4.0, 4.0}}}, allDirections());
  ASSERT_EQ(out.lines.count, 2);
  const auto& a = out.lines.lines[0];
  const auto& b = out.lines.lines[1];
  EXPECT_NEAR(a.length(), 3.0, 0.1);
  EXPECT_NEAR(b.length(), 3.0, 0.1);
}

TEST(Hough, GivenThetaWindowWhenExtractedThenOnlyLinesInsideIt) {
  std::vector<Wall> walls;
  bi::test::addBox(walls, -3.0, -4.0, 5.0, 2.5);
  LineSearch search = allDirections();
  search.window_rad = degToRad(20.0);
  search.normal_rad = 0.0;
  const auto out = extract(walls, search);
  ASSERT_GE(out.lines.count, 1);
  EXPECT_NEAR(out.lines.lines[0].line.rho, 5.0, 0.02);
  for (const auto& s : out.lines) EXPECT_LT(std::abs(s.line.theta), degToRad(25.0));
}

TEST(Hough, GivenConcaveCornerWhenExtractedThenTheEdgeIsSeenButOcclusionHidesIt) {
  LineSearch search = allDirections();
  // A wall meeting a ceiling that overhangs towards the sensor: a concave corner at y = 2.
  auto out = extract({{{4.0, -2.0}, {4.0, 2.0}}, {{2.5, 2.0}, {4.0, 2.0}}}, search);
  const bi::perception::LineSegment* wall = nullptr;
  for (const auto& s : out.lines) {
    if (std::abs(s.line.theta) < 0.1) wall = &s;
  }
  ASSERT_NE(wall, nullptr);
  EXPECT_TRUE(wall->end_edge_seen);
  EXPECT_NEAR(wall->end_edge_m, 2.0, 0.05);
  // A post well in front of the wall's end hides where the wall really ends.
  out = extract({{{4.0, -2.0}, {4.0, 2.0}}, {{1.5, 1.0}, {1.5, 1.3}}}, search);
  wall = nullptr;
  for (const auto& s : out.lines) {
    if (std::abs(s.line.theta) < 0.1 && s.length() > 2.0) wall = &s;
  }
  ASSERT_NE(wall, nullptr);
  EXPECT_TRUE(wall->start_edge_seen);
}

TEST(Hough, GivenTooFewPointsOrNoiseWhenExtractedThenNothingOrNoCrash) {
  LineSearch search = allDirections();
  auto out = extract({{{4.0, -0.1}, {4.0, 0.1}}}, search);  // 3 returns
  EXPECT_EQ(out.lines.count, 0);
  std::mt19937_64 rng(3);
  std::vector<Wall> junk;
  bi::test::addVegetation(junk, {-8.0, -8.0}, {8.0, 8.0}, 300, rng);
  out = extract(junk, search, 1000);
  for (const auto& s : out.lines) {
    EXPECT_TRUE(std::isfinite(s.line.rho));
    EXPECT_TRUE(std::isfinite(s.line.theta));
  }
}

}  // namespace
