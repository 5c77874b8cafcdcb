// Robustness on ≥ 1,000 seeded cluttered scans (ground, vegetation, a second girder, a column
// behind, sparse 50-point scans, dropouts). Goals (issue 5): never a wrong surface with a
// valid flag, and a valid fix on ≥ 98% of the scans where the surface is plainly visible.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "perception/perception.hpp"
#include "referee.hpp"

namespace {

using bi::geometry::degToRad;
using bi::perception::SurfaceKind;
using bi::test::Tally;

TEST(Robustness, GivenClutteredGirderScansThenNoWrongFixAndValidWhenPlainlyVisible) {
  std::mt19937_64 rng(5);
  bi::perception::Perception perception;
  Tally tally;
  for (int i = 0; i < 700; ++i) {
    const auto truth = bi::test::randomGirderTruth(rng, {2.5, 8.0, 12.0});
    const bi::test::Clutter clutter = bi::test::randomClutter(rng);
    const auto spec = bi::test::randomSpec(rng, i);
    const auto scans = bi::test::renderGirderCase(truth, clutter, spec, rng);
    const bool plain = bi::test::visibility(scans.vertical, scans.target).plain();
    const auto& fix = perception.process(scans.horizontal, scans.vertical, SurfaceKind::kGirder).fix;
    ++tally.scans;
    tally.plain += plain ? 1 : 0;
    if (!fix.valid) continue;
    ++tally.valid;
    tally.plain_valid += plain ? 1 : 0;
    const std::string why = bi::test::girderFixError(fix, truth, spec);
    if (!why.empty()) ADD_FAILURE() << "wrong girder fix in case " << i << ": " << why << "rays " << spec.rays;
    tally.wrong += why.empty() ? 0 : 1;
  }
  report("girder", tally);
  EXPECT_EQ(tally.wrong, 0);
  // Measured 100% (544/544): ground or a branch just past the web's lower edge hides that
  // edge only (allow_hidden_start), not the fix.
  EXPECT_GE(tally.plain_valid, 0.98 * tally.plain);
  EXPECT_GT(tally.plain, 400);
}

TEST(Robustness, GivenClutteredColumnScansThenNoWrongFixAndValidWhenPlainlyVisible) {
  std::mt19937_64 rng(6);
  bi::perception::Perception perception;
  Tally tally;
  for (int i = 0; i < 500; ++i) {
    const auto truth = bi::test::randomColumnTruth(rng, {2.5, 8.0, 12.0}, 1.5);
    const bi::test::Clutter clutter = bi::test::randomClutter(rng);
    const auto spec = bi::test::randomSpec(rng, i);
    const auto scans = bi::test::renderColumnCase(truth, clutter, spec, rng);
    const bool plain = bi::test::visibility(scans.horizontal, scans.target).plain();
    const auto& fix = perception.process(scans.horizontal, scans.vertical, SurfaceKind::kColumn).fix;
    ++tally.scans;
    tally.plain += plain ? 1 : 0;
    if (!fix.valid) continue;
    ++tally.valid;
    tally.plain_valid += plain ? 1 : 0;
    const std::string why = bi::test::columnFixError(fix, truth, spec);
    if (!why.empty()) ADD_FAILURE() << "wrong column fix in case " << i << ": " << why << "rays " << spec.rays;
    tally.wrong += why.empty() ? 0 : 1;
  }
  report("column", tally);
  EXPECT_EQ(tally.wrong, 0);
  EXPECT_GE(tally.plain_valid, 0.98 * tally.plain);
  EXPECT_GT(tally.plain, 250);
}

}  // namespace
