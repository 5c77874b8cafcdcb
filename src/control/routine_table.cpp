#include "control/routine_table.hpp"

namespace bi::control {
namespace {

using perception::SurfaceKind;

// Signs from docs/conventions.md (body FLU, the drone facing the surface): "right" is body −y.
// Girder and column faces lie ahead (+x); the soffit above (+z), the deck below (−z).
constexpr std::array<RoutineSpec, kRoutineCount> kTable{{
    {RoutineId::kGR, "GR", SurfaceKind::kGirder, BodyAxis::kX, +1.0, EdgeSource::kTop,
     BodyAxis::kZ, EdgeTarget::kBelowGirderTop, BodyAxis::kY, -1.0, true,
     EndCue::kColumnBelowOrSurfaceEnd},
    {RoutineId::kGL, "GL", SurfaceKind::kGirder, BodyAxis::kX, +1.0, EdgeSource::kTop,
     BodyAxis::kZ, EdgeTarget::kBelowGirderTop, BodyAxis::kY, +1.0, true,
     EndCue::kColumnBelowOrSurfaceEnd},
    {RoutineId::kCU, "CU", SurfaceKind::kColumn, BodyAxis::kX, +1.0, EdgeSource::kCentre,
     BodyAxis::kY, EdgeTarget::kColumnCentre, BodyAxis::kZ, +1.0, true,
     EndCue::kGirderInHorizontal},
    {RoutineId::kCD, "CD", SurfaceKind::kColumn, BodyAxis::kX, +1.0, EdgeSource::kCentre,
     BodyAxis::kY, EdgeTarget::kColumnCentre, BodyAxis::kZ, -1.0, true, EndCue::kGroundNear},
    {RoutineId::kBR, "BR", SurfaceKind::kBottom, BodyAxis::kZ, +1.0, EdgeSource::kBottom,
     BodyAxis::kX, EdgeTarget::kSoffitEdge, BodyAxis::kY, -1.0, false, EndCue::kObstacleAhead},
    {RoutineId::kBL, "BL", SurfaceKind::kBottom, BodyAxis::kZ, +1.0, EdgeSource::kBottom,
     BodyAxis::kX, EdgeTarget::kSoffitEdge, BodyAxis::kY, +1.0, false, EndCue::kObstacleAhead},
    {RoutineId::kTR, "TR", SurfaceKind::kTop, BodyAxis::kZ, -1.0, EdgeSource::kBottom,
     BodyAxis::kX, EdgeTarget::kDeckEdge, BodyAxis::kY, -1.0, false, EndCue::kObstacleAhead},
    {RoutineId::kTL, "TL", SurfaceKind::kTop, BodyAxis::kZ, -1.0, EdgeSource::kBottom,
     BodyAxis::kX, EdgeTarget::kDeckEdge, BodyAxis::kY, +1.0, false, EndCue::kObstacleAhead},
}};

}  // namespace

const std::array<RoutineSpec, kRoutineCount>& routineTable() { return kTable; }

const RoutineSpec& routineSpec(RoutineId id) {
  const auto index = static_cast<std::size_t>(id);
  return kTable[index < kTable.size() ? index : 0];
}

std::string_view toString(RoutineId id) { return routineSpec(id).name; }

std::optional<RoutineId> routineIdFromString(std::string_view text) {
  for (const RoutineSpec& spec : kTable) {
    if (spec.name == text) return spec.id;
  }
  return std::nullopt;
}

}  // namespace bi::control
