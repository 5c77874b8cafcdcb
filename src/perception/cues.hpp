#pragma once
// Switching cues for the supervisor, computed every step from the scans, the lines and the fix
// (the paper: climbing a column, the horizontal scan's points and line length jump when the
// girder enters its plane). Holds the running means the jumps are measured against.

#include <array>
#include <vector>

#include "perception/config.hpp"
#include "perception/scan_points.hpp"
#include "perception/types.hpp"

namespace bi::perception {

// Median distance from the plane origin along `axis` of the returns whose bearing is within
// `cone` of `axis`'s direction, and how many there were. Any ray state with a measured range
// counts (the region of interest does not apply: the ground is often outside it).
struct ConeStats {
  int count = 0;
  int rays = 0;  // rays in the cone
  double median_m = kNaN;
  double spread_m = kNaN;  // interquartile range of the distances
};

class CueTracker {
 public:
  explicit CueTracker(const CueConfig& config);

  void compute(const ScanPoints& horizontal, const LineSet& horizontal_lines,
               const ScanPoints& vertical, const LineSet& vertical_lines, const SurfaceFix& fix,
               SurfaceKind kind, Cues& out);
  void reset();

  // Exposed for tests.
  ConeStats cone(const ScanPoints& points, double bearing, double half_width);

 private:
  CueConfig config_;
  double mean_points_ = -1.0;  // running means of the horizontal scan; < 0 before the first
  double mean_longest_ = -1.0;
  std::vector<double> scratch_;
  // The cones' axes and limits, kept per (bearing, half width): the same two cones every step,
  // and their sine and cosine cost more than the rest of the axis work.
  struct ConeAxis {
    double bearing = kNaN;
    double half_width = kNaN;
    geometry::Vec2 axis = geometry::Vec2::UnitX();
    double cos_limit = 1.0;
    // The rays the cone visits, for the scan geometry below (coneWindows).
    long n_rays = -1;
    bool full_circle = false;
    double step = kNaN;
    double bearing0 = kNaN;
    long windows[2][2] = {{0, -1}, {1, 0}};
    bool wrap = false;
  };
  static void coneWindows(const ScanPoints& points, double bearing, double half_width,
                          ConeAxis& slot);
  std::array<ConeAxis, 2> axes_{};
  std::size_t next_axis_ = 0;
};

}  // namespace bi::perception
