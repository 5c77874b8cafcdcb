#pragma once
// Wind at the vehicle: mean wind, Dryden turbulence (MIL-F-8785C, low altitude, h < 1,000 ft)
// and discrete (1 − cos) gusts. Seeded; the same seed and the same calls give the same wind.

#include <cstdint>
#include <random>
#include <vector>

#include "geometry/types.hpp"
#include "sim/config.hpp"
#include "sim/sample_noise.hpp"

namespace bi::sim {

// The MIL-F-8785C low-altitude scales at a height above ground (SI in and out).
struct DrydenScales {
  double sigma_u = 0.0;  // m/s, longitudinal (along the mean wind)
  double sigma_v = 0.0;  // m/s, lateral
  double sigma_w = 0.0;  // m/s, vertical
  double length_u = 0.0;  // m
  double length_v = 0.0;
  double length_w = 0.0;
};
DrydenScales drydenLowAltitude(double height_m, double w20_mps);

// The three Dryden filters, driven by white noise. u is the first-order form
// σ_u √(2L_u/πV) / (1 + (L_u/V)s); v and w are the second-order forms
// σ √(L/πV) (1 + √3 (L/V)s) / (1 + (L/V)s)², realised as √3·y₁ + (1−√3)·y₂ of two cascaded
// unit-variance first-order stages, scaled by 1/√2 to variance σ².
class DrydenTurbulence {
 public:
  explicit DrydenTurbulence(std::uint64_t seed);
  // Advances by dt at airspeed V through the frozen field; returns (u, v, w) in m/s.
  geometry::Vec3 step(double dt, double airspeed_mps, const DrydenScales& scales);
  geometry::Vec3 current() const { return current_; }

 private:
  SampleNoise noise_;  // five draws per physics step: the cheap generator
  double u_ = 0.0;
  double v1_ = 0.0;
  double v2_ = 0.0;
  double w1_ = 0.0;
  double w2_ = 0.0;
  geometry::Vec3 current_ = geometry::Vec3::Zero();
};

// The velocity of one discrete gust at time t (zero outside it): the MIL-F-8785C (1 − cos)
// shape, horizontal, towards gust.toward_deg. Wind adds its scheduled and random gusts this
// way; injected gusts (sim/faults.hpp) too.
geometry::Vec3 gustVelocity(const GustEvent& gust, double t);

class Wind {
 public:
  Wind(const WindConfig& config, std::uint64_t seed);  // validates (throws InputError)
  void setConfig(const WindConfig& config);  // e.g. from a CLI flag; keeps the turbulence state
  const WindConfig& config() const { return config_; }

  // Advances to time t + dt for a vehicle at `position` moving at `velocity` (world) and
  // returns the wind velocity there (world frame, m/s: where the air moves to).
  geometry::Vec3 step(double t, double dt, const geometry::Vec3& position,
                      const geometry::Vec3& velocity);
  geometry::Vec3 mean() const;
  geometry::Vec3 current() const { return current_; }

 private:
  geometry::Vec3 gustAt(double t) const;
  void scheduleRandomGusts(double until);

  WindConfig config_;
  DrydenTurbulence turbulence_;
  std::mt19937_64 gust_rng_;
  std::vector<GustEvent> random_gusts_;
  double random_scheduled_until_ = 0.0;
  geometry::Vec3 current_ = geometry::Vec3::Zero();
};

}  // namespace bi::sim
