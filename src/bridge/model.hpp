#pragma once
// The 3D model form of a bridge description: supports, box girder cross-section, deck profile,
// terrain and what to inspect, as parsed from YAML (docs/bridge-format.md), plus the geometric
// queries the planner and the simulator need. Everything in metres, world frame
// (docs/conventions.md: x along the axis from the first support, y to the left, z up).

#include <optional>
#include <string>
#include <vector>

#include "bridge/surfaces.hpp"
#include "core/input_error.hpp"
#include "geometry/types.hpp"

namespace bi::bridge {

// Limits that keep a description from asking for absurd work (docs/bridge-format.md).
struct ModelLimits {
  static constexpr std::size_t kMaxSupports = 200;
  static constexpr std::size_t kMaxTerrainPoints = 10000;
  static constexpr double kMaxCoordinate_m = 50000.0;  // |x|, |y|
  static constexpr double kMaxElevation_m = 10000.0;   // |z|
  static constexpr double kMaxDimension_m = 1000.0;    // widths, depths, lengths of parts
  static constexpr double kMaxStandoff_m = 100.0;
  // Lanes one soffit or deck span may be split into: a real deck needs a handful, and each
  // lane is a surface with its own polygon and a cluster in the planner's GTSP.
  static constexpr int kMaxSlabLanes = 32;
};

enum class SupportKind { Column, Abutment };

struct Support {
  SupportKind kind = SupportKind::Column;
  double x_m = 0.0;         // centre line along the bridge
  double width_m = 2.0;     // along the bridge (x)
  double depth_m = 6.0;     // across the bridge (y), centred on y = 0
  double ground_z_m = 0.0;  // elevation of the ground at the foot
  SourceLocation where;     // the support's entry in the file, for messages
};

enum class Haunch { Linear, Parabolic };

struct Girder {
  // Overall depth (deck top to soffit) at each support; all equal for a constant depth girder.
  std::vector<double> depth_at_supports_m;
  // Depth at the middle of every span for a haunched girder; none: the depth varies from one
  // support's depth to the next one's.
  std::optional<double> mid_span_depth_m;
  Haunch haunch = Haunch::Linear;
  // Width of the bottom flange (soffit) where the girder is shallowest.
  double bottom_width_m = 6.0;
  // Web inclination from vertical, rad; > 0 leans the webs outwards towards the deck.
  double web_inclination_rad = 0.0;
  double deck_width_m = 6.0;       // total, overhangs included
  double deck_thickness_m = 0.25;  // deck slab
};

struct VerticalCurve {
  double start_x_m = 0.0;  // where the curve begins (end of the initial grade)
  double length_m = 0.0;   // horizontal length
  double end_grade = 0.0;  // grade after the curve, as a fraction (0.02 = 2 %)
};

struct Profile {
  double start_z_m = 0.0;  // deck top elevation at x = 0
  double grade = 0.0;      // fraction (rise over run) from x = 0
  std::optional<VerticalCurve> curve;
};

struct TerrainPoint {
  double x_m = 0.0;
  double z_m = 0.0;
};

// Per surface kind; the paper flies at 4.5 m from every surface.
struct Standoffs {
  double girder_m = 4.5;
  double column_m = 4.5;
  double bottom_m = 4.5;
  double top_m = 4.5;
  double of(SurfaceKind kind) const;
};

struct Inspection {
  bool left = false;
  bool right = true;
  bool bottom = false;
  bool top = false;
  Standoffs standoff;
  // Side sweeps fly this far below the girder's top edge (the deck top), as in the paper.
  double sweep_below_top_m = 2.5;
  // Column foot nodes are this far above the ground at the column.
  double column_foot_clearance_m = 3.0;
  // A soffit or deck span wider than this is split across the bridge into equal lanes, one
  // surface each: the default camera's usable swath (3 mm/px, 45 deg incidence) at the default
  // standoffs is about 3.5 m to each side of the sweep line (docs/bridge-format.md).
  double slab_lane_width_m = 7.0;
  bool inspects(Face face) const;
};

struct Model {
  std::string name;
  std::vector<Support> supports;  // sorted by x, at least two
  Girder girder;
  Profile profile;
  std::vector<TerrainPoint> terrain;  // sorted by x; empty: the supports' ground elevations
  Inspection inspection;
  std::optional<geometry::Vec3> launch;  // take-off point, world frame

  std::size_t spanCount() const { return supports.empty() ? 0 : supports.size() - 1; }
  double spanLength(std::size_t span) const {
    return supports[span + 1].x_m - supports[span].x_m;
  }
  std::size_t columnCount() const;

  // Deck top elevation on the axis at x (the profile: start, grade, vertical curve).
  double deckTopZ(double x) const;
  // The girder's top edge as the side sweeps see it: the deck top.
  double girderTopZ(double x) const { return deckTopZ(x); }
  // Overall girder depth at x (constant, or the haunch between supports).
  double girderDepth(double x) const;
  // Soffit (underside of the bottom flange) elevation at x.
  double girderBottomZ(double x) const { return deckTopZ(x) - girderDepth(x); }
  double deckUndersideZ(double x) const { return deckTopZ(x) - girder.deck_thickness_m; }
  // Ground elevation at x: the terrain polyline (held constant beyond its ends), or the
  // supports' ground elevations interpolated when no terrain is given.
  double groundZ(double x) const;

  // Half-width of the box (outer web face) at the deck underside; constant along the bridge.
  double webTopHalfWidth() const;
  // Half-width of the outer web face at elevation z at station x (narrower below when the
  // webs lean out).
  double webHalfWidthAt(double x, double z) const;
  double bottomHalfWidth(double x) const { return webHalfWidthAt(x, girderBottomZ(x)); }

  // The girder's extent along x: flush with the outer faces of the end supports.
  double girderStartX() const;
  double girderEndX() const;

  // The column's solid: x ± width/2, y ± depth/2, from the ground up into the girder.
  geometry::Aabb columnBox(std::size_t support) const;
  // Everything solid except the terrain.
  geometry::Aabb bounds() const;
};

}  // namespace bi::bridge

namespace bi::bridge {

// The inspection surfaces the model's `inspect` block asks for (ids, nodes and routines as
// docs/bridge-format.md describes).
Surfaces buildSurfaces(const Model& model);

// The closed solids the simulator ray-casts: girder boxes, deck slabs, columns, abutments and
// the terrain, one part per piece.
Solids buildSolids(const Model& model);

// Stations along [x0, x1] at which the girder's cross-section is sampled: just the two ends
// for a prismatic stretch (constant depth, straight grade), every <= 2 m otherwise.
std::vector<double> stationsBetween(const Model& model, double x0, double x1);

// Into how many lanes span `span`'s soffit (`Face::Bottom`) or deck top (`Face::Top`) is split:
// ceil(widest / slab_lane_width_m), at least 1 (docs/bridge-format.md). buildSurfaces uses at
// most ModelLimits::kMaxSlabLanes; the reader refuses a description that needs more.
int slabLaneCount(const Model& model, std::size_t span, Face face);

}  // namespace bi::bridge
