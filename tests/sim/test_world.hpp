#pragma once
// Small hand-built worlds for the simulator tests.

#include <memory>

#include "bridge/surfaces.hpp"
#include "geometry/mesh.hpp"
#include "sim/config.hpp"
#include "sim/world.hpp"

namespace bi::sim::test {

// A wall (box) occupying x in [x0, x0 + thickness], y in [y_min, y_max], z in [z_min, z_max].
inline bridge::Solids wallSolids(double x0, double y_min, double y_max, double z_min,
                                 double z_max, double thickness = 1.0) {
  bridge::Solids solids;
  solids.parts.push_back({bridge::SolidKind::Girder, "wall"});
  geometry::appendBox(solids.mesh, {x0, y_min, z_min}, {x0 + thickness, y_max, z_max}, 0);
  return solids;
}

inline std::shared_ptr<const World> makeWorld(bridge::Solids solids) {
  return std::make_shared<const World>(std::move(solids));
}

// The wall's face at x = x0 as an inspection surface seen from −x.
inline bridge::Surfaces wallFace(double x0, double y_min, double y_max, double z_min,
                                 double z_max) {
  bridge::Surfaces surfaces;
  bridge::Surface face;
  face.id = "A";
  face.outward_normal = -geometry::Vec3::UnitX();
  // Counter-clockwise seen from −x.
  face.polygon.vertices = {{x0, y_max, z_min}, {x0, y_min, z_min}, {x0, y_min, z_max},
                           {x0, y_max, z_max}};
  surfaces.surfaces.push_back(face);
  return surfaces;
}

// A slab occupying x in [x_min, x_max], y in [y_min, y_max], z in [z, z + 1], and its soffit
// (the face at z, seen from below) as an inspection surface.
inline bridge::Solids slabSolids(double x_min, double x_max, double y_min, double y_max, double z) {
  bridge::Solids solids;
  solids.parts.push_back({bridge::SolidKind::Deck, "deck"});
  geometry::appendBox(solids.mesh, {x_min, y_min, z}, {x_max, y_max, z + 1.0}, 0);
  return solids;
}

inline bridge::Surfaces soffitFace(double x_min, double x_max, double y_min, double y_max,
                                   double z) {
  bridge::Surfaces surfaces;
  bridge::Surface soffit;
  soffit.id = "S";
  soffit.kind = bridge::SurfaceKind::Bottom;
  soffit.outward_normal = -geometry::Vec3::UnitZ();
  // Counter-clockwise seen from below.
  soffit.polygon.vertices = {{x_min, y_min, z}, {x_min, y_max, z}, {x_max, y_max, z},
                             {x_max, y_min, z}};
  surfaces.surfaces.push_back(soffit);
  return surfaces;
}

// A LiDAR without noise, quantisation or dropouts, for exact geometry checks.
inline LidarConfig exactLidar(LidarConfig config) {
  config.noise_sigma_m = 0.0;
  config.resolution_m = 0.0;
  config.dropout_probability = 0.0;
  return config;
}

// A vehicle whose autopilot knows its velocity exactly, for checks against PX4's ideal loop.
inline VehicleConfig perfectEstimate(VehicleConfig config) {
  config.velocity_noise_sigma_mps = 0.0;
  config.velocity_bias_sigma_mps = 0.0;
  config.imu_attitude_noise_deg = 0.0;
  config.imu_yaw_rate_noise_deg_s = 0.0;
  return config;
}

}  // namespace bi::sim::test
