// The temporal heading filter: on its own with drawn measurements (converges, follows a real
// turn, gates an outlier, resets on a different surface) and inside Perception::step on
// rendered column scans (resets on a kind change, a gap, a NaN yaw, resetCues; unaffected by
// the gyro's drift; single-shot entry points unfiltered).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "core/input_error.hpp"
#include "perception/heading_filter.hpp"
#include "perception/perception.hpp"
#include "referee.hpp"

namespace {

using bi::geometry::degToRad;
using bi::geometry::radToDeg;
using bi::geometry::wrapAngle;
using bi::perception::HeadingFilter;
using bi::perception::HeadingFilterConfig;
using bi::perception::HeadingMeasurement;
using bi::perception::HeadingUpdate;
using bi::perception::Perception;
using bi::perception::SurfaceKind;
using bi::test::Rms;

// A column face's heading as one scan measures it: σ = 0.18° (the suite's Cramér–Rao bound).
const double kScanSigma = degToRad(0.18);

HeadingMeasurement measurement(double t, double yaw, double error, double sigma = kScanSigma) {
  HeadingMeasurement m;
  m.stamp_s = t;
  m.yaw_rad = yaw;
  m.heading_error_rad = error;
  m.variance_rad2 = sigma * sigma;
  m.standoff_m = 4.0;
  m.start_offset_m = -1.0;
  m.end_offset_m = 1.0;
  return m;
}

// The published heading error; NaN (a failing comparison) without an estimate.
double err(const HeadingFilter& filter, double yaw) {
  return filter.headingError(yaw).value_or(std::nan(""));
}

TEST(HeadingFilter, GivenScansOfAFixedBearingWhenFusedThenConvergesFarBelowOneScansError) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, kScanSigma);
  HeadingFilter filter;
  const double facing = degToRad(37.0);
  Rms raw, filtered;
  for (int k = 0; k < 100; ++k) {
    const double t = 0.1 * k;
    const double yaw = degToRad(30.0) + degToRad(5.0) * std::sin(0.3 * t);  // slow turns
    const double truth = wrapAngle(facing - yaw);
    const double scan = truth + noise(rng);
    const HeadingUpdate u = filter.update(measurement(t, yaw, scan));
    EXPECT_EQ(u, k == 0 ? HeadingUpdate::kStarted : HeadingUpdate::kFused) << k;
    if (k < 10) continue;
    raw.add(scan - truth);
    filtered.add(err(filter, yaw) - truth);
  }
  std::printf("fixed bearing, 10 Hz: one scan %.3f deg RMS, filtered %.3f deg RMS, "
              "sigma %.3f deg\n",
              radToDeg(raw.value()), radToDeg(filtered.value()), radToDeg(filter.sigma()));
  EXPECT_GT(raw.value(), degToRad(0.12));
  EXPECT_LT(filtered.value(), degToRad(0.06));
  EXPECT_LT(filter.sigma(), degToRad(0.05));
  EXPECT_EQ(filter.fusedScans(), 100);
}

TEST(HeadingFilter, GivenAGyroYawDriftingWhenTheSameFaceIsScannedThenTheDriftCancels) {
  // yaw_integrated = true yaw + an arbitrary origin + bias × t (+ the angle random walk): the
  // scan's bearing and the yaw it is published at carry the same drift. Only the filter's lag
  // behind the drift is left (≈ bias × 3 s at 10 Hz on a column face).
  for (const double bias_deg_h : {10.0, -10.0, 36.0}) {
    std::mt19937_64 rng(14);
    std::normal_distribution<double> noise(0.0, kScanSigma);
    std::normal_distribution<double> unit(0.0, 1.0);
    HeadingFilter filter;
    const double facing = -2.5;
    const double origin = 1.9;
    double walk = 0.0;
    Rms filtered;
    double mean = 0.0;
    for (int k = 0; k < 1200; ++k) {  // 2 minutes at 10 Hz
      const double t = 0.1 * k;
      walk += degToRad(0.01) * std::sqrt(0.1) * unit(rng);
      const double yaw = facing + degToRad(6.0) * std::sin(0.2 * t);
      const double integrated = wrapAngle(yaw + origin + degToRad(bias_deg_h / 3600.0) * t + walk);
      const double truth = wrapAngle(facing - yaw);
      const HeadingUpdate u = filter.update(measurement(t, integrated, truth + noise(rng)));
      ASSERT_EQ(u, k == 0 ? HeadingUpdate::kStarted : HeadingUpdate::kFused) << k;
      if (k < 20) continue;
      const double e = err(filter, integrated) - truth;
      filtered.add(e);
      mean += e / 1180.0;
    }
    std::printf("gyro drift %+.0f deg/h: filtered %.3f deg RMS, mean %+.4f deg\n", bias_deg_h,
                radToDeg(filtered.value()), radToDeg(mean));
    EXPECT_LT(filtered.value(), degToRad(0.06)) << bias_deg_h;
    EXPECT_LT(std::abs(mean), degToRad(std::abs(bias_deg_h) / 3600.0 * 3.0 + 0.01)) << bias_deg_h;
  }
}

TEST(HeadingFilter, GivenARealTurnOfTheSurfaceWhenScannedThenFollowedWithinTwoScans) {
  for (const double step_deg : {1.5, 3.0, -8.0, 45.0}) {
    std::mt19937_64 rng(12);
    std::normal_distribution<double> noise(0.0, kScanSigma);
    HeadingFilter filter;
    const double yaw = 0.4;
    double truth = 0.02;
    for (int k = 0; k < 40; ++k) filter.update(measurement(0.1 * k, yaw, truth + noise(rng)));
    truth += degToRad(step_deg);
    const HeadingUpdate first = filter.update(measurement(4.0, yaw, truth + noise(rng)));
    const HeadingUpdate second = filter.update(measurement(4.1, yaw, truth + noise(rng)));
    EXPECT_EQ(first, HeadingUpdate::kGated) << step_deg;
    EXPECT_EQ(second, HeadingUpdate::kFollowed) << step_deg;
    // Two scans in: the new surface, as well as two scans can say.
    EXPECT_NEAR(err(filter, yaw), truth, 4.0 * kScanSigma) << step_deg;
    for (int k = 0; k < 30; ++k) filter.update(measurement(4.2 + 0.1 * k, yaw, truth + noise(rng)));
    EXPECT_NEAR(err(filter, yaw), truth, degToRad(0.1)) << step_deg;
  }
}

TEST(HeadingFilter, GivenOneOutlierScanWhenGatedThenEstimateUntouchedAndNextScanFused) {
  std::mt19937_64 rng(13);
  std::normal_distribution<double> noise(0.0, kScanSigma);
  HeadingFilter filter;
  for (int k = 0; k < 40; ++k) filter.update(measurement(0.1 * k, 0.0, noise(rng)));
  const double before = filter.bearing();
  const int fused = filter.fusedScans();
  EXPECT_EQ(filter.update(measurement(4.0, 0.0, degToRad(2.5))), HeadingUpdate::kGated);
  EXPECT_DOUBLE_EQ(filter.bearing(), before);
  EXPECT_EQ(filter.fusedScans(), fused);
  EXPECT_EQ(filter.update(measurement(4.1, 0.0, noise(rng))), HeadingUpdate::kFused);
  EXPECT_NEAR(err(filter, 0.0), 0.0, degToRad(0.1));
  // Scans that disagree with the estimate and with one another: after max_rejections the
  // filter starts again rather than hold an estimate nothing confirms.
  EXPECT_EQ(filter.update(measurement(4.2, 0.0, degToRad(3.0))), HeadingUpdate::kGated);
  EXPECT_EQ(filter.update(measurement(4.3, 0.0, degToRad(-3.0))), HeadingUpdate::kGated);
  EXPECT_EQ(filter.update(measurement(4.4, 0.0, degToRad(6.0))), HeadingUpdate::kStarted);
  EXPECT_NEAR(err(filter, 0.0), degToRad(6.0), 1e-12);
}

TEST(HeadingFilter, GivenADifferentSurfaceOrAGapWhenScannedThenStartsAgain) {
  HeadingFilter filter;
  auto warm = [&] {
    filter.reset();
    for (int k = 0; k < 10; ++k) filter.update(measurement(0.1 * k, 0.0, 0.0));
    EXPECT_EQ(filter.fusedScans(), 10);
  };
  warm();
  HeadingMeasurement far = measurement(1.0, 0.0, degToRad(0.05));
  far.standoff_m = 4.6;  // 0.6 m behind in 0.1 s: another surface
  EXPECT_EQ(filter.update(far), HeadingUpdate::kStarted);
  warm();
  HeadingMeasurement aside = measurement(1.0, 0.0, degToRad(0.05));
  aside.start_offset_m = 2.0;  // the last face ended at +1 m
  aside.end_offset_m = 4.0;
  EXPECT_EQ(filter.update(aside), HeadingUpdate::kStarted);
  warm();
  // A slow approach is the same surface (1 m/s allowed, 0.1 m per scan here).
  HeadingMeasurement nearer = measurement(1.0, 0.0, degToRad(0.05));
  nearer.standoff_m = 3.9;
  EXPECT_EQ(filter.update(nearer), HeadingUpdate::kFused);
  warm();
  EXPECT_EQ(filter.update(measurement(0.9 + 1.3, 0.0, 0.0)), HeadingUpdate::kStarted);  // gap
  warm();
  EXPECT_EQ(filter.update(measurement(0.5, 0.0, 0.0)), HeadingUpdate::kStarted);  // clock back
  warm();
  EXPECT_EQ(filter.update(measurement(1.0, std::nan(""), 0.0)), HeadingUpdate::kRejected);
  EXPECT_FALSE(filter.hasEstimate());  // no gyro, no filter
  EXPECT_FALSE(filter.headingError(0.0).has_value());
  warm();
  EXPECT_EQ(filter.update(measurement(1.0, 0.0, 0.0, std::nan(""))), HeadingUpdate::kRejected);
  EXPECT_TRUE(filter.hasEstimate());  // a scan that cannot say is skipped, not a reset
  EXPECT_FALSE(filter.headingError(std::nan("")).has_value());
}

TEST(HeadingFilter, GivenUnusableSettingsWhenPerceptionBuiltThenInputError) {
  HeadingFilterConfig c;
  EXPECT_TRUE(bi::perception::checkHeadingFilterConfig(c).empty());
  c.gate_sigmas = std::nan("");
  EXPECT_THROW(Perception(bi::perception::defaultPerceptionConfig(), c), bi::InputError);
  c = {};
  c.max_rejections = 1;
  EXPECT_NE(bi::perception::checkHeadingFilterConfig(c).find("max_rejections"), std::string::npos);
  c = {};
  c.max_gap_s = -1.0;
  EXPECT_FALSE(bi::perception::checkHeadingFilterConfig(c).empty());
}

double at(const bi::perception::YawHistory& history, double t) {
  return history.at(t).value_or(std::nan(""));
}

TEST(YawHistory, GivenFramesWhenAskedBetweenThemThenInterpolatedAcrossTheWrap) {
  bi::perception::YawHistory history;
  EXPECT_FALSE(history.at(0.0).has_value());
  history.add(0.0, 3.1);
  history.add(0.1, -3.1);  // +0.083 rad across ±π
  EXPECT_NEAR(at(history, 0.05), wrapAngle(3.1 + 0.5 * (2.0 * M_PI - 6.2)), 1e-12);
  EXPECT_FALSE(history.at(0.2).has_value());
  EXPECT_FALSE(history.at(-0.1).has_value());
  for (int k = 2; k < 1000; ++k) history.add(0.1 * k, 0.001 * k);
  EXPECT_NEAR(at(history, 99.85), 0.9985, 1e-9);
  EXPECT_FALSE(history.at(1.0).has_value());  // older than the ring holds
  history.add(0.1 * 999, 0.5);  // the same frame again: its latest yaw
  EXPECT_NEAR(at(history, 99.85), 0.5 * (0.998 + 0.5), 1e-9);
  history.add(5.0, 0.0);  // the clock went back: start again
  EXPECT_FALSE(history.at(99.85).has_value());
  EXPECT_NEAR(at(history, 5.0), 0.0, 1e-12);
}

// --- inside Perception::step, on rendered column scans -------------------------------------

struct Drone {
  double facing = degToRad(20.0);  // the column face's normal in the world
  double drift = degToRad(1.5);    // yaw_integrated − true yaw
};

bi::msg::SensorFrame columnFrame(std::mt19937_64& rng, double t, double yaw, const Drone& d,
                                 double standoff = 4.0, double centre = 0.2) {
  bi::test::ColumnTruth truth;
  truth.standoff_m = standoff;
  truth.heading_rad = wrapAngle(d.facing - yaw);
  truth.centre_m = centre;
  bi::test::ScanSpec spec;
  spec.rays = 360;
  const auto scans = bi::test::renderColumnCase(truth, {}, spec, rng);
  bi::msg::SensorFrame frame;
  frame.stamp_s = t;
  frame.horizontal = scans.horizontal;
  frame.vertical = scans.vertical;
  frame.horizontal.stamp_s = frame.vertical.stamp_s = t;
  frame.horizontal_fresh = frame.vertical_fresh = true;
  frame.imu.yaw_integrated = wrapAngle(yaw + d.drift);
  return frame;
}

// `scans` column scans at 10 Hz from t = 0, the drone yawed 0.3 rad.
void warm(Perception& perception, std::mt19937_64& rng, const Drone& d, int scans) {
  for (int k = 0; k < scans; ++k) {
    perception.step(columnFrame(rng, 0.1 * k, 0.3, d), SurfaceKind::kColumn);
  }
}

TEST(HeadingFilterStep, GivenColumnScansWhenSteppedThenFilteredAndTheScanValueKept) {
  std::mt19937_64 rng(21);
  Perception perception;
  Drone d;
  Rms raw, filtered;
  for (int k = 0; k < 60; ++k) {
    const double t = 0.1 * k;
    const double yaw = degToRad(18.0) + degToRad(3.0) * std::sin(0.5 * t);
    const auto& r = perception.step(columnFrame(rng, t, yaw, d), SurfaceKind::kColumn);
    ASSERT_TRUE(r.fix.valid) << k;
    EXPECT_TRUE(r.fix.heading_filtered);
    EXPECT_EQ(r.heading_update, k == 0 ? HeadingUpdate::kStarted : HeadingUpdate::kFused) << k;
    EXPECT_GT(r.fix.heading_sigma_rad, 0.0);
    if (k == 0) {
      EXPECT_DOUBLE_EQ(r.fix.heading_error_rad, r.fix.heading_error_scan_rad);
    }
    if (k < 10) continue;
    const double truth = wrapAngle(d.facing - yaw);
    raw.add(r.fix.heading_error_scan_rad - truth);
    filtered.add(r.fix.heading_error_rad - truth);
  }
  std::printf("column, 360 rays, 10 Hz: one scan %.3f deg RMS, filtered %.3f deg RMS\n",
              radToDeg(raw.value()), radToDeg(filtered.value()));
  EXPECT_LT(filtered.value(), 0.6 * raw.value());
  EXPECT_LT(filtered.value(), degToRad(0.1));
  EXPECT_EQ(perception.headingFilter().fusedScans(), 60);
}

// A scan the gate holds back may be an outlier or the face really turned; until the next scan
// says which, the fix carries no heading rather than the stale estimate (a wrong heading is
// worse than none). Here the face did turn, by 5°, with the gyro still: the scan after it
// follows the turn.
TEST(HeadingFilterStep, GivenAScanHeldBackAtTheGateWhenSteppedThenNoHeadingUntilTheNextScan) {
  std::mt19937_64 rng(23);
  Perception perception;
  Drone d;
  warm(perception, rng, d, 20);
  d.facing += degToRad(5.0);
  const auto& held = perception.step(columnFrame(rng, 2.0, 0.3, d), SurfaceKind::kColumn);
  EXPECT_EQ(held.heading_update, HeadingUpdate::kGated);
  EXPECT_TRUE(held.fix.valid);           // the standoff and edges still stand
  EXPECT_FALSE(held.fix.heading_valid);  // the heading does not
  const auto& next = perception.step(columnFrame(rng, 2.1, 0.3, d), SurfaceKind::kColumn);
  EXPECT_EQ(next.heading_update, HeadingUpdate::kFollowed);
  ASSERT_TRUE(next.fix.heading_valid);
  EXPECT_NEAR(next.fix.heading_error_rad, wrapAngle(d.facing - 0.3), degToRad(0.5));
}

TEST(HeadingFilterStep, GivenAKindChangeResetCuesOrSingleShotWhenSteppedThenStartsAgain) {
  std::mt19937_64 rng(22);
  Perception perception;
  const Drone d;
  warm(perception, rng, d, 5);
  EXPECT_EQ(perception.headingFilter().fusedScans(), 5);

  // The girder's routine on the same scans: another surface kind, another filter.
  auto frame = columnFrame(rng, 0.5, 0.3, d);
  perception.step(frame, SurfaceKind::kGirder);
  EXPECT_LE(perception.headingFilter().fusedScans(), 1);
  frame = columnFrame(rng, 0.6, 0.3, d);
  const auto& back = perception.step(frame, SurfaceKind::kColumn);
  EXPECT_EQ(back.heading_update, HeadingUpdate::kStarted);
  EXPECT_DOUBLE_EQ(back.fix.heading_error_rad, back.fix.heading_error_scan_rad);

  perception.step(columnFrame(rng, 0.7, 0.3, d), SurfaceKind::kColumn);
  EXPECT_EQ(perception.headingFilter().fusedScans(), 2);
  perception.resetCues();  // the supervisor's routine switch
  EXPECT_FALSE(perception.headingFilter().hasEstimate());

  perception.step(columnFrame(rng, 0.8, 0.3, d), SurfaceKind::kColumn);
  const auto scans = columnFrame(rng, 0.9, 0.3, d);
  const auto& single = perception.process(scans.horizontal, scans.vertical, SurfaceKind::kColumn);
  EXPECT_FALSE(single.fix.heading_filtered);
  EXPECT_DOUBLE_EQ(single.fix.heading_error_rad, single.fix.heading_error_scan_rad);
  EXPECT_FALSE(perception.headingFilter().hasEstimate());
}

TEST(HeadingFilterStep, GivenNoGyroYawWhenSteppedThenTheScansOwnHeading) {
  std::mt19937_64 rng(23);
  Perception perception;
  const Drone d;
  warm(perception, rng, d, 5);
  auto frame = columnFrame(rng, 0.5, 0.3, d);
  frame.imu.yaw_integrated = std::nan("");
  const auto& r = perception.step(frame, SurfaceKind::kColumn);
  ASSERT_TRUE(r.fix.valid);
  EXPECT_FALSE(r.fix.heading_filtered);
  EXPECT_DOUBLE_EQ(r.fix.heading_error_rad, r.fix.heading_error_scan_rad);
  EXPECT_FALSE(perception.headingFilter().hasEstimate());
  // The soffit's tilt is not a yaw: never filtered.
  frame.imu.yaw_integrated = 0.3;
  EXPECT_FALSE(perception.step(frame, SurfaceKind::kBottom).fix.heading_filtered);
}

TEST(HeadingFilterStep, GivenTheFaceLostBrieflyOrLongWhenSeenAgainThenKeptOrStartedAgain) {
  std::mt19937_64 rng(24);
  Perception perception;
  const Drone d;
  warm(perception, rng, d, 5);
  auto lost = [&](double t) {
    auto frame = columnFrame(rng, t, 0.3, d);
    for (float& r : frame.horizontal.ranges) r = std::numeric_limits<float>::infinity();
    const auto& r = perception.step(frame, SurfaceKind::kColumn);
    EXPECT_FALSE(r.fix.valid);
    EXPECT_FALSE(r.fix.heading_filtered);
  };
  lost(0.5);
  lost(0.6);  // 0.3 s without the face: still the same one
  EXPECT_EQ(perception.step(columnFrame(rng, 0.7, 0.3, d), SurfaceKind::kColumn).heading_update,
            HeadingUpdate::kFused);
  for (int k = 8; k <= 21; ++k) lost(0.1 * k);  // 1.4 s: it may have changed
  EXPECT_FALSE(perception.headingFilter().hasEstimate());
  EXPECT_EQ(perception.step(columnFrame(rng, 2.2, 0.3, d), SurfaceKind::kColumn).heading_update,
            HeadingUpdate::kStarted);
}

TEST(HeadingFilterStep, GivenAStaleScanWhenTheDroneYawedThenTheFilteredHeadingFollowsTheGyro) {
  std::mt19937_64 rng(25);
  Perception perception;
  const Drone d;
  warm(perception, rng, d, 10);
  auto frame = columnFrame(rng, 1.0, 0.3, d);
  const double before = perception.step(frame, SurfaceKind::kColumn).fix.heading_error_rad;
  const double scan_before = perception.result().fix.heading_error_scan_rad;
  // No new scan, the drone turned 0.5°: the scan's value is stale, the filtered one is not.
  frame.stamp_s = 1.05;
  frame.horizontal_fresh = frame.vertical_fresh = false;
  frame.imu.yaw_integrated += degToRad(0.5);
  const auto& r = perception.step(frame, SurfaceKind::kColumn);
  EXPECT_EQ(r.heading_update, HeadingUpdate::kNone);
  EXPECT_NEAR(r.fix.heading_error_rad, before - degToRad(0.5), 1e-9);
  EXPECT_DOUBLE_EQ(r.fix.heading_error_scan_rad, scan_before);
}

TEST(HeadingFilterStep, GivenAScannerSweepingWhileTheDroneYawsWhenFusedThenTheSweepsYawIsUsed) {
  // A 2 Hz spinning scan stamped at its first sample, delivered 0.5 s later: the face in front
  // (bearing 0, half a turn after angle_min = −π) was swept 0.25 s after the stamp.
  std::mt19937_64 rng(26);
  Perception perception;
  Drone d;
  d.facing = degToRad(10.0);
  d.drift = 0.0;
  const double rate = degToRad(2.0);  // the drone yaws at 2°/s all along: +10° to −10° heading
  Rms error;
  for (int k = 0; k < 20; ++k) {
    const double t_scan = 0.5 * k;
    const double swept = t_scan + 0.25;
    // The scan sees the face at the yaw of the sweep.
    auto frame = columnFrame(rng, t_scan + 0.5, rate * swept, d);
    frame.horizontal.stamp_s = t_scan;
    frame.horizontal.time_increment = 0.5 / static_cast<double>(frame.horizontal.ranges.size());
    // Frames at 20 Hz in between feed the yaw history.
    for (int j = 1; j < 10; ++j) {
      bi::msg::SensorFrame between = frame;
      between.stamp_s = t_scan + 0.05 * j;
      between.horizontal_fresh = between.vertical_fresh = false;
      between.imu.yaw_integrated = rate * between.stamp_s;
      perception.step(between, SurfaceKind::kColumn);
    }
    frame.imu.yaw_integrated = rate * frame.stamp_s;
    const auto& r = perception.step(frame, SurfaceKind::kColumn);
    ASSERT_TRUE(r.fix.valid);
    if (k < 5) continue;
    error.add(r.fix.heading_error_rad - wrapAngle(d.facing - rate * frame.stamp_s));
  }
  // Without the sweep's yaw the bearing would be off by 2°/s × 0.25 s = 0.5°.
  EXPECT_LT(error.value(), degToRad(0.15));
}

// A spinning scan of the column taken ray by ray while the drone yaws: ray i sees the face at
// the heading the drone had at stamp + i × time_increment.
bi::msg::LaserScan sweepingColumnScan(std::mt19937_64& rng, double stamp, double period,
                                      const std::function<double(double)>& heading) {
  bi::test::ScanSpec spec;
  spec.rays = 360;
  bi::msg::LaserScan scan = bi::test::renderScan({}, spec, rng);
  scan.stamp_s = stamp;
  scan.time_increment = period / spec.rays;
  std::normal_distribution<double> noise(0.0, spec.sigma_m);
  for (int i = 0; i < spec.rays; ++i) {
    const double t = stamp + i * scan.time_increment;
    bi::test::ColumnTruth truth;
    truth.standoff_m = 4.0;
    truth.heading_rad = heading(t);
    const auto scene = bi::test::makeColumnScene(truth, {}, rng);
    const double angle = scan.angle_min + i * scan.angle_increment;
    double r = bi::test::castRay(scene.horizontal, {std::cos(angle), std::sin(angle)});
    if (!std::isfinite(r)) continue;
    r = std::round((r + noise(rng)) / spec.quantum_m) * spec.quantum_m;
    scan.ranges[static_cast<std::size_t>(i)] = static_cast<float>(r);
  }
  return scan;
}

TEST(HeadingFilterStep, GivenADeskewedScanWhenFusedThenTheYawOfItsBodyFrameIsUsed) {
  // With the autopilot's attitude stream, step() turns a spinning scan to the body of the
  // stream's newest sample (deskew.hpp): that instant's yaw, not the sweep's, is the one.
  std::mt19937_64 rng(27);
  Perception perception;
  const double facing = degToRad(15.0);  // the heading runs from +9° to −11°
  const double rate = degToRad(2.0);
  const double origin = 0.7;  // yaw_integrated and the attitude stream have their own origins
  auto heading = [&](double t) { return wrapAngle(facing - rate * t); };
  bi::msg::AttitudeHistory stream;
  auto streamUntil = [&](double t) {
    stream.count = 0;
    for (int j = 0; j < bi::msg::AttitudeHistory::kCapacity; ++j) {
      const double ts = t - 0.02 * (bi::msg::AttitudeHistory::kCapacity - 1 - j);
      stream.samples[static_cast<std::size_t>(j)] = {ts, 0.0, 0.0, wrapAngle(-1.2 + rate * ts)};
      ++stream.count;
    }
  };
  Rms error;
  int deskewed = 0;
  for (int k = 0; k < 20; ++k) {
    const double t_scan = 3.0 + 0.5 * k;  // the stream reaches 2.5 s back
    const double delivered = t_scan + 0.52;
    for (int j = 1; j < 10; ++j) {  // frames between scans feed the yaw history
      bi::msg::SensorFrame between;
      between.stamp_s = t_scan + 0.05 * j;
      between.imu.yaw_integrated = wrapAngle(origin + rate * between.stamp_s);
      if (k > 0) perception.step(between, SurfaceKind::kColumn);
    }
    bi::msg::SensorFrame frame;
    frame.stamp_s = delivered;
    frame.horizontal = sweepingColumnScan(rng, t_scan, 0.5, heading);
    frame.vertical = columnFrame(rng, delivered, rate * delivered, Drone{facing, 0.0}).vertical;
    frame.horizontal_fresh = frame.vertical_fresh = true;
    frame.imu.yaw_integrated = wrapAngle(origin + rate * delivered);
    streamUntil(delivered - 0.01);
    frame.attitude = stream;
    const auto& r = perception.step(frame, SurfaceKind::kColumn);
    ASSERT_TRUE(r.fix.valid) << k;
    // The deskewed scan's own heading is that of the stream's newest sample.
    if (std::abs(r.fix.heading_error_scan_rad - heading(delivered - 0.01)) < degToRad(0.5)) {
      ++deskewed;
    }
    if (k < 5) continue;
    error.add(r.fix.heading_error_rad - heading(delivered));
  }
  std::printf("deskewed 2 Hz scans while yawing at 2 deg/s: filtered heading %.3f deg RMS\n",
              radToDeg(error.value()));
  EXPECT_EQ(deskewed, 20);
  // Taking the sweep's yaw for a deskewed scan would be off by 2°/s × 0.26 s ≈ 0.5°.
  EXPECT_LT(error.value(), degToRad(0.15));
}

}  // namespace
