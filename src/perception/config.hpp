#pragma once
// Configuration of perception: sensor mounts, the line search and the table of expected
// characteristics per surface kind (the paper's "≈90° and 3–5 m wide" for the girder web).
// Every value is SI; defaults suit the paper's bridge and Scanse Sweep scanners and are meant
// to be overridden per bridge.

#include <array>
#include <string>

#include "geometry/types.hpp"
#include "perception/heading_filter.hpp"
#include "perception/types.hpp"

namespace bi::perception {

// Where a scanner sits on the body: sensor frame → body frame. The scan is taken in the sensor
// x–y plane; the horizontal scanner's plane must be the body x–y plane and the vertical
// scanner's the body x–z plane (angles from x towards +z: a +90° roll about x).
struct MountPose {
  geometry::Isometry3 sensor_to_body = geometry::Isometry3::Identity();

  static MountPose horizontal(const geometry::Vec3& offset = geometry::Vec3::Zero());
  static MountPose vertical(const geometry::Vec3& offset = geometry::Vec3::Zero());
};

// Which returns of a scan take part: ranges (too near = the airframe, too far = ground, trees)
// and a window of bearings in the scan plane (rad, counter-clockwise from the first axis).
struct RegionOfInterest {
  double min_range_m = 0.3;
  double max_range_m = 15.0;
  double min_bearing_rad = -geometry::kPi;
  double max_bearing_rad = geometry::kPi;
};

// The line search for one scan: pieces of consecutive returns and a Hough transform over what
// they leave (hough.hpp), and the refinement.
struct LineSearch {
  RegionOfInterest roi;
  double normal_rad = 0.0;      // centre of the θ window: the expected direction to the surface
  double window_rad = geometry::degToRad(30.0);  // half-width of the θ window (π: all lines)
  double theta_step_rad = geometry::degToRad(1.5);
  double rho_step_m = 0.06;
  int min_support = 8;          // a line needs this many inliers
  int max_lines = 6;            // lines returned per scan (≤ kMaxLinesPerScan)
  double coarse_band_m = 0.15;  // inliers of the Hough line before refinement
  double inlier_band_m = 0.05;  // inliers of the refined line
  // TLS refits of a Hough seed, each on the inliers of the previous. A straight piece's line
  // (hough.hpp) counts as three: it collects its inliers after refinements − 3 more.
  int refinements = 3;
  double min_gap_m = 0.35;      // a gap wider than this splits a segment...
  double gap_spacings = 2.5;    // ...and wider than this many expected ray spacings
  // A return this close to a line beyond its end is a concave corner (the web meeting the deck
  // overhang): the edge is seen. Farther in front it occludes the edge.
  double corner_distance_m = 0.3;
  // The same for the start end (smaller offsets: −z, −y), where the surface's corner may be
  // convex (the web's soffit corner: nothing meets it in front, so a return in front there is
  // something hiding it). Negative: corner_distance_m.
  double start_corner_distance_m = -1.0;
};

// What the followed surface looks like in its primary scan, and how the other scan confirms it.
struct SurfaceExpectation {
  ScanRole primary = ScanRole::kVertical;
  LineSearch primary_search;
  LineSearch secondary_search;
  bool use_secondary = true;        // the other scan sees the same surface (girder, column)
  double angle_tolerance_rad = geometry::degToRad(15.0);  // classification window about normal
  // Both ends of the primary segment must be seen (not hidden, not cut by the scan or the
  // region): a surface with a hidden end could be anything longer.
  bool require_edges = true;
  // Primary segment length: the girder's web height (girder depth less the deck where the
  // deck overhangs), a column's width across the horizontal scan, the soffit's or deck's width.
  double min_extent_m = 3.0;
  double max_extent_m = 5.0;
  // The surface may rest flush on another one that continues its line at the lower end (the
  // start of the offsets: −z in the vertical scan): a girder web over a column whose face is
  // flush with the web. A line whose upper edge is seen and that runs at least
  // `continuation_min_m` past `max_extent_m` below it is then this surface plus the other; the
  // fix comes from its upper `min_extent_m` and reports the continuation (the column below).
  // Between max_extent_m and max_extent_m + continuation_min_m the line is neither: no fix.
  bool allow_continuation_below = false;
  double continuation_min_m = 1.0;
  // The start end (−z: the girder web's lower edge) may be hidden when the routine does not
  // hold it: a line whose upper edge is seen at or above the scanner and that, counting
  // collinear pieces below it, spans min_extent_m..max_extent_m from its lowest return up to
  // that edge is the surface (ground or a branch just past the lower edge hides that edge
  // only). The fix then has no `bottom`, and when both scans are processed the other scan must
  // see the surface at a consistent standoff.
  bool allow_hidden_start = false;
  double min_standoff_m = 1.0;
  double max_standoff_m = 12.0;
  int min_support = 5;
  double secondary_min_extent_m = 2.0;
  // Another matching line this close in range to the chosen one makes the fix ambiguous.
  double ambiguity_gap_m = 0.25;
  // The two scans must agree on the standoff within this, else the fix is ambiguous.
  double consistency_tolerance_m = 0.3;
};

struct CueConfig {
  double girder_min_length_m = 6.0;    // a horizontal line this long is the girder, not a column
  double jump_ratio = 1.5;             // points or line length over their running mean
  double history_weight = 0.2;         // weight of the newest step in the running means
  double column_min_length_m = 1.0;
  double surface_end_distance_m = 1.5;
  double ground_near_m = 2.0;
  double straight_cone_rad = geometry::degToRad(15.0);  // "straight above/below"
  double above_below_max_m = 15.0;
  int cone_min_points = 3;
};

struct PerceptionConfig {
  MountPose horizontal_mount = MountPose::horizontal();
  MountPose vertical_mount = MountPose::vertical();
  std::array<SurfaceExpectation, kSurfaceKindCount> expectations{};
  CueConfig cues;
  // The temporal heading filter of Perception::step (heading_filter.hpp).
  HeadingFilterConfig heading_filter;

  SurfaceExpectation& expectation(SurfaceKind kind) {
    return expectations[static_cast<std::size_t>(kind)];
  }
  const SurfaceExpectation& expectation(SurfaceKind kind) const {
    return expectations[static_cast<std::size_t>(kind)];
  }
};

// The paper's bridge: girder web ≈ 4 m tall, 2 m columns, standoff about 4.5 m.
PerceptionConfig defaultPerceptionConfig();

// Every line a scan holds, in every direction out to the Sweep's 40 m, not only one surface's:
// for a scan without an expected surface (`lines`) and the hops' odometry.
LineSearch allLinesSearch(int max_lines = 10);

// Returns an empty string when the configuration is usable, else what is wrong with it.
std::string checkConfig(const PerceptionConfig& config);

}  // namespace bi::perception
