#pragma once
// A fault injector between the mission loop and the real autopilot: on a schedule it blanks a
// LiDAR (every range no-return), silences the LiDARs (no fresh scan), fills scans with spurious
// returns, or withholds commands (the stream goes stale). Everything else passes through.
//
// A withheld command is returned as a setpoint with NaN fields: the loop forwards it, and the
// vehicle ignores it as PX4 ignores non-finite setpoints (sim::Vehicle::setCommand), so the
// last real setpoint ages and PX4's offboard timeout (1 s) puts the vehicle in hold. The loop
// has no other way to say "no new command" (see the report in docs/missions.md).

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "core/messages.hpp"
#include "mission/autopilot.hpp"

namespace bi::scenario {

enum class FaultKind {
  kBlankLidar,       // scans still arrive, but every range is no-return (NaN)
  kSilentLidar,      // no scan arrives: the fresh flags stay down
  kSpuriousReturns,  // every range replaced by a random return (dust, rain, a bad sensor)
  kStaleCommands,    // the autopilot is not stepped and no new setpoint reaches the vehicle
};

enum class Scanner { kHorizontal, kVertical, kBoth };

struct Fault {
  FaultKind kind = FaultKind::kBlankLidar;
  // Seconds after the autopilot first reports that it follows its leg (so the fault hits a
  // routine in flight, whatever the acquisition took), for duration_s.
  double start_after_follow_s = 5.0;
  double duration_s = 2.0;
  Scanner scanner = Scanner::kHorizontal;
};

// What the injector did, for the tests to check the fault really happened.
struct FaultLog {
  double follow_t_s = std::numeric_limits<double>::quiet_NaN();  // anchor of the schedule
  double first_t_s = std::numeric_limits<double>::quiet_NaN();   // first step a fault acted on
  double last_t_s = std::numeric_limits<double>::quiet_NaN();
  int blanked_scans = 0;   // fresh scans blanked
  int silenced_scans = 0;  // fresh scans withheld
  int spurious_scans = 0;  // fresh scans replaced
  int withheld_steps = 0;  // control steps without a new setpoint
};

class FaultyAutopilot final : public mission::Autopilot {
 public:
  FaultyAutopilot(mission::Autopilot& inner, std::vector<Fault> schedule, std::uint64_t seed)
      : inner_(inner), schedule_(std::move(schedule)), rng_(seed) {}

  msg::VelocityCommand step(const msg::SensorFrame& frame) override {
    const double t = frame.stamp_s;
    if (std::isnan(log_.follow_t_s) && inner_.status().following) log_.follow_t_s = t;
    bool stale = false;
    bool touched = false;
    frame_ = frame;  // reuses the copy's buffers once warm
    for (const Fault& f : schedule_) {
      if (!active(f, t)) continue;
      touched = true;
      switch (f.kind) {
        case FaultKind::kStaleCommands: stale = true; break;
        case FaultKind::kBlankLidar:
          forScans(f.scanner, [&](msg::LaserScan& scan, bool& fresh) {
            for (float& r : scan.ranges) r = std::numeric_limits<float>::quiet_NaN();
            if (fresh) ++log_.blanked_scans;
          });
          break;
        case FaultKind::kSilentLidar:
          forScans(f.scanner, [&](msg::LaserScan&, bool& fresh) {
            if (fresh) ++log_.silenced_scans;
            fresh = false;
          });
          break;
        case FaultKind::kSpuriousReturns:
          forScans(f.scanner, [&](msg::LaserScan& scan, bool& fresh) {
            // Returns anywhere from the sensor's minimum to 15 m, at every angle: many closer
            // than the minimum clearance, all around the drone.
            std::uniform_real_distribution<double> range(scan.range_min, 15.0);
            for (float& r : scan.ranges) r = static_cast<float>(range(rng_));
            if (fresh) ++log_.spurious_scans;
          });
          break;
      }
    }
    if (touched) {
      if (std::isnan(log_.first_t_s)) log_.first_t_s = t;
      log_.last_t_s = t;
    }
    if (stale) {
      ++log_.withheld_steps;
      msg::VelocityCommand none;
      none.stamp_s = t;
      none.linear_body.setConstant(std::numeric_limits<double>::quiet_NaN());
      none.yaw_rate = std::numeric_limits<double>::quiet_NaN();
      return none;
    }
    return inner_.step(frame_);
  }

  mission::AutopilotStatus status() const override { return inner_.status(); }
  bool finished() const override { return inner_.finished(); }
  bool aborted() const override { return inner_.aborted(); }
  const std::vector<mission::AutopilotEvent>& events() const override { return inner_.events(); }
  const std::vector<mission::SwitchRecord>& switches() const override {
    return inner_.switches();
  }

  const FaultLog& log() const { return log_; }

 private:
  bool active(const Fault& f, double t) const {
    if (std::isnan(log_.follow_t_s)) return false;
    const double start = log_.follow_t_s + f.start_after_follow_s;
    return t >= start && t < start + f.duration_s;
  }

  template <typename Fn>
  void forScans(Scanner which, Fn&& fn) {
    if (which != Scanner::kVertical) fn(frame_.horizontal, frame_.horizontal_fresh);
    if (which != Scanner::kHorizontal) fn(frame_.vertical, frame_.vertical_fresh);
  }

  mission::Autopilot& inner_;
  std::vector<Fault> schedule_;
  std::mt19937_64 rng_;
  msg::SensorFrame frame_;
  FaultLog log_;
};

}  // namespace bi::scenario
