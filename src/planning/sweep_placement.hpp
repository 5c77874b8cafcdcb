#pragma once
// Where each sweep is flown. A surface's nominal sweep (its standoff, and for a girder face the
// altitude below the top edge) can pass near another solid: the deck's overhang above a
// leaning web, an abutment seat or a pier head under a sweep's end, the terrain under a column's
// foot. Every sweep the plan flies keeps `clearance_m` from every solid over its whole length;
// where the nominal one does not, the sweep is moved (a girder's up or down on its face,
// farther out up to the camera's resolution limit) or shortened (the part not flown is named),
// and a surface no clear placement can image is refused with the reason, so the rest can be
// planned (docs/planning.md, "Sweep placement").

#include <optional>
#include <string>
#include <vector>

#include "bridge/surfaces.hpp"
#include "geometry/types.hpp"
#include "planning/plan.hpp"
#include "planning/structure_view.hpp"

namespace bi::planning {

struct SweepRules {
  // Least distance from a sweep to any solid: above the supervisor's 2.5 m back-away distance,
  // so a sweep flown as planned never triggers it. 0: no placement (nominal sweeps).
  double clearance_m = 3.0;
  // The farthest a sweep may be from its surface: where the inspection camera still resolves
  // the surface finely enough (docs/planning.md derives the default, 6.2 m, from the default
  // camera: 3 mm/px across 3840 px and 85.8 deg). A surface whose nominal standoff is farther
  // is never moved out.
  double max_standoff_m = 6.2;
  // The most oblique the camera may look at a surface and still count it imaged (the mission
  // camera's max_incidence_deg; 45 deg for the default camera): bounds a girder sweep moved
  // off its face, which images the web looking up at it (docs/planning.md, "Sweep placement").
  double max_incidence_rad = 0.7853981633974483;
  // The search grid for moves, m.
  double step_m = 0.25;
};

// The farthest standoff at which a camera of `width_px` pixels across a horizontal field of
// view `horizontal_fov_rad` still images at `max_gsd_m` per pixel, looking square on.
double resolutionLimitedStandoff(double width_px, double horizontal_fov_rad, double max_gsd_m);

struct SweepPlacement {
  double standoff_m = 0.0;                 // as flown
  std::optional<double> below_top_m;       // girder faces: altitude below the top edge, as flown
  double not_flown_m = 0.0;                // of the sweep's length, shortened away at its ends
  double clearance_m = 0.0;                // the flown sweep's least distance to any solid
  std::optional<geometry::Vec3> closest;   // where on the sweep that is
  std::string adjusted_because;            // empty: flown as the description puts it
  // A girder sweep that leaves its face for part of the way (below the web's bottom edge, or
  // nearer than the description's standoff): there the horizontal scan no longer cuts the web
  // and the camera images the whole of it looking up (Leg::off_face).
  bool off_face = false;
};

struct PlacedSweeps {
  bridge::Surfaces surfaces;                // the surfaces kept, nodes where their sweeps are
  std::vector<SweepPlacement> placements;   // one per kept surface, in the same order
  std::vector<SurfaceRefusal> refused;      // surfaces no clear placement can image
  double seconds = 0.0;                     // wall time placing them (benchmarks)
};

// Without solids (a photo description) every sweep is kept as it is, its clearance unknown
// (+inf). Node ids are kept, so a plan's node numbers are the description's.
// `solids` (may be null) only names the part a sweep passes near, for the messages.
PlacedSweeps placeSweeps(const bridge::Surfaces& surfaces, const StructureView& view,
                         const SweepRules& rules, const bridge::Solids* solids);

}  // namespace bi::planning
