// The pre-segmentation that seeds the line search: straight pieces of consecutive returns, and
// the Hough search that still finds a surface no piece can seed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "perception/config.hpp"
#include "perception/hough.hpp"
#include "perception/pieces.hpp"
#include "synthetic_scan.hpp"

namespace {

using bi::perception::LineExtractor;
using bi::perception::LineSet;
using bi::perception::MountPose;
using bi::perception::PieceSplitter;
using bi::perception::ScanConverter;
using bi::perception::ScanPoints;
using bi::perception::ScanRole;
using bi::test::Wall;

ScanPoints convert(const bi::msg::LaserScan& scan, const bi::perception::RegionOfInterest& roi = {}) {
  ScanConverter converter(ScanRole::kHorizontal, MountPose::horizontal());
  ScanPoints points;
  converter.convert(scan, roi, points);
  return points;
}

// Every return in exactly one piece, pieces contiguous and in scan order.
void expectPartition(const PieceSplitter& splitter, const ScanPoints& points) {
  int next = 0;
  for (const auto& piece : splitter.pieces()) {
    EXPECT_EQ(piece.first, next);
    EXPECT_GE(piece.last, piece.first);
    EXPECT_EQ(piece.moments.count, piece.count());
    next = piece.last + 1;
  }
  EXPECT_EQ(next, static_cast<int>(points.plane.size()));
}

TEST(Pieces, GivenCornerWhenSplitThenTwoStraightPiecesMeetingThere) {
  // Two walls meeting at (4, 2): one facing the scanner, one running towards it.
  const std::vector<Wall> walls{{{4.0, -3.0}, {4.0, 2.0}}, {{4.0, 2.0}, {1.0, 2.0}}};
  const auto points = convert(bi::test::render(walls, 720, 3));
  PieceSplitter splitter(0.05);
  splitter.split(points);
  expectPartition(splitter, points);
  int big = 0;
  for (const auto& piece : splitter.pieces()) {
    if (piece.count() < 10) continue;
    ++big;
    const auto& a = points.plane[static_cast<std::size_t>(piece.first)];
    const auto& b = points.plane[static_cast<std::size_t>(piece.last)];
    // Each big piece lies on one wall (within a return of the corner).
    const bool face = std::abs(a.x() - 4.0) < 0.05 && std::abs(b.x() - 4.0) < 0.05;
    const bool side = std::abs(a.y() - 2.0) < 0.1 && std::abs(b.y() - 2.0) < 0.1;
    EXPECT_TRUE(face || side) << a.transpose() << " .. " << b.transpose();
  }
  EXPECT_EQ(big, 2);
}

TEST(Pieces, GivenParallelWallBehindWhenSplitThenBreakAtTheJump) {
  // A wall and a parallel one 0.5 m behind it beside it: collinear with nothing, one jump.
  const std::vector<Wall> walls{{{4.0, -3.0}, {4.0, 0.0}}, {{4.5, 0.0}, {4.5, 3.0}}};
  const auto points = convert(bi::test::render(walls, 720, 4));
  PieceSplitter splitter(0.05);
  splitter.split(points);
  expectPartition(splitter, points);
  for (const auto& piece : splitter.pieces()) {
    const double xa = points.plane[static_cast<std::size_t>(piece.first)].x();
    const double xb = points.plane[static_cast<std::size_t>(piece.last)].x();
    EXPECT_LT(std::abs(xa - xb), 0.1) << "a piece spans the jump";
  }
}

TEST(Pieces, GivenNoReturnsWhenSplitThenNoPieces) {
  bi::msg::LaserScan scan;
  scan.angle_min = -1.0;
  scan.angle_increment = 0.01;
  scan.range_min = 0.1;
  scan.range_max = 30.0;
  scan.ranges.assign(200, std::numeric_limits<float>::quiet_NaN());
  const auto points = convert(scan);
  PieceSplitter splitter(0.05);
  splitter.split(points);
  EXPECT_TRUE(splitter.pieces().empty());
  splitter.split(convert(bi::test::render({{{4.0, -1.0}, {4.0, 1.0}}}, 360, 5)));
  EXPECT_FALSE(splitter.pieces().empty());
}

TEST(Pieces, GivenLongZigzagWhenSplitThenWorkBoundedAndEveryReturnInOnePiece) {
  // Every return a corner: the split would peel one return at a time (quadratic) without its
  // work budget. 50,000 returns, each 6 cm off its neighbours' line, no breakpoint between.
  ScanPoints points;
  const int n = 50000;
  points.angle_increment = 0.001;
  points.state.assign(n, bi::perception::RayState::kReturn);
  points.range.assign(n, 5.0F);
  for (int i = 0; i < n; ++i) {
    points.index.push_back(i);
    points.plane.emplace_back(0.01 * i, i % 2 == 0 ? 0.0 : 0.06);
  }
  PieceSplitter splitter(0.05);
  splitter.split(points);
  expectPartition(splitter, points);
  bool unbounded = false;
  for (const auto& piece : splitter.pieces()) unbounded = unbounded || !piece.bounded;
  EXPECT_TRUE(unbounded);  // the budget ran out: the rest stayed whole, flagged
}

TEST(Pieces, GivenSurfaceBrokenIntoTinyPiecesWhenExtractedThenHoughStillFindsIt) {
  // Posts in front hide two rays of every five: the wall's returns come in runs of three, too
  // few to seed a line, so only the Hough search over the small pieces can find it.
  bi::msg::LaserScan scan;
  scan.angle_min = -0.4;
  scan.angle_increment = 0.002;
  scan.range_min = 0.1;
  scan.range_max = 30.0;
  for (int i = 0; i < 400; ++i) {
    const double angle = scan.angle_min + i * scan.angle_increment;
    const double x = i % 5 < 2 ? 2.0 + 0.3 * (i % 2) : 4.0;  // posts staggered: no line
    scan.ranges.push_back(static_cast<float>(x / std::cos(angle)));
  }
  auto search = bi::perception::defaultPerceptionConfig()
                    .expectation(bi::perception::SurfaceKind::kColumn)
                    .primary_search;
  search.roi.min_bearing_rad = -1.0;
  search.roi.max_bearing_rad = 1.0;
  const auto points = convert(scan, search.roi);
  PieceSplitter splitter(search.inlier_band_m);
  splitter.split(points);
  for (const auto& piece : splitter.pieces()) ASSERT_LT(piece.count(), search.min_support);
  LineExtractor extractor(search);
  LineSet lines;
  extractor.extract(points, lines);
  bool found = false;
  for (const auto& line : lines) {
    if (std::abs(line.line.rho - 4.0) < 0.01 && std::abs(line.line.theta) < 0.01) {
      found = true;
      EXPECT_GE(line.support, 200);  // three of every five of the 400 rays
    }
  }
  EXPECT_TRUE(found);
}

}  // namespace
