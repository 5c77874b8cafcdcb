#include "autonomy/web_aim.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace bi::autonomy {
namespace {

// Both edges of the web inside the frame, with the margin, at this pitch.
bool frames(double pitch, double top_m, double bottom_m, double standoff_m,
            const WebAimConfig& c) {
  const double half = 0.5 * c.vertical_fov_rad - c.margin_rad + 1e-12;
  return std::atan2(top_m, standoff_m) <= pitch + half &&
         std::atan2(bottom_m, standoff_m) >= pitch - half;
}

TEST(WebAim, AWebThatFitsIsFramedInTheMiddleAtAllTimes) {
  const WebAimConfig c;
  // The paper's 4 m web from 2.5 m below its top, at 4.5 m: one aim.
  EXPECT_FALSE(webNeedsTwoAims(1.5, -2.5, 4.5, c));
  for (const double t : {0.0, 1.0, 2.5, 7.0}) {
    const double pitch = webAimPitch(1.5, -2.5, 4.5, t, c);
    EXPECT_NEAR(pitch, 0.5 * (std::atan2(1.5, 4.5) + std::atan2(-2.5, 4.5)), 1e-12);
    EXPECT_TRUE(frames(pitch, 1.5, -2.5, 4.5, c));
  }
}

TEST(WebAim, ADeepWebAlternatesBetweenFramingItsTopAndItsBottom) {
  const WebAimConfig c;  // 55.2° frame, 2 s on each aim
  // VTTI over a pier: the web from 2.2 m above the camera to 5 m below it, at 4.5 m.
  ASSERT_TRUE(webNeedsTwoAims(2.2, -5.0, 4.5, c));
  const double first = webAimPitch(2.2, -5.0, 4.5, 0.5, c);
  const double second = webAimPitch(2.2, -5.0, 4.5, 2.5, c);
  EXPECT_DOUBLE_EQ(webAimPitch(2.2, -5.0, 4.5, 4.5, c), first);  // and back
  const double half = 0.5 * c.vertical_fov_rad - c.margin_rad;
  // The first aim puts the top edge at the frame's top, the second the bottom at its bottom.
  EXPECT_NEAR(first + half, std::atan2(2.2, 4.5), 1e-12);
  EXPECT_NEAR(second - half, std::atan2(-5.0, 4.5), 1e-12);
  // Together they see every height of the web: the frames overlap.
  EXPECT_LT(first - half, second + half);
}

TEST(WebAim, TheTiltStaysWithinItsLimit) {
  WebAimConfig c;
  c.max_tilt_rad = 0.2;
  EXPECT_DOUBLE_EQ(webAimPitch(9.0, 6.0, 4.5, 0.0, c), 0.2);     // a web far above
  EXPECT_DOUBLE_EQ(webAimPitch(-8.0, -20.0, 4.5, 0.0, c), -0.2);  // and far below
}

TEST(WebAim, WhatIsNotAWebInFrontGivesNoAim) {
  const WebAimConfig c;
  const double nan = std::nan("");
  EXPECT_TRUE(std::isnan(webAimPitch(nan, -2.0, 4.5, 0.0, c)));
  EXPECT_TRUE(std::isnan(webAimPitch(1.0, -2.0, 0.0, 0.0, c)));   // no standoff
  EXPECT_TRUE(std::isnan(webAimPitch(-2.0, 1.0, 4.5, 0.0, c)));   // top below bottom
  EXPECT_TRUE(std::isnan(webAimPitch(1.0, -2.0, 4.5, nan, c)));
  EXPECT_FALSE(webNeedsTwoAims(nan, -2.0, 4.5, c));
}

}  // namespace
}  // namespace bi::autonomy
