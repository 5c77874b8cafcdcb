#pragma once
// The photo form of a bridge description (docs/bridge-format.md, "Photo form"): the paper's
// field practice of outlining the surfaces of one side face on a side-view photo. Pixel
// coordinates map to the world by a scale and an origin:
//   right face: x = (u - u0) * s,  left face: x = (u0 - u) * s,  z = datum_z + (v0 - v) * s,
//   y = face_y_m (the photo has no depth).

#include <optional>
#include <string>
#include <vector>

#include "bridge/model.hpp"
#include "core/yaml_reader.hpp"
#include "geometry/polygon.hpp"

namespace bi::bridge {

struct PhotoOutline {
  SurfaceKind kind = SurfaceKind::Girder;  // girder or column
  geometry::Polygon2 pixels;               // (u right, v down), as drawn on the photo
  SourceLocation where;
};

struct PhotoDescription {
  std::string name;
  Face face = Face::Right;
  double m_per_px = 1.0;
  geometry::Vec2 origin_px = geometry::Vec2::Zero();
  double datum_z_m = 0.0;
  double face_y_m = 0.0;
  Inspection inspection;  // standoffs, sweep altitude and foot clearance; faces = `face`
  std::vector<PhotoOutline> outlines;
  std::optional<geometry::Vec3> launch;

  // Pixel → world (x, z) in metres.
  geometry::Vec2 toWorld(const geometry::Vec2& pixel) const;
};

// Reads and checks the photo form; throws bi::InputError.
PhotoDescription readPhoto(const yaml::MapReader& root);

// Surfaces of the photographed face: ids by position along the bridge, nodes at standoff off
// the plane y = face_y_m (docs/bridge-format.md).
Surfaces buildSurfaces(const PhotoDescription& photo);

}  // namespace bi::bridge
