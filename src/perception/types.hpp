#pragma once
// What perception hands to the supervisor and the routines: lines found in a scan, the surface
// fix (standoff, heading, edges) and the switching cues. Plain values with fixed capacity, so a
// step never allocates. Geometry is in each scan's plane frame: the body x–y plane for the
// horizontal scanner, the body x–z plane for the vertical one (first axis body x, second axis
// body y or z), origin at the body origin.

#include <array>
#include <cstdint>
#include <limits>
#include <string_view>

#include "geometry/types.hpp"

namespace bi::perception {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The four kinds of surface the eight routines follow (GR GL → girder, CU CD → column,
// BR BL → bottom, TR TL → top).
enum class SurfaceKind : std::uint8_t { kGirder = 0, kColumn = 1, kBottom = 2, kTop = 3 };
inline constexpr int kSurfaceKindCount = 4;

enum class ScanRole : std::uint8_t { kHorizontal = 0, kVertical = 1 };

std::string_view toString(SurfaceKind kind);
std::string_view toString(ScanRole role);

// One straight piece of surface in a scan plane. The line is in Hough normal form with rho ≥ 0
// (x cos θ + y sin θ = ρ, so θ is the direction from the origin towards the surface). Offsets
// run along `direction`: the line direction pointing towards the plane's second axis, or
// towards its first axis when the line is closer to the first axis than to the second (the
// soffit and the deck in the vertical scan), so that the sign never flips with noise.
struct LineSegment {
  geometry::Line2 line;
  geometry::Vec2 direction = geometry::Vec2::UnitY();
  geometry::Vec2 start = geometry::Vec2::Zero();  // the end with the smaller offset
  geometry::Vec2 end = geometry::Vec2::Zero();    // the end with the larger offset
  double start_offset_m = 0.0;  // signed, from the foot of the perpendicular from the origin
  double end_offset_m = 0.0;
  int support = 0;        // inlier returns: the line's confidence
  double rms_m = 0.0;     // RMS orthogonal residual of the inliers
  // Edges: where the surface really ends (between the last return on it and the first ray that
  // misses it). Not seen when the next ray is occluded, outside the scan or the region.
  bool start_edge_seen = false;
  bool end_edge_seen = false;
  double start_edge_m = kNaN;  // offset of the edge, same axis as start_offset_m
  double end_edge_m = kNaN;
  int start_ray = -1;  // scan index of the extreme inliers
  int end_ray = -1;

  double length() const { return end_offset_m - start_offset_m; }
};

inline constexpr int kMaxLinesPerScan = 16;

struct LineSet {
  std::array<LineSegment, kMaxLinesPerScan> lines{};
  int count = 0;

  const LineSegment* begin() const { return lines.data(); }
  const LineSegment* end() const { return lines.data() + count; }
  bool full() const { return count >= kMaxLinesPerScan; }
};

// A signed offset along the fitted surface line (see LineSegment), present only when seen.
struct EdgeFeature {
  bool valid = false;
  double offset_m = kNaN;
};

enum class FixStatus : std::uint8_t {
  kValid,
  kNoPoints,      // too few usable returns in the region of interest
  kNoSurface,     // no line matches the expected orientation, extent and range
  kAmbiguous,     // more than one plausible surface, or the two scans disagree
};
std::string_view toString(FixStatus status);

// The surface the active routine follows, as the scans see it. When `valid` is false nothing
// else may be used: a wrong fix is far worse than none.
struct SurfaceFix {
  bool valid = false;
  FixStatus status = FixStatus::kNoPoints;
  SurfaceKind kind = SurfaceKind::kGirder;
  ScanRole primary = ScanRole::kVertical;  // the scan that identified the surface

  // Perpendicular distance from the body origin to the surface (m): girder and column from the
  // horizontal scan when it sees the surface (independent of heading), else from the primary.
  double standoff_m = kNaN;
  // Angle of the surface normal from its expected direction, counter-clockwise in the scan
  // plane that gives it: yaw (about body z) for girder and column from the horizontal scan;
  // for bottom and top, the tilt in the vertical scan plane (about body −y).
  bool heading_valid = false;
  double heading_error_rad = kNaN;
  // The same as this step's scan alone measured it. Perception::step publishes in
  // heading_error_rad the temporal heading filter's value instead when `heading_filtered`
  // (heading_filter.hpp: girder and column, with a finite Imu::yaw_integrated); process() and
  // processSingle() are single-shot and leave the two equal.
  double heading_error_scan_rad = kNaN;
  bool heading_filtered = false;
  // 1σ of heading_error_rad (rad): the filter's, or the scan's own fit's; NaN when unknown.
  double heading_sigma_rad = kNaN;

  // Edge features, each a signed offset along the surface line from the foot of the
  // perpendicular from the body origin (positive towards +y in the horizontal plane, +z in the
  // vertical; for the soffit and deck, towards +x).
  EdgeFeature top;     // vertical scan, upper end: girder top edge height; soffit/deck: +x end
  EdgeFeature bottom;  // vertical scan, lower end: the web edge under the deck; soffit/deck: −x end
  EdgeFeature left;    // horizontal scan, +y end (column left side edge)
  EdgeFeature right;   // horizontal scan, −y end
  EdgeFeature centre;  // midpoint of left and right when both are seen (column centre)

  // The primary line runs on past the surface's expected extent at its lower end (see
  // SurfaceExpectation::allow_continuation_below): a column flush with the girder web. The
  // web's lower edge is then not seen (`bottom` invalid); `primary_line.line` is the fit of the
  // web part alone.
  struct Continuation {
    bool seen = false;
    double length_m = kNaN;  // surely below the surface: from top − max_extent_m down
    int support = 0;         // returns on that part
    double rho_m = kNaN;     // its own fit's distance in the primary scan plane
  } continuation_below;

  int support = 0;  // inliers of the primary line
  LineSegment primary_line;    // meaningful when valid
  bool secondary_seen = false;
  LineSegment secondary_line;  // the same surface in the other scan, when seen
};

// A switching cue: a plain value and how sure we are of it.
struct Cue {
  bool detected = false;
  double confidence = 0.0;  // 0..1
  double value = kNaN;      // the cue's measurement (m, or a ratio), see Cues
};

// Computed every step, whatever the routine; the supervisor reads the ones it needs.
struct Cues {
  int horizontal_points = 0;  // usable returns in the whole horizontal scan
  int vertical_points = 0;
  double horizontal_longest_m = 0.0;  // longest line in the horizontal scan
  double vertical_longest_m = 0.0;

  // Climbing a column (CU): the horizontal scan's points and line length jump when the girder
  // comes into its plane. value = longest horizontal line (m).
  Cue girder_in_horizontal;
  // Along a girder (GR/GL): a vertical surface below the web's lower edge in the vertical scan.
  // value = its standoff (m).
  Cue column_below;
  // The followed surface ends within `surface_end_distance_m` of the foot of the
  // perpendicular, on the +y (left) or −y (right) side in the horizontal scan, or above/below
  // in the vertical scan. value = the edge offset (m).
  Cue surface_end_left;
  Cue surface_end_right;
  Cue surface_end_top;
  Cue surface_end_bottom;
  // Returns straight below (vertical scan, around −z) closer than `ground_near_m`: the ground
  // or the deck. value = the height above it (m).
  Cue ground_near;
  // A surface straight above (soffit) or below (deck) in the vertical scan. value = distance (m).
  Cue soffit_above;
  Cue deck_below;
};

}  // namespace bi::perception
