#include <gtest/gtest.h>

#include "core/input_error.hpp"

namespace {

TEST(InputError, FormatsFileLineColumnLikeACompiler) {
  const bi::InputError error({"bridge.yaml", 12, 5}, "supports[2].x_m", "is negative");
  EXPECT_STREQ(error.what(), "bridge.yaml:12:5: is negative");
  EXPECT_EQ(error.field(), "supports[2].x_m");
  EXPECT_EQ(error.message(), "is negative");
  EXPECT_EQ(error.where().line, 12);
}

TEST(InputError, OmitsUnknownParts) {
  EXPECT_EQ(bi::formatLocated({"f.yaml", 0, 0}, "no such file"), "f.yaml: no such file");
  EXPECT_EQ(bi::formatLocated({"f.yaml", 3, 0}, "bad line"), "f.yaml:3: bad line");
  EXPECT_EQ(bi::formatLocated({"", 0, 0}, "x"), "<input>: x");
}

}  // namespace
