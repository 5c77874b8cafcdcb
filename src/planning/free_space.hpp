#pragma once
// Free space around a bridge, and hops planned through it. The solids (girder, deck, columns,
// abutments, terrain, clutter) make a voxel grid holding, per cell centre, whether it lies
// inside a solid (by the parity of a vertical line's crossings, for the whole grid at once) and
// its exact distance to the nearest triangle up to what any hop's rule can ask (computed by the
// view's distance query when a search first needs it, then kept for the grid's later
// searches). A hop is an A* search over the cells' 26 neighbours, from one end to the other,
// that keeps the hop clearance rule (ReferenceRules::hop_clearance_m with its end rule), then
// pulled tight into few corners.
// The result is checked by StructureView::checkHop, the same exact rule every straight hop
// passes, so the grid only finds paths and never relaxes the rule (docs/planning.md, "Hops
// through free space").

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bridge/surfaces.hpp"
#include "geometry/types.hpp"
#include "planning/structure_view.hpp"

namespace bi::planning {

struct FreeSpaceSettings {
  // Edge of a grid cell. 1 m: fine enough that a 6 m gap between a soffit and the ground is
  // still found at 3 m clearance (distances are exact at the cells where it matters), coarse
  // enough that a 9-span bridge fits in a few million cells.
  double cell_m = 1.0;
  // The grid grows its cells when the bridge's box would need more than this many.
  std::size_t max_cells = 4'000'000;
  // How far the grid reaches beyond the structure and the nodes: room to go round a girder's
  // corner, under it, or over the deck at the clearance.
  double margin_m = 12.0;
  // Where the nearest inspection surface is farther than half the LiDAR range, each metre
  // flown costs up to this much more (linearly to the range itself, beyond which a hop loses
  // its reference): hops keep structure in view for the odometry when they can.
  double view_weight = 1.0;
};

// Why no path was found between two points.
enum class NoPathReason {
  None,
  OutsideGrid,   // an end lies outside the grid (cannot happen for the graph's own nodes)
  EndBlocked,    // no cell next to an end can be reached while keeping the rule
  NoPath,        // the search ran out of cells within the length bound
  RuleFailed,    // a path was found but the exact check refused it (see the loss)
};

struct FreeSpaceHop {
  std::vector<geometry::Vec3> points;  // first end, corners, last end
  double length_m = 0.0;
};

struct FreeSpaceResult {
  std::optional<FreeSpaceHop> hop;
  NoPathReason reason = NoPathReason::None;
  std::optional<ReferenceLoss> loss;  // RuleFailed: why the exact check refused the path
  std::size_t expanded = 0;           // cells expanded by the search (work done)
};

class FreeSpace {
 public:
  // `points` are the places hops start and end (surface nodes, launch, landing): the grid
  // covers them and the solids other than the terrain, plus the margin. `solids` are the
  // view's (its distance query measures the cells' distances).
  FreeSpace(const bridge::Solids& solids, const StructureView& view,
            const std::vector<geometry::Vec3>& points, FreeSpaceSettings settings = {});

  // The shortest hop (by the view-weighted length) from `from` to `to` no longer than
  // `max_length_m` that passes StructureView::checkHop, pulled tight. Deterministic.
  FreeSpaceResult plan(const geometry::Vec3& from, const geometry::Vec3& to,
                       double max_length_m) const;

  double cellSize() const { return h_; }
  std::size_t cellCount() const { return inside_.size(); }

 private:
  struct Cell {
    int i = 0, j = 0, k = 0;
  };
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(ny_) +
            static_cast<std::size_t>(j)) * static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(i);
  }
  Cell cellOf(std::size_t index) const;
  geometry::Vec3 centre(std::size_t index) const;
  geometry::Vec3 centre(const Cell& c) const;
  bool inGrid(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < nx_ && j < ny_ && k < nz_;
  }

  void markInside(const bridge::Solids& solids);
  void surfaceRange();

  // The exact distance from a cell's centre to the nearest solid, or the band where that is
  // farther than the band.
  double distance(std::size_t cell) const;
  // Whether the cell's centre is outside every solid and at least `need` from each.
  bool clearOf(std::size_t cell, double need) const;
  // The same at any point, the distance interpolated between the cell centres around it:
  // for pulling a path tight (the exact check follows).
  bool pointClear(const geometry::Vec3& p, double need) const;
  double coarseViewDistance(const geometry::Vec3& p) const;
  std::size_t coarseIndex(int i, int j, int k) const {
    return (static_cast<std::size_t>(coarse_k_[static_cast<std::size_t>(k)]) * cny_ +
            static_cast<std::size_t>(coarse_j_[static_cast<std::size_t>(j)])) * cnx_ +
           static_cast<std::size_t>(coarse_i_[static_cast<std::size_t>(i)]);
  }
  double coarseValue(std::size_t coarse) const;
  double viewFactor(const geometry::Vec3& p) const;
  bool outOfRange(const geometry::Vec3& p) const;
  double viewFactorAt(double view_distance) const;
  bool outOfRangeAt(double view_distance) const;

  struct Ends {
    geometry::Vec3 from, to;
    double from_clearance = 0.0, to_clearance = 0.0;
    double margin = 0.0;
  };
  double need(const Ends& ends, double flown, const geometry::Vec3& p) const;
  double needAt(const Ends& ends, double flown, double to_go) const;
  // `bound`: the longest the cells' path may be.
  std::optional<std::vector<geometry::Vec3>> search(const Ends& ends, double bound,
                                                    std::size_t& expanded,
                                                    NoPathReason& reason) const;
  bool segmentClear(const Ends& ends, const geometry::Vec3& a, const geometry::Vec3& b,
                    double flown) const;
  std::vector<geometry::Vec3> pullTight(const Ends& ends,
                                        const std::vector<geometry::Vec3>& path) const;

  const StructureView& view_;
  FreeSpaceSettings settings_;
  double clearance_m_ = 0.0;  // what the grid keeps in the open
  geometry::Vec3 origin_ = geometry::Vec3::Zero();
  double h_ = 1.0;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<std::uint8_t> inside_;
  // Exact distance from each cell centre to the solids, or band_ where that is farther: every
  // distance a hop's rule can ask about. Computed when first asked (negative until then).
  double band_ = 0.0;
  mutable std::vector<float> exact_;
  // Distance to the nearest inspection surface on a coarse grid (range and view cost).
  geometry::Vec3 coarse_origin_ = geometry::Vec3::Zero();
  double coarse_h_ = 6.0;
  int cnx_ = 0, cny_ = 0, cnz_ = 0;
  mutable std::vector<float> surface_distance_;  // negative: not computed yet
  std::vector<int> coarse_i_, coarse_j_, coarse_k_;  // a fine cell's coarse cell, per axis
  // Search scratch, reused between searches (a stamp marks the cells a search has touched).
  mutable std::vector<float> g_;      // view-weighted cost from the first end
  mutable std::vector<float> flown_;  // length flown from the first end (the end rule's s)
  mutable std::vector<std::int32_t> parent_;
  mutable std::vector<std::uint32_t> stamp_;
  mutable std::uint32_t search_id_ = 0;
};

}  // namespace bi::planning
