#include "sim/faults.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <utility>

#include "sim/wind.hpp"

namespace bi::sim {
namespace {

constexpr double kMaxTime_s = 1e7;
constexpr double kDefaultGustDuration_s = 4.0;

struct KindName {
  FaultKind kind;
  std::string_view name;
};
constexpr KindName kKinds[] = {
    {FaultKind::LidarBlackout, "lidar_blackout"}, {FaultKind::LidarDead, "lidar_dead"},
    {FaultKind::VelocityBias, "velocity_bias"},   {FaultKind::GyroBias, "gyro_bias"},
    {FaultKind::Gust, "gust"},                    {FaultKind::CommandLoss, "command_loss"},
};

std::string number(double value) { return fmt::format("{:g}", value); }

void requireRange(double value, double lo, double hi, const std::string& field,
                  const SourceLocation& where) {
  if (!(value >= lo && value <= hi)) {
    throw InputError(where, field,
                     fmt::format("{} = {} is outside [{:g}, {:g}]", field, number(value), lo, hi));
  }
}

bool isLidar(LidarSelect wanted, LidarSelect fault) {
  return fault == LidarSelect::Both || fault == wanted;
}

LidarSelect lidarNamed(const std::string& text, const std::string& field) {
  if (text == "both") return LidarSelect::Both;
  if (text == "horizontal") return LidarSelect::Horizontal;
  if (text == "vertical") return LidarSelect::Vertical;
  throw InputError({"--fault", 0, 0}, field,
                   field + " = " + text + ": expected both, horizontal or vertical");
}

double parseNumber(const std::string& text, const std::string& field) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE) {
    throw InputError({"--fault", 0, 0}, field, field + " = " + text + " is not a number");
  }
  return value;
}

void setField(FaultConfig& fault, const std::string& key, const std::string& value,
              const std::string& field) {
  if (key == "lidar") {
    fault.lidar = lidarNamed(value, field);
  } else if (key == "frame") {
    if (value != "body" && value != "world") {
      throw InputError({"--fault", 0, 0}, field, field + " = " + value + ": expected body or world");
    }
    fault.frame = value == "world" ? BiasFrame::World : BiasFrame::Body;
  } else {
    const double v = parseNumber(value, field);
    if (key == "start_s") fault.start_s = v;
    else if (key == "duration_s") fault.duration_s = v;
    else if (key == "bias_x_mps") fault.bias_mps.x() = v;
    else if (key == "bias_y_mps") fault.bias_mps.y() = v;
    else if (key == "bias_z_mps") fault.bias_mps.z() = v;
    else if (key == "bias_deg_s") fault.bias_deg_s = v;
    else if (key == "peak_mps") fault.peak_mps = v;
    else if (key == "toward_deg") fault.toward_deg = v;
  }
}

}  // namespace

std::string_view toString(FaultKind kind) {
  for (const auto& k : kKinds) {
    if (k.kind == kind) return k.name;
  }
  return "unknown";
}

std::string_view toString(LidarSelect lidar) {
  switch (lidar) {
    case LidarSelect::Both: return "both";
    case LidarSelect::Horizontal: return "horizontal";
    case LidarSelect::Vertical: return "vertical";
  }
  return "both";
}

std::vector<std::string_view> faultKeys(FaultKind kind) {
  switch (kind) {
    case FaultKind::LidarBlackout: return {"start_s", "duration_s", "lidar"};
    case FaultKind::LidarDead: return {"start_s", "lidar"};
    case FaultKind::VelocityBias:
      return {"start_s", "duration_s", "bias_x_mps", "bias_y_mps", "bias_z_mps", "frame"};
    case FaultKind::GyroBias: return {"start_s", "duration_s", "bias_deg_s"};
    case FaultKind::Gust: return {"start_s", "duration_s", "peak_mps", "toward_deg"};
    case FaultKind::CommandLoss: return {"start_s", "duration_s"};
  }
  return {};
}

FaultKind faultKind(const std::string& name, const SourceLocation& where,
                    const std::string& field) {
  for (const auto& k : kKinds) {
    if (k.name == name) return k.kind;
  }
  throw InputError(where, field,
                   field + " = " + name +
                       ": expected lidar_blackout, lidar_dead, velocity_bias, gyro_bias, gust or "
                       "command_loss");
}

FaultConfig defaultFault(FaultKind kind) {
  FaultConfig fault;
  fault.kind = kind;
  // A blackout and a command loss have no sensible length of their own: validate() asks.
  if (kind == FaultKind::LidarBlackout || kind == FaultKind::CommandLoss) {
    fault.duration_s = std::numeric_limits<double>::quiet_NaN();
  }
  if (kind == FaultKind::Gust) fault.duration_s = kDefaultGustDuration_s;
  // One LiDAR dies; which one must be said.
  if (kind == FaultKind::LidarDead) fault.lidar = LidarSelect::Both;
  return fault;
}

void validate(const FaultConfig& f, const SourceLocation& where, const std::string& field) {
  requireRange(f.start_s, 0.0, kMaxTime_s, field + ".start_s", where);
  const std::string duration = field + ".duration_s";
  switch (f.kind) {
    case FaultKind::LidarBlackout:
    case FaultKind::CommandLoss:
      if (std::isnan(f.duration_s)) {
        throw InputError(where, duration, duration + " is required for " +
                                              std::string(toString(f.kind)));
      }
      requireRange(f.duration_s, 0.01, 3600.0, duration, where);
      break;
    case FaultKind::LidarDead:
      if (f.lidar == LidarSelect::Both) {
        throw InputError(where, field + ".lidar",
                         field + ".lidar must be horizontal or vertical for lidar_dead (both "
                                 "dead is a lidar_blackout that never ends)");
      }
      break;
    case FaultKind::VelocityBias:
      if (f.duration_s != kForever) requireRange(f.duration_s, 0.01, kMaxTime_s, duration, where);
      for (int axis = 0; axis < 3; ++axis) {
        const char* names[] = {".bias_x_mps", ".bias_y_mps", ".bias_z_mps"};
        requireRange(f.bias_mps[axis], -5.0, 5.0, field + names[axis], where);
      }
      break;
    case FaultKind::GyroBias:
      if (f.duration_s != kForever) requireRange(f.duration_s, 0.01, kMaxTime_s, duration, where);
      requireRange(f.bias_deg_s, -30.0, 30.0, field + ".bias_deg_s", where);
      break;
    case FaultKind::Gust:
      requireRange(f.duration_s, 0.05, 600.0, duration, where);
      requireRange(f.peak_mps, 0.0, 40.0, field + ".peak_mps", where);
      if (!std::isnan(f.toward_deg)) {
        requireRange(f.toward_deg, -360.0, 360.0, field + ".toward_deg", where);
      }
      break;
  }
}

FaultConfig parseFaultSpec(const std::string& spec) {
  const auto colon = spec.find(':');
  const std::string name = spec.substr(0, colon);
  FaultConfig fault = defaultFault(faultKind(name, {"--fault", 0, 0}, "--fault"));
  const auto keys = faultKeys(fault.kind);
  const std::string rest = colon == std::string::npos ? std::string() : spec.substr(colon + 1);
  std::size_t begin = 0;
  while (begin < rest.size()) {
    std::size_t end = rest.find(',', begin);
    if (end == std::string::npos) end = rest.size();
    const std::string item = rest.substr(begin, end - begin);
    begin = end + 1;
    const auto equals = item.find('=');
    const std::string key = item.substr(0, equals);
    std::string field = "--fault ";
    field.append(name).append(" ").append(key);
    if (equals == std::string::npos) {
      throw InputError({"--fault", 0, 0}, field, field + ": expected key=value");
    }
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
      std::string known;
      for (const auto k : keys) known.append(known.empty() ? "" : ", ").append(k);
      throw InputError({"--fault", 0, 0}, field,
                       field + " is not a key of " + name + " (known: " + known + ")");
    }
    setField(fault, key, item.substr(equals + 1), field);
  }
  validate(fault, {"--fault", 0, 0}, "--fault " + name);
  return fault;
}

std::string describe(const FaultConfig& f) {
  std::string out(toString(f.kind));
  auto add = [&](const char* key, const std::string& value) {
    out.append(" ").append(key).append("=").append(value);
  };
  if (f.kind == FaultKind::LidarBlackout || f.kind == FaultKind::LidarDead) {
    add("lidar", std::string(toString(f.lidar)));
  }
  add("start_s", number(f.start_s));
  if (f.kind != FaultKind::LidarDead && std::isfinite(f.duration_s)) {
    add("duration_s", number(f.duration_s));
  }
  if (f.kind == FaultKind::VelocityBias) {
    add("bias_x_mps", number(f.bias_mps.x()));
    add("bias_y_mps", number(f.bias_mps.y()));
    add("bias_z_mps", number(f.bias_mps.z()));
    add("frame", f.frame == BiasFrame::World ? "world" : "body");
  }
  if (f.kind == FaultKind::GyroBias) add("bias_deg_s", number(f.bias_deg_s));
  if (f.kind == FaultKind::Gust) {
    add("peak_mps", number(f.peak_mps));
    add("toward_deg", std::isnan(f.toward_deg) ? std::string("heading") : number(f.toward_deg));
  }
  return out;
}

std::string expectedBehaviour(const FaultConfig& f) {
  switch (f.kind) {
    case FaultKind::LidarBlackout:
      return "hold while the scans are empty (lost), re-acquire when they return; a blackout "
             "longer than supervisor.lost_timeout_s aborts clear of the structure";
    case FaultKind::LidarDead:
      return "notice the silent LiDAR, finish the legs the other one can fly, else hold and land; "
             "never nearer the structure than supervisor.min_clearance_m";
    case FaultKind::VelocityBias:
      return "surface following stays on its LiDAR standoff (the PID absorbs the bias); hops "
             "and holds drift by the bias times their duration; no collision";
    case FaultKind::GyroBias:
      return "the integrated heading drifts by the bias times the time; surface following "
             "re-aligns on the LiDAR lines; no collision";
    case FaultKind::Gust:
      return "the too-close failsafe backs away when the gust closes on the structure, then "
             "resumes; never within supervisor.min_clearance_m";
    case FaultKind::CommandLoss:
      return "the autopilot holds its estimated position after vehicle.setpoint_timeout_s "
             "(PX4 COM_OF_LOSS_T) and follows commands again when they return";
  }
  return "";
}

FaultInjector::FaultInjector(std::vector<FaultConfig> faults)
    : faults_(std::move(faults)), started_(faults_.size(), 0), ended_(faults_.size(), 0) {}

bool FaultInjector::active(const FaultConfig& f, double t) const {
  return t >= f.start_s && t < f.start_s + f.duration_s;
}

void FaultInjector::update(double t, double vehicle_yaw) {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    FaultConfig& f = faults_[i];
    if (!started_[i] && t >= f.start_s) {
      started_[i] = 1;
      if (f.kind == FaultKind::Gust && std::isnan(f.toward_deg)) {
        f.toward_deg = geometry::radToDeg(vehicle_yaw);
      }
      transitions_.push_back({f.start_s, i, true});
    }
    if (started_[i] && !ended_[i] && t >= f.start_s + f.duration_s) {
      ended_[i] = 1;
      transitions_.push_back({f.start_s + f.duration_s, i, false});
    }
  }
}

bool FaultInjector::commandsLost(double t) const {
  for (const auto& f : faults_) {
    if (f.kind == FaultKind::CommandLoss && active(f, t)) return true;
  }
  return false;
}

bool FaultInjector::silenced(LidarSelect lidar, double scan_end_s) const {
  for (const auto& f : faults_) {
    if (f.kind == FaultKind::LidarDead && f.lidar == lidar && scan_end_s >= f.start_s) return true;
  }
  return false;
}

void FaultInjector::blank(msg::LaserScan& scan, LidarSelect lidar) const {
  for (const auto& f : faults_) {
    if (f.kind != FaultKind::LidarBlackout || !isLidar(lidar, f.lidar)) continue;
    const double end = f.start_s + f.duration_s;
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      const double t = scan.stamp_s + static_cast<double>(i) * scan.time_increment;
      if (t >= f.start_s && t < end) scan.ranges[i] = std::numeric_limits<float>::quiet_NaN();
    }
  }
}

geometry::Vec3 FaultInjector::velocityBias(double t, double yaw) const {
  geometry::Vec3 sum = geometry::Vec3::Zero();
  for (const auto& f : faults_) {
    if (f.kind != FaultKind::VelocityBias || !active(f, t)) continue;
    if (f.frame == BiasFrame::World) {
      sum += f.bias_mps;
    } else {
      const double c = std::cos(yaw), s = std::sin(yaw);
      sum += geometry::Vec3(c * f.bias_mps.x() - s * f.bias_mps.y(),
                            s * f.bias_mps.x() + c * f.bias_mps.y(), f.bias_mps.z());
    }
  }
  return sum;
}

double FaultInjector::gyroBias(double t) const {
  double sum = 0.0;
  for (const auto& f : faults_) {
    if (f.kind == FaultKind::GyroBias && active(f, t)) sum += geometry::degToRad(f.bias_deg_s);
  }
  return sum;
}

geometry::Vec3 FaultInjector::gustWind(double t) const {
  geometry::Vec3 sum = geometry::Vec3::Zero();
  for (const auto& f : faults_) {
    if (f.kind != FaultKind::Gust || std::isnan(f.toward_deg)) continue;
    GustEvent gust;
    gust.start_s = f.start_s;
    gust.duration_s = f.duration_s;
    gust.peak_mps = f.peak_mps;
    gust.toward_deg = f.toward_deg;
    sum += gustVelocity(gust, t);
  }
  return sum;
}

}  // namespace bi::sim
