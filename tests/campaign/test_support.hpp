#pragma once
// Small helpers for the campaign tests: a fresh directory per test, files and executable
// stand-in scripts written into it.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace bi::campaign::test {

// A fresh, empty directory named after the running test (tests may run in parallel).
inline std::string freshDirectory() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string dir = ::testing::TempDir() + "bi_campaign_" + info->test_suite_name() + "_" +
                          info->name() + "_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void writeFile(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
}

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// An executable /bin/sh script: a stand-in for the program a campaign runs for each run.
// It is called as `SCRIPT simulate BRIDGE --out DIR --seed S ...`: $4 is the run's directory,
// $6 its seed.
inline std::string writeScript(const std::string& path, const std::string& body) {
  writeFile(path, "#!/bin/sh\n" + body + "\n");
  ::chmod(path.c_str(), 0755);
  return path;
}

// The run numbers of a page's rows (<tr id="run-N"), in the order listed. A plain scan, not
// std::regex: GCC 12 warns falsely inside <regex> under the sanitizers (-Wmaybe-uninitialized).
inline std::vector<std::size_t> listedRuns(const std::string& html) {
  static const std::string kRow = "<tr id=\"run-";
  std::vector<std::size_t> runs;
  for (auto at = html.find(kRow); at != std::string::npos; at = html.find(kRow, at + 1)) {
    std::size_t end = at + kRow.size();
    std::size_t number = 0;
    while (end < html.size() && html[end] >= '0' && html[end] <= '9') {
      number = number * 10 + static_cast<std::size_t>(html[end] - '0');
      ++end;
    }
    if (end < html.size() && html[end] == '"' && end > at + kRow.size()) runs.push_back(number);
  }
  return runs;
}

// Strings are built with append() in these tests: `"a" + std::to_string(n)` trips GCC 12's
// -Wrestrict false positive once inlined (it did in the sanitizer build).
inline const std::string kOneSpan = std::string(BI_SOURCE_DIR) + "/tests/mission/one-span.yaml";

}  // namespace bi::campaign::test
