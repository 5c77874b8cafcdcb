#pragma once
// Faults injected into the simulated flight (docs/simulator.md, "Injected faults"): what a
// sensor, the estimator, the air or the link to the autopilot does wrong, and when. They are
// applied by the simulator to what the autonomy receives (the sensor frame) and to what the
// autopilot receives (the command) — never inside the autonomy, which must cope on its own.
//
// A fault is active over [start_s, start_s + duration_s); duration +inf: until the end.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "core/input_error.hpp"
#include "core/messages.hpp"
#include "geometry/types.hpp"

namespace bi::sim {

enum class FaultKind : std::uint8_t {
  LidarBlackout,  // every sample of one or both LiDARs returns nothing (NaN), scans still arrive
  LidarDead,      // one LiDAR stops publishing: no scan completes after start_s
  VelocityBias,   // a step bias added to the autopilot's velocity estimate (PX4 flies it too)
  GyroBias,       // a step bias on the yaw gyro: the IMU's yaw rate and integrated heading
  Gust,           // a (1 - cos) gust of peak_mps on top of the configured wind
  CommandLoss,    // the offboard setpoint stream stops reaching the autopilot
};
std::string_view toString(FaultKind kind);

enum class LidarSelect : std::uint8_t { Both, Horizontal, Vertical };
std::string_view toString(LidarSelect lidar);

enum class BiasFrame : std::uint8_t { Body, World };

inline constexpr double kForever = std::numeric_limits<double>::infinity();

struct FaultConfig {
  FaultKind kind = FaultKind::LidarBlackout;
  double start_s = 0.0;            // s of sim time
  double duration_s = kForever;    // s; see faultKeys() for each kind's default
  LidarSelect lidar = LidarSelect::Both;
  geometry::Vec3 bias_mps = geometry::Vec3::Zero();  // velocity_bias, in `frame`
  BiasFrame frame = BiasFrame::Body;  // body: the yaw-rotated level frame of the setpoints
  double bias_deg_s = 0.0;  // gyro_bias, about body z (counter-clockwise from above)
  double peak_mps = 0.0;    // gust
  // gust: where the air moves to, from world +x counter-clockwise; NaN: the vehicle's heading
  // when the gust starts (towards the surface it faces: the worst case).
  double toward_deg = std::numeric_limits<double>::quiet_NaN();
};

// The keys a fault of this kind takes besides `kind` (the mission file's and --fault's).
std::vector<std::string_view> faultKeys(FaultKind kind);
// The kind named `name` (lidar_blackout, lidar_dead, velocity_bias, gyro_bias, gust,
// command_loss); throws InputError naming `field` for anything else.
FaultKind faultKind(const std::string& name, const SourceLocation& where,
                    const std::string& field);

// Fills the kind's defaults that depend on the kind (a gust lasts 4 s) where not given; the
// readers call it before setting the fields they read.
FaultConfig defaultFault(FaultKind kind);

// Ranges and required fields; throws InputError at `where` naming `field` (e.g. "faults[1]").
void validate(const FaultConfig& fault, const SourceLocation& where = {},
              const std::string& field = "faults");

// `--fault KIND:key=value,key=value` (the mission file's keys; lidar=, frame= take words).
// Throws InputError naming --fault and the key.
FaultConfig parseFaultSpec(const std::string& spec);

// "lidar_blackout lidar=both start_s=60 duration_s=5": the fault in the spec's own words.
std::string describe(const FaultConfig& fault);
// What the mission is expected to do about it (docs/simulator.md says the same).
std::string expectedBehaviour(const FaultConfig& fault);

// A fault starting or ending, for the mission's events.
struct FaultTransition {
  double t_s = 0.0;
  std::size_t fault = 0;  // index into the schedule
  bool started = true;    // false: it ended
};

// The schedule the simulator applies. Cheap to query when empty (the default): a mission
// without faults steps exactly as before.
class FaultInjector {
 public:
  FaultInjector() = default;
  explicit FaultInjector(std::vector<FaultConfig> faults);

  bool empty() const { return faults_.empty(); }
  const std::vector<FaultConfig>& faults() const { return faults_; }

  // Called at the start of every physics step that ends at `t`, with the vehicle's heading
  // then: records the transitions up to t and fixes a gust's direction when it starts.
  void update(double t, double vehicle_yaw);
  const std::vector<FaultTransition>& transitions() const { return transitions_; }

  bool commandsLost(double t) const;
  // A scan of this LiDAR that completes at `scan_end_s` is never delivered (LiDAR dead).
  bool silenced(LidarSelect lidar, double scan_end_s) const;
  // Sets every sample taken during a blackout of this LiDAR to NaN (no return).
  void blank(msg::LaserScan& scan, LidarSelect lidar) const;
  // Added to the autopilot's velocity estimate, world frame, at time t for a vehicle heading
  // `yaw` (a body-frame bias turns with it).
  geometry::Vec3 velocityBias(double t, double yaw) const;
  double gyroBias(double t) const;  // rad/s about body z
  geometry::Vec3 gustWind(double t) const;  // world, m/s

 private:
  bool active(const FaultConfig& fault, double t) const;

  std::vector<FaultConfig> faults_;
  std::vector<FaultTransition> transitions_;
  std::vector<unsigned char> started_, ended_;
};

}  // namespace bi::sim
