#pragma once
// The inspection plan: what the supervisor executes. It carries only what the drone can act on
// (surfaces by id, the routine to run, where each leg starts and ends as the planner expected
// it) and never anything from ground truth the drone could not know in flight.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bridge/surfaces.hpp"
#include "geometry/types.hpp"

namespace bi::planning {

// Node ids of the two points that are not surface nodes. Surface nodes are 1-based (the paper's
// numbers), so these never collide with them.
inline constexpr int kLaunchNodeId = 0;
inline constexpr int kLandingNodeId = -1;

enum class LegKind {
  Inspect,  // sweep the surface with its routine, camera recording: covers it
  Transit,  // follow an already planned surface with its routine, inspecting nothing
  Hop,      // a short straight flight between nodes, structure kept within LiDAR range
};
std::string_view toString(LegKind kind);
std::optional<LegKind> legKindFromString(std::string_view text);

struct PlanNode {
  int id = 0;  // surface node id, or kLaunchNodeId / kLandingNodeId
  geometry::Vec3 position = geometry::Vec3::Zero();  // world frame, m (scaled from a photo)
};

struct Leg {
  LegKind kind = LegKind::Inspect;
  // Inspect/Transit: the surface swept. Hop: the surface whose node the hop arrives at (empty
  // when it arrives at the landing point).
  std::string surface;
  std::optional<bridge::Routine> routine;  // none for a hop
  PlanNode entry;
  PlanNode exit;
  // Inspect/Transit: the distance the routine holds from the surface (the bridge description's
  // standoff for the surface); 0 for a hop.
  double standoff_m = 0.0;
  // Inspect/Transit over a soffit or deck (a whole span or one lane of it): the horizontal
  // distances from the sweep line to the slab's two edges, left = +y, right = -y (the slab's
  // edges, which the vertical LiDAR sees, not the lane's), averaged over the sweep, from the
  // bridge description. The B*/T* routines hold their lateral distance from one of them. None
  // for girders, columns, hops, and surfaces from a photo.
  std::optional<bridge::SlabEdges> slab_edges;
  // Inspect/Transit along a girder face: how far the face runs on past the exit node, along
  // the sweep (0 where the next span's sweep begins; metres where the sweep ends short of an
  // abutment seat). The routine ends when the LiDAR sees the face's end this far ahead.
  // Up or down a column: the same along the climb, negative when the exit node lies past the
  // face's end (a column's top node sits at the girder's sweep height, metres above the pier's
  // head, where CU's end cue fires). None for slabs and hops.
  std::optional<double> surface_beyond_exit_m;
  // Inspect/Transit, with the bridge's solids known: the least distance from the sweep as the
  // routine flies it (along the girder's top edge, the slab's own curve, up the column) to any
  // solid (girder, deck, column, abutment, terrain), and where. The planner places every sweep
  // at least PlannerOptions::sweeps.clearance_m clear (sweep_placement.hpp).
  std::optional<double> sweep_clearance_m;
  std::optional<geometry::Vec3> sweep_closest;
  // Girder faces: the altitude below the girder's top edge (the deck top) the GR/GL routine
  // holds on this leg: the description's sweep_below_top_m, or where the planner moved it.
  std::optional<double> below_top_m;
  // Inspect/Transit: why the sweep is not where the description puts it (moved up or down its
  // face, farther out, shortened), empty when it is; and how much of its nominal length is not
  // flown (shortened away at its ends), m.
  std::string adjusted_because;
  double not_flown_m = 0.0;
  // Girder faces: the sweep leaves its face for part of the way (below the web's bottom edge,
  // or nearer than the description's standoff under a deep overhang): there the horizontal
  // scan no longer cuts the web, and the camera images it looking up (docs/planning.md,
  // "Sweep placement"). The routine holds the leg's standoff and below_top_m all the same.
  bool off_face = false;
  // Corners a hop turns at, in order (empty: a straight line from entry to exit).
  std::vector<geometry::Vec3> waypoints;
  // Where the leg flies, world frame: entry, the hop's corners, exit (an inspect or transit
  // leg: its two nodes; the routine follows the surface between them).
  std::vector<geometry::Vec3> path;
  // With the bridge's solids known: the least distance from `path` to any solid, m.
  std::optional<double> clearance_m;
  double length_m = 0.0;
  double duration_s = 0.0;  // at the plan's nominal speed

  bool inspect() const { return kind == LegKind::Inspect; }
};

// A surface the plan leaves out, and why (no sweep placement images it clear of the solids).
struct SurfaceRefusal {
  std::string surface;
  std::string reason;
};

enum class PlanStatus {
  Optimal,   // the solver proved no cheaper order exists
  Feasible,  // the best order found within the time limit, not proven optimal
};
std::string_view toString(PlanStatus status);
std::optional<PlanStatus> planStatusFromString(std::string_view text);

struct Plan {
  std::string bridge;       // the bridge's name
  bool from_model = true;   // false: distances scaled from a side-view photo
  std::optional<geometry::Vec3> launch;
  std::optional<geometry::Vec3> landing;
  double nominal_speed_mps = 0.5;

  std::vector<Leg> legs;    // in flight order
  // The solver's answer: one entry node per surface, in visiting order (the paper's 1, 2, 8, 4, 5).
  std::vector<int> tour;
  // The same expanded to entry/exit pairs (the paper's 1, 6, 2, 7, 8, 3, 4, 9, 5, 10).
  std::vector<int> nodes;

  double cost = 0.0;        // GTSP objective: sweeps plus transitions, m
  double length_m = 0.0;    // all legs
  double duration_s = 0.0;  // all legs at the nominal speed
  PlanStatus status = PlanStatus::Feasible;
  std::string solver;       // which algorithm answered ("exact", "lns")
  double solve_time_s = 0.0;

  // Requested surfaces the plan does not inspect, each with the reason.
  std::vector<SurfaceRefusal> refused;

  // The inspect legs' surfaces in order: the order the bridge gets covered.
  std::vector<std::string> inspectionOrder() const;
};

// One line per inspect or transit leg whose sweep passes nearer than `clearance_m` to the
// structure (Leg::sweep_clearance_m), saying which and where: a user reads them before flying.
// `bridgeinspect plan` and `simulate` print them for the supervisor's default back-away
// distance, kSweepWarningClearance_m.
inline constexpr double kSweepWarningClearance_m = 2.5;
std::vector<std::string> sweepClearanceWarnings(const Plan& plan,
                                                double clearance_m = kSweepWarningClearance_m);

// One line per surface the plan refused ("warning: ...") and per inspect leg whose sweep the
// planner moved or shortened ("note: ..."), for a user to read before flying.
std::vector<std::string> placementNotes(const Plan& plan);

}  // namespace bi::planning
