#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "../mission/scripted.hpp"
#include "mission/loop.hpp"
#include "report/csv.hpp"
#include "report/html_report.hpp"
#include "report/mission_json.hpp"
#include "report/outputs.hpp"
#include "report/svg_chart.hpp"

namespace bi::report {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::size_t countLines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

struct Flown {
  mission::test::WallScene scene = mission::test::wallScene();
  mission::MissionRun run;
  explicit Flown(std::uint64_t seed = 1) {
    auto setup = mission::test::wallSetup(scene);
    setup.simulator.sim.seed = seed;
    mission::test::WallFollower pilot;
    run = mission::runMission(setup, pilot);
  }
  ReportInputs inputs() const {
    ReportInputs in;
    in.bridge_path = "wall.yaml";
    in.surfaces = &scene.surfaces;
    in.plan = &scene.plan;
    in.run = &run;
    return in;
  }
};

TEST(MissionJson, HasTheIssuesKeys) {
  const Flown flown;
  const nlohmann::json j = missionJson(flown.run.result);
  for (const char* key : {"completed", "legs", "coverage_min_pct", "coverage_mean_pct",
                          "min_clearance_m", "standoff_rms_m", "edge_rms_m", "switches",
                          "sim_time_s", "wall_time_s", "seed"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_TRUE(j["completed"].get<bool>());
  ASSERT_EQ(j["legs"].size(), 2u);
  for (const char* key : {"surface", "routine", "start_s", "end_s", "coverage_pct"}) {
    EXPECT_TRUE(j["legs"][0].contains(key)) << key;
  }
  EXPECT_EQ(j["legs"][0]["routine"], "GL");
  EXPECT_TRUE(j["legs"][1]["routine"].is_null());  // a hop
  ASSERT_EQ(j["switches"].size(), 2u);
  for (const char* key : {"t_s", "from", "to", "cue"}) {
    EXPECT_TRUE(j["switches"][1].contains(key)) << key;
  }
  EXPECT_EQ(j["seed"], 1);
}

TEST(MissionJson, NeverMeasuredIsNull) {
  mission::MissionResult result;  // nothing flown: NaN RMS, infinite clearance
  const nlohmann::json j = missionJson(result);
  EXPECT_TRUE(j["standoff_rms_m"].is_null());
  EXPECT_TRUE(j["min_clearance_m"].is_null());
  EXPECT_EQ(nlohmann::json::parse(j.dump()), j);
}

TEST(MissionOutputs, WritesFourParseableFiles) {
  const Flown flown;
  const std::string dir = ::testing::TempDir() + "bi_report_outputs";
  std::filesystem::remove_all(dir);
  const auto paths = writeMissionOutputs(dir + "/nested", flown.inputs());
  const auto json = nlohmann::json::parse(readFile(paths.mission_json));
  EXPECT_TRUE(json["completed"].get<bool>());

  const std::string trajectory = readFile(paths.trajectory_csv);
  EXPECT_EQ(countLines(trajectory), flown.run.log.trajectory.size() + 1);
  const std::string header = trajectory.substr(0, trajectory.find('\n'));
  const auto columns = std::count(header.begin(), header.end(), ',') + 1;
  EXPECT_EQ(columns, 37);
  std::istringstream rows(trajectory);
  std::string row;
  while (std::getline(rows, row)) {
    ASSERT_EQ(std::count(row.begin(), row.end(), ',') + 1, columns) << row;
  }
  EXPECT_NE(header.find("cmd_vx_mps"), std::string::npos);
  EXPECT_NE(header.find("standoff_error_m"), std::string::npos);
  EXPECT_NE(header.find("localized_sigma_m"), std::string::npos);

  const std::string events = readFile(paths.events_csv);
  EXPECT_EQ(countLines(events), flown.run.log.events.size() + 1);
  EXPECT_EQ(events.rfind("t_s,leg,state,decision,reason\n", 0), 0u);

  const std::string html = readFile(paths.report_html);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);
  EXPECT_EQ(html.find("href="), std::string::npos);
  EXPECT_GE(std::count(html.begin(), html.end(), '\n'), 50);
  for (const char* piece : {"Side view", "Top view", "Standoff correction velocity",
                            "Altitude correction velocity", "Coverage per surface",
                            "Mission completed", "switch 2 at"}) {
    EXPECT_NE(html.find(piece), std::string::npos) << piece;
  }
  // No temporary files left behind.
  for (const auto& entry : std::filesystem::directory_iterator(dir + "/nested")) {
    EXPECT_NE(entry.path().extension(), ".tmp");
  }
}

TEST(MissionOutputs, SameSeedSameFilesApartFromTheWallClock) {
  auto strip = [](nlohmann::json j) {
    j.erase("wall_time_s");
    j.erase("real_time_factor");
    return j;
  };
  const Flown a(3), b(3), c(4);
  EXPECT_EQ(strip(missionJson(a.run.result)), strip(missionJson(b.run.result)));
  EXPECT_NE(strip(missionJson(a.run.result)), strip(missionJson(c.run.result)));
  std::ostringstream ta, tb;
  writeTrajectoryCsv(ta, a.run.log);
  writeTrajectoryCsv(tb, b.run.log);
  EXPECT_EQ(ta.str(), tb.str());
}

TEST(MissionOutputs, AnUnwritableDirectoryIsAnInputError) {
  const Flown flown;
  EXPECT_THROW(writeMissionOutputs("/proc/bi_no_such_dir", flown.inputs()), InputError);
}

TEST(Csv, QuotesTextWithCommas) {
  mission::MissionLog log;
  log.events.push_back({1.5, 0, "hold", "hold", "no scan for 1.2 s, holding"});
  std::ostringstream out;
  writeEventsCsv(out, log);
  EXPECT_NE(out.str().find("\"no scan for 1.2 s, holding\""), std::string::npos);
}

TEST(SvgChart, TicksAreRoundAndCoverTheRange) {
  const auto ticks = niceTicks(0.3, 9.7, 5);
  ASSERT_FALSE(ticks.empty());
  EXPECT_DOUBLE_EQ(ticks.front(), 2.0);
  EXPECT_DOUBLE_EQ(ticks[1], 4.0);
  EXPECT_TRUE(niceTicks(1.0, 1.0, 5).empty());
  EXPECT_TRUE(niceTicks(std::nan(""), 1.0, 5).empty());
  Chart chart(400, 300, "a < b & c", "x", "y");
  Series s;
  s.x = {0.0, 1.0, 2.0, 3.0};
  s.y = {0.0, std::nan(""), 2.0, 3.0};  // the NaN breaks the line into two pieces
  chart.addSeries(s);
  const std::string svg = chart.svg();
  EXPECT_NE(svg.find("a &lt; b &amp; c"), std::string::npos);
  const auto path = svg.substr(svg.find("<path d=\""));
  EXPECT_EQ(std::count(path.begin(), path.begin() + static_cast<long>(path.find('"', 9)), 'M'), 2);
}

}  // namespace
}  // namespace bi::report
