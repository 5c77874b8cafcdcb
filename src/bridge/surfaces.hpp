#pragma once
// The inspection surfaces of a bridge: what the planner plans over and what camera coverage is
// measured on. Produced by the bridge module from either description form (model or photo).
//
// Conventions (docs/conventions.md): world x runs along the bridge axis from the first
// support, y across it (+y = the bridge's left side when looking along +x), z up.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/mesh.hpp"
#include "geometry/polygon.hpp"

namespace bi::bridge {

enum class SurfaceKind { Girder, Column, Bottom, Top };

// Which face of the bridge a surface belongs to. A column has a face too: the side it is
// inspected from (its left or right face, the ones a side-face sweep sees).
enum class Face { Left, Right, Bottom, Top };

// The eight local navigation routines of the paper.
//   GR/GL: along a girder face, moving to the drone's right/left while facing the face.
//   CU/CD: up/down a column face.
//   BR/BL: under the soffit, moving to the drone's right/left (see docs/conventions.md).
//   TR/TL: over the deck, moving to the drone's right/left.
enum class Routine { GR, GL, CU, CD, BR, BL, TR, TL };

std::string_view toString(SurfaceKind kind);
std::string_view toString(Face face);
std::string_view toString(Routine routine);
std::optional<SurfaceKind> surfaceKindFromString(std::string_view text);
std::optional<Face> faceFromString(std::string_view text);
std::optional<Routine> routineFromString(std::string_view text);

// An entry/exit node: one end of a surface's sweep, at standoff from the surface.
struct Node {
  int id = 0;  // 1-based, unique over all surfaces of one Surfaces (the paper's node numbers)
  geometry::Vec3 position = geometry::Vec3::Zero();  // world frame, metres; or scaled pixels
};

// Horizontal distances from a slab sweep's line to the slab's own two edges (the soffit's or
// the deck's, the edges the vertical LiDAR sees; not a lane's), averaged over the sweep's
// length. The soffit and deck routines hold their lateral distance from one of these.
struct SlabEdges {
  double left_m = 0.0;   // to the +y edge
  double right_m = 0.0;  // to the -y edge
};

struct Surface {
  std::string id;  // "A", "B", "TOP-B.2", ... (docs/bridge-format.md, "Surface ids")
  SurfaceKind kind = SurfaceKind::Girder;
  Face face = Face::Right;
  geometry::Polygon3 polygon;  // the surface itself, vertices counter-clockwise seen from outside
  geometry::Vec3 outward_normal = geometry::Vec3::UnitY();  // unit, pointing away from the solid
  double standoff_m = 4.5;     // distance of the sweep from the surface
  // nodes[0] and nodes[1] are the two ends of the sweep; routines[i] sweeps from nodes[i] to
  // nodes[1 - i] (e.g. a column: nodes[0] at the foot, routines[0] = CU).
  std::array<Node, 2> nodes;
  std::array<Routine, 2> routines{Routine::GR, Routine::GL};
  // Index along the bridge: the support index for a column, the span index for the others.
  int index_along_bridge = 0;
  // Soffit and deck surfaces of the model form (a whole span or one lane of it); none for
  // girders, columns and the photo form.
  std::optional<SlabEdges> slab_edges;
  // Girder faces: how far below the girder's top edge (the deck top) the sweep flies, the
  // altitude the GR/GL routines hold (the description's inspect.sweep_below_top_m). None for
  // the other kinds.
  std::optional<double> sweep_below_top_m;
};

struct Surfaces {
  std::vector<Surface> surfaces;
  // True when positions are in metres from a 3D model; false when scaled from a photo
  // (then y is 0 and the scale error of the photo applies).
  bool from_model = true;

  const Surface* find(std::string_view id) const;
};

// What each tag in the solid mesh is: lets the simulator tell a column hit from terrain.
enum class SolidKind : std::uint8_t { Girder, Deck, Column, Abutment, Terrain, Clutter };
std::string_view toString(SolidKind kind);

struct SolidPart {
  SolidKind kind = SolidKind::Girder;
  std::string name;  // "girder span 2", "column C", "terrain"
};

// The bridge as closed solids for ray casting. mesh.tags[i] indexes `parts`.
struct Solids {
  geometry::TriangleMesh mesh;
  std::vector<SolidPart> parts;
};

}  // namespace bi::bridge
