#include "mission/tracking.hpp"

#include <cmath>
#include <limits>

namespace bi::mission {

namespace {

// A face is looked for along the normal this far beyond the leg's standoff: a haunch's curve
// is metres off the sweep line, a face's end (or the gap beside it) is not a face.
constexpr double kFaceSearchBeyond_m = 6.0;

}  // namespace

LegTracker::LegTracker(const planning::Plan& plan, const bridge::Surfaces& surfaces,
                       const sim::World* world)
    : world_(world) {
  lines_.resize(plan.legs.size());
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    const auto& leg = plan.legs[i];
    if (leg.kind == planning::LegKind::Hop) continue;
    const auto* surface = surfaces.find(leg.surface);
    if (surface == nullptr) continue;
    const geometry::Vec3 sweep = leg.exit.position - leg.entry.position;
    const geometry::Vec3 normal = surface->outward_normal.normalized();
    const geometry::Vec3 across = normal.cross(sweep);
    if (sweep.norm() < 1e-6 || across.norm() < 1e-9 || !normal.allFinite()) continue;
    Line& line = lines_[i];
    line.valid = true;
    line.kind = surface->kind;
    line.entry = leg.entry.position;
    line.normal = normal;
    line.standoff_m = leg.standoff_m;
    // One sign whatever the sweep's direction, so a plot reads the same both ways.
    line.across = across.normalized();
    const bool flip = line.across.z() < -1e-9 ||
                      (std::abs(line.across.z()) <= 1e-9 && line.across.x() < 0.0);
    if (flip) line.across = -line.across;
  }
}

std::optional<TrackingError> LegTracker::error(std::size_t leg,
                                               const geometry::Vec3& position) const {
  if (leg >= lines_.size() || !lines_[leg].valid) return std::nullopt;
  const Line& line = lines_[leg];
  const geometry::Vec3 offset = position - line.entry;
  TrackingError error{offset.dot(line.normal), offset.dot(line.across)};
  if (world_ != nullptr && line.standoff_m > 0.0) {
    const geometry::Ray ray{position, -line.normal};
    if (const auto hit = world_->castRay(ray, line.standoff_m + kFaceSearchBeyond_m)) {
      error.standoff_m = hit->distance - line.standoff_m;
    }
  }
  return error;
}

std::optional<bridge::SurfaceKind> LegTracker::kind(std::size_t leg) const {
  if (leg >= lines_.size() || !lines_[leg].valid) return std::nullopt;
  return lines_[leg].kind;
}

double Rms::value() const {
  if (count_ == 0) return std::numeric_limits<double>::quiet_NaN();
  return std::sqrt(sum_squares_ / static_cast<double>(count_));
}

}  // namespace bi::mission
