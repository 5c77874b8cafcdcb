#pragma once
// A scripted side face for supervisor tests, without the simulator: two columns (x = 0 and
// x = 30, 2 m wide, ground to z = 16) under a girder web (z 16–20, x −1…31) in the plane y = 0,
// seen from −y. The drone is the kinematic plant of the control tests; perception is replaced
// by exact fixes and cues computed from its pose, as perception's contract defines them, and
// the raw scans the clearance check reads are drawn from the same geometry.

#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "../control/kinematic_plant.hpp"
#include "core/messages.hpp"
#include "perception/perception.hpp"
#include "planning/plan.hpp"

namespace bi::test {

inline constexpr double kGirderBottom = 16.0;
inline constexpr double kGirderTop = 20.0;
inline constexpr std::array<double, 2> kColumns{0.0, 30.0};

inline msg::LaserScan emptyScan(double stamp) {
  msg::LaserScan scan;
  scan.stamp_s = stamp;
  scan.angle_min = -geometry::kPi;
  scan.angle_increment = 2.0 * geometry::kPi / 360.0;
  scan.range_min = 0.1;
  scan.range_max = 40.0;
  scan.scan_time = 0.2;
  scan.ranges.assign(360, std::numeric_limits<float>::quiet_NaN());
  return scan;
}

inline double bearing(const msg::LaserScan& scan, std::size_t i) {
  return scan.angle_min + static_cast<double>(i) * scan.angle_increment;
}

class ScriptedWorld {
 public:
  explicit ScriptedWorld(geometry::Vec3 start, double yaw = 0.5 * geometry::kPi)
      : plant_(Scene{}, {start, yaw, geometry::Vec3::Zero()}) {}

  const geometry::Vec3& position() const { return plant_.state().position; }
  // Farther than this from the face, perception has no points of it (its region of interest).
  void setFaceRange(double range_m) { face_range_m_ = range_m; }
  // A flat surface this far straight below in the vertical scan (the deck_below cue), as over
  // the deck; NaN: none.
  void setDeckBelow(double distance_m) { deck_below_m_ = distance_m; }
  double yaw() const { return plant_.state().yaw; }
  void apply(const msg::VelocityCommand& command, double dt) { plant_.apply(command, dt); }
  void teleport(const geometry::Vec3& p) {
    PlantState s = plant_.state();
    s.position = p;
    plant_ = KinematicPlant(Scene{}, s);
  }

  static bool onColumn(double x, double half) {
    for (const double c : kColumns) {
      if (std::abs(x - c) < half) return true;
    }
    return false;
  }
  static double nearestColumn(double x) {
    return std::abs(x - kColumns[0]) < std::abs(x - kColumns[1]) ? kColumns[0] : kColumns[1];
  }

  // What perception would report looking for `kind`.
  perception::PerceptionResult perceive(perception::SurfaceKind kind) const {
    perception::PerceptionResult r;
    const geometry::Vec3& p = position();
    const double standoff = -p.y();
    perception::SurfaceFix& fix = r.fix;
    fix.kind = kind;
    fix.status = perception::FixStatus::kNoSurface;
    const double heading = geometry::wrapAngle(0.5 * geometry::kPi - yaw());
    if (standoff > face_range_m_) {
      fix.status = perception::FixStatus::kNoPoints;
    } else if (kind == perception::SurfaceKind::kColumn && p.z() < kGirderBottom + 0.5 &&
        onColumn(p.x(), 2.5)) {
      const double c = nearestColumn(p.x());
      fix.valid = true;
      fix.centre = {true, p.x() - c};
      fix.left = {true, p.x() - c + 1.0};
      fix.right = {true, p.x() - c - 1.0};
    } else if (kind == perception::SurfaceKind::kGirder && p.z() > 13.0 && p.z() < 22.0 &&
               p.x() > -1.0 && p.x() < 31.0) {
      fix.valid = true;
      fix.top = {true, kGirderTop - p.z()};
      fix.bottom = {true, kGirderBottom - p.z()};
      // The web's ends in the horizontal scan, seen from −y facing +y: body +y is world −x.
      fix.left = {true, p.x() + 1.0};
      fix.right = {true, -(31.0 - p.x())};
    }
    if (fix.valid) {
      fix.status = perception::FixStatus::kValid;
      fix.standoff_m = standoff;
      fix.heading_valid = true;
      fix.heading_error_rad = heading;
    }
    perception::Cues& cues = r.cues;
    cues.horizontal_points = 100;
    cues.vertical_points = 100;
    if (p.z() >= kGirderBottom + 0.2) cues.girder_in_horizontal = {true, 1.0, 32.0};
    if (p.z() > kGirderBottom && onColumn(p.x(), 1.0)) cues.column_below = {true, 1.0, standoff};
    cues.ground_near = {p.z() < 2.0, 1.0, p.z()};
    if (std::isfinite(deck_below_m_)) cues.deck_below = {true, 1.0, deck_below_m_};
    if (kind == perception::SurfaceKind::kGirder && fix.valid) {
      cues.surface_end_left = {p.x() + 1.0 < 1.5, 1.0, p.x() + 1.0};
      cues.surface_end_right = {31.0 - p.x() < 1.5, 1.0, -(31.0 - p.x())};
    }
    return r;
  }

  // Raw scans: the face ahead at the standoff (horizontal ±70°, vertical ±45°) and the ground
  // below in the vertical scan. They are drawn around the drone, not from a fixed structure:
  // the face's ends move with it. The hop's odometry (line_odometry.hpp), which takes them
  // for the structure's, is off in the tests that hop along the face.
  msg::SensorFrame frame(double t, bool fresh = true) const {
    msg::SensorFrame f;
    f.stamp_s = t;
    f.horizontal = emptyScan(t);
    f.vertical = emptyScan(t);
    f.horizontal_fresh = fresh;
    f.vertical_fresh = fresh;
    f.imu.stamp_s = t;
    const double standoff = -position().y();
    for (std::size_t i = 0; i < f.horizontal.ranges.size(); ++i) {
      const double b = bearing(f.horizontal, i);
      if (std::abs(b) < geometry::degToRad(70.0)) {
        f.horizontal.ranges[i] = static_cast<float>(standoff / std::cos(b));
      }
      if (std::abs(b) < geometry::degToRad(45.0)) {
        f.vertical.ranges[i] = static_cast<float>(standoff / std::cos(b));
      }
      const double down = b + 0.5 * geometry::kPi;
      if (std::abs(down) < geometry::degToRad(20.0) && position().z() > 0.05) {
        f.vertical.ranges[i] = static_cast<float>(position().z() / std::cos(down));
      }
    }
    return f;
  }

 private:
  KinematicPlant plant_;
  double face_range_m_ = std::numeric_limits<double>::infinity();
  double deck_below_m_ = std::numeric_limits<double>::quiet_NaN();
};

inline planning::Leg surfaceLeg(const char* surface, bridge::Routine routine,
                                const geometry::Vec3& entry, const geometry::Vec3& exit) {
  planning::Leg leg;
  leg.kind = planning::LegKind::Inspect;
  leg.surface = surface;
  leg.routine = routine;
  leg.entry = {1, entry};
  leg.exit = {2, exit};
  leg.length_m = (exit - entry).norm();
  leg.duration_s = leg.length_m / 0.5;
  return leg;
}

inline planning::Leg hopLeg(const char* surface, const geometry::Vec3& entry,
                            const geometry::Vec3& exit) {
  planning::Leg leg;
  leg.kind = planning::LegKind::Hop;
  leg.surface = surface;
  leg.entry = {3, entry};
  leg.exit = {4, exit};
  leg.length_m = (exit - entry).norm();
  return leg;
}

}  // namespace bi::test
