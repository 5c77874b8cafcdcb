#include "sim/wind.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace bi::sim {
namespace {

using geometry::Vec3;

TEST(Dryden, LowAltitudeScalesFollowMilF8785C) {
  // At 100 ft with W20 = 30 kt (15.43 m/s): σ_w = 1.543 m/s, σ_u = σ_w / 0.2593^0.4,
  // L_w = 100 ft, L_u = 100 ft / 0.2593^1.2.
  const double h = 100.0 * 0.3048;
  const auto s = drydenLowAltitude(h, 15.433);
  EXPECT_NEAR(s.sigma_w, 1.5433, 1e-4);
  EXPECT_NEAR(s.sigma_u, 1.5433 / std::pow(0.2593, 0.4), 1e-3);
  EXPECT_EQ(s.sigma_u, s.sigma_v);
  EXPECT_NEAR(s.length_w, h, 1e-9);
  EXPECT_NEAR(s.length_u, h / std::pow(0.2593, 1.2), 1e-2);
  EXPECT_EQ(drydenLowAltitude(h, 0.0).sigma_u, 0.0);
}

struct Series {
  std::vector<double> u, v, w;
};

Series simulate(std::uint64_t seed, double dt, double airspeed, const DrydenScales& scales,
                int steps) {
  DrydenTurbulence turbulence(seed);
  Series out;
  out.u.reserve(static_cast<std::size_t>(steps));
  out.v.reserve(static_cast<std::size_t>(steps));
  out.w.reserve(static_cast<std::size_t>(steps));
  for (int k = 0; k < steps; ++k) {
    const Vec3 s = turbulence.step(dt, airspeed, scales);
    out.u.push_back(s.x());
    out.v.push_back(s.y());
    out.w.push_back(s.z());
  }
  return out;
}

double variance(const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double sum = 0.0;
  for (double v : x) sum += (v - mean) * (v - mean);
  return sum / static_cast<double>(x.size());
}

double autocorrelation(const std::vector<double>& x, std::size_t lag) {
  double sum = 0.0;
  for (std::size_t i = 0; i + lag < x.size(); ++i) sum += x[i] * x[i + lag];
  return sum / static_cast<double>(x.size() - lag) / variance(x);
}

// Dryden's correlation functions (MIL-F-8785C): longitudinal exp(−ξ/L), lateral and vertical
// (1 − ξ/2L) exp(−ξ/L), with ξ = V·τ.
TEST(Dryden, VariancesAndCorrelationsMatchTheModel) {
  DrydenScales scales;
  scales.sigma_u = 2.0;
  scales.sigma_v = 1.5;
  scales.sigma_w = 1.0;
  scales.length_u = 40.0;
  scales.length_v = 30.0;
  scales.length_w = 10.0;
  const double airspeed = 10.0;
  const double dt = 0.02;
  // 400 correlation times of the slowest component (4 s), a few seeds.
  double var_u = 0, var_v = 0, var_w = 0, rho_u = 0, rho_v = 0, rho_w = 0;
  const int seeds = 4;
  for (int seed = 0; seed < seeds; ++seed) {
    const auto s = simulate(static_cast<std::uint64_t>(seed) + 1, dt, airspeed, scales, 80000);
    var_u += variance(s.u) / seeds;
    var_v += variance(s.v) / seeds;
    var_w += variance(s.w) / seeds;
    // At a separation of one length scale.
    rho_u += autocorrelation(s.u, 200) / seeds;  // 40 m at 10 m/s = 4 s = 200 steps
    rho_v += autocorrelation(s.v, 150) / seeds;
    rho_w += autocorrelation(s.w, 50) / seeds;
  }
  EXPECT_NEAR(std::sqrt(var_u), 2.0, 0.2);
  EXPECT_NEAR(std::sqrt(var_v), 1.5, 0.15);
  EXPECT_NEAR(std::sqrt(var_w), 1.0, 0.1);
  EXPECT_NEAR(rho_u, std::exp(-1.0), 0.07);
  EXPECT_NEAR(rho_v, 0.5 * std::exp(-1.0), 0.07);
  EXPECT_NEAR(rho_w, 0.5 * std::exp(-1.0), 0.07);
}

TEST(Dryden, LowFrequencySpectrumLevelMatchesTheModel) {
  // Φ_u(ω → 0) = σ_u² · 2L_u / (π V) per rad/s (one-sided): estimated from the variance of
  // block means over blocks much longer than L/V.
  DrydenScales scales;
  scales.sigma_u = 1.0;
  scales.length_u = 20.0;
  const double airspeed = 10.0;  // L/V = 2 s
  const double dt = 0.05;
  const auto s = simulate(3, dt, airspeed, scales, 400000);
  const std::size_t block = 800;  // 40 s blocks
  std::vector<double> means;
  for (std::size_t start = 0; start + block <= s.u.size(); start += block) {
    double sum = 0;
    for (std::size_t i = start; i < start + block; ++i) sum += s.u[i];
    means.push_back(sum / static_cast<double>(block));
  }
  // For T ≫ τ, var(mean over T) ≈ 2 σ² τ / T (the integral time scale of exp(−t/τ) is τ).
  const double tau = scales.length_u / airspeed;
  const double expected = 2.0 * tau / (static_cast<double>(block) * dt);
  EXPECT_NEAR(variance(means), expected, 0.3 * expected);
}

TEST(Wind, MeanWindPointsWhereTheAirGoesAndTurbulenceScalesWithW20) {
  WindConfig config;
  config.mean_speed_mps = 5.0;
  config.toward_deg = 90.0;
  config.turbulence_scale = 0.0;
  Wind calm_gusts(config, 1);
  const Vec3 w = calm_gusts.step(0.0, 0.002, Vec3(0, 0, 30), Vec3::Zero());
  EXPECT_NEAR(w.x(), 0.0, 1e-12);
  EXPECT_NEAR(w.y(), 5.0, 1e-12);

  config.turbulence_scale = 1.0;
  Wind turbulent(config, 1);
  double sum_squared_vertical = 0.0;
  const int steps = 250000;
  for (int k = 0; k < steps; ++k) {
    const Vec3 v = turbulent.step(k * 0.004, 0.004, Vec3(0, 0, 30), Vec3::Zero());
    sum_squared_vertical += v.z() * v.z();
  }
  // σ_w = 0.1 · W20 (here W20 = the mean speed); 1,000 s ≈ 160 correlation times of w.
  EXPECT_NEAR(std::sqrt(sum_squared_vertical / steps), 0.5, 0.1);
}

TEST(Wind, ScheduledGustsHaveTheOneMinusCosineShape) {
  WindConfig config;
  config.turbulence_scale = 0.0;
  config.gusts.push_back({10.0, 2.0, 4.0, 0.0});
  Wind wind(config, 1);
  EXPECT_NEAR(wind.step(4.999, 0.001, Vec3(0, 0, 20), Vec3::Zero()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(wind.step(10.999, 0.001, Vec3(0, 0, 20), Vec3::Zero()).x(), 4.0, 1e-9);
  EXPECT_NEAR(wind.step(10.499, 0.001, Vec3(0, 0, 20), Vec3::Zero()).x(), 2.0, 1e-9);
  EXPECT_NEAR(wind.step(12.5, 0.001, Vec3(0, 0, 20), Vec3::Zero()).norm(), 0.0, 1e-12);
}

TEST(Wind, RandomGustsArriveAtTheConfiguredRateAndAreSeeded) {
  WindConfig config;
  config.turbulence_scale = 0.0;
  config.random_gusts_per_min = 6.0;
  config.random_gust_duration_s = 1.0;
  const auto gusty_seconds = [&](std::uint64_t seed) {
    Wind wind(config, seed);
    int gusty = 0;
    std::vector<double> trace;
    for (int k = 0; k < 60000; ++k) {  // 600 s at 100 Hz
      const double m = wind.step(k * 0.01, 0.01, Vec3(0, 0, 20), Vec3::Zero()).norm();
      if (m > 1e-9) ++gusty;
      if (k % 1000 == 0) trace.push_back(m);
    }
    return std::make_pair(gusty * 0.01, trace);
  };
  const auto [seconds_a, trace_a] = gusty_seconds(5);
  const auto [seconds_b, trace_b] = gusty_seconds(5);
  EXPECT_EQ(trace_a, trace_b);
  // 60 gusts of 1 s expected in 600 s (some overlap).
  EXPECT_GT(seconds_a, 35.0);
  EXPECT_LT(seconds_a, 85.0);
}

TEST(Wind, BadSettingsAreRejected) {
  WindConfig config;
  config.mean_speed_mps = -1.0;
  EXPECT_THROW(Wind(config, 1), InputError);
  config.mean_speed_mps = std::nan("");
  EXPECT_THROW(Wind(config, 1), InputError);
}

}  // namespace
}  // namespace bi::sim
