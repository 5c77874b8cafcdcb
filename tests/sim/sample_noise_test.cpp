#include "sim/sample_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace bi::sim {
namespace {

TEST(SampleNoise, InverseCdfMatchesKnownQuantiles) {
  // Reference quantiles of the standard normal.
  EXPECT_NEAR(SampleNoise::inverseNormalCdf(0.5), 0.0, 1e-15);
  EXPECT_NEAR(SampleNoise::inverseNormalCdf(0.975), 1.959963984540054, 1e-8);
  EXPECT_NEAR(SampleNoise::inverseNormalCdf(0.8413447460685429), 1.0, 1e-8);
  EXPECT_NEAR(SampleNoise::inverseNormalCdf(0.001), -3.090232306167814, 1e-8);  // lower tail
  EXPECT_NEAR(SampleNoise::inverseNormalCdf(1.0 - 1e-7), 5.199337582290662, 1e-7);
  EXPECT_NEAR(SampleNoise::inverseNormalCdf(0.02425), -1.9729610513118845, 1e-8);  // at the seam
}

TEST(SampleNoise, DrawsHaveTheRightMomentsAndTails) {
  SampleNoise noise(12345);
  constexpr int kDraws = 400000;
  double sum = 0.0, sum_squared = 0.0, u_sum = 0.0;
  int beyond_two = 0;
  for (int i = 0; i < kDraws; ++i) {
    const double g = noise.gaussian();
    ASSERT_TRUE(std::isfinite(g));
    sum += g;
    sum_squared += g * g;
    beyond_two += std::abs(g) > 2.0 ? 1 : 0;
    const double u = noise.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    u_sum += u;
  }
  EXPECT_NEAR(sum / kDraws, 0.0, 0.01);
  EXPECT_NEAR(sum_squared / kDraws, 1.0, 0.01);
  EXPECT_NEAR(static_cast<double>(beyond_two) / kDraws, 0.0455, 0.002);
  EXPECT_NEAR(u_sum / kDraws, 0.5, 0.005);
}

TEST(SampleNoise, TheSameSeedGivesTheSameStream) {
  SampleNoise a(7), b(7), c(8);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.gaussian();
    EXPECT_EQ(x, b.gaussian());
    differs = differs || x != c.gaussian();
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace bi::sim
