#include "core/yaml_reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace {

using bi::InputError;
using bi::yaml::MapReader;
using bi::yaml::Range;
using ::testing::HasSubstr;

MapReader rootOf(const std::string& text) {
  static std::vector<YAML::Node> keep;  // MapReader holds the node; keep documents alive
  keep.push_back(bi::yaml::parseText(text, "t.yaml"));
  return MapReader::root(keep.back(), "t.yaml");
}

// Runs `action` and returns the InputError's what(), or "" when nothing was thrown.
template <typename Action>
std::string errorOf(Action action) {
  try {
    action();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(EditDistance, CountsInsertionsDeletionsSubstitutions) {
  EXPECT_EQ(bi::yaml::editDistance("girder", "girder"), 0u);
  EXPECT_EQ(bi::yaml::editDistance("grider", "girder"), 2u);
  EXPECT_EQ(bi::yaml::editDistance("", "abc"), 3u);
  EXPECT_EQ(bi::yaml::editDistance("depth_m", "depht_m"), 2u);
  EXPECT_EQ(bi::yaml::editDistance("kitten", "sitting"), 3u);
}

TEST(NearestKey, SuggestsCloseKeysOnly) {
  const std::vector<std::string_view> known{"supports", "girder", "profile", "terrain"};
  EXPECT_EQ(bi::yaml::nearestKey("grilder", known).value_or(""), "girder");
  EXPECT_EQ(bi::yaml::nearestKey("suports", known).value_or(""), "supports");
  EXPECT_FALSE(bi::yaml::nearestKey("wind_speed", known).has_value());
}

TEST(ParseText, SyntaxErrorCarriesLineAndColumn) {
  const std::string message = errorOf([] { bi::yaml::parseText("a: 1\nb: [1, 2\n", "s.yaml"); });
  EXPECT_THAT(message, HasSubstr("s.yaml:"));
  EXPECT_THAT(message, HasSubstr("YAML syntax error"));
}

TEST(ParseText, EmptyAndCommentOnlyDocumentsAreErrors) {
  EXPECT_EQ(errorOf([] { bi::yaml::parseText("", "e.yaml"); }),
            "e.yaml:1:1: file is empty (no YAML content)");
  EXPECT_EQ(errorOf([] { bi::yaml::parseText("# only a comment\n", "e.yaml"); }),
            "e.yaml:1:1: file is empty (no YAML content)");
}

TEST(ReadFile, MissingDirectoryAndOversizedFilesAreRefused) {
  EXPECT_EQ(errorOf([] { bi::yaml::readFileText("/no/such/file.yaml"); }),
            "/no/such/file.yaml: no such file");
  EXPECT_THAT(errorOf([] { bi::yaml::readFileText("/tmp"); }), HasSubstr("is a directory"));
  const std::string path = ::testing::TempDir() + "bi_big.yaml";
  {
    std::ofstream out(path);
    out << std::string(5000, 'x');
  }
  EXPECT_THAT(errorOf([&] { bi::yaml::readFileText(path, 4096); }), HasSubstr("larger than"));
  EXPECT_EQ(bi::yaml::readFileText(path, 8192).size(), 5000u);
}

TEST(MapReader, UnknownKeySuggestsNearestAndPointsAtTheKey) {
  const auto root = rootOf("name: x\ngrilder: 3\n");
  EXPECT_EQ(errorOf([&] { root.allowKeys({"name", "girder"}); }),
            "t.yaml:2:1: unknown key 'grilder'; did you mean 'girder'?");
}

TEST(MapReader, UnknownKeyWithoutNearOneListsKnownKeys) {
  const auto root = rootOf("zzzzzz: 3\n");
  EXPECT_EQ(errorOf([&] { root.allowKeys({"name", "girder"}); }),
            "t.yaml:1:1: unknown key 'zzzzzz'; known keys: name, girder");
}

TEST(MapReader, DuplicateKeysAreRejected) {
  const auto root = rootOf("name: a\nname: b\n");
  EXPECT_EQ(errorOf([&] { root.allowKeys({"name"}); }), "t.yaml:2:1: duplicate key 'name'");
}

TEST(MapReader, NumbersAreCheckedForTypeFinitenessAndRange) {
  const auto root = rootOf(
      "ok_m: 2.5\nneg_m: -1\nnan_m: .nan\ninf_m: .inf\ntext_m: deep\nlist_m: [1]\nhuge_m: 1e12\n");
  const Range positive = Range::positive(1000.0);
  EXPECT_DOUBLE_EQ(root.number("ok_m", positive), 2.5);
  EXPECT_EQ(errorOf([&] { root.number("neg_m", positive); }),
            "t.yaml:2:8: neg_m must be > 0 m and <= 1000 m, got -1 m");
  EXPECT_EQ(errorOf([&] { root.number("nan_m", positive); }), "t.yaml:3:8: nan_m must not be NaN");
  EXPECT_EQ(errorOf([&] { root.number("inf_m", positive); }),
            "t.yaml:4:8: inf_m must be finite, got inf");
  EXPECT_EQ(errorOf([&] { root.number("text_m", positive); }),
            "t.yaml:5:9: text_m must be a number, got 'deep'");
  EXPECT_EQ(errorOf([&] { root.number("list_m", positive); }),
            "t.yaml:6:9: list_m must be a number, got a list");
  EXPECT_THAT(errorOf([&] { root.number("huge_m", positive); }), HasSubstr("got 1e+12 m"));
}

TEST(MapReader, MissingRequiredFieldAndDefaults) {
  const auto root = rootOf("a: 1\nempty:\n");
  EXPECT_EQ(errorOf([&] { root.number("b_m", Range::positive(10)); }),
            "t.yaml:1:1: missing required field 'b_m'");
  EXPECT_DOUBLE_EQ(root.number("b_m", 7.0, Range::positive(10)), 7.0);
  EXPECT_FALSE(root.has("empty"));  // `key:` with no value counts as absent
  EXPECT_THAT(errorOf([&] { root.string("empty"); }), HasSubstr("t.yaml:2:1: missing required"));
}

TEST(MapReader, NestedPathsAppearInMessages) {
  const auto root = rootOf("girder:\n  depth_m: 0\nsupports:\n  - {x_m: 1}\n  - {x_m: oops}\n");
  EXPECT_EQ(errorOf([&] { root.map("girder").number("depth_m", Range::positive(100)); }),
            "t.yaml:2:12: girder.depth_m must be > 0 m and <= 100 m, got 0 m");
  const auto list = root.sequence("supports", 1, 10);
  EXPECT_DOUBLE_EQ(list.map(0).number("x_m", Range::magnitude(10)), 1.0);
  EXPECT_EQ(errorOf([&] { list.map(1).number("x_m", Range::magnitude(10)); }),
            "t.yaml:5:11: supports[1].x_m must be a number, got 'oops'");
}

TEST(MapReader, SequenceLengthLimits) {
  const auto root = rootOf("xs: [1, 2, 3, 4]\n");
  EXPECT_EQ(errorOf([&] { root.sequence("xs", 1, 3); }),
            "t.yaml:1:5: xs has 4 items; the limit is 3");
  EXPECT_EQ(errorOf([&] { root.sequence("xs", 5, 9); }),
            "t.yaml:1:5: xs needs at least 5 items, got 4");
  EXPECT_EQ(root.numbers("xs", 1, 4, Range::magnitude(10)).size(), 4u);
}

TEST(MapReader, ChoiceSuggestsAndBooleansAreStrict) {
  const auto root = rootOf("kind: colum\nflag: maybe\nyes_flag: true\n");
  EXPECT_EQ(errorOf([&] { root.choice("kind", {"column", "abutment"}); }),
            "t.yaml:1:7: kind must be one of column, abutment, got 'colum'; did you mean "
            "'column'?");
  EXPECT_THAT(errorOf([&] { root.boolean("flag", false); }), HasSubstr("must be true or false"));
  EXPECT_TRUE(root.boolean("yes_flag", false));
  EXPECT_EQ(root.choice("other", "abutment", {"column", "abutment"}), "abutment");
}

TEST(MapReader, NonMapTopLevelIsRejected) {
  const auto node = bi::yaml::parseText("- a\n- b\n", "l.yaml");
  EXPECT_EQ(errorOf([&] { MapReader::root(node, "l.yaml"); }),
            "l.yaml:1:1: the file's top level must be a mapping of 'key: value' lines, got a list");
}

TEST(MapReader, IntegersAreWholeAndBounded) {
  const auto root = rootOf("n: 3\nf: 2.5\nbig: 99999\n");
  EXPECT_EQ(root.integer("n", 0, 10), 3);
  EXPECT_THAT(errorOf([&] { root.integer("f", 0, 10); }), HasSubstr("must be a whole number"));
  EXPECT_THAT(errorOf([&] { root.integer("big", 0, 10); }), HasSubstr("between 0 and 10"));
}

TEST(MapReader, ControlCharactersInValuesDoNotBreakTheOneLineMessage) {
  const auto root = rootOf("x_m: \"a\\nb\"\n");
  const std::string message = errorOf([&] { root.number("x_m", Range::magnitude(1)); });
  EXPECT_EQ(message.find('\n'), std::string::npos);
  EXPECT_THAT(message, HasSubstr("'a?b'"));
}

TEST(UnitOfKey, ReadsTheSuffix) {
  EXPECT_EQ(bi::yaml::unitOfKey("width_m"), "m");
  EXPECT_EQ(bi::yaml::unitOfKey("heading_deg"), "deg");
  EXPECT_EQ(bi::yaml::unitOfKey("grade_pct"), "%");
  EXPECT_EQ(bi::yaml::unitOfKey("speed_mps"), "m/s");
  EXPECT_EQ(bi::yaml::unitOfKey("name"), "");
}

TEST(Range, DescribesAndContains) {
  EXPECT_TRUE(Range::positive(1).contains(1.0));
  EXPECT_FALSE(Range::positive(1).contains(0.0));
  EXPECT_TRUE(Range::nonNegative(1).contains(0.0));
  EXPECT_FALSE(Range::magnitude(5).contains(std::nan("")));
  EXPECT_EQ(Range::between(-1, 2).describe("m"), ">= -1 m and <= 2 m");
}

}  // namespace
