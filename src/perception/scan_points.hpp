#pragma once
// Scan → points. Each ray of a LaserScan is classified (return, no return, too near, ...) and
// the returns are converted to the sensor frame, the body frame and the scan-plane frame
// through the scanner's mount pose. Buffers grow to the largest scan seen and are then reused:
// converting never allocates once warmed up.

#include <cstdint>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/messages.hpp"
#include "geometry/types.hpp"
#include "perception/config.hpp"

namespace bi::perception {

enum class RayState : std::uint8_t {
  kReturn,         // a usable return inside the region of interest
  kNoReturn,       // NaN, +inf, 0 or beyond range_max: the ray hit nothing it could measure
  kTooNear,        // below range_min, −inf, or nearer than the region (airframe): occluded
  kBeyondRegion,   // a return farther than the region's max range (ground, trees)
  kOutsideWindow,  // a return outside the region's bearing window
};

struct ScanCounts {
  int rays = 0;
  int returns = 0;       // usable, inside the region
  int no_return = 0;     // dropped: NaN, ±inf, 0, outside [range_min, range_max]
  int too_near = 0;      // dropped by the region's near limit
  int beyond_region = 0;
  int outside_window = 0;
};

// An allocator whose resize() leaves new elements default-initialised (uninitialised for ints
// and Eigen vectors): the converter writes every entry it keeps, and zero-filling the rest of
// each scan's arrays cost more than a tenth of the conversion.
template <typename T>
struct UninitialisedAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = UninitialisedAllocator<U>;
  };
  UninitialisedAllocator() = default;
  template <typename U>
  UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}
  template <typename U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

// The returns of one scan. Arrays of `returns` entries, in scan order.
struct ScanPoints {
  std::vector<RayState> state;          // per ray (size = rays)
  // Per ray: the measured range; not finite when there is none: NaN where the range was NaN,
  // +inf for the rest (+inf: nothing in range, 0, beyond range_max, −inf).
  std::vector<float> range;
  // The scan marks rays that went out free apart from NaN (some no-return is +inf, 0 or beyond
  // range_max): its NaNs are then failed measurements (REP 117), which say nothing about what
  // is there. A source that writes every no-return as NaN (rosbridge's null) cannot tell them
  // apart, and its NaNs count as free rays.
  bool nan_is_failure = false;
  std::vector<geometry::Vec2> ray_dir;  // per ray: unit direction in the plane frame
  geometry::Vec2 origin = geometry::Vec2::Zero();  // the sensor in the plane frame
  std::vector<int, UninitialisedAllocator<int>> index;  // per return: ray index
  // Per return: plane-frame point (body x–y or x–z).
  std::vector<geometry::Vec2, UninitialisedAllocator<geometry::Vec2>> plane;
  std::vector<double> bearing;          // per ray: bearing in the plane frame, (−π, π]
  // Signed step when bearing[i] = bearing[0] + i·step (wrapped) for every ray, else NaN: lets a
  // bearing window be visited without scanning every ray.
  double bearing_step = kNaN;
  bool full_circle = false;             // the rays cover 360°: index wrap-around is continuity
  double angle_increment = 0.0;         // |rad| between rays
  double max_range = 0.0;               // the scan's range_max: silence beyond it proves nothing
  ScanCounts counts;

  // The scan geometry the per-ray tables were built for (one ScanPoints per converter).
  double table_angle_min = kNaN;
  double table_increment = kNaN;
};

// Converts scans of one scanner. Keeps the per-ray direction table of the last scan geometry so
// that consecutive scans with the same angles cost no trigonometry.
class ScanConverter {
 public:
  ScanConverter(ScanRole role, const MountPose& mount);

  // Classifies every ray and converts the returns inside `roi`. A malformed scan (non-finite
  // angles, a zero increment, intensities of the wrong size are ignored) yields zero returns.
  void convert(const msg::LaserScan& scan, const RegionOfInterest& roi, ScanPoints& out);

  ScanRole role() const { return role_; }

 private:
  void rebuildDirections(const msg::LaserScan& scan, ScanPoints& out);

  ScanRole role_;
  MountPose mount_;
  int axis_b_ = 1;  // body axis of the plane's second coordinate (y or z)
};

// Returns of a scan in the sensor frame (x, y in the scan plane) and the body frame, for tools
// and tests; allocates, not for the hot path. Invalid returns are dropped.
std::vector<geometry::Vec2> sensorPoints(const msg::LaserScan& scan);
std::vector<geometry::Vec3> bodyPoints(const msg::LaserScan& scan, const MountPose& mount);

// A range that is a return per LaserScan semantics (finite, > 0, within [range_min, range_max]).
bool isReturn(float range, double range_min, double range_max);

}  // namespace bi::perception
