#pragma once
// The eight local navigation routines as data (DESIGN.md "The routines are data"): one row per
// routine says which surface and scan give the standoff, which edge feature holds the second
// axis, which body axis carries the nominal velocity and its sign, whether the heading loop
// runs, and which LiDAR cue ends the routine. The one law in surface_follower.hpp reads it.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "perception/types.hpp"

namespace bi::control {

// Same order and meaning as bridge::Routine (the control module does not see the bridge model;
// the supervisor maps one onto the other).
enum class RoutineId : std::uint8_t { kGR, kGL, kCU, kCD, kBR, kBL, kTR, kTL };
inline constexpr int kRoutineCount = 8;

enum class BodyAxis : std::uint8_t { kX = 0, kY = 1, kZ = 2 };

// Which field of the SurfaceFix holds the second axis.
enum class EdgeSource : std::uint8_t { kTop, kBottom, kLeft, kRight, kCentre };

// Which target (ControlConfig field) the edge loop holds.
enum class EdgeTarget : std::uint8_t {
  kBelowGirderTop,  // −girder_below_top_m: the drone below the top edge
  kColumnCentre,    // column_centre_offset_m
  kSoffitEdge,      // soffit_edge_offset_m
  kDeckEdge,        // deck_edge_offset_m
};

// The LiDAR cue that says the routine's surface is done (perception::Cues).
enum class EndCue : std::uint8_t {
  kColumnBelowOrSurfaceEnd,  // GR/GL: a column under the web, or the girder ends ahead
  kGirderInHorizontal,       // CU: the girder enters the horizontal scan
  kGroundNear,               // CD: the ground (or the column foot) below
  kObstacleAhead,            // B*/T*: structure ahead in the horizontal scan, else distance
};

struct RoutineSpec {
  RoutineId id = RoutineId::kGR;
  std::string_view name;
  perception::SurfaceKind surface = perception::SurfaceKind::kGirder;
  // Loop 1. The surface lies at +standoff_m along `standoff_axis` times `surface_sign`.
  BodyAxis standoff_axis = BodyAxis::kX;
  double surface_sign = 1.0;
  // Loop 2. The feature lies at +offset_m along `edge_axis` (perception's offsets run along
  // +y in the horizontal plane, +z in the vertical, +x for soffit and deck).
  EdgeSource edge_source = EdgeSource::kTop;
  BodyAxis edge_axis = BodyAxis::kZ;
  EdgeTarget edge_target = EdgeTarget::kBelowGirderTop;
  // Nominal motion: `nominal_sign` × nominal_speed_mps along `nominal_axis`.
  BodyAxis nominal_axis = BodyAxis::kY;
  double nominal_sign = -1.0;
  // Loop 3: yaw from the fix's heading error. Off where the heading error is a tilt in the
  // vertical scan plane (soffit, deck): yaw is not observable there and the autopilot holds it.
  bool heading_loop = true;
  EndCue end_cue = EndCue::kColumnBelowOrSurfaceEnd;
};

// The table, indexed by RoutineId.
const std::array<RoutineSpec, kRoutineCount>& routineTable();
const RoutineSpec& routineSpec(RoutineId id);

std::string_view toString(RoutineId id);
std::optional<RoutineId> routineIdFromString(std::string_view text);

inline int axisIndex(BodyAxis axis) { return static_cast<int>(axis); }

}  // namespace bi::control
