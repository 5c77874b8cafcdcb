#include "autonomy/line_odometry.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace bi::autonomy {
namespace {

using geometry::Vec2;
using geometry::Vec3;

// A direction in a scan's plane (first axis body x, second body y or z) in the world, through
// the yaw alone: the autopilot holds the body level within a few degrees, and a tilt of the
// scan plane changes a line's distance only by the cosine of it.
Vec3 planeToWorld(perception::ScanRole role, const Vec2& v, double yaw) {
  const Vec3 body = role == perception::ScanRole::kHorizontal ? Vec3(v.x(), v.y(), 0.0)
                                                               : Vec3(v.x(), 0.0, v.y());
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return {c * body.x() - s * body.y(), s * body.x() + c * body.y(), body.z()};
}

// tan 60°: an edge farther along its line than this times the line's distance is seen at a
// glancing angle.
constexpr double kMaxEdgeSlant = 1.732;


// How long before `t_s` the rays from `first` to `last` were taken, at their middle (a line
// across the scan's seam runs from its end round to its start).
double sweptAge(double start_s, double increment_s, int rays, int first, int last, double t_s) {
  if (rays < 1 || first < 0 || last < 0 || !(increment_s > 0.0) || !std::isfinite(increment_s) ||
      !std::isfinite(start_s)) {
    return 0.0;
  }
  const double n = rays;
  double middle = 0.5 * (first + last);
  if (last < first) middle = std::fmod(middle + 0.5 * n, n);
  // A stamp from another clock or a stuck one must not move the drone by seconds of flight.
  return std::clamp(t_s - (start_s + middle * increment_s), 0.0, 2.0);
}

}  // namespace

std::optional<std::string> validate(const LineOdometryConfig& c) {
  if (c.min_support < 2) return "odometry_min_support must be at least 2";
  if (!(c.min_length_m >= 0.0 && c.min_length_m <= 100.0)) {
    return "odometry_min_length_m must be within [0, 100]";
  }
  if (!(c.gate_m > 0.0 && c.gate_m <= 5.0)) return "odometry_gate_m must be within (0, 5]";
  if (!(c.gate_angle_rad > 0.0 && c.gate_angle_rad <= 0.5)) {
    return "odometry_gate_angle_deg must be within (0, 28.6]";
  }
  if (!(c.line_sigma_m > 0.0 && c.line_sigma_m <= 1.0)) {
    return "odometry_line_sigma_m must be within (0, 1]";
  }
  if (!(c.edge_sigma_m > 0.0 && c.edge_sigma_m <= 1.0)) {
    return "odometry_edge_sigma_m must be within (0, 1]";
  }
  if (!(c.edge_max_range_m > 0.0 && c.edge_max_range_m <= 100.0)) {
    return "odometry_edge_max_range_m must be within (0, 100]";
  }
  if (!(c.drift_variance_m2_per_s >= 0.0 && c.drift_variance_m2_per_s <= 10.0)) {
    return "odometry_drift_m2_per_s must be within [0, 10]";
  }
  if (!(c.forget_s > 0.0 && c.forget_s <= 600.0)) return "odometry_forget_s must be within (0, 600]";
  if (!(c.max_yaw_rate_rad_s > 0.0 && c.max_yaw_rate_rad_s <= 2.0 * geometry::kPi)) {
    return "odometry_max_yaw_rate_deg_s must be within (0, 360]";
  }
  return std::nullopt;
}

LineOdometry::LineOdometry(const LineOdometryConfig& config,
                           const perception::MountPose& horizontal,
                           const perception::MountPose& vertical)
    : config_(config),
      cos_gate_(std::cos(config.gate_angle_rad)),
      horizontal_(perception::ScanRole::kHorizontal, horizontal),
      vertical_(perception::ScanRole::kVertical, vertical),
      extractor_(perception::allLinesSearch(12)) {}

Vec3 LineOdometry::correct(perception::ScanRole role, const msg::LaserScan& scan, double yaw,
                           double t_s) {
  matched_ = 0;
  if (!config_.enabled) return Vec3::Zero();
  const bool horizontal = role == perception::ScanRole::kHorizontal;
  perception::ScanPoints& points = horizontal ? horizontal_points_ : vertical_points_;
  (horizontal ? horizontal_ : vertical_).convert(scan, extractor_.search().roi, points);
  extractor_.extract(points, lines_);
  const ScanTiming timing{scan.stamp_s, scan.time_increment,
                          static_cast<int>(scan.ranges.size())};
  return update(role, lines_, yaw, t_s, &timing);
}

Vec3 LineOdometry::correct(perception::ScanRole role, const perception::LineSet& lines,
                           double yaw, double t_s) {
  return update(role, lines, yaw, t_s, nullptr);
}

Vec3 LineOdometry::predict(const Vec3& world_velocity, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt) || !world_velocity.allFinite()) return Vec3::Zero();
  velocity_ = world_velocity;
  const Vec3 motion = velocity_ * dt;
  position_ += motion;
  variance_.array() += config_.drift_variance_m2_per_s * dt;
  return motion;
}

Vec3 LineOdometry::sweptPosition(const Observation& o) const {
  return position_ - velocity_ * o.age_s;
}

// The distance `o` would have had from where the drone was at `age_s` (m).
double LineOdometry::valueAt(const Observation& o, double age_s) const {
  return o.value - o.normal.dot(velocity_) * (o.age_s - age_s);
}

int LineOdometry::observe(perception::ScanRole role, const perception::LineSet& lines,
                          double yaw, double t_s, const ScanTiming* timing,
                          std::array<Observation, kMaxObservations>& out) const {
  int n = 0;
  for (const perception::LineSegment& s : lines) {
    if (s.support < config_.min_support || !(s.length() >= config_.min_length_m) ||
        !std::isfinite(s.line.rho) || !std::isfinite(s.line.theta)) {
      continue;
    }
    const double age =
        timing == nullptr
            ? 0.0
            : sweptAge(timing->start_s, timing->increment_s, timing->rays, s.start_ray, s.end_ray,
                       t_s);
    const Observation surface{planeToWorld(role, s.line.normal(), yaw), s.line.rho,
                              config_.line_sigma_m, Feature::kSurface, age, s.support};
    // A gap splits one plane into pieces (the ground behind a pier's shadow): they are one
    // landmark, measured by the best-supported piece.
    bool merged = false;
    for (int j = 0; j < n && !merged; ++j) {
      Observation& other = out[static_cast<std::size_t>(j)];
      if (other.feature != Feature::kSurface || other.normal.dot(surface.normal) < cos_gate_ ||
          std::abs(valueAt(surface, other.age_s) - other.value) > 0.5 * config_.gate_m) {
        continue;
      }
      if (surface.support > other.support) other = surface;
      merged = true;
    }
    if (!merged) out[static_cast<std::size_t>(n++)] = surface;
    // Where the surface really stops, the offset along the line locates the drone along it
    // too: the edge is a line of the structure across the scan plane. Only near and not seen
    // at a glancing angle: far off the rays are a metre apart, a surface that runs out of the
    // LiDAR's range "ends" where the range does, and a long web seen along its length ends
    // where its returns thin out — both move with the drone. A pier's corner beside it, a
    // girder's top edge above it are a few metres off the foot of the perpendicular.
    const Vec3 along = planeToWorld(role, s.direction, yaw);
    const auto addEdge = [&](bool seen, double offset, Feature feature) {
      if (!seen || !std::isfinite(offset) || n >= kMaxObservations ||
          std::hypot(s.line.rho, offset) > config_.edge_max_range_m ||
          std::abs(offset) > kMaxEdgeSlant * s.line.rho) {
        return;
      }
      out[static_cast<std::size_t>(n++)] = {along, offset, config_.edge_sigma_m, feature, age,
                                            s.support};
    };
    addEdge(s.start_edge_seen, s.start_edge_m, Feature::kStartEdge);
    addEdge(s.end_edge_seen, s.end_edge_m, Feature::kEndEdge);
  }
  return n;
}

void LineOdometry::forget(double t_s) {
  int kept = 0;
  for (int i = 0; i < count_; ++i) {
    if (t_s - landmarks_[static_cast<std::size_t>(i)].last_seen_s <= config_.forget_s) {
      landmarks_[static_cast<std::size_t>(kept++)] = landmarks_[static_cast<std::size_t>(i)];
    }
  }
  count_ = kept;
}

bool LineOdometry::alike(const Landmark& l, perception::ScanRole role, const Observation& o,
                         double gate_m) const {
  return l.role == role && l.feature == o.feature &&
         l.normal.dot(o.normal) >= cos_gate_ &&
         std::abs(innovation(l, o)) <= gate_m;
}

double LineOdometry::innovation(const Landmark& l, const Observation& o) const {
  return o.value - (l.distance - l.normal.dot(sweptPosition(o)));
}

int LineOdometry::add(perception::ScanRole role, const Observation& o, double t_s,
                      const std::array<bool, kMaxLandmarks>& matched) {
  const Landmark fresh{o.normal, o.value + o.normal.dot(sweptPosition(o)), role, o.feature, t_s};
  // A landmark like it, just beyond the gate and not seen in this scan, is most likely the same
  // surface, predicted wrong: the new one replaces it, or the two would make every later
  // sighting ambiguous.
  for (int i = 0; i < count_; ++i) {
    const Landmark& l = landmarks_[static_cast<std::size_t>(i)];
    if (!matched[static_cast<std::size_t>(i)] && alike(l, role, o, 2.0 * config_.gate_m)) {
      landmarks_[static_cast<std::size_t>(i)] = fresh;
      return i;
    }
  }
  if (count_ < kMaxLandmarks) {
    landmarks_[static_cast<std::size_t>(count_)] = fresh;
    return count_++;
  }
  // Full: the one seen longest ago makes room.
  auto oldest = std::min_element(landmarks_.begin(), landmarks_.end(),
                                 [](const Landmark& a, const Landmark& b) {
                                   return a.last_seen_s < b.last_seen_s;
                                 });
  *oldest = fresh;
  return static_cast<int>(oldest - landmarks_.begin());
}

Vec3 LineOdometry::update(perception::ScanRole role, const perception::LineSet& lines,
                          double yaw, double t_s, const ScanTiming* timing) {
  matched_ = 0;
  if (!config_.enabled || !std::isfinite(yaw) || !std::isfinite(t_s)) return Vec3::Zero();
  forget(t_s);
  std::array<Observation, kMaxObservations> seen;
  const int n = observe(role, lines, yaw, t_s, timing, seen);
  const Vec3 before = position();
  std::array<bool, kMaxLandmarks> used{};
  for (int k = 0; k < n; ++k) {
    const Observation& o = seen[static_cast<std::size_t>(k)];
    int best = -1;
    int candidates = 0;
    double best_innovation = 0.0;
    for (int i = 0; i < count_; ++i) {
      const Landmark& l = landmarks_[static_cast<std::size_t>(i)];
      if (used[static_cast<std::size_t>(i)] || !alike(l, role, o, config_.gate_m)) continue;
      const double y = innovation(l, o);
      ++candidates;
      if (best < 0 || std::abs(y) < std::abs(best_innovation)) {
        best = i;
        best_innovation = y;
      }
    }
    // Two known surfaces both where this one is: which it is, is a guess. Neither is updated
    // nor is a third added on top of them.
    if (candidates > 1) continue;
    if (best < 0) {
      // Seen in this scan: neither matched by another of its lines nor replaced.
      used[static_cast<std::size_t>(add(role, o, t_s, used))] = true;
      continue;
    }
    Landmark& l = landmarks_[static_cast<std::size_t>(best)];
    used[static_cast<std::size_t>(best)] = true;
    l.last_seen_s = t_s;
    ++matched_;
    // value = distance − normal · position: H = −normalᵀ. The covariance is kept diagonal in
    // the world's axes: with the full matrix, two lines that disagree (a leaning web in the
    // vertical scan and its cut in the horizontal one, climbing beside it) settled their
    // quarrel through the correlations, along the unseen axis (VTTI: 7 m along the bridge
    // in one hop). A line corrects only along its own normal.
    const Vec3 pn = variance_.cwiseProduct(l.normal);
    const double s = l.normal.dot(pn) + o.sigma * o.sigma;
    position_ -= pn * (best_innovation / s);
    variance_ -= pn.cwiseProduct(pn) / s;
  }
  variance_ = variance_.cwiseMax(0.0);  // round-off
  return position() - before;
}

}  // namespace bi::autonomy
