#pragma once
// Seeded bridge scenes for the perception tests and benchmarks, in each scanner's plane frame
// (drone at the origin): a box girder beside the drone, a column in front of it, the soffit
// above, the deck below, with optional clutter. Each scene states its truth.

#include <random>
#include <vector>

#include "synthetic_scan.hpp"

namespace bi::test {

struct GirderTruth {
  double standoff_m = 4.5;  // horizontal distance to the web
  double heading_rad = 0.0; // the web's normal in the horizontal scan
  double top_m = 2.0;       // web top (deck underside) above the drone
  double bottom_m = -1.5;   // web bottom (soffit corner)
};

struct Clutter {
  bool ground = false;
  double ground_depth_m = 8.0;  // ground this far below the drone
  bool vegetation = false;
  bool second_girder = false;
  bool column_behind = false;
  double column_setback_m = 0.6;  // column face behind the web face
  double second_girder_setback_m = 2.0;
};

// The girder's cross-section in the vertical scan plane (x–z) and the web at the drone's
// height in the horizontal plane (x–y), for a drone yawed so the web normal is at `heading`.
struct GirderScene {
  std::vector<Wall> vertical;
  std::vector<Wall> horizontal;
  GirderTruth truth;
};

inline GirderScene makeGirderScene(const GirderTruth& truth, const Clutter& clutter,
                                   std::mt19937_64& rng) {
  GirderScene scene;
  scene.truth = truth;
  const double c = std::cos(truth.heading_rad);
  const double d = truth.standoff_m / c;  // the web cuts the vertical plane obliquely
  const double box = 5.0 / c;
  const double overhang = 1.2 / c;
  const double deck = 0.25;
  // Box girder: web, soffit, far web, and the deck slab with its overhang.
  addBox(scene.vertical, d, truth.bottom_m, d + box, truth.top_m);
  addBox(scene.vertical, d - overhang, truth.top_m, d + box + overhang, truth.top_m + deck);
  if (clutter.ground) {
    scene.vertical.push_back({{-60.0, -clutter.ground_depth_m}, {60.0, -clutter.ground_depth_m}});
  }
  if (clutter.column_behind) {
    const double bottom = clutter.ground ? -clutter.ground_depth_m : truth.bottom_m - 12.0;
    addBox(scene.vertical, d + clutter.column_setback_m / c, bottom, d + box * 0.6, truth.bottom_m);
  }
  if (clutter.second_girder) {
    // Another girder behind and lower (a parallel bridge): a web of the expected shape.
    const double x = d + clutter.second_girder_setback_m / c;
    addBox(scene.vertical, x, truth.bottom_m - 6.0, x + box, truth.bottom_m - 2.5);
  }
  if (clutter.vegetation) {
    const double floor = clutter.ground ? -clutter.ground_depth_m : truth.bottom_m - 6.0;
    addVegetation(scene.vertical, {0.8, floor}, {d - 0.5, floor + 2.5}, 40, rng);
  }
  // Horizontal plane: the web runs far to both sides; a second girder behind is hidden.
  std::vector<Wall> flat;
  flat.push_back({{truth.standoff_m, -40.0}, {truth.standoff_m, 40.0}});
  if (clutter.vegetation) addVegetation(flat, {-6.0, -8.0}, {-1.0, 8.0}, 40, rng);
  scene.horizontal = rotated(flat, truth.heading_rad);
  return scene;
}

struct ColumnTruth {
  double standoff_m = 4.5;
  double heading_rad = 0.0;
  double centre_m = 0.0;   // column centre along the face, +y
  double width_m = 2.0;
  double girder_bottom_m = 3.0;  // the girder's soffit above the drone, vertical scan
};

struct ColumnScene {
  std::vector<Wall> horizontal;
  std::vector<Wall> vertical;
  ColumnTruth truth;
};

inline ColumnScene makeColumnScene(const ColumnTruth& truth, const Clutter& clutter,
                                   std::mt19937_64& rng) {
  ColumnScene scene;
  scene.truth = truth;
  std::vector<Wall> flat;
  const double half = 0.5 * truth.width_m;
  addBox(flat, truth.standoff_m, truth.centre_m - half, truth.standoff_m + 1.5,
         truth.centre_m + half);
  if (clutter.column_behind) {  // the next column of a twin pier, behind and aside
    addBox(flat, truth.standoff_m + 6.0, truth.centre_m + 3.0, truth.standoff_m + 7.5,
           truth.centre_m + 3.0 + truth.width_m);
  }
  if (clutter.vegetation) addVegetation(flat, {-6.0, -8.0}, {-1.0, 8.0}, 40, rng);
  scene.horizontal = rotated(flat, truth.heading_rad);
  const double c = std::cos(truth.heading_rad);
  const double d = truth.standoff_m / c;
  const double ground = clutter.ground ? -clutter.ground_depth_m : -20.0;
  addBox(scene.vertical, d, ground, d + 1.5 / c, truth.girder_bottom_m);
  // The girder above overhangs the column towards the drone.
  addBox(scene.vertical, d - 1.0, truth.girder_bottom_m, d + 5.0, truth.girder_bottom_m + 3.0);
  if (clutter.ground) scene.vertical.push_back({{-60.0, ground}, {60.0, ground}});
  return scene;
}

}  // namespace bi::test
