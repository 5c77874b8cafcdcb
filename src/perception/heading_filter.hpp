#pragma once
// The temporal heading filter: fuses the heading error of consecutive scans of the same face
// through the autopilot's gyro-integrated yaw (msg::Imu::yaw_integrated).
//
// Why: one scan of a column face (2 m, 13–160 returns of σ ≈ 1 cm) cannot measure its heading
// better than ≈ 0.18° RMS (the Cramér–Rao bound, tests/perception/accuracy_test.cpp), but the
// drone sees the same face scan after scan while the gyro says how much it turned in between.
// In the gyro's frame the face's bearing (yaw_integrated + the scan's heading error) is a
// constant up to the gyro's drift (≈ 10°/h), so a scalar Kalman filter on that bearing averages
// the scans; the heading error it publishes is the filtered bearing − the current yaw.
//
// A filter that smooths over a real change of surface is worse than none, so it resets
// rather than guesses: on a change of kind, a gap without valid scans, a jump of the standoff
// or of the line's extent along the surface, a yaw that is not finite, and when the innovation
// leaves its k-σ gate twice in a row on consistent scans (a real turn: followed by the second
// scan) — a single gated scan is an outlier and leaves the estimate alone.
//
// Plain scalars: update() never allocates and never throws.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "geometry/types.hpp"
#include "perception/types.hpp"

namespace bi::perception {

// Settings (SI). The defaults suit the paper's Scanse Sweep (1 cm noise, 1 cm resolution) and a
// calibrated MEMS gyro (10°/h bias, 0.01°/s/√Hz noise density).
struct HeadingFilterConfig {
  // Off: every entry point publishes the single-scan heading.
  bool enabled = true;
  // σ of one return across the surface (m), the floor of the fit's own RMS residual in the
  // measurement variance: √(σ² + q²/12) of 1 cm noise and 1 cm quantisation. Range 1e-4–0.5.
  double range_sigma_m = 0.0104;
  // The smallest σ a single scan's heading is credited with (rad; 0.005° by default): a long
  // web's fit claims less, but the scan plane's own wobble (roll, pitch, timing) is not in it.
  // Range 0–1°.
  double min_measurement_sigma_rad = geometry::degToRad(0.005);
  // Random-walk density of the face's bearing in the gyro frame (rad/√s; 0.02°/√s): the gyro's
  // angle random walk (0.01°/√s), its bias (10°/h ≈ 0.003°/s) and the scan's timing while the
  // drone yaws. Larger follows faster and averages less. Range 0–1°/√s.
  double process_noise_rad_per_sqrt_s = geometry::degToRad(0.02);
  // k of the k-σ innovation gate over the innovation's predicted spread (√(P + R)), never below
  // gate_floor_rad (0.3°: the wobble a long web's tiny R does not cover). Range k 2–10,
  // floor 0–10°.
  double gate_sigmas = 4.0;
  double gate_floor_rad = geometry::degToRad(0.3);
  // Consecutive gated scans after which the filter restarts on the latest scan even when they
  // disagree with one another (the surface is not what the estimate says). Range 2–10.
  int max_rejections = 3;
  // Reset when no valid heading arrived for longer than this (s): one lost scan at 2 Hz is a
  // 1 s gap. Range 0.05–10 s.
  double max_gap_s = 1.2;
  // A different surface: the standoff moved more than standoff_jump_m + approach_speed_mps × dt
  // since the last scan, or the line's extent along the surface moved by more than that
  // (its ends no longer overlap the last scan's). Ranges 0.05–5 m, 0–10 m/s.
  double standoff_jump_m = 0.3;
  double approach_speed_mps = 1.0;
  // A scan whose face was swept more than this before the frame (s, by the scan's stamp and
  // time_increment) is put into the gyro frame at the frame's yaw instead: its stamp is not in
  // the frames' clock. Range 0–10 s.
  double max_scan_age_s = 1.0;
};

// Empty when usable, else what is wrong (for bi::InputError).
std::string checkHeadingFilterConfig(const HeadingFilterConfig& config);

// One scan's heading, in the form the filter takes it.
struct HeadingMeasurement {
  double stamp_s = kNaN;              // when the scan was taken (the frame's stamp)
  double yaw_rad = kNaN;              // imu.yaw_integrated then
  double heading_error_rad = kNaN;    // the scan's heading error (SurfaceFix convention)
  double variance_rad2 = kNaN;        // its variance, e.g. headingVariance()
  double standoff_m = kNaN;
  double start_offset_m = kNaN;       // the line's extent along the surface
  double end_offset_m = kNaN;
};

// The variance of a TLS line's heading from its N inliers over its extent L with residual σ
// (max of the line's RMS and config.range_sigma_m): σ² / Σ(sᵢ − s̄)², the returns taken as
// evenly spread along L, so 12 σ² (N − 1) / (N (N + 1) L²). NaN when the line cannot say
// (fewer than 3 returns, no extent, non-finite).
double headingVariance(const LineSegment& line, const HeadingFilterConfig& config);

enum class HeadingUpdate : std::uint8_t {
  kNone,         // no fresh heading this step
  kRejected,     // not a usable measurement (non-finite, bad variance): nothing changed
  kStarted,      // the estimate (re)started on this scan
  kFused,        // the scan was fused into the estimate
  kGated,        // outside the gate: held back as a possible outlier, the estimate unchanged
  kFollowed,     // outside the gate like the scan before, consistent with it: a real turn; the
                 // estimate restarted on the two
};
std::string_view toString(HeadingUpdate update);

// The gyro's yaw over the last second or two (a fixed ring of frames), so a scan's heading is
// put into the gyro frame at the yaw the drone had when the scanner swept the face, not when
// the frame arrived: a spinning scanner at 2 Hz sees the face up to half a second before the
// frame that delivers the scan, and the drone may be yawing meanwhile.
class YawHistory {
 public:
  static constexpr int kCapacity = 256;

  void clear() { count_ = 0; }
  // A stamp before the last one restarts the history (a reset clock); the same stamp again
  // replaces the last yaw.
  void add(double stamp_s, double yaw_rad);
  // The yaw at t, interpolated between the frames around it; nullopt outside the history.
  std::optional<double> at(double t_s) const;

 private:
  struct Sample {
    double stamp_s = 0.0;
    double yaw_rad = 0.0;
  };
  const Sample& sample(int k) const {  // k = 0: the oldest held
    return samples_[static_cast<std::size_t>((head_ + kCapacity - count_ + k) % kCapacity)];
  }
  std::array<Sample, kCapacity> samples_{};
  int head_ = 0;   // where the next sample goes
  int count_ = 0;
};

class HeadingFilter {
 public:
  explicit HeadingFilter(const HeadingFilterConfig& config = {});

  const HeadingFilterConfig& config() const { return config_; }
  void reset();
  bool hasEstimate() const { return has_estimate_; }

  // Fuses one fresh scan's heading (or starts on it, or gates it: see HeadingUpdate).
  HeadingUpdate update(const HeadingMeasurement& m);

  // The filtered heading error at the drone's current gyro yaw; nullopt without an estimate
  // or with a non-finite yaw.
  std::optional<double> headingError(double yaw_rad) const;
  // The face's bearing in the gyro frame (rad, wrapped) and its σ; NaN without an estimate.
  double bearing() const { return has_estimate_ ? bearing_ : kNaN; }
  double sigma() const;
  int fusedScans() const { return has_estimate_ ? fused_ : 0; }
  // The stamp of the last scan taken into the estimate; NaN without one.
  double lastStamp() const { return has_estimate_ ? last_.stamp_s : kNaN; }

 private:
  struct Pending {
    bool held = false;
    double bearing = 0.0;
    double variance = 0.0;
    int count = 0;
  };

  void start(const HeadingMeasurement& m, double bearing);
  bool sameSurface(const HeadingMeasurement& m) const;

  HeadingFilterConfig config_;
  bool has_estimate_ = false;
  double bearing_ = 0.0;   // rad, gyro frame
  double variance_ = 0.0;  // rad²
  int fused_ = 0;
  HeadingMeasurement last_;  // the last scan taken into the estimate
  Pending pending_;
};

}  // namespace bi::perception
