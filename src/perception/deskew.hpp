#pragma once
// A spinning 2D LiDAR takes its scan over a whole rotation (0.5 s for the paper's Scanse Sweep
// at 2 Hz) while the multirotor tilts and turns under its corrections: a flat deck seen from a
// pitching drone comes out kinked, a few degrees between the parts swept before and after a
// pitch change, and the classifier then sees two rival slabs where there is one. The
// autopilot's gyro-propagated attitude says how far the body turned between each ray and the
// newest attitude sample; turning each ray back by that much gives the scan as if it had been
// taken at that instant, in the body frame of now.
//
// Only the turn about the scan plane's normal is undone (pitch for the vertical scanner, yaw
// for the horizontal one): a turn about an axis in the plane tilts the plane itself, which a
// 2D scan cannot undo. The rays are turned about the scanner, not the body's centre: the
// difference is the mount offset times the angle (0.1 m × 2° = 3.5 mm). The translation over
// the scan is not undone (the drone moves at 0.5 m/s mostly across the scan planes).

#include <vector>

#include "core/messages.hpp"
#include "perception/scan_points.hpp"
#include "perception/types.hpp"

namespace bi::perception {

// One per scanner. Deskewing turns the points' per-ray direction table, which the converter
// keeps from scan to scan (it is only rebuilt when the scan geometry changes): the deskew keeps
// the plain table and puts it back before the next conversion, so no scan pays for a rebuild.
class ScanDeskew {
 public:
  // Puts back the plain per-ray table if the last apply() turned it. Call before converting the
  // next scan into `points`.
  void restore(ScanPoints& points);

  // Turns `points` (just converted from `scan` by the scanner of `role`) to the body frame at
  // the newest sample of `history`. Returns false, leaving the points as they were, when the
  // history does not cover the scan's time span (no stream, a gap, the scan older than the
  // history) or the scan has no timing; true when the points are in that body frame (turned,
  // or the body did not turn measurably). Never allocates once warmed up.
  bool apply(const msg::LaserScan& scan, ScanRole role, const msg::AttitudeHistory& history,
             ScanPoints& points);

 private:
  std::vector<geometry::Vec2> plain_dir_;
  std::vector<double> plain_bearing_;
  double plain_bearing_step_ = kNaN;
  bool turned_ = false;
};

}  // namespace bi::perception
