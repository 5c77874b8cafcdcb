#pragma once
// Where the drone has moved, from the structure its two LiDARs see. Without GPS the autopilot's
// velocity estimate carries a bias of a few cm/s that wanders over a minute: a 40 s hop ends
// metres from its planned end, beside or above the surface the next leg looks for (VTTI's
// climbing hops arrived 1.5–8 m off). The structure does not drift. Every straight line a scan
// finds is a plane of it — the horizontal scan's lines vertical planes, the vertical scan's
// planes through the body's y axis — and the ends of a line where the surface really stops
// (a pier's corner, a girder's top edge) are lines of it too. While one stays in view, the
// change of its distance says how far the drone moved along its normal, whatever the velocity
// estimate says. Directions no line constrains keep the dead-reckoned motion.
//
// A small Kalman filter on the position alone, its variance per world axis: the velocity
// estimate predicts, each landmark seen again corrects along its normal. (A bias state was tried: on VTTI's haunched webs and
// soffits the lines' slow drift along the drone's way read as a bias of 3σ within one sweep,
// and the hops that fed it forward flew into the structure.) A landmark is anchored where it is first seen, from
// the position estimate of that moment, so the filter measures motion relative to what it has
// in view (which is what a hop needs), not an absolute position. It assumes the structure is
// straight along the body's y axis where the vertical scan cuts it (true across a girder,
// soffit or deck the drone faces); a haunched soffit passed along its length reads as a climb.

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "core/messages.hpp"
#include "geometry/types.hpp"
#include "perception/config.hpp"
#include "perception/hough.hpp"
#include "perception/scan_points.hpp"
#include "perception/types.hpp"

namespace bi::autonomy {

struct LineOdometryConfig {
  bool enabled = true;
  int min_support = 12;            // returns on a line before it can be a landmark
  double min_length_m = 1.0;       // shorter pieces are clutter or a surface seen edge-on
  double gate_m = 0.3;             // further from where a landmark predicts it: another surface
  double gate_angle_rad = 0.05;    // ≈ 3°: between a landmark's normal and the line's
  double line_sigma_m = 0.02;      // 1σ of a line's distance, scan to scan
  double edge_sigma_m = 0.10;      // 1σ of an edge's offset: about the rays' spacing at 5 m
  double edge_max_range_m = 15.0;  // farther edges are not used (see observe)
  // Growth of the dead-reckoned position's variance: a 0.05 m/s bias is 2.5 cm per 0.5 s scan.
  double drift_variance_m2_per_s = 0.0025;
  double forget_s = 2.0;           // a landmark unseen this long is dropped
  double max_yaw_rate_rad_s = 0.1; // turning faster, a scan is smeared: not used
};

// Empty when usable, else what is wrong (one sentence naming the field).
std::optional<std::string> validate(const LineOdometryConfig& config);

class LineOdometry {
 public:
  LineOdometry(const LineOdometryConfig& config, const perception::MountPose& horizontal,
               const perception::MountPose& vertical);

  // Dead reckoning between scans: the velocity estimate `world_velocity` (m/s) held for `dt`
  // (s). Returns the motion it predicted (world, m).
  geometry::Vec3 predict(const geometry::Vec3& world_velocity, double dt);
  // One fresh scan at time `t_s`, the body at world yaw `yaw` (rad). Its lines are its own, in
  // every direction out to 40 m (the routines' searches look only where their surface is).
  // Each line's distance is where the drone was when the rotor swept it (the scan's stamp and
  // time increment say when): a Sweep at 2 Hz takes half a second per turn, and a drone
  // speeding up moves centimetres in between. Returns the correction it made to the position
  // (world, m): zero when nothing known was seen again.
  geometry::Vec3 correct(perception::ScanRole role, const msg::LaserScan& scan, double yaw,
                         double t_s);
  // The same with the scan's lines already found (in the scan plane's body frame), all seen at
  // `t_s`.
  geometry::Vec3 correct(perception::ScanRole role, const perception::LineSet& lines, double yaw,
                         double t_s);

  const geometry::Vec3& position() const { return position_; }
  int landmarks() const { return count_; }
  // Landmarks seen again in the last correct() call.
  int matched() const { return matched_; }

 private:
  enum class Feature : std::uint8_t { kSurface, kStartEdge, kEndEdge };
  struct Landmark {
    geometry::Vec3 normal = geometry::Vec3::UnitX();  // world, unit
    double distance = 0.0;                            // normal · (a point of it), m
    perception::ScanRole role = perception::ScanRole::kHorizontal;
    Feature feature = Feature::kSurface;
    double last_seen_s = 0.0;
  };
  struct Observation {
    geometry::Vec3 normal = geometry::Vec3::UnitX();
    double value = 0.0;  // the measured distance along `normal` from the body, m
    double sigma = 0.0;
    Feature feature = Feature::kSurface;
    double age_s = 0.0;  // how long before `t_s` the rotor swept it
    int support = 0;
  };
  // When the rays of a scan were taken (none: all at the correct() call's time).
  struct ScanTiming {
    double start_s = 0.0;
    double increment_s = 0.0;
    int rays = 0;
  };
  geometry::Vec3 update(perception::ScanRole role, const perception::LineSet& lines, double yaw,
                        double t_s, const ScanTiming* timing);
  static constexpr int kMaxLandmarks = 48;
  static constexpr int kMaxObservations = 3 * perception::kMaxLinesPerScan;

  int observe(perception::ScanRole role, const perception::LineSet& lines, double yaw, double t_s,
              const ScanTiming* timing, std::array<Observation, kMaxObservations>& out) const;
  // Where the drone was when the rotor swept `o` (the last prediction's velocity back).
  geometry::Vec3 sweptPosition(const Observation& o) const;
  double valueAt(const Observation& o, double age_s) const;
  double innovation(const Landmark& l, const Observation& o) const;
  // The same kind of feature from the same scan, facing the same way, within `gate_m`.
  bool alike(const Landmark& l, perception::ScanRole role, const Observation& o,
             double gate_m) const;
  void forget(double t_s);
  // Returns the new landmark's index.
  int add(perception::ScanRole role, const Observation& o, double t_s,
          const std::array<bool, kMaxLandmarks>& matched);

  LineOdometryConfig config_;
  double cos_gate_ = 1.0;  // of config_.gate_angle_rad
  perception::ScanConverter horizontal_;
  perception::ScanConverter vertical_;
  // One per converter: each keeps its scanner's ray directions in them.
  perception::ScanPoints horizontal_points_;
  perception::ScanPoints vertical_points_;
  perception::LineExtractor extractor_;
  perception::LineSet lines_;
  geometry::Vec3 position_ = geometry::Vec3::Zero();  // world, m
  geometry::Vec3 variance_ = geometry::Vec3::Zero();
  geometry::Vec3 velocity_ = geometry::Vec3::Zero();  // the last prediction's (world, m/s)
  std::array<Landmark, kMaxLandmarks> landmarks_{};
  int count_ = 0;
  int matched_ = 0;
};

}  // namespace bi::autonomy
