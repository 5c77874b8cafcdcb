#include "localization/localizer.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace bi::localization {
namespace {

using geometry::Vec3;
constexpr int kYaw = 3;
// Seen more obliquely than this (|cos| between the ray and the face's normal), a face's end is
// smeared over several metres of it: not used.
constexpr double kMinEdgeIncidence = 0.2;
constexpr int kBias = 4;

Eigen::Matrix3d yawMatrix(double yaw) {
  return Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
}

// Z-Y-X attitude without its yaw: body → level.
Eigen::Matrix3d levelMatrix(double roll, double pitch) {
  return (Eigen::AngleAxisd(pitch, Vec3::UnitY()) * Eigen::AngleAxisd(roll, Vec3::UnitX()))
      .toRotationMatrix();
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

std::optional<std::string> validate(const LocalizationConfig& c) {
  const std::pair<const char*, double> positives[] = {
      {"initial_position_sigma_m", c.initial_position_sigma_m},
      {"initial_height_sigma_m", c.initial_height_sigma_m},
      {"initial_yaw_sigma_rad", c.initial_yaw_sigma_rad},
      {"velocity_noise_mps", c.velocity_noise_mps},
      {"velocity_bias_sigma_mps", c.velocity_bias_sigma_mps},
      {"velocity_bias_time_constant_s", c.velocity_bias_time_constant_s},
      {"yaw_random_walk_rad_per_sqrt_s", c.yaw_random_walk_rad_per_sqrt_s},
      {"point_sigma_m", c.point_sigma_m},
      {"effective_points_per_scan", c.effective_points_per_scan},
      {"huber_sigmas", c.huber_sigmas},
      {"gate_sigmas", c.gate_sigmas},
      {"min_gate_m", c.min_gate_m},
      {"healthy_sigma_m", c.healthy_sigma_m},
      {"degenerate_sigma_m", c.degenerate_sigma_m}};
  for (const auto& [name, value] : positives)
    if (!positive(value)) return std::string(name) + " must be a positive number";
  if (!(c.min_range_m >= 0.0)) return std::string("min_range_m must be >= 0");
  if (!(c.max_gate_m >= c.min_gate_m)) return std::string("max_gate_m must be >= min_gate_m");
  if (c.max_points_per_scan < 3) return std::string("max_points_per_scan must be >= 3");
  if (c.iterations < 1 || c.converging_iterations < c.iterations)
    return std::string("iterations must be >= 1 and converging_iterations >= iterations");
  if (c.min_matches < 3) return std::string("min_matches must be >= 3");
  return std::nullopt;
}

Localizer::Localizer(std::shared_ptr<const StructureMap> map, const LocalizationConfig& config,
                     const perception::MountPose& horizontal, const perception::MountPose& vertical)
    : map_(std::move(map)),
      config_(config),
      horizontal_(perception::ScanRole::kHorizontal, horizontal),
      vertical_(perception::ScanRole::kVertical, vertical) {
  roi_.min_range_m = config.min_range_m;
  roi_.max_range_m = 1e9;  // the scan's own range_max bounds it
  selected_.reserve(static_cast<std::size_t>(config.max_points_per_scan));
  reset(Vec3::Zero(), 0.0, 0.0);
}

void Localizer::reset(const Vec3& position, double yaw, double t_s) {
  x_.setZero();
  x_.head<3>() = position;
  x_[kYaw] = geometry::wrapAngle(yaw);
  p_.setZero();
  const double s = config_.initial_position_sigma_m;
  p_.diagonal() << s * s, s * s, config_.initial_height_sigma_m * config_.initial_height_sigma_m,
      config_.initial_yaw_sigma_rad * config_.initial_yaw_sigma_rad,
      Vec3::Constant(config_.velocity_bias_sigma_mps * config_.velocity_bias_sigma_mps);
  t_ = t_s;
  started_ = false;
  last_imu_yaw_ = std::numeric_limits<double>::quiet_NaN();
  estimate_ = PoseEstimate{};
  refreshEstimate();
}

Vec3 Localizer::worldVelocity(const msg::SensorFrame& frame) const {
  if (!frame.velocity.valid || !frame.velocity.velocity_body.allFinite()) return Vec3::Zero();
  const double roll = std::isfinite(frame.imu.roll) ? frame.imu.roll : 0.0;
  const double pitch = std::isfinite(frame.imu.pitch) ? frame.imu.pitch : 0.0;
  return yawMatrix(x_[kYaw]) * levelMatrix(roll, pitch) * frame.velocity.velocity_body;
}

void Localizer::predict(const msg::SensorFrame& frame) {
  const double integrated = frame.imu.yaw_integrated;
  if (!started_) {
    started_ = true;
    t_ = frame.stamp_s;
    last_imu_yaw_ = integrated;
    return;
  }
  const double dt = frame.stamp_s - t_;
  if (!(dt > 0.0)) return;  // a repeated or backward stamp: nothing new to integrate
  double turn = 0.0;
  if (std::isfinite(integrated) && std::isfinite(last_imu_yaw_)) {
    turn = geometry::wrapAngle(integrated - last_imu_yaw_);
  } else if (std::isfinite(frame.imu.yaw_rate)) {
    turn = frame.imu.yaw_rate * dt;
  }
  last_imu_yaw_ = integrated;
  t_ = frame.stamp_s;

  const Vec3 v = worldVelocity(frame);
  const double a = std::exp(-dt / config_.velocity_bias_time_constant_s);
  Eigen::Matrix<double, 7, 7> f = Eigen::Matrix<double, 7, 7>::Identity();
  f.block<3, 1>(0, kYaw) = Vec3::UnitZ().cross(v) * dt;
  f.block<3, 3>(0, kBias) = -dt * Eigen::Matrix3d::Identity();
  f.block<3, 3>(kBias, kBias) = a * Eigen::Matrix3d::Identity();
  x_.head<3>() += (v - x_.segment<3>(kBias)) * dt;
  x_[kYaw] = geometry::wrapAngle(x_[kYaw] + turn);
  x_.segment<3>(kBias) *= a;

  Covariance q = Covariance::Zero();
  const double vn = config_.velocity_noise_mps;
  // Without a velocity estimate the drone's motion is its command's, unknown here: the
  // position's uncertainty grows as if the estimate were ten times noisier.
  const double noise = frame.velocity.valid ? vn : 10.0 * vn;
  q.diagonal().head<3>().setConstant(noise * noise * dt);
  q(kYaw, kYaw) = config_.yaw_random_walk_rad_per_sqrt_s * config_.yaw_random_walk_rad_per_sqrt_s * dt;
  q.diagonal().tail<3>().setConstant(config_.velocity_bias_sigma_mps *
                                     config_.velocity_bias_sigma_mps * (1.0 - a * a));
  p_ = f * p_ * f.transpose() + q;
  refreshEstimate();
}

namespace {

geometry::Vec3 toBody(const geometry::Vec2& p, bool vertical) {
  return vertical ? Vec3(p.x(), 0.0, p.y()) : Vec3(p.x(), p.y(), 0.0);
}

// Deskew: a return swept `age` before the frame, the drone having moved and turned since.
double sweepAge(const msg::LaserScan& scan, double stamp_s, int ray) {
  // A scan far older than the frame is not deskewed by the motion of the moment: at most
  // kMaxAge_s (two turns of a 2 Hz LiDAR) of it.
  constexpr double kMaxAge_s = 1.0;
  if (!std::isfinite(scan.time_increment) || !std::isfinite(scan.stamp_s)) return 0.0;
  return std::clamp(stamp_s - (scan.stamp_s + ray * scan.time_increment), 0.0, kMaxAge_s);
}

}  // namespace

int Localizer::collect(perception::ScanRole role, const msg::LaserScan& scan,
                       const msg::SensorFrame& frame) {
  selected_.clear();
  edges_.clear();
  perception::ScanConverter& converter =
      role == perception::ScanRole::kHorizontal ? horizontal_ : vertical_;
  converter.convert(scan, roi_, points_);
  const std::size_t n = points_.plane.size();
  if (n == 0) return 0;
  const double roll = std::isfinite(frame.imu.roll) ? frame.imu.roll : 0.0;
  const double pitch = std::isfinite(frame.imu.pitch) ? frame.imu.pitch : 0.0;
  const Eigen::Matrix3d level = levelMatrix(roll, pitch);
  const Vec3 v = worldVelocity(frame) - x_.segment<3>(kBias);
  const double yaw_rate = std::isfinite(frame.imu.yaw_rate) ? frame.imu.yaw_rate : 0.0;
  const bool vertical = role == perception::ScanRole::kVertical;
  const std::size_t wanted =
      std::min<std::size_t>(n, static_cast<std::size_t>(config_.max_points_per_scan));
  for (std::size_t k = 0; k < wanted; ++k) {
    const std::size_t i = k * n / wanted;  // evenly over the scan's returns
    const double age = sweepAge(scan, frame.stamp_s, points_.index[i]);
    Point point;
    point.level = yawMatrix(-yaw_rate * age) * (level * toBody(points_.plane[i], vertical));
    point.motion = v * age;
    selected_.push_back(point);
  }
  collectEdges(level, v, yaw_rate, scan, frame.stamp_s, vertical);
  return static_cast<int>(selected_.size());
}

void Localizer::collectEdges(const Eigen::Matrix3d& level, const Vec3& velocity, double yaw_rate,
                             const msg::LaserScan& scan, double stamp_s, bool vertical) {
  const int rays = static_cast<int>(points_.range.size());
  if (rays < 3) return;
  auto open = [&](int ray, float range) {
    if (ray < 0 || ray >= rays) return false;  // a partial scan's end says nothing
    const float r = points_.range[static_cast<std::size_t>(ray)];
    if (std::isnan(r)) return !points_.nan_is_failure;
    return !std::isfinite(r) || static_cast<double>(r) > static_cast<double>(range) + config_.edge_jump_m;
  };
  // Near the range limit a face that goes on is missed all the same: not an end.
  constexpr double kRangeLimitFraction = 0.9;
  for (std::size_t i = 0; i < points_.plane.size(); ++i) {
    const int ray = points_.index[i];
    const float range = points_.range[static_cast<std::size_t>(ray)];
    if (static_cast<double>(range) > kRangeLimitFraction * points_.max_range) continue;
    for (int side : {-1, 1}) {
      int next = ray + side;
      if (points_.full_circle) next = (next + rays) % rays;
      if (!open(next, range)) continue;
      const geometry::Vec2 beside =
          points_.origin + points_.ray_dir[static_cast<std::size_t>(next)] * range;
      const geometry::Vec2 step = beside - points_.plane[i];
      if (step.norm() < 1e-6) continue;
      const double age = sweepAge(scan, stamp_s, ray);
      const Eigen::Matrix3d turn = yawMatrix(-yaw_rate * age);
      Edge e;
      e.point.level = turn * (level * toBody(points_.plane[i], vertical));
      e.point.motion = velocity * age;
      e.level_dir = turn * (level * toBody(step.normalized(), vertical));
      e.gap_m = step.norm();
      edges_.push_back(e);
    }
  }
  // The nearest edges first: their ray spacing is finest.
  std::sort(edges_.begin(), edges_.end(),
            [](const Edge& a, const Edge& b) { return a.point.level.norm() < b.point.level.norm(); });
  if (edges_.size() > static_cast<std::size_t>(config_.max_edges_per_scan))
    edges_.resize(static_cast<std::size_t>(config_.max_edges_per_scan));
}

std::optional<double> Localizer::faceEnd(const Vec3& start, const Vec3& normal, const Vec3& dir,
                                         const Vec3& viewpoint, double reach_m) const {
  constexpr double kOnFace_m = 0.02;
  auto on = [&](double s) {
    const auto m = map_->nearestSeenFrom(start + s * dir, viewpoint);
    return m && m->distance_m <= kOnFace_m && m->normal.dot(normal) > 0.99;
  };
  if (!on(0.0) || on(reach_m)) return std::nullopt;
  double lo = 0.0, hi = reach_m;
  while (hi - lo > 0.005) {
    const double mid = 0.5 * (lo + hi);
    (on(mid) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The residuals and Jacobians of the scan at `op`: surface returns point to face (to edge at a
// solid's edge), face ends along the face. Returns the surface returns matched.
int Localizer::linearise(const State& op, double sigma_pos, double sigma_yaw) {
  rows_.clear();
  const Eigen::Matrix3d yaw = yawMatrix(op[kYaw]);
  const Vec3 t = op.head<3>();
  const double inv_var = 1.0 / (config_.point_sigma_m * config_.point_sigma_m);
  auto gateFor = [&](const Vec3& arm) {
    return std::clamp(config_.gate_sigmas * std::hypot(sigma_pos, arm.norm() * sigma_yaw),
                      config_.min_gate_m, config_.max_gate_m);
  };
  int matched = 0;
  gated_out_ = 0;
  for (const Point& pt : selected_) {
    const Vec3 arm = yaw * pt.level;
    const Vec3 w = t + arm - pt.motion;
    const auto m = map_->nearestSeenFrom(w, t);
    if (!m) continue;
    if (m->distance_m > gateFor(arm)) {
      ++gated_out_;  // near the structure, but not where the estimate expects it
      continue;
    }
    const Vec3 diff = w - m->closest;
    Vec3 u = m->normal;
    double r = u.dot(diff);
    if (!m->on_face && m->distance_m > 1e-6) {
      u = diff / m->distance_m;
      r = m->distance_m;
    }
    Row row;
    row.j << u.transpose(), u.dot(Vec3::UnitZ().cross(arm));
    row.r = r;
    row.inv_var = inv_var;
    row.scaled = true;
    rows_.push_back(row);
    ++matched;
  }
  for (const Edge& e : edges_) {
    const Vec3 arm = yaw * e.point.level;
    const Vec3 w = t + arm - e.point.motion;
    const auto m = map_->nearestSeenFrom(w, t);
    if (!m || m->distance_m > gateFor(arm)) continue;
    // Along the face, towards the open ray: where the map says the face ends.
    Vec3 along = yaw * e.level_dir;
    along -= along.dot(m->normal) * m->normal;
    if (along.norm() < 0.3) continue;  // the open ray leaves the face's plane: a depth step
    along.normalize();
    const auto end = faceEnd(m->closest, m->normal, along, t, gateFor(arm) + e.gap_m);
    if (!end) continue;
    // Consecutive rays meet the face this far apart along it (more than their spacing across
    // the ray when the face is seen obliquely); the face ends somewhere in between, uniformly.
    const double incidence = std::abs((w - t).normalized().dot(m->normal));
    if (incidence < kMinEdgeIncidence) continue;
    const double spacing = e.gap_m / incidence;
    if (spacing > config_.max_edge_spacing_m) continue;
    const Vec3 measured = w + 0.5 * spacing * along;
    const Vec3 map_end = m->closest + *end * along;
    const double sigma = std::hypot(spacing / std::sqrt(12.0), config_.point_sigma_m);
    Row row;
    row.j << along.transpose(), along.dot(Vec3::UnitZ().cross(measured - t));
    row.r = along.dot(measured - map_end);
    row.inv_var = 1.0 / (sigma * sigma);
    rows_.push_back(row);
  }
  return matched;
}

int Localizer::update(perception::ScanRole role, const msg::LaserScan& scan,
                      const msg::SensorFrame& frame) {
  if (!config_.enabled || !map_) return 0;
  if (collect(role, scan, frame) < config_.min_matches) return 0;
  // The heading and the horizontal position are what the search looks for: the horizontal
  // scan's returns say both, the vertical scan's little of either.
  if (role == perception::ScanRole::kHorizontal &&
      std::sqrt(p_(kYaw, kYaw)) > config_.search_above_yaw_sigma_rad)
    searchStart();
  relocaliseIfInconsistent();
  const State prior = x_;
  const Covariance prior_info = p_.inverse();
  const double sigma_pos = std::sqrt(p_.topLeftCorner<3, 3>().diagonal().maxCoeff());
  const double sigma_yaw = std::sqrt(p_(kYaw, kYaw));
  const bool converging = sigma_pos > config_.healthy_sigma_m;
  const int iterations = converging ? config_.converging_iterations : config_.iterations;

  State op = prior;
  Covariance info = prior_info;
  int matched = 0;
  for (int it = 0; it < iterations; ++it) {
    matched = linearise(op, sigma_pos, sigma_yaw);
    if (matched < config_.min_matches) {
      estimate_.matched = 0;
      return 0;
    }
    const double scale = std::min(1.0, config_.effective_points_per_scan / matched);
    info = prior_info;
    State pull = prior - op;  // towards the prediction, the yaw the short way round
    pull[kYaw] = geometry::wrapAngle(pull[kYaw]);
    State g = prior_info * pull;
    for (const Row& row : rows_) {
      const double e = std::abs(row.r) * std::sqrt(row.inv_var);
      const double huber = e <= config_.huber_sigmas ? 1.0 : config_.huber_sigmas / e;
      const double w = (row.scaled ? scale : 1.0) * huber * row.inv_var;
      info.topLeftCorner<4, 4>() += w * row.j.transpose() * row.j;
      g.head<4>() -= w * row.j.transpose() * row.r;
    }
    const State delta = info.ldlt().solve(g);
    op += delta;
    op[kYaw] = geometry::wrapAngle(op[kYaw]);
    if (delta.head<3>().norm() < 1e-3 && std::abs(delta[kYaw]) < 1e-4) break;
  }
  x_ = op;
  p_ = info.inverse();
  p_ = 0.5 * (p_ + p_.transpose()).eval();
  estimate_.matched = matched;
  estimate_.last_update_s = frame.stamp_s;
  refreshEstimate();
  return matched;
}

// From a wide prior (the launch: ±2 m, ±10°) the nearest-face matching has local minima: a
// column seen square-on with the heading 10° off fits as well one metre to the side. Before the
// first fine update, the scan is scored on a grid of starts over the prior's 2σ (heading and
// horizontal position) by a truncated distance to the map, and the filter starts from the best.
// The covariance stays the prior's: this picks where to linearise, it adds no information.
void Localizer::searchStart() {
  const double sx = std::sqrt(p_(0, 0));
  const double sy = std::sqrt(p_(1, 1));
  const double syaw = std::sqrt(p_(kYaw, kYaw));
  const int steps = config_.search_steps;
  const double truncate2 = config_.search_truncation_m * config_.search_truncation_m;
  auto score = [&](const Vec3& t, double yaw_angle) {
    const Eigen::Matrix3d yaw = yawMatrix(yaw_angle);
    double cost = 0.0;
    for (const Point& pt : selected_) {
      const auto m = map_->nearestSeenFrom(t + yaw * pt.level - pt.motion, t);
      const double d2 = m ? m->distance_m * m->distance_m : truncate2;
      cost += std::min(d2, truncate2);
    }
    return cost;
  };
  State best = x_;
  const double start_cost = score(x_.head<3>(), x_[kYaw]);
  double best_cost = start_cost;
  for (int iy = -steps; iy <= steps; ++iy)
    for (int ix = -steps; ix <= steps; ++ix)
      for (int ia = -steps; ia <= steps; ++ia) {
        const double f = 2.0 / steps;  // the grid spans ±2σ
        const Vec3 t = x_.head<3>() + Vec3(ix * f * sx, iy * f * sy, 0.0);
        const double yaw = x_[kYaw] + ia * f * syaw;
        const double cost = score(t, yaw);
        if (cost < best_cost) {
          best_cost = cost;
          best.head<3>() = t;
          best[kYaw] = geometry::wrapAngle(yaw);
        }
      }
  // Only a clearly better fit moves the start: along a direction the scan does not see (a web
  // without its ends in view) every start fits alike, and the noise would pick one at random.
  if (best_cost < config_.search_gain * start_cost) x_ = best;
}

// A confident estimate at the wrong place gates out the very returns that would correct it:
// arriving beside a column after an along-web drift, the column's returns land a metre beside
// the column the estimate expects and are all refused. When most returns near the structure
// fall outside the gate, the covariance is widened back to the launch prior's and the start
// search runs again: the filter re-localizes instead of keeping a wrong fix.
void Localizer::relocaliseIfInconsistent() {
  const double sigma_pos = std::sqrt(p_.topLeftCorner<3, 3>().diagonal().maxCoeff());
  const int matched = linearise(x_, sigma_pos, std::sqrt(p_(kYaw, kYaw)));
  const int near = matched + gated_out_;
  if (near < config_.min_matches ||
      gated_out_ <= config_.relocalise_fraction * static_cast<double>(near))
    return;
  const double s = config_.initial_position_sigma_m;
  p_.topLeftCorner<2, 2>() += s * s * Eigen::Matrix2d::Identity();
  p_(2, 2) += config_.initial_height_sigma_m * config_.initial_height_sigma_m;
  p_(kYaw, kYaw) += config_.initial_yaw_sigma_rad * config_.initial_yaw_sigma_rad;
  ++relocalisations_;
  searchStart();
}

void Localizer::step(const msg::SensorFrame& frame) {
  predict(frame);
  if (frame.horizontal_fresh) update(perception::ScanRole::kHorizontal, frame.horizontal, frame);
  if (frame.vertical_fresh) update(perception::ScanRole::kVertical, frame.vertical, frame);
}

void Localizer::refreshEstimate() {
  estimate_.stamp_s = t_;
  estimate_.position = x_.head<3>();
  estimate_.yaw = x_[kYaw];
  estimate_.velocity_bias = x_.segment<3>(kBias);
  estimate_.covariance = p_.topLeftCorner<4, 4>();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(p_.topLeftCorner<3, 3>());
  estimate_.worst_sigma_m = std::sqrt(std::max(0.0, eig.eigenvalues()[2]));
  estimate_.worst_direction = eig.eigenvectors().col(2);
  estimate_.degenerate = estimate_.worst_sigma_m > config_.degenerate_sigma_m;
  estimate_.healthy = estimate_.worst_sigma_m <= config_.healthy_sigma_m;
}

}  // namespace bi::localization
