#pragma once
// Clearance and look-ahead from the raw scans, independent of the routine's region of interest:
// the nearest returns of both scans in the body frame, the direction to back away in, returns
// ahead along a body direction, and whether the structure is in view at all. Converts with
// perception's ScanConverter, so it never allocates once warmed up.

#include <vector>

#include "core/messages.hpp"
#include "geometry/types.hpp"
#include "perception/config.hpp"
#include "perception/scan_points.hpp"

namespace bi::autonomy {

// A scan's plane-frame point (ScanConverter's output) in the body frame: the horizontal scan's
// plane is body x–y, the vertical scan's body x–z.
inline geometry::Vec3 bodyPoint(const geometry::Vec2& p, bool vertical) {
  return vertical ? geometry::Vec3(p.x(), 0.0, p.y()) : geometry::Vec3(p.x(), p.y(), 0.0);
}

// The z row of the body → level rotation from the IMU's roll and pitch (Z-Y-X; non-finite
// angles read as level): its dot product with a body point is the point's height above the
// drone's level plane. How the clearance checks tell the ground below from structure.
geometry::Vec3 levelUp(const msg::Imu& imu);

struct ClearanceConfig {
  double airframe_m = 0.3;      // returns nearer are the drone itself
  double min_clearance_m = 2.5;
  int min_close_returns = 3;
  double ahead_cone_rad = geometry::degToRad(25.0);
  // Taking off and landing, the ground below is where the drone is meant to be: returns
  // more than this below the drone's level plane (levelled with the IMU's roll and pitch) are
  // then not "too close". Just off the ground it is near at every downward angle, and a
  // horizontal scan tilted by the wind hits it too; structure beside the drone stays in view.
  double ground_band_m = 0.1;
  // Flying without a surface fix (hops, descents, landing), returns nearer than this push the
  // drone away gently, before the wind can carry it into the back-away band.
  double soft_clearance_m = 3.5;
  // Momentum: the structure closing in faster than the floor (m/s; the median range rate,
  // beam by beam between a scanner's consecutive scans, of the beams within reach of the
  // widest band) widens the too-close and hysteresis bands by closing speed × reaction time
  // (s), at most max_lead_m. Beam by beam and the median: structure coming into view or an
  // edge passing is a jump in a few beams, not the drone moving.
  double reaction_time_s = 1.5;
  double closing_speed_floor_mps = 1.0;
  double max_lead_m = 2.0;
};

struct Clearance {
  double min_range_m = perception::kNaN;  // nearest return of either scan, body origin
  int close_returns = 0;                  // returns nearer than min_clearance_m
  int near_returns = 0;                   // nearer than min_clearance_m + margin
  // Unit direction away from the near returns, and |mean unit vector| of them (0..1).
  geometry::Vec3 away_body = geometry::Vec3::Zero();
  double coherence = 0.0;
  int returns = 0;                        // measured returns of both scans (structure in view)
  int soft_returns = 0;                   // nearer than soft_clearance_m
  geometry::Vec3 soft_away_body = geometry::Vec3::Zero();  // unit, away from them
  double soft_min_range_m = perception::kNaN;
  // Range rate of the near structure towards the drone (m/s, 0 without two scans to compare)
  // and the band widening it earned (m).
  double closing_speed_mps = 0.0;
  double lead_m = 0.0;
};

class ClearanceMonitor {
 public:
  ClearanceMonitor(const perception::PerceptionConfig& perception, const ClearanceConfig& config);

  // `margin_m`: the hysteresis band counted in near_returns. `ground_below_ok`: taking off or
  // landing (returns below the drone are the ground, not structure).
  const Clearance& update(const msg::SensorFrame& frame, double margin_m,
                          bool ground_below_ok = false);
  // Returns of the last horizontal scan within the cone about body direction `direction`
  // (unit, in the x–y plane) nearer than `range_m`.
  int returnsAhead(const geometry::Vec3& direction, double range_m) const;
  const Clearance& last() const { return last_; }

 private:
  // `level_z`: the z row of the body → level rotation (NaN row: no ground filter).
  void accumulate(const perception::ScanPoints& points, bool vertical, double margin_m,
                  const geometry::Vec3& level_z, geometry::Vec3& sum, geometry::Vec3& soft_sum);
  // Appends the range rates (m/s, positive closing) of `scan`'s beams within `reach_m` now
  // and at its previous scan, then remembers this one.
  // False: not a new scan.
  bool rangeRates(const msg::LaserScan& scan, double reach_m, std::vector<float>& previous,
                  double& previous_stamp_s);

  ClearanceConfig config_;
  perception::ScanConverter horizontal_;
  perception::ScanConverter vertical_;
  perception::ScanPoints horizontal_points_;
  perception::ScanPoints vertical_points_;
  perception::RegionOfInterest roi_;
  Clearance last_;
  std::vector<float> previous_horizontal_;
  std::vector<float> previous_vertical_;
  double previous_horizontal_s_ = perception::kNaN;
  double previous_vertical_s_ = perception::kNaN;
  std::vector<double> rates_;
  double closing_speed_mps_ = 0.0;  // of the last scans compared (held until a new scan)
};

}  // namespace bi::autonomy
