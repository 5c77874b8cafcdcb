#pragma once
// Readers for real 2D scan logs, for tests and benchmarks (not the hot path: they allocate and
// throw bi::InputError with file, line and column on malformed input).
//
// CARMEN logs (FLASER lines, e.g. the Intel Research Lab and ACES logs): n ranges over a 180°
// front field of view. Bearing convention: bearing_i = −90° + i·180°/(n−1), counter-clockwise,
// 0 = robot forward (the linspace of acschaefer/ple's carmenread.m); the 1°-step alternative
// differs by under 1° at the ends. Ranges at or beyond `max_range_m` are max-range readings:
// range_max is set just below it so they are no return.
//
// YDLIDAR X4 text (BradleyWood/Lidar-Dataset): per line "distance, angle change, elapsed time,
// r_0, r_1, ...". The source states neither the angle of sample 0 nor the direction; we take
// sample 0 at 0 rad, counter-clockwise (LaserScan's convention), step 2π/n. 0 and values
// outside [0.12, 10] m are no return.

#include <string>
#include <vector>

#include "core/messages.hpp"

namespace bi::perception {

struct CarmenScan {
  msg::LaserScan scan;
  double x = 0.0;  // SLAM-corrected pose of the robot (m, m, rad)
  double y = 0.0;
  double theta = 0.0;
  int line = 0;    // 1-based line in the file
};

struct YdlidarScan {
  msg::LaserScan scan;
  double distance = 0.0;      // pose change as logged (units unstated by the source)
  double angle_change = 0.0;
  double elapsed_s = 0.0;
  int line = 0;
};

std::vector<CarmenScan> readCarmenLog(const std::string& path, double max_range_m = 50.0);
std::vector<YdlidarScan> readYdlidarLog(const std::string& path);

// The same, from text already in memory (`name` is used in error messages).
std::vector<CarmenScan> parseCarmenLog(const std::string& text, const std::string& name,
                                       double max_range_m = 50.0);
std::vector<YdlidarScan> parseYdlidarLog(const std::string& text, const std::string& name);

}  // namespace bi::perception
