// Accuracy on seeded synthetic scans of known geometry: σ = 1 cm range noise, 1 cm range
// quantisation, surfaces 2–10 m away, 360 to 1,000 rays a scan. Goals (issue 5): standoff
// ≤ 5 mm RMS, heading ≤ 0.1° RMS, girder top edge and column side edges ≤ 5 cm RMS. The
// single-scan suites check each fix alone (process()); the sequence suites fly past the faces
// and check the heading Perception::step publishes through its heading filter.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <utility>
#include <vector>

#include "perception/line_fit.hpp"
#include "perception/perception.hpp"
#include "referee.hpp"

namespace {

using bi::geometry::degToRad;
using bi::geometry::radToDeg;
using bi::perception::SurfaceKind;

using bi::test::Rms;

constexpr int kRays[] = {360, 720, 1000};

// The heading of a TLS fit on exactly the returns that lie on the column's face (known from
// the truth): the best a fit of that face can do with this noise.
double oracleHeading(const bi::test::RenderedCase& scans) {
  const auto& scan = scans.horizontal;
  const bi::geometry::Vec2 a = scans.target.a;
  const bi::geometry::Vec2 e = (scans.target.b - a).normalized();
  const bi::geometry::Vec2 n(-e.y(), e.x());
  const double length = (scans.target.b - a).norm();
  std::vector<bi::geometry::Vec2> points;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const float r = scan.ranges[i];
    if (!std::isfinite(r)) continue;
    const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const bi::geometry::Vec2 q = static_cast<double>(r) * bi::geometry::Vec2(std::cos(angle), std::sin(angle));
    const double along = e.dot(q - a);
    if (std::abs(n.dot(q - a)) < 0.05 && along > 0.0 && along < length) points.push_back(q);
  }
  std::vector<int> index(points.size());
  for (std::size_t k = 0; k < index.size(); ++k) index[k] = static_cast<int>(k);
  const auto fit = bi::perception::fitLineTls(points.data(), index.data(), static_cast<int>(index.size()), 0.0);
  return fit ? bi::geometry::wrapAngle(fit->line.theta) : std::nan("");
}

// The Cramér–Rao bound on the heading of the column's face from one scan: the Fisher
// information of (ρ, θ) of the face's line from the ranges r = ρ / cos(α − θ) of the rays α
// that meet it, each with the noise and the quantisation's variance (σ² + q²/12, treated as
// Gaussian). No unbiased estimator from that one scan has a smaller heading variance.
double headingBoundVariance(const bi::test::RenderedCase& scans) {
  const auto& scan = scans.horizontal;
  const bi::geometry::Vec2 e = (scans.target.b - scans.target.a).normalized();
  const bi::geometry::Vec2 normal(-e.y(), e.x());
  const double rho = std::abs(normal.dot(scans.target.a));
  const double theta = std::atan2(normal.y(), normal.x()) + (normal.dot(scans.target.a) < 0.0 ? M_PI : 0.0);
  const double variance = scans.spec.sigma_m * scans.spec.sigma_m +
                          scans.spec.quantum_m * scans.spec.quantum_m / 12.0;
  double jrr = 0.0, jrt = 0.0, jtt = 0.0;
  const std::vector<bi::test::Wall> target{scans.target};  // once, not per ray
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    if (!std::isfinite(bi::test::castRay(target, {std::cos(angle), std::sin(angle)}))) continue;
    const double c = std::cos(angle - theta);
    const double dr = 1.0 / c;                                  // ∂r/∂ρ
    const double dt = rho * std::sin(angle - theta) / (c * c);  // ∂r/∂θ
    jrr += dr * dr / variance;
    jrt += dr * dt / variance;
    jtt += dt * dt / variance;
  }
  const double det = jrr * jtt - jrt * jrt;
  return det > 0.0 ? jrr / det : std::nan("");
}

TEST(Accuracy, GivenSeededGirderScansWhenFixedThenWithinGoals) {
  std::mt19937_64 rng(20261212);
  bi::perception::Perception perception;
  Rms standoff_rms, heading_rms, top_rms, bottom_rms;
  int cases = 0;
  int valid = 0;
  for (int i = 0; i < 300; ++i) {
    const auto truth = bi::test::randomGirderTruth(rng, {2.0, 9.0, 10.0});
    bi::test::ScanSpec spec;
    spec.rays = kRays[i % 3];
    const auto scans = bi::test::renderGirderCase(truth, {}, spec, rng);
    const auto& fix = perception.process(scans.horizontal, scans.vertical, SurfaceKind::kGirder).fix;
    ++cases;
    if (!fix.valid) continue;
    ++valid;
    standoff_rms.add(fix.standoff_m - truth.standoff_m);
    if (fix.heading_valid) heading_rms.add(fix.heading_error_rad - truth.heading_rad);
    if (fix.top.valid) top_rms.add(fix.top.offset_m - truth.top_m);
    if (fix.bottom.valid) bottom_rms.add(fix.bottom.offset_m - truth.bottom_m);
  }
  std::printf("girder: %d/%d valid; standoff RMS %.2f mm (n=%d), heading RMS %.3f deg (n=%d), "
              "top edge RMS %.1f mm (n=%d), bottom edge RMS %.1f mm (n=%d)\n",
              valid, cases, 1e3 * standoff_rms.value(), standoff_rms.n,
              radToDeg(heading_rms.value()), heading_rms.n, 1e3 * top_rms.value(), top_rms.n,
              1e3 * bottom_rms.value(), bottom_rms.n);
  EXPECT_EQ(valid, cases);
  EXPECT_GE(heading_rms.n, cases * 99 / 100);
  EXPECT_GE(top_rms.n, cases * 95 / 100);
  EXPECT_LE(standoff_rms.value(), 0.005);
  EXPECT_LE(heading_rms.value(), degToRad(0.1));
  EXPECT_LE(top_rms.value(), 0.05);
  EXPECT_LE(bottom_rms.value(), 0.05);
}

TEST(Accuracy, GivenSeededColumnScansWhenFixedThenWithinGoals) {
  std::mt19937_64 rng(4242);
  bi::perception::Perception perception;
  Rms standoff_rms, heading_rms, edge_rms, centre_rms, oracle_rms;
  double bound_sum = 0.0;  // Cramér–Rao variances of the heading
  int bound_n = 0;
  int faces_seen = 0;      // frames where a side face of the column is in view too
  int cases = 0;
  int valid = 0;
  for (int i = 0; i < 300; ++i) {
    const auto truth = bi::test::randomColumnTruth(rng, {2.0, 8.5, 10.0}, 1.0);
    bi::test::ScanSpec spec;
    spec.rays = kRays[i % 3];
    const auto scans = bi::test::renderColumnCase(truth, {}, spec, rng);
    const auto& fix = perception.process(scans.horizontal, scans.vertical, SurfaceKind::kColumn).fix;
    ++cases;
    if (!fix.valid) continue;
    ++valid;
    standoff_rms.add(fix.standoff_m - truth.standoff_m);
    heading_rms.add(fix.heading_error_rad - truth.heading_rad);
    oracle_rms.add(oracleHeading(scans) - truth.heading_rad);
    bound_sum += headingBoundVariance(scans);
    ++bound_n;
    // A side face (at centre ± width/2, 1.5 m deep) faces the scanner only when the scanner
    // is beyond it along the face: |centre| > width / 2.
    faces_seen += std::abs(truth.centre_m) > 0.5 * truth.width_m ? 1 : 0;
    if (fix.left.valid) edge_rms.add(fix.left.offset_m - (truth.centre_m + 0.5 * truth.width_m));
    if (fix.right.valid) edge_rms.add(fix.right.offset_m - (truth.centre_m - 0.5 * truth.width_m));
    if (fix.centre.valid) centre_rms.add(fix.centre.offset_m - truth.centre_m);
  }
  std::printf("column: %d/%d valid; standoff RMS %.2f mm, heading RMS %.3f deg (a TLS fit on "
              "exactly the face's returns: %.3f deg), side edges RMS %.1f mm (n=%d), centre RMS "
              "%.1f mm (n=%d)\n",
              valid, cases, 1e3 * standoff_rms.value(), radToDeg(heading_rms.value()),
              radToDeg(oracle_rms.value()), 1e3 * edge_rms.value(), edge_rms.n,
              1e3 * centre_rms.value(), centre_rms.n);
  const double bound_rms = std::sqrt(bound_sum / bound_n);
  std::printf("column heading: Cramer-Rao bound %.3f deg RMS (one scan, sigma^2 + q^2/12); a "
              "side face in view in %d of %d frames\n",
              radToDeg(bound_rms), faces_seen, cases);
  // One scan cannot meet 0.1° here: a 2 m face carries 14–160 returns of σ = 1 cm, and the
  // heading is as good as a fit on exactly the face's returns, both at the Cramér–Rao bound of
  // one scan of the face (the single-scan fit is efficient). The goal is met by fusing scans
  // (GivenSeededFlightsPastAColumnFace... below).
  EXPECT_LE(heading_rms.value(), 1.05 * oracle_rms.value());
  EXPECT_LE(heading_rms.value(), 1.1 * bound_rms);
  EXPECT_GE(oracle_rms.value(), 0.85 * bound_rms);  // the bound is computed right
  EXPECT_EQ(valid, cases);
  EXPECT_GE(centre_rms.n, cases * 95 / 100);
  EXPECT_LE(standoff_rms.value(), 0.005);
  EXPECT_LE(edge_rms.value(), 0.05);
  EXPECT_LE(centre_rms.value(), 0.05);
}

// --- sequences: the heading filter -------------------------------------------------------

// A seeded flight past a face: the drone moves along it (1.5 m over the flight) and towards and
// away from it (±0.4 m), and turns slowly (±4°, a 12 s period, at most 2.1°/s) about a heading
// drawn within ±6°, so the true heading error stays within the single-scan suites' ±10°. Scans
// at `rate_hz`, rendered at the pose of their frame with the suites' noise and quantisation;
// yaw_integrated from the simulator's gyro model (GyroYaw).
struct Flight {
  double rate_hz = 10.0;
  int rays = 360;
  double duration_s = 15.0;
  double standoff_m = 4.0;
  double facing_rad = 0.0;  // the face's normal in the world
  double yaw0_rad = 0.0;
  double phase_rad = 0.0;
  double along0_m = -0.75;  // the column's centre from the foot of the perpendicular at t = 0

  double yaw(double t) const {
    return yaw0_rad + degToRad(4.0) * std::sin(2.0 * M_PI * t / 12.0 + phase_rad);
  }
  double standoff(double t) const { return standoff_m + 0.4 * std::sin(2.0 * M_PI * t / 20.0); }
  double along(double t) const { return along0_m + 1.5 * t / duration_s; }
};

Flight randomFlight(std::mt19937_64& rng, int i, double standoff_lo, double standoff_hi) {
  const double rates[] = {2.0, 5.0, 10.0};
  Flight f;
  f.rate_hz = rates[i % 3];
  f.rays = kRays[(i / 3) % 3];
  f.standoff_m = std::uniform_real_distribution<double>(standoff_lo + 0.4, standoff_hi - 0.4)(rng);
  f.facing_rad = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
  f.yaw0_rad = f.facing_rad - degToRad(std::uniform_real_distribution<double>(-6.0, 6.0)(rng));
  f.phase_rad = std::uniform_real_distribution<double>(0.0, 2.0 * M_PI)(rng);
  f.along0_m = std::uniform_real_distribution<double>(-1.0, -0.5)(rng);
  return f;
}

// The first scans of a flight are the filter's start: not counted.
constexpr int kSettleScans = 5;

struct FlightFigures {
  Rms scan;      // the single-scan heading (heading_error_scan_rad)
  Rms filtered;  // the published heading (heading_error_rad)
  std::array<Rms, 3> filtered_by_rate;  // 2, 5, 10 Hz
  int scans = 0;
  int valid = 0;
  int filtered_scans = 0;
  int restarts = 0;  // the filter started again after a flight's first scan
  // Valid fixes whose filtered heading is more than 0.5° further from the truth than the
  // scan's own: the filter made the fix worse in a way that matters.
  int worse = 0;
  double max_filtered_error = 0.0;
  double max_scan_error = 0.0;
};

int rateIndex(double rate_hz) { return rate_hz < 3.0 ? 0 : rate_hz < 7.0 ? 1 : 2; }

void printFigures(const char* name, const FlightFigures& f) {
  std::printf("%s flights: %d scans (%d valid, %d filtered, %d restarts); after %d scans of each "
              "flight: one scan %.3f deg RMS, filtered %.3f deg RMS (2 Hz %.3f, 5 Hz %.3f, "
              "10 Hz %.3f)\n",
              name, f.scans, f.valid, f.filtered_scans, f.restarts, kSettleScans,
              radToDeg(f.scan.value()), radToDeg(f.filtered.value()),
              radToDeg(f.filtered_by_rate[0].value()), radToDeg(f.filtered_by_rate[1].value()),
              radToDeg(f.filtered_by_rate[2].value()));
}

template <typename Render>
void fly(const Flight& flight, std::uint64_t seed, SurfaceKind kind, Render render,
         FlightFigures& out) {
  std::mt19937_64 rng(seed);
  bi::test::GyroYaw gyro(seed ^ 0x5eedULL);
  bi::perception::Perception perception;
  const int scans = static_cast<int>(flight.duration_s * flight.rate_hz);
  for (int k = 0; k < scans; ++k) {
    const double t = k / flight.rate_hz;
    const double yaw = flight.yaw(t);
    const double truth = bi::geometry::wrapAngle(flight.facing_rad - yaw);
    bi::msg::SensorFrame frame = render(flight, t, truth, rng);
    frame.stamp_s = frame.horizontal.stamp_s = frame.vertical.stamp_s = t;
    frame.horizontal_fresh = frame.vertical_fresh = true;
    frame.imu.yaw_integrated = gyro.at(t, yaw);
    const auto& r = perception.step(frame, kind);
    ++out.scans;
    if (k > 0 && r.heading_update == bi::perception::HeadingUpdate::kStarted) ++out.restarts;
    if (!r.fix.valid || !r.fix.heading_valid) continue;
    ++out.valid;
    out.filtered_scans += r.fix.heading_filtered ? 1 : 0;
    const double scan_error = std::abs(r.fix.heading_error_scan_rad - truth);
    const double filtered_error = std::abs(r.fix.heading_error_rad - truth);
    out.worse += filtered_error > scan_error + degToRad(0.5) ? 1 : 0;
    out.max_filtered_error = std::max(out.max_filtered_error, filtered_error);
    out.max_scan_error = std::max(out.max_scan_error, scan_error);
    if (k < kSettleScans) continue;
    out.scan.add(r.fix.heading_error_scan_rad - truth);
    out.filtered.add(r.fix.heading_error_rad - truth);
    out.filtered_by_rate[static_cast<std::size_t>(rateIndex(flight.rate_hz))].add(
        r.fix.heading_error_rad - truth);
  }
}

TEST(Accuracy, GivenSeededFlightsPastAColumnFaceWhenSteppedThenFilteredHeadingWithinGoal) {
  std::mt19937_64 rng(4243);
  FlightFigures figures;
  for (int i = 0; i < 18; ++i) {
    const Flight flight = randomFlight(rng, i, 2.0, 8.5);
    const double width = std::uniform_real_distribution<double>(1.7, 2.3)(rng);
    auto render = [width](const Flight& f, double t, double heading, std::mt19937_64& r) {
      bi::test::ColumnTruth truth;
      truth.standoff_m = f.standoff(t);
      truth.heading_rad = heading;
      truth.centre_m = f.along(t);
      truth.width_m = width;
      bi::test::ScanSpec spec;
      spec.rays = f.rays;
      const auto scans = bi::test::renderColumnCase(truth, {}, spec, r);
      bi::msg::SensorFrame frame;
      frame.horizontal = scans.horizontal;
      frame.vertical = scans.vertical;
      return frame;
    };
    fly(flight, rng(), SurfaceKind::kColumn, render, figures);
  }
  printFigures("column", figures);
  EXPECT_EQ(figures.valid, figures.scans);
  EXPECT_EQ(figures.filtered_scans, figures.valid);
  EXPECT_EQ(figures.restarts, 0);  // one face all along: nothing to reset on
  EXPECT_GT(figures.scan.value(), degToRad(0.14));  // one scan alone misses the goal...
  EXPECT_LE(figures.filtered.value(), degToRad(0.1));  // ...the filtered heading meets it
  for (const Rms& r : figures.filtered_by_rate) EXPECT_LE(r.value(), degToRad(0.1));
}

TEST(Accuracy, GivenSeededFlightsAlongAGirderWebWhenSteppedThenFilteredHeadingWithinGoal) {
  std::mt19937_64 rng(20261213);
  FlightFigures figures;
  for (int i = 0; i < 12; ++i) {
    const Flight flight = randomFlight(rng, i, 2.0, 9.0);
    const double top = std::uniform_real_distribution<double>(0.8, 2.5)(rng);
    const double bottom = top - std::uniform_real_distribution<double>(3.3, 4.7)(rng);
    auto render = [top, bottom](const Flight& f, double t, double heading, std::mt19937_64& r) {
      bi::test::GirderTruth truth;
      truth.standoff_m = f.standoff(t);
      truth.heading_rad = heading;
      truth.top_m = top;
      truth.bottom_m = bottom;
      bi::test::ScanSpec spec;
      spec.rays = f.rays;
      const auto scans = bi::test::renderGirderCase(truth, {}, spec, r);
      bi::msg::SensorFrame frame;
      frame.horizontal = scans.horizontal;
      frame.vertical = scans.vertical;
      return frame;
    };
    fly(flight, rng(), SurfaceKind::kGirder, render, figures);
  }
  printFigures("girder", figures);
  EXPECT_EQ(figures.valid, figures.scans);
  EXPECT_EQ(figures.filtered_scans, figures.valid);
  EXPECT_LE(figures.filtered.value(), degToRad(0.1));
  // The web's long line is nearly exact already: filtering must not make it worse.
  EXPECT_LE(figures.filtered.value(), 1.1 * figures.scan.value());
}

// Clutter, sparse scans and dropouts, drawn anew every scan (the robustness suites' generators:
// vegetation, ground, a second girder or a column behind, 50–1,000 rays, up to 30% dropouts):
// fixes come and go, the filter restarts on gaps. Wherever a fix is valid the filtered heading
// must not be more than 0.5° worse than the scan's own.
TEST(Accuracy, GivenClutteredFlightsWhenSteppedThenTheFilteredHeadingIsNeverWorseThanTheScan) {
  std::mt19937_64 rng(777);
  FlightFigures column, girder;
  for (int i = 0; i < 12; ++i) {
    const Flight flight = randomFlight(rng, i, 2.0, 8.5);
    const bi::test::Clutter clutter = bi::test::randomClutter(rng);
    const bool is_column = i % 2 == 0;
    int scan_index = 0;
    auto render = [&](const Flight& f, double t, double heading, std::mt19937_64& r) {
      const bi::test::ScanSpec spec = bi::test::randomSpec(r, scan_index++);
      bi::test::RenderedCase scans;
      if (is_column) {
        bi::test::ColumnTruth truth;
        truth.standoff_m = f.standoff(t);
        truth.heading_rad = heading;
        truth.centre_m = f.along(t);
        scans = bi::test::renderColumnCase(truth, clutter, spec, r);
      } else {
        bi::test::GirderTruth truth;
        truth.standoff_m = f.standoff(t);
        truth.heading_rad = heading;
        scans = bi::test::renderGirderCase(truth, clutter, spec, r);
      }
      bi::msg::SensorFrame frame;
      frame.horizontal = scans.horizontal;
      frame.vertical = scans.vertical;
      return frame;
    };
    fly(flight, rng(), is_column ? SurfaceKind::kColumn : SurfaceKind::kGirder, render,
        is_column ? column : girder);
  }
  for (const auto& [name, f] :
       {std::pair{"cluttered column", &column}, {"cluttered girder", &girder}}) {
    printFigures(name, *f);
    std::printf("%s: %d valid fixes filtered more than 0.5 deg worse than their scan; largest "
                "error filtered %.2f deg, one scan %.2f deg\n",
                name, f->worse, radToDeg(f->max_filtered_error), radToDeg(f->max_scan_error));
    EXPECT_EQ(f->worse, 0) << name;
    EXPECT_GT(f->valid, f->scans / 2) << name;  // the suite does exercise the filter
    EXPECT_LE(f->filtered.value(), f->scan.value()) << name;
  }
}

}  // namespace
