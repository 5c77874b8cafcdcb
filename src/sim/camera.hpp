#pragma once
// Camera coverage: every inspection surface carries a grid of cells; a cell becomes covered when
// a frame images it inside the frustum, unoccluded (ray cast), within the incidence limit and
// finer than the required ground sample distance. The camera hangs in a gimbal (Gimbal) that
// the autonomy points, or that holds one of the fixed modes.

#include <cstdint>
#include <string>
#include <vector>

#include "bridge/surfaces.hpp"
#include "core/messages.hpp"
#include "geometry/types.hpp"
#include "sim/config.hpp"
#include "sim/world.hpp"

namespace bi::sim {

struct SurfaceCoverage {
  std::string id;
  std::size_t cells = 0;
  std::size_t covered = 0;
  double coverage_pct = 0.0;  // 100 · covered / cells; 0 for a surface without cells
};

// Where the gimbal points the optical axis, rad: pitch above the horizon (+pi/2 straight up),
// yaw relative to the body's heading, counter-clockwise seen from above.
struct GimbalState {
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
};

// The gimbal's mechanics: a command sets the set point (clamped to the limits, yaw wrapped to
// (-pi, pi] first), each axis slews towards it at the rate limit. In a fixed mode the state is
// that mode's and commands are ignored; a command with a non-finite angle is ignored whole (a
// corrupt message must not steer the camera), so the last set point stands.
class Gimbal {
 public:
  explicit Gimbal(const CameraConfig& config);

  void command(const msg::GimbalCommand& command);
  // Moves the state towards the set point for dt seconds; no-op for dt <= 0 or non-finite.
  void step(double dt);

  const GimbalState& state() const { return state_; }
  const GimbalState& setPoint() const { return set_point_; }

 private:
  bool commanded_ = true;
  double pitch_min_ = 0.0;
  double pitch_max_ = 0.0;
  double yaw_max_ = 0.0;
  double rate_ = 0.0;  // rad/s
  GimbalState state_;
  GimbalState set_point_;
};

// The camera's optical frame in the world: the gimbal keeps it level in roll and holds its
// pitch and heading in the world whatever the body's roll and pitch. A fixed mode looks
// forward along the body's heading, straight up or straight down (and ignores `gimbal`);
// commanded, the optical axis is cos(p)·(cos h, sin h, 0) + sin(p)·z with h the body's yaw plus
// the gimbal's, and the image x axis (sin h, −cos h, 0) is level.
struct CameraFrame {
  geometry::Vec3 position = geometry::Vec3::Zero();
  geometry::Vec3 forward = geometry::Vec3::UnitX();  // optical axis
  geometry::Vec3 right = -geometry::Vec3::UnitY();   // image x
  geometry::Vec3 down = -geometry::Vec3::UnitZ();    // image y
};
CameraFrame cameraFrame(const CameraConfig& config, const geometry::Isometry3& body_pose,
                        const GimbalState& gimbal = {});

// Ground sample distance, m, where a pinhole camera (the config's linear field of view) with
// `ifov` rad per pixel at the image centre images `point` on a surface with unit normal
// `normal`: the longer side of one pixel's footprint there. Looking straight at a flat face it
// is ifov · depth everywhere in the frame (a linear lens maps a parallel plane uniformly);
// obliquely, the side along the tilt stretches. +inf for a point behind the camera or seen
// edge-on.
double groundSampleDistance(const CameraFrame& frame, double ifov, const geometry::Vec3& point,
                            const geometry::Vec3& normal);

class CameraCoverage {
 public:
  // Validates the config; throws InputError when the grids would exceed 20 million cells.
  // A surface's cells lie on its polygon's plane; with `world`, the cells of a polygon that is
  // not flat (a haunched soffit follows the girder's curve, up to metres off its best plane)
  // are moved along the normal onto the structure's face, where the camera really sees it.
  CameraCoverage(const CameraConfig& config, const bridge::Surfaces& surfaces,
                 const World* world = nullptr);

  // One frame from the body pose and gimbal state; returns how many cells it newly covered.
  std::size_t capture(const World& world, const geometry::Isometry3& body_pose,
                      const GimbalState& gimbal = {});

  std::vector<SurfaceCoverage> coverage() const;
  std::size_t totalCells() const;
  std::size_t totalCovered() const;
  const CameraConfig& config() const { return config_; }
  std::uint64_t rayCasts() const { return ray_casts_; }
  // The farthest a cell can be and still meet max_gsd_mm anywhere in the frame (at the
  // frame's corner a face turned towards the ray images finer than at the centre).
  double maxRange() const { return max_range_; }

 private:
  struct Grid {
    std::string id;
    geometry::Vec3 origin = geometry::Vec3::Zero();  // cell (0, 0) corner
    geometry::Vec3 u = geometry::Vec3::UnitX();
    geometry::Vec3 v = geometry::Vec3::UnitY();
    geometry::Vec3 normal = geometry::Vec3::UnitZ();  // outward
    int nu = 0;
    int nv = 0;
    std::vector<std::uint8_t> state;  // 0 outside the polygon, 1 not yet covered, 2 covered
    // Per cell, how far the face lies off the plane along the normal (empty: flat), and the
    // largest such distance.
    std::vector<float> lift;
    double max_lift = 0.0;
    std::size_t cells = 0;
    std::size_t covered = 0;
  };

  void liftOntoFace(const World& world, const std::vector<geometry::Vec3>& ring, Grid& grid);

  CameraConfig config_;
  std::vector<Grid> grids_;
  double tan_half_h_ = 0.0;
  double tan_half_v_ = 0.0;
  double ifov_ = 0.0;  // rad per pixel at the image centre
  double cos_incidence_ = 0.0;
  double max_range_ = 0.0;
  std::uint64_t ray_casts_ = 0;
};

}  // namespace bi::sim
