#pragma once
// A point-mass drone with yaw in front of one idealised bridge surface, for closed-loop tests of
// the routines without the simulator: commands are body-frame velocities reached through a
// first-order lag; the synthetic SurfaceFix is computed exactly from the pose (plus optional
// seeded noise), with perception's sign conventions (perception/types.hpp).

#include <cmath>
#include <random>

#include "core/messages.hpp"
#include "geometry/types.hpp"
#include "perception/types.hpp"

namespace bi::test {

// The scene: a side face in the plane y = 0 (girder web from z = girder_bottom to girder_top;
// a column of `column_width` centred on x = column_x), a soffit at z = soffit_z spanning
// y ∈ [soffit_y_near, soffit_y_far], a deck at z = deck_z spanning the same y.
struct Scene {
  double girder_top = 20.0;
  double column_x = 30.0;
  double column_width = 2.0;
  double soffit_z = 20.0;
  double deck_z = 22.0;
  double slab_y_near = -3.0;
  double slab_y_far = 3.0;
  bool left_face = false;  // the side face seen from +y (the drone facing −y)
};

struct PlantState {
  geometry::Vec3 position = geometry::Vec3::Zero();  // world
  double yaw = 0.5 * geometry::kPi;                  // world, rad
  geometry::Vec3 velocity_body = geometry::Vec3::Zero();
};

class KinematicPlant {
 public:
  KinematicPlant(Scene scene, PlantState state, double lag_s = 0.3, double noise_m = 0.0,
                 unsigned seed = 1)
      : scene_(scene), state_(state), lag_s_(lag_s), noise_m_(noise_m), rng_(seed) {}

  void apply(const msg::VelocityCommand& command, double dt_s) {
    const double a = lag_s_ > 0.0 ? std::min(1.0, dt_s / lag_s_) : 1.0;
    state_.velocity_body += a * (command.linear_body - state_.velocity_body);
    const geometry::Vec3 world =
        Eigen::AngleAxisd(state_.yaw, geometry::Vec3::UnitZ()) * state_.velocity_body;
    state_.position += world * dt_s;
    state_.yaw = geometry::wrapAngle(state_.yaw + command.yaw_rate * dt_s);
  }

  perception::SurfaceFix fix(perception::SurfaceKind kind) {
    perception::SurfaceFix fix;
    fix.kind = kind;
    fix.valid = true;
    fix.status = perception::FixStatus::kValid;
    const geometry::Vec3& p = state_.position;
    const double facing = scene_.left_face ? -0.5 * geometry::kPi : 0.5 * geometry::kPi;
    switch (kind) {
      case perception::SurfaceKind::kGirder:
      case perception::SurfaceKind::kColumn: {
        fix.standoff_m = std::abs(p.y()) + noise();
        fix.heading_valid = true;
        fix.heading_error_rad = geometry::wrapAngle(facing - state_.yaw);
        // Offsets along the face line, towards body +y: world −x on the right face, +x on the left.
        const double along = scene_.left_face ? 1.0 : -1.0;
        fix.top = {true, scene_.girder_top - p.z() + noise()};
        fix.centre = {true, along * (scene_.column_x - p.x()) + noise()};
        fix.left = {true, fix.centre.offset_m + 0.5 * scene_.column_width};
        fix.right = {true, fix.centre.offset_m - 0.5 * scene_.column_width};
        break;
      }
      case perception::SurfaceKind::kBottom:
      case perception::SurfaceKind::kTop: {
        const bool bottom = kind == perception::SurfaceKind::kBottom;
        fix.standoff_m = (bottom ? scene_.soffit_z - p.z() : p.z() - scene_.deck_z) + noise();
        // Facing +y, body +x is world +y: the near slab edge lies at y_near − y ahead.
        fix.bottom = {true, scene_.slab_y_near - p.y() + noise()};
        fix.top = {true, scene_.slab_y_far - p.y() + noise()};
        break;
      }
    }
    return fix;
  }

  const PlantState& state() const { return state_; }

 private:
  double noise() { return noise_m_ > 0.0 ? std::normal_distribution<double>(0.0, noise_m_)(rng_) : 0.0; }

  Scene scene_;
  PlantState state_;
  double lag_s_;
  double noise_m_;
  std::mt19937_64 rng_;
};

}  // namespace bi::test
