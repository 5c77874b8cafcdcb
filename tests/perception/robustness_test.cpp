// Robustness on ≥ 1,000 seeded cluttered scans (ground, vegetation, a second girder, a column
// behind, sparse 50-point scans, dropouts). Goals (issue 5): never a wrong surface with a
// valid flag, and a valid fix on ≥ 98% of the scans where the surface is plainly visible.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "perception/perception.hpp"
#include "scenes.hpp"

namespace {

using bi::geometry::degToRad;
using bi::perception::SurfaceKind;
using bi::test::Wall;

// Returns of `scan` on the target segment (within 4 cm), and rays that point at it.
struct Visibility {
  int expected = 0;
  int returned = 0;
  bool first_seen = false;  // the extreme rays towards the target return from it: its ends
  bool last_seen = false;   // are in view, not hidden
  bool plain() const {
    return returned >= 6 && returned >= 0.8 * expected && first_seen && last_seen;
  }
};

Visibility visibility(const bi::msg::LaserScan& scan,
                      const Wall& target) {
  Visibility v;
  const bi::geometry::Vec2 e = (target.b - target.a).normalized();
  const bi::geometry::Vec2 n(-e.y(), e.x());
  auto onTarget = [&](const bi::geometry::Vec2& p) {
    const double along = e.dot(p - target.a);
    return std::abs(n.dot(p - target.a)) < 0.04 && along >= -0.05 &&
           along <= (target.b - target.a).norm() + 0.05;
  };
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const bi::geometry::Vec2 dir(std::cos(angle), std::sin(angle));
    // Expected: every ray towards the target, occluded or not; an occluded surface is not
    // plainly visible.
    if (!std::isfinite(bi::test::castRay({target}, dir))) continue;
    ++v.expected;
    const float r = scan.ranges[i];
    // A dropout at an end is not hiding it (the scanner simply lost that return).
    const bool on = std::isfinite(r) && onTarget(static_cast<double>(r) * dir);
    const bool unhidden = on || std::isnan(r);
    if (v.expected == 1) v.first_seen = unhidden;
    v.last_seen = unhidden;
    if (on) ++v.returned;
  }
  return v;
}

struct Tally {
  int scans = 0;
  int plain = 0;
  int plain_valid = 0;
  int valid = 0;
  int wrong = 0;
};

void report(const char* name, const Tally& t) {
  std::printf("%s: %d scans, %d valid, %d wrong; plainly visible %d, valid among them %d (%.1f%%)\n",
              name, t.scans, t.valid, t.wrong, t.plain, t.plain_valid,
              t.plain > 0 ? 100.0 * t.plain_valid / t.plain : 0.0);
}

bi::test::ScanSpec randomSpec(std::mt19937_64& rng, int i) {
  bi::test::ScanSpec spec;
  const int sizes[] = {50, 360, 500, 720, 1000};
  spec.rays = sizes[i % 5];
  std::uniform_real_distribution<double> dropout(0.0, 0.3);
  spec.dropout = i % 3 == 0 ? dropout(rng) : 0.0;
  return spec;
}

bi::test::Clutter randomClutter(std::mt19937_64& rng) {
  std::bernoulli_distribution coin(0.5);
  bi::test::Clutter clutter;
  clutter.ground = coin(rng);
  clutter.ground_depth_m = std::uniform_real_distribution<double>(3.0, 10.0)(rng);
  clutter.vegetation = coin(rng);
  clutter.second_girder = coin(rng);
  clutter.second_girder_setback_m = std::uniform_real_distribution<double>(1.0, 4.0)(rng);
  clutter.column_behind = coin(rng);
  clutter.column_setback_m = std::uniform_real_distribution<double>(0.3, 1.5)(rng);
  return clutter;
}

TEST(Robustness, GivenClutteredGirderScansThenNoWrongFixAndValidWhenPlainlyVisible) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> standoff(2.5, 8.0);
  std::uniform_real_distribution<double> heading(degToRad(-12.0), degToRad(12.0));
  std::uniform_real_distribution<double> top(0.8, 2.5);
  std::uniform_real_distribution<double> depth(3.3, 4.7);
  bi::perception::Perception perception;
  Tally tally;
  for (int i = 0; i < 700; ++i) {
    bi::test::GirderTruth truth;
    truth.standoff_m = standoff(rng);
    truth.heading_rad = heading(rng);
    truth.top_m = top(rng);
    truth.bottom_m = truth.top_m - depth(rng);
    const bi::test::Clutter clutter = randomClutter(rng);
    const auto scene = bi::test::makeGirderScene(truth, clutter, rng);
    const auto spec = randomSpec(rng, i);
    const auto horizontal = bi::test::renderScan(scene.horizontal, spec, rng);
    const auto vertical = bi::test::renderScan(scene.vertical, spec, rng);
    const double dv = truth.standoff_m / std::cos(truth.heading_rad);
    const Visibility seen = visibility(vertical, {{dv, truth.bottom_m}, {dv, truth.top_m}});
    const auto& fix = perception.process(horizontal, vertical, SurfaceKind::kGirder).fix;
    ++tally.scans;
    tally.plain += seen.plain() ? 1 : 0;
    if (!fix.valid) continue;
    ++tally.valid;
    tally.plain_valid += seen.plain() ? 1 : 0;
    // A wrong surface, or an edge off by more than a run of three dropouts at 10 m.
    const double spacing = 10.0 * spec.fov / spec.rays;  // ray spacing at 10 m
    bool wrong = std::abs(fix.standoff_m - truth.standoff_m) > 0.15;
    wrong |= fix.heading_valid && std::abs(fix.heading_error_rad - truth.heading_rad) > degToRad(2.0);
    wrong |= fix.top.valid && std::abs(fix.top.offset_m - truth.top_m) > 0.1 + 3.0 * spacing;
    wrong |= fix.bottom.valid && std::abs(fix.bottom.offset_m - truth.bottom_m) > 0.1 + 3.0 * spacing;
    if (wrong) {
      ADD_FAILURE() << "wrong girder fix in case " << i << ": standoff " << fix.standoff_m
                    << " vs " << truth.standoff_m << ", top " << fix.top.offset_m << " vs "
                    << truth.top_m << ", bottom " << fix.bottom.offset_m << " vs " << truth.bottom_m
                    << " heading " << fix.heading_error_rad << " vs " << truth.heading_rad
                    << ", rays " << spec.rays;
    }
    tally.wrong += wrong ? 1 : 0;
  }
  report("girder", tally);
  EXPECT_EQ(tally.wrong, 0);
  EXPECT_GE(tally.plain_valid, 0.98 * tally.plain);
  EXPECT_GT(tally.plain, 400);
}

TEST(Robustness, GivenClutteredColumnScansThenNoWrongFixAndValidWhenPlainlyVisible) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> standoff(2.5, 8.0);
  std::uniform_real_distribution<double> heading(degToRad(-12.0), degToRad(12.0));
  std::uniform_real_distribution<double> centre(-1.5, 1.5);
  std::uniform_real_distribution<double> width(1.7, 2.3);
  bi::perception::Perception perception;
  Tally tally;
  for (int i = 0; i < 500; ++i) {
    bi::test::ColumnTruth truth;
    truth.standoff_m = standoff(rng);
    truth.heading_rad = heading(rng);
    truth.centre_m = centre(rng);
    truth.width_m = width(rng);
    const bi::test::Clutter clutter = randomClutter(rng);
    const auto scene = bi::test::makeColumnScene(truth, clutter, rng);
    const auto spec = randomSpec(rng, i);
    const auto horizontal = bi::test::renderScan(scene.horizontal, spec, rng);
    const auto vertical = bi::test::renderScan(scene.vertical, spec, rng);
    const Eigen::Rotation2Dd rot(truth.heading_rad);
    const Wall face{rot * bi::geometry::Vec2(truth.standoff_m, truth.centre_m - 0.5 * truth.width_m),
                    rot * bi::geometry::Vec2(truth.standoff_m, truth.centre_m + 0.5 * truth.width_m)};
    const Visibility seen = visibility(horizontal, face);
    const auto& fix = perception.process(horizontal, vertical, SurfaceKind::kColumn).fix;
    ++tally.scans;
    tally.plain += seen.plain() ? 1 : 0;
    if (!fix.valid) continue;
    ++tally.valid;
    tally.plain_valid += seen.plain() ? 1 : 0;
    const double spacing = 10.0 * spec.fov / spec.rays;
    const double tol = 0.1 + 3.0 * spacing;
    bool wrong = std::abs(fix.standoff_m - truth.standoff_m) > 0.15;
    wrong |= std::abs(fix.heading_error_rad - truth.heading_rad) > degToRad(5.0);
    wrong |= fix.left.valid && std::abs(fix.left.offset_m - (truth.centre_m + 0.5 * truth.width_m)) > tol;
    wrong |= fix.right.valid && std::abs(fix.right.offset_m - (truth.centre_m - 0.5 * truth.width_m)) > tol;
    if (wrong) {
      ADD_FAILURE() << "wrong column fix in case " << i << ": standoff " << fix.standoff_m << " vs "
                    << truth.standoff_m << ", centre " << fix.centre.offset_m << " vs "
                    << truth.centre_m << ", left " << fix.left.offset_m << " right "
                    << fix.right.offset_m << " heading " << fix.heading_error_rad << " vs "
                    << truth.heading_rad << ", rays " << spec.rays;
    }
    tally.wrong += wrong ? 1 : 0;
  }
  report("column", tally);
  EXPECT_EQ(tally.wrong, 0);
  EXPECT_GE(tally.plain_valid, 0.98 * tally.plain);
  EXPECT_GT(tally.plain, 250);
}

}  // namespace
