#pragma once
// Basic geometric vocabulary. Eigen underneath; SI units (metres, radians) throughout.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace bi::geometry {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Isometry3 = Eigen::Isometry3d;

constexpr double kPi = std::numbers::pi;

constexpr double degToRad(double degrees) { return degrees * kPi / 180.0; }
constexpr double radToDeg(double radians) { return radians * 180.0 / kPi; }

// Wraps an angle to (-pi, pi].
inline double wrapAngle(double radians) {
  double wrapped = std::remainder(radians, 2.0 * kPi);
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

// A pose in the world frame from position and yaw (rotation about +z), roll = pitch = 0.
inline Isometry3 poseFromYaw(const Vec3& position, double yaw) {
  Isometry3 pose = Isometry3::Identity();
  pose.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  pose.translation() = position;
  return pose;
}

// A pose from position and Z-Y-X Euler angles (yaw, then pitch, then roll), the aerospace
// convention used by PX4 and mavros.
inline Isometry3 poseFromYawPitchRoll(const Vec3& position, double yaw, double pitch,
                                      double roll) {
  Isometry3 pose = Isometry3::Identity();
  pose.linear() = (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
                   Eigen::AngleAxisd(roll, Vec3::UnitX()))
                      .toRotationMatrix();
  pose.translation() = position;
  return pose;
}

inline bool allFinite(const Vec3& v) { return v.allFinite(); }

// An infinite plane n·p = offset with unit normal n.
struct Plane {
  Vec3 normal = Vec3::UnitZ();
  double offset = 0.0;

  static Plane throughPoint(const Vec3& point, const Vec3& normal) {
    const Vec3 unit = normal.normalized();
    return {unit, unit.dot(point)};
  }
  double signedDistance(const Vec3& point) const { return normal.dot(point) - offset; }
};

// An infinite 2D line in Hough normal form: x cos(theta) + y sin(theta) = rho.
struct Line2 {
  double rho = 0.0;
  double theta = 0.0;

  Vec2 normal() const { return {std::cos(theta), std::sin(theta)}; }
  Vec2 direction() const { return {-std::sin(theta), std::cos(theta)}; }
  Vec2 foot() const { return rho * normal(); }  // closest point to the origin
  double signedDistance(const Vec2& point) const { return normal().dot(point) - rho; }
};

// An axis-aligned bounding box.
struct Aabb {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());

  void extend(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void extend(const Aabb& other) {
    min = min.cwiseMin(other.min);
    max = max.cwiseMax(other.max);
  }
  bool empty() const { return (min.array() > max.array()).any(); }
  Vec3 centre() const { return 0.5 * (min + max); }
  Vec3 extent() const { return max - min; }
  bool contains(const Vec3& p, double tolerance = 0.0) const {
    return (p.array() >= min.array() - tolerance).all() &&
           (p.array() <= max.array() + tolerance).all();
  }
};

}  // namespace bi::geometry
