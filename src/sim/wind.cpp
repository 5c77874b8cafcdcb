#include "sim/wind.hpp"

#include <algorithm>
#include <cmath>

namespace bi::sim {
namespace {

constexpr double kFeetPerMetre = 1.0 / 0.3048;
// Below this the frozen-field model breaks down (a hovering drone in calm air); the
// turbulence then evolves as if the air passed at this speed.
constexpr double kMinAirspeed = 1.0;
// Random gusts are drawn this far ahead, so a gust can start between two steps.
constexpr double kGustHorizon = 60.0;

}  // namespace

DrydenScales drydenLowAltitude(double height_m, double w20_mps) {
  // MIL-F-8785C is written in feet; the spec covers 10–1,000 ft.
  const double h_ft = std::clamp(height_m * kFeetPerMetre, 10.0, 1000.0);
  const double ratio = 1.0 / std::pow(0.177 + 0.000823 * h_ft, 0.4);
  DrydenScales s;
  s.sigma_w = 0.1 * std::max(w20_mps, 0.0);
  s.sigma_u = s.sigma_w * ratio;
  s.sigma_v = s.sigma_u;
  const double length_uv_ft = h_ft / std::pow(0.177 + 0.000823 * h_ft, 1.2);
  s.length_u = length_uv_ft / kFeetPerMetre;
  s.length_v = s.length_u;
  s.length_w = h_ft / kFeetPerMetre;
  return s;
}

DrydenTurbulence::DrydenTurbulence(std::uint64_t seed) : noise_(seed) {}

geometry::Vec3 DrydenTurbulence::step(double dt, double airspeed_mps, const DrydenScales& s) {
  const double speed = std::max(airspeed_mps, kMinAirspeed);
  // One unit-variance first-order Gauss–Markov stage, discretised exactly.
  const auto markov = [&](double& state, double length) {
    const double a = std::exp(-dt * speed / length);
    state = a * state + std::sqrt(1.0 - a * a) * noise_.gaussian();
    return a;
  };
  // The second stage is driven by the first (zero-order hold on its input).
  const auto cascade = [&](double& first, double& second, double length) {
    const double previous = first;
    const double a = markov(first, length);
    second = a * second + (1.0 - a) * previous;
  };
  markov(u_, std::max(s.length_u, 1.0));
  cascade(v1_, v2_, std::max(s.length_v, 1.0));
  cascade(w1_, w2_, std::max(s.length_w, 1.0));
  const double root3 = std::sqrt(3.0);
  const double norm = 1.0 / std::sqrt(2.0);
  current_ = geometry::Vec3(s.sigma_u * u_, s.sigma_v * norm * (root3 * v1_ + (1.0 - root3) * v2_),
                            s.sigma_w * norm * (root3 * w1_ + (1.0 - root3) * w2_));
  return current_;
}

Wind::Wind(const WindConfig& config, std::uint64_t seed)
    : config_(config), turbulence_(seed), gust_rng_(seed ^ 0x9e3779b97f4a7c15ULL) {
  validate(config_);
}

void Wind::setConfig(const WindConfig& config) {
  validate(config);
  config_ = config;
  random_gusts_.clear();
  random_scheduled_until_ = 0.0;
}

geometry::Vec3 Wind::mean() const {
  const double heading = geometry::degToRad(config_.toward_deg);
  return config_.mean_speed_mps * geometry::Vec3(std::cos(heading), std::sin(heading), 0.0);
}

void Wind::scheduleRandomGusts(double until) {
  if (config_.random_gusts_per_min <= 0.0) return;
  std::exponential_distribution<double> gap(config_.random_gusts_per_min / 60.0);
  std::uniform_real_distribution<double> heading(-180.0, 180.0);
  while (random_scheduled_until_ < until) {
    random_scheduled_until_ += gap(gust_rng_);
    GustEvent gust;
    gust.start_s = random_scheduled_until_;
    gust.duration_s = config_.random_gust_duration_s;
    gust.peak_mps = config_.random_gust_peak_mps;
    gust.toward_deg = heading(gust_rng_);
    random_gusts_.push_back(gust);
  }
  // Forget gusts long past so the list stays short on long runs.
  const double forget_before = until - 2.0 * kGustHorizon;
  std::erase_if(random_gusts_, [&](const GustEvent& g) {
    return g.start_s + g.duration_s < forget_before;
  });
}

geometry::Vec3 gustVelocity(const GustEvent& g, double t) {
  if (t < g.start_s || t > g.start_s + g.duration_s) return geometry::Vec3::Zero();
  // The MIL-F-8785C discrete gust shape.
  const double magnitude =
      0.5 * g.peak_mps * (1.0 - std::cos(2.0 * geometry::kPi * (t - g.start_s) / g.duration_s));
  const double heading = geometry::degToRad(g.toward_deg);
  return magnitude * geometry::Vec3(std::cos(heading), std::sin(heading), 0.0);
}

geometry::Vec3 Wind::gustAt(double t) const {
  geometry::Vec3 sum = geometry::Vec3::Zero();
  const auto add = [&](const GustEvent& g) {
    if (t < g.start_s || t > g.start_s + g.duration_s) return;
    sum += gustVelocity(g, t);
  };
  for (const auto& g : config_.gusts) add(g);
  for (const auto& g : random_gusts_) add(g);
  return sum;
}

geometry::Vec3 Wind::step(double t, double dt, const geometry::Vec3& position,
                          const geometry::Vec3& velocity) {
  const double t_next = t + dt;
  if (t_next + kGustHorizon > random_scheduled_until_) scheduleRandomGusts(t_next + 2 * kGustHorizon);
  const geometry::Vec3 mean_wind = mean();
  geometry::Vec3 turbulence_world = geometry::Vec3::Zero();
  if (config_.turbulence_scale > 0.0) {
    const double w20 = config_.w20_mps >= 0.0 ? config_.w20_mps : config_.mean_speed_mps;
    DrydenScales scales =
        drydenLowAltitude(position.z() - config_.ground_elevation_m, w20);
    scales.sigma_u *= config_.turbulence_scale;
    scales.sigma_v *= config_.turbulence_scale;
    scales.sigma_w *= config_.turbulence_scale;
    const geometry::Vec3 relative = mean_wind - velocity;
    const double airspeed = std::isfinite(relative.norm()) ? relative.norm() : kMinAirspeed;
    const geometry::Vec3 uvw = turbulence_.step(dt, airspeed, scales);
    // u along the mean wind (or world x in calm air), v to its left, w up.
    const double heading = config_.mean_speed_mps > 0.0 ? geometry::degToRad(config_.toward_deg) : 0.0;
    const double c = std::cos(heading);
    const double s = std::sin(heading);
    turbulence_world = geometry::Vec3(c * uvw.x() - s * uvw.y(), s * uvw.x() + c * uvw.y(), uvw.z());
  }
  current_ = mean_wind + turbulence_world + gustAt(t_next);
  return current_;
}

}  // namespace bi::sim
