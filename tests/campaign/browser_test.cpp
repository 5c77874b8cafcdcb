// A generated bridge's campaign page opened in a real browser (headless Chromium): it renders,
// its script runs to the end without an error, and every run is listed. Skipped, saying so,
// only where Chromium is not installed (scripts/setup.sh installs it).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "../cli/run_command.hpp"
#include "test_support.hpp"

namespace bi::campaign {
namespace {

using test::freshDirectory;
using test::readFile;

std::string chromium() {
  for (const char* path : {"/usr/bin/chromium", "/usr/bin/chromium-browser",
                           "/usr/bin/google-chrome"}) {
    if (std::filesystem::exists(path)) return path;
  }
  return {};
}

TEST(CampaignPage, RendersInHeadlessChromiumWithEveryRunListedAndNoScriptError) {
  const std::string browser = chromium();
  if (browser.empty()) {
    GTEST_SKIP() << "Chromium is not installed (no /usr/bin/chromium): run scripts/setup.sh, "
                    "which installs the Debian package `chromium`, to run this test";
  }
  const std::string dir = freshDirectory();
  // Two generated bridges (the generator's seeds 2 and 3) and the one-span file, one simulator
  // seed each; whatever the runs come to, the page must list them all.
  const auto flown = bi::test::runCli("campaign " + test::kOneSpan + " --generate 2 --first-seed 2 "
                                      "--jobs 2 --quiet --run-timeout 120 --out " + dir + "/c");
  ASSERT_TRUE(flown.exit_code == 0 || flown.exit_code == 1) << flown.err;
  const auto json = nlohmann::json::parse(readFile(dir + "/c/campaign.json"));
  ASSERT_EQ(json["runs"].size(), 3u);

  // --dump-dom prints the page after its scripts ran; --enable-logging=stderr puts the
  // console's messages (an uncaught exception among them) on stderr.
  const std::string command =
      "timeout 120 " + browser + " --headless --disable-gpu --no-sandbox --no-first-run "
      "--user-data-dir=" + dir + "/profile --enable-logging=stderr --v=0 --dump-dom file://" +
      dir + "/c/campaign.html >" + dir + "/dom.html 2>" + dir + "/console.txt";
  const int status = std::system(command.c_str());
  ASSERT_EQ(status, 0) << command << "\n" << readFile(dir + "/console.txt");
  const std::string dom = readFile(dir + "/dom.html");
  const std::string console = readFile(dir + "/console.txt");

  // No script error: nothing uncaught on the console, and the script reached its last line.
  std::istringstream lines(console);
  for (std::string line; std::getline(lines, line);) {
    if (line.find("CONSOLE") == std::string::npos) continue;
    EXPECT_EQ(line.find("Uncaught"), std::string::npos) << line;
    EXPECT_EQ(line.find("Error"), std::string::npos) << line;
  }
  EXPECT_NE(dom.find("data-script=\"ran\""), std::string::npos) << dom.substr(0, 2000);
  EXPECT_NE(dom.find("3 of 3 runs shown"), std::string::npos);

  // Every run is a row of the rendered table, each once, with its bridge and its status.
  std::set<std::size_t> rows;
  for (const std::size_t run : test::listedRuns(dom)) {
    EXPECT_TRUE(rows.insert(run).second) << "run listed twice: " << run;
  }
  EXPECT_EQ(rows, (std::set<std::size_t>{0, 1, 2}));
  for (const auto& run : json["runs"]) {
    // Appended piece by piece: `">" + name + "<"` trips GCC 12's -Wrestrict false positive.
    const std::string cell = std::string(">").append(run["bridge"].get<std::string>()).append("<");
    EXPECT_NE(dom.find(cell), std::string::npos)
        << run["bridge"];
    EXPECT_EQ(run["bridge_seed"].is_number(), run["bridge"] != "one-span") << run["bridge"];
  }
  EXPECT_NE(dom.find("Mission campaign:"), std::string::npos);
}

}  // namespace
}  // namespace bi::campaign
