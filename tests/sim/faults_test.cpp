// Injected faults (sim/faults.hpp): each is really applied to what the autonomy or the
// autopilot receives, only while it lasts, and a schedule that never fires changes nothing.

#include "sim/faults.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "sim/simulator.hpp"
#include "test_world.hpp"

namespace bi::sim {
namespace {

using geometry::Vec3;

// A hover 4.5 m from a wall (face at x = 5), facing it, with a fresh zero command every 0.1 s
// unless `command` is false. Returns the simulator after `until` seconds; `each` sees every
// frame at the command rate.
template <typename Each>
void hover(Simulator& sim, double until, bool command, Each&& each) {
  for (int k = 1; 0.1 * k <= until + 1e-9; ++k) {
    if (command) {
      msg::VelocityCommand c;
      c.stamp_s = sim.time();
      sim.setCommand(c);
    }
    sim.advanceTo(0.1 * k);
    each(sim.sensorFrame());
  }
}

std::shared_ptr<const World> wall() { return test::makeWorld(test::wallSolids(5.0, -30, 30, 0, 20)); }
const bridge::Surfaces& face() {
  static const bridge::Surfaces surfaces = test::wallFace(5.0, -30, 30, 0, 20);
  return surfaces;
}
const StartState kStart{{0.5, 0.0, 10.0}, 0.0};

SimulatorConfig withFault(const std::string& spec) {
  SimulatorConfig config;
  config.faults.push_back(parseFaultSpec(spec));
  return config;
}

int returnsIn(const msg::LaserScan& scan) {
  int n = 0;
  for (const float r : scan.ranges) n += std::isfinite(r) ? 1 : 0;
  return n;
}

TEST(FaultSpec, ParsesEveryKindAndSaysWhatIsWrong) {
  const auto blackout = parseFaultSpec("lidar_blackout:start_s=60,duration_s=5,lidar=vertical");
  EXPECT_EQ(blackout.kind, FaultKind::LidarBlackout);
  EXPECT_EQ(blackout.lidar, LidarSelect::Vertical);
  EXPECT_DOUBLE_EQ(blackout.start_s, 60.0);
  EXPECT_DOUBLE_EQ(blackout.duration_s, 5.0);
  EXPECT_EQ(describe(blackout), "lidar_blackout lidar=vertical start_s=60 duration_s=5");
  EXPECT_EQ(parseFaultSpec("lidar_dead:start_s=3,lidar=horizontal").duration_s, kForever);
  const auto bias = parseFaultSpec("velocity_bias:start_s=1,bias_y_mps=0.3,frame=world");
  EXPECT_EQ(bias.frame, BiasFrame::World);
  EXPECT_DOUBLE_EQ(bias.bias_mps.y(), 0.3);
  EXPECT_DOUBLE_EQ(parseFaultSpec("gust:start_s=1,peak_mps=8").duration_s, 4.0);
  EXPECT_TRUE(std::isnan(parseFaultSpec("gust:start_s=1,peak_mps=8").toward_deg));
  EXPECT_DOUBLE_EQ(parseFaultSpec("gyro_bias:start_s=0,bias_deg_s=2").bias_deg_s, 2.0);
  EXPECT_DOUBLE_EQ(parseFaultSpec("command_loss:start_s=2,duration_s=3").duration_s, 3.0);

  auto message = [](const std::string& spec) {
    try {
      (void)parseFaultSpec(spec);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("lidar_storm:start_s=1").find("expected lidar_blackout"), std::string::npos);
  EXPECT_NE(message("lidar_blackout:start_s=1").find("duration_s is required"), std::string::npos);
  EXPECT_NE(message("lidar_dead:start_s=1").find("horizontal or vertical"), std::string::npos);
  EXPECT_NE(message("gust:start_s=1,peak_mps=8,lidar=both").find("not a key of gust"),
            std::string::npos);
  EXPECT_NE(message("gust:start_s=1,peak_mps=eight").find("is not a number"), std::string::npos);
  EXPECT_NE(message("gyro_bias:start_s=1,bias_deg_s=90").find("bias_deg_s = 90 is outside"),
            std::string::npos);
  EXPECT_NE(message("command_loss:start_s=-1,duration_s=1").find("start_s = -1"), std::string::npos);
}

TEST(InjectedFaults, AScheduleThatNeverFiresChangesNoBit) {
  auto log = [](const SimulatorConfig& config) {
    Simulator sim(wall(), face(), config, kStart);
    std::vector<double> out;
    hover(sim, 6.0, true, [&](const msg::SensorFrame& f) {
      out.insert(out.end(), {sim.truth().position.x(), sim.truth().position.y(),
                             f.velocity.velocity_body.x(), f.imu.yaw_rate, f.imu.yaw_integrated,
                             sim.truth().wind.x()});
      for (const float r : f.horizontal.ranges) out.push_back(r);
    });
    return out;
  };
  SimulatorConfig none;
  none.wind.mean_speed_mps = 3.0;
  SimulatorConfig late = none;
  for (const char* spec : {"lidar_blackout:start_s=1000,duration_s=5", "lidar_dead:start_s=1000,lidar=vertical",
                           "velocity_bias:start_s=1000,bias_x_mps=1", "gyro_bias:start_s=1000,bias_deg_s=5",
                           "gust:start_s=1000,peak_mps=8", "command_loss:start_s=1000,duration_s=5"}) {
    late.faults.push_back(parseFaultSpec(spec));
  }
  const auto a = log(none);
  const auto b = log(late);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

TEST(InjectedFaults, ABlackoutEmptiesEverySampleTakenDuringItAndOnlyThose) {
  Simulator sim(wall(), face(), withFault("lidar_blackout:start_s=2,duration_s=1.5,lidar=horizontal"), kStart);
  int blank_scans = 0, seen_inside = 0, seen_outside = 0;
  hover(sim, 6.0, true, [&](const msg::SensorFrame& f) {
    if (f.horizontal_fresh) {
      const auto& s = f.horizontal;
      for (std::size_t i = 0; i < s.ranges.size(); ++i) {
        const double t = s.stamp_s + static_cast<double>(i) * s.time_increment;
        const bool inside = t >= 2.0 && t < 3.5;
        if (inside) {
          ASSERT_TRUE(std::isnan(s.ranges[i])) << "sample at " << t << " s";
          ++seen_inside;
        } else if (std::isfinite(s.ranges[i])) {
          ++seen_outside;
        }
      }
      if (returnsIn(s) == 0) ++blank_scans;
    }
    // The other LiDAR is untouched.
    if (f.vertical_fresh) {
      EXPECT_GT(returnsIn(f.vertical), 10);
    }
  });
  EXPECT_GE(blank_scans, 2);  // the scans wholly inside [2, 3.5) s
  EXPECT_GT(seen_inside, 1000);
  EXPECT_GT(seen_outside, 1000);
  ASSERT_EQ(sim.faults().transitions().size(), 2u);
  EXPECT_DOUBLE_EQ(sim.faults().transitions()[0].t_s, 2.0);
  EXPECT_FALSE(sim.faults().transitions()[1].started);
}

TEST(InjectedFaults, ADeadLidarDeliversNoScanEndingAfterItDied) {
  Simulator sim(wall(), face(), withFault("lidar_dead:start_s=2.2,lidar=vertical"), kStart);
  int vertical_before = 0, vertical_late = 0, horizontal_late = 0;
  hover(sim, 6.0, true, [&](const msg::SensorFrame& f) {
    if (f.vertical_fresh) {
      EXPECT_LT(f.vertical.stamp_s + f.vertical.scan_time, 2.2);
      ++vertical_before;
    }
    // A 2 Hz scan that began before 2.2 s has ended by 2.7 s: nothing may arrive after that.
    if (f.vertical_fresh && f.stamp_s > 2.7) ++vertical_late;
    if (f.horizontal_fresh && f.stamp_s > 2.7) ++horizontal_late;
  });
  EXPECT_GE(vertical_before, 3);
  EXPECT_EQ(vertical_late, 0);
  EXPECT_GE(horizontal_late, 6);  // the other LiDAR goes on
}

TEST(InjectedFaults, LostCommandsPutTheAutopilotInHoldUntilTheyReturn) {
  SimulatorConfig config = withFault("command_loss:start_s=2,duration_s=3");
  Simulator sim(wall(), face(), config, kStart);
  double first_hold = -1.0, last_hold = -1.0;
  for (int k = 1; k <= 80; ++k) {
    msg::VelocityCommand c;
    c.stamp_s = sim.time();
    c.linear_body = Vec3(0.0, 0.5, 0.0);  // along the wall, sent every 0.1 s throughout
    sim.setCommand(c);
    sim.advanceTo(0.1 * k);
    if (sim.truth().holding) {
      if (first_hold < 0.0) first_hold = sim.time();
      last_hold = sim.time();
    }
  }
  // PX4 holds once the last setpoint is older than COM_OF_LOSS_T (1 s), and leaves the hold on
  // the first setpoint after the loss.
  EXPECT_NEAR(first_hold, 2.0 + config.vehicle.setpoint_timeout_s, 0.11);
  EXPECT_NEAR(last_hold, 5.0, 0.11);
  EXPECT_FALSE(sim.truth().holding);
}

TEST(InjectedFaults, AVelocityBiasIsInTheEstimateAndPx4FliesOnIt) {
  SimulatorConfig config = withFault("velocity_bias:start_s=1,bias_x_mps=0.4,frame=world");
  config.vehicle.velocity_bias_sigma_mps = 0.0;
  config.vehicle.velocity_noise_sigma_mps = 0.0;
  Simulator sim(wall(), face(), config, kStart);
  double estimate_minus_truth = 0.0;
  hover(sim, 12.0, true, [&](const msg::SensorFrame& f) {
    estimate_minus_truth = f.velocity.velocity_body.x() - sim.truth().velocity.x();
  });
  EXPECT_NEAR(estimate_minus_truth, 0.4, 1e-9);
  // Told to stop, PX4 brings the biased estimate to zero: the vehicle really moves at -0.4.
  EXPECT_NEAR(sim.truth().velocity.x(), -0.4, 0.05);
  EXPECT_LT(sim.truth().position.x(), kStart.position.x() - 3.0);
}

TEST(InjectedFaults, AGyroBiasDriftsTheIntegratedHeadingAtItsRate) {
  SimulatorConfig config = withFault("gyro_bias:start_s=1,duration_s=10,bias_deg_s=2");
  config.vehicle.gyro_bias_sigma_deg_h = 0.0;
  config.vehicle.gyro_noise_density_deg_s_rthz = 0.0;
  Simulator sim(wall(), face(), config, kStart);
  double yaw_at_1 = 0.0, yaw_at_11 = 0.0, yaw_at_14 = 0.0;
  hover(sim, 14.0, true, [&](const msg::SensorFrame& f) {
    const double drift = f.imu.yaw_integrated - sim.truth().yaw;
    if (std::abs(f.stamp_s - 1.0) < 1e-6) yaw_at_1 = drift;
    if (std::abs(f.stamp_s - 11.0) < 1e-6) yaw_at_11 = drift;
    if (std::abs(f.stamp_s - 14.0) < 1e-6) yaw_at_14 = drift;
  });
  EXPECT_NEAR(geometry::radToDeg(yaw_at_11 - yaw_at_1), 20.0, 0.05);
  EXPECT_NEAR(yaw_at_14, yaw_at_11, 1e-6);  // over once it ends
}

TEST(InjectedFaults, AGustBlowsTowardsWhereTheVehicleFacesWhenNoDirectionIsGiven) {
  Simulator sim(wall(), face(), withFault("gust:start_s=1,duration_s=2,peak_mps=8"), kStart);
  Vec3 peak = Vec3::Zero();
  hover(sim, 4.0, true, [&](const msg::SensorFrame&) {
    if (sim.truth().wind.norm() > peak.norm()) peak = sim.truth().wind;
  });
  EXPECT_NEAR(peak.norm(), 8.0, 0.05);  // calm air: the gust alone, (1 - cos) peak at 2 s
  EXPECT_NEAR(peak.x(), 8.0, 0.05);     // the start heading is 0: towards the wall at +x
  EXPECT_TRUE(sim.truth().wind.isZero(1e-12));
}

}  // namespace
}  // namespace bi::sim
