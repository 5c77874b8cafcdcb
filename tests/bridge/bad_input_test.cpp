// Bad input: every file in tests/bridge/bad/ must fail with exactly the message on its first
// line ("# expect: :LINE:COL: message", after the file's path). Plus generated cases that are
// too big for the corpus, and mutated examples that must never crash.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "bridge/load.hpp"
#include "bridge/test_support.hpp"

namespace {

using ::testing::HasSubstr;

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::string badDir() { return std::string(BI_SOURCE_DIR) + "/tests/bridge/bad"; }

std::vector<std::string> corpus() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(badDir())) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

template <typename Action>
std::string inputErrorOf(Action action) {
  try {
    action();
  } catch (const bi::InputError& error) {
    return error.what();
  }
  return "<no InputError>";
}

TEST(BadInput, CorpusIsThere) { EXPECT_GE(corpus().size(), 40u); }

TEST(BadInput, EveryCorpusFileFailsWithItsExpectedMessage) {
  const std::string prefix = "# expect: ";
  for (const auto& path : corpus()) {
    SCOPED_TRACE(path);
    const std::string text = readAll(path);
    ASSERT_EQ(text.rfind(prefix, 0), 0u) << "first line must be '# expect: ...'";
    const std::string expected = text.substr(prefix.size(), text.find('\n') - prefix.size());
    const std::string message = inputErrorOf([&] { bi::bridge::loadBridge(path); });
    EXPECT_EQ(message, path + expected);
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line";
    // The same text in memory fails the same way.
    EXPECT_EQ(inputErrorOf([&] { bi::bridge::parseBridge(text, path); }), message);
  }
}

TEST(BadInput, MissingFileAndDirectory) {
  EXPECT_EQ(inputErrorOf([] { bi::bridge::loadBridge("/no/such/bridge.yaml"); }),
            "/no/such/bridge.yaml: no such file");
  EXPECT_THAT(inputErrorOf([] { bi::bridge::loadBridge(BI_SOURCE_DIR); }),
              HasSubstr("is a directory"));
}

TEST(BadInput, AMillionSupportsAreRefusedByTheLimitQuickly) {
  // Aliases keep the text small (3 bytes per support) so that it gets past the size limit
  // and reaches the support-count limit.
  std::string text = "supports: [&s {x_m: 0, width_m: 1, depth_m: 1, ground_z_m: 0}";
  for (int i = 1; i < 1000000; ++i) text += ",*s";
  text += "]\ngirder: {depth_m: 3, bottom_width_m: 5}\nprofile: {start_z_m: 15}\n";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THAT(inputErrorOf([&] { bi::bridge::parseBridge(text, "million.yaml"); }),
              HasSubstr("million.yaml:1:11: supports has 1000000 items; the limit is 200"));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 30.0);
}

TEST(BadInput, HugeTextIsRefusedBeforeParsing) {
  const std::string text(5u << 20, ' ');
  EXPECT_THAT(inputErrorOf([&] { bi::bridge::parseBridge(text, "huge.yaml"); }),
              HasSubstr("huge.yaml: description is larger than 4 MiB"));
}

TEST(BadInput, DeepNestingIsASyntaxErrorNotAStackOverflow) {
  const std::string text = "name: " + std::string(100000, '[');
  EXPECT_THAT(inputErrorOf([&] { bi::bridge::parseBridge(text, "deep.yaml"); }),
              HasSubstr("deep.yaml:"));
}

TEST(BadInput, MutatedExamplesEitherLoadOrFailCleanly) {
  // A deterministic mini-fuzz: byte flips, deletions, duplications and truncations of the
  // examples. Every outcome must be a bridge or an InputError, never anything else.
  std::mt19937_64 random(20240611);
  const std::string alphabet = "0123456789-.:[]{},#&*!|> \n\tabcxyz_eE";
  int loaded = 0;
  int rejected = 0;
  for (const auto& name : {"paper-five-span.yaml", "paper-five-span-photo.yaml",
                           "vtti-smart-road.yaml", "two-span-curve.yaml"}) {
    const std::string original = readAll(bi::test::examplePath(name));
    for (int trial = 0; trial < 150; ++trial) {
      std::string text = original;
      const int edits = 1 + static_cast<int>(random() % 4);
      for (int e = 0; e < edits && !text.empty(); ++e) {
        const std::size_t at = random() % text.size();
        switch (random() % 4) {
          case 0: text[at] = alphabet[random() % alphabet.size()]; break;
          case 1: text.erase(at, 1 + random() % 8); break;
          case 2: text.insert(at, text.substr(at, 1 + random() % 16)); break;
          default: text.resize(at); break;
        }
      }
      try {
        const auto bridge = bi::bridge::parseBridge(text, "mutant.yaml");
        ++loaded;
        for (const auto& s : bridge.surfaces.surfaces) {
          ASSERT_TRUE(s.nodes[0].position.allFinite());
          ASSERT_TRUE(s.nodes[1].position.allFinite());
          ASSERT_GE(s.polygon.vertices.size(), 3u);
        }
      } catch (const bi::InputError& error) {
        ++rejected;
        ASSERT_EQ(std::string(error.what()).rfind("mutant.yaml", 0), 0u) << error.what();
      }
    }
  }
  EXPECT_GT(rejected, 0);
  EXPECT_GT(loaded, 0);
}

}  // namespace
