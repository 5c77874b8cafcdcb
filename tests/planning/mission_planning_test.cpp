#include <gtest/gtest.h>

#include "core/input_error.hpp"
#include "planning/mission_planning.hpp"

namespace bi::planning {
namespace {

TEST(MissionPlanning, ReadsEveryField) {
  PlannerOptions options;
  applyMissionPlanningText(
      "other: {x: 1}\n"
      "planning:\n"
      "  nominal_speed_mps: 0.8\n"
      "  lidar_range_m: 25\n"
      "  min_sample_step_m: 0.5\n"
      "  hop_clearance_m: 2.5\n"
      "  support_clearance_m: 4\n"
      "  solver: exact\n"
      "  time_limit_s: 2\n"
      "  seed: 7\n"
      "  transits: false\n"
      "  launch: {x_m: 1, y_m: -2, z_m: 3}\n"
      "  landing: {x_m: 4, y_m: 5, z_m: 6}\n",
      "m.yaml", options);
  EXPECT_EQ(options.nominal_speed_mps, 0.8);
  EXPECT_EQ(options.reference.lidar_range_m, 25.0);
  EXPECT_EQ(options.reference.min_sample_step_m, 0.5);
  EXPECT_EQ(options.reference.hop_clearance_m, 2.5);
  EXPECT_EQ(options.reference.support_clearance_m, 4.0);
  EXPECT_EQ(options.solver, gtsp::Solver::kExact);
  EXPECT_EQ(options.time_limit_s, 2.0);
  EXPECT_EQ(options.seed, 7U);
  EXPECT_FALSE(options.transits);
  EXPECT_EQ(*options.launch, geometry::Vec3(1, -2, 3));
  EXPECT_EQ(*options.landing, geometry::Vec3(4, 5, 6));
}

TEST(MissionPlanning, NoSectionChangesNothing) {
  PlannerOptions options;
  applyMissionPlanningText("vehicle: {preset: x}\n", "m.yaml", options);
  EXPECT_EQ(options.nominal_speed_mps, PlannerOptions{}.nominal_speed_mps);
  EXPECT_FALSE(options.launch);
}

TEST(MissionPlanning, BadValuesPointAtTheirLine) {
  PlannerOptions options;
  const auto lineOf = [&](const std::string& text) {
    try {
      applyMissionPlanningText(text, "m.yaml", options);
    } catch (const InputError& error) {
      return error.where().line;
    }
    return -1;
  };
  EXPECT_EQ(lineOf("planning:\n  nominal_speed_mps: -1\n"), 2);
  EXPECT_EQ(lineOf("planning:\n  x: 1\n  lidar_range_m: .nan\n"), 2);  // unknown key first
  EXPECT_EQ(lineOf("planning:\n  lidar_range_m: .nan\n"), 2);
  EXPECT_EQ(lineOf("planning:\n  solver: quick\n"), 2);
  EXPECT_EQ(lineOf("planning:\n  seed: 3\n  hop_clearance_m: -1\n"), 3);
  EXPECT_EQ(lineOf("planning:\n  launch: {x_m: 1, y_m: 2}\n"), 2);
  EXPECT_EQ(lineOf("planning: [1, 2]\n"), 1);
}

}  // namespace
}  // namespace bi::planning
