// The real scans in ../shared/data/scans (not part of the repository): the readers, nothing
// crashing on any scan of any file, and the dominant walls of consecutive Intel and ACES scans
// consistent with the logged (SLAM-corrected) pose change.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "core/input_error.hpp"
#include "perception/perception.hpp"
#include "perception/line_fit.hpp"
#include "perception/scan_readers.hpp"

namespace {

using bi::geometry::degToRad;
using bi::geometry::Line2;

const std::string kScans = std::string(BI_SHARED_DATA_DIR) + "/scans/";

#define SKIP_WITHOUT(file)                                                              \
  if (!std::filesystem::exists(kScans + (file))) {                                      \
    GTEST_SKIP() << "shared scan data absent: " << kScans + (file) << " (not in the repo)"; \
  }

// A robot-frame line in the world frame through the robot pose.
Line2 toWorld(const Line2& line, double x, double y, double yaw) {
  const double theta = line.theta + yaw;
  return bi::perception::normalised(line.rho + x * std::cos(theta) + y * std::sin(theta), theta);
}

struct Consistency {
  int pairs = 0;
  int matched = 0;
  std::vector<double> rho_errors;
  std::vector<double> theta_errors;
};

template <typename Scans>
Consistency wallConsistency(const Scans& scans) {
  bi::perception::Perception perception;
  Consistency c;
  std::vector<Line2> previous;
  Line2 previous_dominant;
  bool have_previous = false;
  for (const auto& s : scans) {
    const auto& result = perception.processSingle(s.scan, std::nullopt);
    std::vector<Line2> world;
    const bi::perception::LineSegment* dominant = nullptr;
    for (const auto& line : result.horizontal.lines) {
      world.push_back(toWorld(line.line, s.x, s.y, s.theta));
      if (dominant == nullptr || line.support > dominant->support) dominant = &line;
    }
    if (have_previous) {
      ++c.pairs;
      double best = 1e9;
      double best_rho = 0.0;
      double best_theta = 0.0;
      for (const Line2& w : world) {
        const double dt = std::abs(bi::geometry::wrapAngle(w.theta - previous_dominant.theta));
        const double dr = std::abs(w.rho - previous_dominant.rho);
        const double score = dr + 2.0 * dt;
        if (score < best) {
          best = score;
          best_rho = dr;
          best_theta = dt;
        }
      }
      if (best_rho <= 0.15 && best_theta <= degToRad(3.0)) {
        ++c.matched;
        c.rho_errors.push_back(best_rho);
        c.theta_errors.push_back(best_theta);
      }
    }
    have_previous = dominant != nullptr && dominant->support >= 20;
    if (have_previous) previous_dominant = toWorld(dominant->line, s.x, s.y, s.theta);
    previous = world;
  }
  return c;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

void expectConsistent(const char* name, const Consistency& c) {
  std::printf("%s: dominant wall re-found in the next scan in %d of %d pairs (%.1f%%); median "
              "|d rho| %.1f mm, median |d theta| %.2f deg\n",
              name, c.matched, c.pairs, 100.0 * c.matched / std::max(c.pairs, 1),
              1e3 * median(c.rho_errors), bi::geometry::radToDeg(median(c.theta_errors)));
  EXPECT_GT(c.pairs, 100);
  EXPECT_GE(c.matched, 0.55 * c.pairs);  // measured 62.6% (Intel), 58.4% (ACES)
  EXPECT_LT(median(c.rho_errors), 0.05);
  EXPECT_LT(median(c.theta_errors), degToRad(0.5));
}

TEST(RealScans, GivenIntelLogWhenReadThenEveryScanAndConsecutiveWallsAgree) {
  SKIP_WITHOUT("intel-corrected.log");
  const auto scans = bi::perception::readCarmenLog(kScans + "intel-corrected.log");
  ASSERT_EQ(scans.size(), 910U);
  EXPECT_EQ(scans[0].scan.ranges.size(), 180U);
  EXPECT_NEAR(scans[0].scan.angle_min, -M_PI / 2, 1e-12);
  EXPECT_NEAR(scans[0].scan.angle_min + 179 * scans[0].scan.angle_increment, M_PI / 2, 1e-9);
  EXPECT_FLOAT_EQ(scans[0].scan.ranges[0], 1.09F);
  expectConsistent("intel", wallConsistency(scans));
}

TEST(RealScans, GivenAcesLogWhenReadThenEveryScanAndConsecutiveWallsAgree) {
  SKIP_WITHOUT("aces-corrected.log");
  const auto scans = bi::perception::readCarmenLog(kScans + "aces-corrected.log");
  ASSERT_EQ(scans.size(), 440U);
  expectConsistent("aces", wallConsistency(scans));
}

TEST(RealScans, GivenEveryScanOfEveryFileWhenProcessedForEveryKindThenNothingBreaks) {
  SKIP_WITHOUT("ydlidar-x4-2019-05-03-19-39-14.dat");
  const auto yd = bi::perception::readYdlidarLog(kScans + "ydlidar-x4-2019-05-03-19-39-14.dat");
  ASSERT_EQ(yd.size(), 215U);
  std::vector<bi::msg::LaserScan> all;
  for (const auto& s : yd) all.push_back(s.scan);
  for (const char* file : {"intel-corrected.log", "aces-corrected.log"}) {
    if (!std::filesystem::exists(kScans + file)) continue;
    for (const auto& s : bi::perception::readCarmenLog(kScans + file)) all.push_back(s.scan);
  }
  bi::perception::Perception perception;
  int lines = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const auto& scan = all[i];
    const auto& other = all[(i + 1) % all.size()];
    for (int k = 0; k < bi::perception::kSurfaceKindCount; ++k) {
      const auto kind = static_cast<bi::perception::SurfaceKind>(k);
      const auto& r = perception.process(scan, other, kind);
      if (r.fix.valid) {
        ASSERT_TRUE(std::isfinite(r.fix.standoff_m));
      }
      perception.processSingle(scan, kind);
    }
    const auto& r = perception.processSingle(scan, std::nullopt);
    for (const auto& s : r.horizontal.lines) {
      ASSERT_TRUE(std::isfinite(s.line.rho) && std::isfinite(s.line.theta));
      ASSERT_GE(s.line.rho, 0.0);
      ++lines;
    }
  }
  EXPECT_GT(lines, static_cast<int>(all.size()));
}

TEST(ScanReaders, GivenMalformedLogsWhenParsedThenInputErrorWithLineAndColumn) {
  try {
    bi::perception::parseCarmenLog("# c\nFLASER 3 1.0 x 2.0 0 0 0 0 0 0 1.5 host 1.6\n", "a.log");
    FAIL() << "no error";
  } catch (const bi::InputError& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().column, 14);
    EXPECT_NE(std::string(e.what()).find("a.log:2:14:"), std::string::npos);
  }
  EXPECT_THROW(bi::perception::parseCarmenLog("FLASER 4 1 2\n", "b.log"), bi::InputError);
  EXPECT_THROW(bi::perception::parseCarmenLog("FLASER -3\n", "c.log"), bi::InputError);
  EXPECT_THROW(bi::perception::parseYdlidarLog("0.1, 0.2, 0.13, 1.0, abc\n", "d.dat"), bi::InputError);
  EXPECT_THROW(bi::perception::parseYdlidarLog("0.1, 0.2\n", "e.dat"), bi::InputError);
  EXPECT_THROW(bi::perception::readCarmenLog("/nonexistent/file.log"), bi::InputError);
  const auto ok = bi::perception::parseYdlidarLog("0.0, 0.1, 0.13, 0.0, 1e-39, 2.5, 3.0\n\n", "f.dat");
  ASSERT_EQ(ok.size(), 1U);
  EXPECT_EQ(ok[0].scan.ranges.size(), 4U);
  EXPECT_NEAR(ok[0].scan.angle_increment, M_PI / 2, 1e-12);
  EXPECT_FALSE(bi::perception::isReturn(ok[0].scan.ranges[1], 0.12, 10.0));
  const auto carmen = bi::perception::parseCarmenLog(
      "PARAM x 1 nohost 0\nFLASER 3 1.0 50 2.0 0.5 0.6 0.7 0 0 0 10.5 host 10.6\nNEFF 3\n", "g.log");
  ASSERT_EQ(carmen.size(), 1U);
  EXPECT_FALSE(bi::perception::isReturn(carmen[0].scan.ranges[1], carmen[0].scan.range_min,
                                        carmen[0].scan.range_max));  // max-range reading
  EXPECT_DOUBLE_EQ(carmen[0].theta, 0.7);
  EXPECT_DOUBLE_EQ(carmen[0].scan.stamp_s, 10.5);
}

}  // namespace
