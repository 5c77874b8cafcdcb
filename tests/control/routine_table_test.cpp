#include "control/routine_table.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace bi::control {
namespace {

using perception::SurfaceKind;

TEST(RoutineTable, CoversAllEightRoutinesOncePerRow) {
  const auto& table = routineTable();
  ASSERT_EQ(table.size(), 8U);
  std::set<std::string> names;
  for (std::size_t i = 0; i < table.size(); ++i) {
    EXPECT_EQ(static_cast<std::size_t>(table[i].id), i) << "row " << i << " out of order";
    names.insert(std::string(table[i].name));
    EXPECT_EQ(routineIdFromString(table[i].name), table[i].id);
  }
  EXPECT_EQ(names, (std::set<std::string>{"GR", "GL", "CU", "CD", "BR", "BL", "TR", "TL"}));
  EXPECT_FALSE(routineIdFromString("XX").has_value());
}

TEST(RoutineTable, SurfaceKindsAndAxesFollowConventions) {
  struct Expect {
    RoutineId id;
    SurfaceKind kind;
    BodyAxis nominal_axis;
    double nominal_sign;
    BodyAxis standoff_axis;
    double surface_sign;
  };
  // Right = body −y, up = +z; side faces ahead, soffit above, deck below (docs/conventions.md).
  const Expect expected[] = {
      {RoutineId::kGR, SurfaceKind::kGirder, BodyAxis::kY, -1.0, BodyAxis::kX, +1.0},
      {RoutineId::kGL, SurfaceKind::kGirder, BodyAxis::kY, +1.0, BodyAxis::kX, +1.0},
      {RoutineId::kCU, SurfaceKind::kColumn, BodyAxis::kZ, +1.0, BodyAxis::kX, +1.0},
      {RoutineId::kCD, SurfaceKind::kColumn, BodyAxis::kZ, -1.0, BodyAxis::kX, +1.0},
      {RoutineId::kBR, SurfaceKind::kBottom, BodyAxis::kY, -1.0, BodyAxis::kZ, +1.0},
      {RoutineId::kBL, SurfaceKind::kBottom, BodyAxis::kY, +1.0, BodyAxis::kZ, +1.0},
      {RoutineId::kTR, SurfaceKind::kTop, BodyAxis::kY, -1.0, BodyAxis::kZ, -1.0},
      {RoutineId::kTL, SurfaceKind::kTop, BodyAxis::kY, +1.0, BodyAxis::kZ, -1.0},
  };
  for (const Expect& e : expected) {
    const RoutineSpec& spec = routineSpec(e.id);
    SCOPED_TRACE(std::string(spec.name));
    EXPECT_EQ(spec.surface, e.kind);
    EXPECT_EQ(spec.nominal_axis, e.nominal_axis);
    EXPECT_EQ(spec.nominal_sign, e.nominal_sign);
    EXPECT_EQ(spec.standoff_axis, e.standoff_axis);
    EXPECT_EQ(spec.surface_sign, e.surface_sign);
    // The three axes of a routine are distinct: one loop per axis, nominal on the third.
    EXPECT_NE(spec.standoff_axis, spec.edge_axis);
    EXPECT_NE(spec.standoff_axis, spec.nominal_axis);
    EXPECT_NE(spec.edge_axis, spec.nominal_axis);
  }
}

}  // namespace
}  // namespace bi::control
