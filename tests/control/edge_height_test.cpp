// The girder's top edge as a height: on a web leaning out the offset along the fitted line is
// not the height the routine holds, and under pitch the body frame is not level.

#include <gtest/gtest.h>

#include <cmath>

#include "control/surface_follower.hpp"

namespace bi::control {
namespace {

using geometry::Vec2;

// A fix of a web seen in the vertical scan (plane body x–z): the line through `a` and `b`
// (scan-plane points, b above a), its top edge at b and bottom edge at a, as perception's
// contract defines them (offsets along the line from the foot of the perpendicular).
perception::SurfaceFix webFix(const Vec2& a, const Vec2& b) {
  perception::SurfaceFix fix;
  fix.valid = true;
  fix.kind = perception::SurfaceKind::kGirder;
  fix.primary = perception::ScanRole::kVertical;
  const Vec2 t = (b - a).normalized();
  const Vec2 n(t.y(), -t.x());  // points away from the sensor for a web ahead (+x)
  geometry::Line2 line;
  line.rho = n.dot(a);
  line.theta = std::atan2(n.y(), n.x());
  fix.primary_line.line = line;
  fix.standoff_m = line.rho;
  const Vec2 foot = line.foot();
  fix.top = {true, (b - foot).dot(line.direction())};
  fix.bottom = {true, (a - foot).dot(line.direction())};
  return fix;
}

TEST(EdgeHeight, OnAWebLeaningOutItIsTheHeightNotTheOffsetAlongTheSlope) {
  // The web 4.5 m ahead at the sensor's height, leaning 10° towards the drone at the top.
  const double lean = geometry::degToRad(10.0);
  const Vec2 bottom(4.5 + 1.5 * std::tan(lean), -1.5);
  const Vec2 top(4.5 - 2.5 * std::tan(lean), 2.5);
  const auto fix = webFix(bottom, top);
  EXPECT_NEAR(edgeHeight(fix, fix.top, 0.0, 0.0), 2.5, 1e-9);
  EXPECT_NEAR(edgeHeight(fix, fix.bottom, 0.0, 0.0), -1.5, 1e-9);
  // The offset along the line is not: the foot of the perpendicular sits above the sensor.
  EXPECT_GT(std::abs(fix.top.offset_m - 2.5), 0.3);
}

TEST(EdgeHeight, UnderPitchAVerticalWebsEdgeIsLevelledWithTheImu) {
  // A vertical web 4.5 m ahead, its top 2.5 m above the sensor in the world; the drone pitched
  // by p (FLU, nose down positive) sees it rotated within the scan plane.
  for (const double p : {-0.15, -0.05, 0.1}) {
    const auto toBody = [p](const Vec2& w) {  // R_y(p)^T on (x, z)
      return Vec2(std::cos(p) * w.x() - std::sin(p) * w.y(), std::sin(p) * w.x() + std::cos(p) * w.y());
    };
    const auto fix = webFix(toBody({4.5, -1.5}), toBody({4.5, 2.5}));
    EXPECT_NEAR(edgeHeight(fix, fix.top, 0.0, p), 2.5, 1e-9) << p;
    EXPECT_NEAR(edgeHeight(fix, fix.bottom, 0.0, p), -1.5, 1e-9) << p;
    // Read in the body frame instead, it would be off by about standoff · p.
    EXPECT_GT(std::abs(edgeHeight(fix, fix.top, 0.0, 0.0) - 2.5), 0.2) << p;
  }
}

TEST(EdgeHeight, WithoutTheVerticalLineOrTheEdgeThereIsNone) {
  auto fix = webFix({4.5, -1.5}, {4.5, 2.5});
  perception::EdgeFeature hidden = fix.top;
  hidden.valid = false;
  EXPECT_TRUE(std::isnan(edgeHeight(fix, hidden, 0.0, 0.0)));
  fix.primary = perception::ScanRole::kHorizontal;  // and no secondary line
  EXPECT_TRUE(std::isnan(edgeHeight(fix, fix.top, 0.0, 0.0)));
  fix = webFix({4.5, -1.5}, {4.5, 2.5});
  EXPECT_NEAR(edgeHeight(fix, fix.top, perception::kNaN, perception::kNaN), 2.5, 1e-9);
}

}  // namespace
}  // namespace bi::control
