#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "gtsp/gtsplib.hpp"
#include "gtsp/solve.hpp"
#include "gtsp/tsplib_distance.hpp"

namespace bi::gtsp {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

const fs::path kShared = fs::path(BI_SHARED_DATA_DIR) / "gtsplib";
const fs::path kHere = fs::path(BI_SOURCE_DIR) / "tests" / "gtsp";

std::string explicitFile(const std::string& format, const std::string& weights) {
  return "NAME : m\nTYPE : GTSP\nDIMENSION : 4\nGTSP_SETS : 2\nEDGE_WEIGHT_TYPE : EXPLICIT\n"
         "EDGE_WEIGHT_FORMAT : " + format + "\nEDGE_WEIGHT_SECTION\n" + weights +
         "\nGTSP_SET_SECTION\n1 1 2 -1\n2 3 4 -1\nEOF\n";
}

TEST(Gtsplib, EveryExplicitFormatGivesTheSameSymmetricMatrix) {
  // d(i,j) = 10*min + max for i != j (1-based), e.g. d(1,2) = 12.
  const std::map<std::string, std::string> forms = {
      {"FULL_MATRIX", "0 12 13 14\n12 0 23 24\n13 23 0 34\n14 24 34 0"},
      {"UPPER_ROW", "12 13 14\n23 24\n34"},
      {"LOWER_ROW", "12\n13 23\n14 24 34"},
      {"UPPER_DIAG_ROW", "0 12 13 14\n0 23 24\n0 34\n0"},
      {"LOWER_DIAG_ROW", "0\n12 0\n13 23 0\n14 24 34 0"},
      {"UPPER_COL", "12\n13 23\n14 24 34"},
      {"LOWER_DIAG_COL", "0 12 13 14\n0 23 24\n0 34\n0"},
  };
  for (const auto& [format, weights] : forms) {
    const Instance instance = parseGtsplib(explicitFile(format, weights), format);
    ASSERT_EQ(instance.validate(), "") << format;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        if (i == j) continue;
        const int lo = std::min(i, j) + 1, hi = std::max(i, j) + 1;
        EXPECT_EQ(instance.cost(i, j), 10.0 * lo + hi) << format << " " << i << "," << j;
      }
    EXPECT_TRUE(instance.symmetric()) << format;
  }
}

TEST(Gtsplib, TsplibRoundingRules) {
  EXPECT_EQ(tsplibDistance(CoordinateMetric::kEuc2d, 0, 0, 3, 4), 5.0);
  EXPECT_EQ(tsplibDistance(CoordinateMetric::kEuc2d, 0, 0, 1, 1), 1.0);   // 1.414 -> 1
  EXPECT_EQ(tsplibDistance(CoordinateMetric::kEuc2d, 0, 0, 1.5, 0), 2.0); // half up
  EXPECT_EQ(tsplibDistance(CoordinateMetric::kCeil2d, 0, 0, 1, 1), 2.0);
  EXPECT_EQ(tsplibDistance(CoordinateMetric::kAtt, 0, 0, 10, 0), 4.0);    // sqrt(10)=3.16 -> 4
  EXPECT_EQ(tsplibDistance(CoordinateMetric::kAtt, 0, 0, 0, 0), 0.0);
  EXPECT_EQ(tsplibDistance(CoordinateMetric::kMan2d, 0, 0, 1, 2), 3.0);
  EXPECT_EQ(tsplibDistance(CoordinateMetric::kMax2d, 0, 0, 1, 2), 2.0);
  // GEO: burma14 nodes 1 and 2 (16.47 96.10) (16.47 94.44) are 153 apart in TSPLIB.
  EXPECT_EQ(tsplibDistance(CoordinateMetric::kGeo, 16.47, 96.10, 16.47, 94.44), 153.0);
}

TEST(Gtsplib, WriterRoundTripsAndKeepsForbiddenEdgesAsPenalty) {
  const auto original = Instance::fromClusters({{0, 1}, {2}, {3, 4}}, [](int from, int to) {
    if (from == 0 && to == 4) return kForbidden;
    return static_cast<double>(3 * from + to);
  });
  const std::string text = writeGtsplib(original);
  EXPECT_NE(text.find("TYPE : AGTSP"), std::string::npos);
  EXPECT_NE(text.find("EDGE_WEIGHT_FORMAT : FULL_MATRIX"), std::string::npos);
  const Instance back = parseGtsplib(text, "roundtrip");
  ASSERT_EQ(back.validate(), "");
  ASSERT_EQ(back.nodeCount(), 5);
  EXPECT_EQ(back.clusters(), original.clusters());
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      if (i == j) continue;
      const double expected = original.allowed(i, j) ? original.cost(i, j) : forbiddenPenalty(original);
      EXPECT_EQ(back.cost(i, j), expected);
    }
  // The penalty exceeds any tour of allowed edges, so the optimum is unchanged.
  SolveOptions options;
  EXPECT_EQ(solve(back, options).cost, solve(original, options).cost);
}

TEST(Gtsplib, RealCostsRoundTripExactly) {
  const auto original = Instance::fromClusters({{0}, {1}, {2}}, [](int from, int to) {
    return 0.1 * from + std::sqrt(2.0) * to;
  });
  const Instance back = parseGtsplib(writeGtsplib(original), "real");
  EXPECT_EQ(back.costs(), original.costs());
}

TEST(Gtsplib, InfMarksForbiddenEdges) {
  const Instance instance = readGtsplib((kHere / "data" / "tiny_infeasible.gtsp").string());
  EXPECT_TRUE(instance.hasForbiddenEdges());
  EXPECT_FALSE(instance.allowed(0, 3));
  EXPECT_EQ(solve(instance, SolveOptions{}).status, SolveStatus::kInfeasible);
}

TEST(Gtsplib, MalformedFilesGiveOneLineNamingFileLineAndProblem) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(kHere / "bad")) {
    if (entry.path().extension() != ".gtsp") continue;
    const std::string name = entry.path().filename().string();
    fs::path expected_path = entry.path();
    expected_path.replace_extension(".expected");
    std::string expected = slurp(expected_path);
    while (!expected.empty() && (expected.back() == '\n' || expected.back() == '\r')) expected.pop_back();
    ASSERT_FALSE(expected.empty()) << "no .expected for " << name;
    try {
      (void)parseGtsplib(slurp(entry.path()), name);
      ADD_FAILURE() << name << " parsed without error";
    } catch (const ParseError& error) {
      EXPECT_EQ(std::string(error.what()), expected) << name;
      EXPECT_EQ(std::string(error.what()).find('\n'), std::string::npos) << name;
      EXPECT_EQ(error.file(), name);
    }
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

TEST(Gtsplib, MissingFileIsAParseError) {
  EXPECT_THROW((void)readGtsplib("/nonexistent/x.gtsp"), ParseError);
}

TEST(Gtsplib, TourFileReader) {
  const auto tour = parseTour("NAME : t\nTYPE : TOUR\nDIMENSION : 3\nTOUR_SECTION\n3\n1\n2\n-1\nEOF\n", "t");
  EXPECT_EQ(tour, (std::vector<int>{2, 0, 1}));
  EXPECT_THROW((void)parseTour("DIMENSION : 3\nTOUR_SECTION\n1 2\n-1\n", "short"), ParseError);
}

struct Optimum {
  int clusters = 0, nodes = 0;
  double value = 0.0;
};

std::map<std::string, Optimum> readOptima() {
  std::map<std::string, Optimum> out;
  std::ifstream in(kShared / "OPTIMA.tsv");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string name;
    Optimum o;
    fields >> name >> o.clusters >> o.nodes >> o.value;
    if (!name.empty()) out[name] = o;
  }
  return out;
}

TEST(GtsplibSharedData, EveryFileParsesAndItsOptimalTourCostsTheOptimum) {
  if (!fs::exists(kShared / "OPTIMA.tsv"))
    GTEST_SKIP() << "shared GTSPLIB data not found at " << kShared << " (a fresh clone has none)";
  const auto optima = readOptima();
  ASSERT_EQ(optima.size(), 38U);
  int tours = 0;
  for (const auto& entry : fs::directory_iterator(kShared / "tours")) {
    const std::string file = entry.path().filename().string();  // name.value.tour
    const std::string name = file.substr(0, file.find('.'));
    const auto found = optima.find(name);
    ASSERT_NE(found, optima.end()) << file;
    const Instance instance = readGtsplib((kShared / (name + ".gtsp")).string());
    ASSERT_EQ(instance.validate(), "") << name;
    EXPECT_EQ(instance.clusterCount(), found->second.clusters) << name;
    EXPECT_EQ(instance.nodeCount(), found->second.nodes) << name;
    EXPECT_TRUE(instance.integral()) << name;
    const std::vector<int> tour = readTourFile(entry.path().string());
    SolveOptions cycle;
    EXPECT_EQ(checkTour(instance, tour, cycle), "") << name;
    EXPECT_EQ(tourCost(instance, tour, TourShape::kCycle), found->second.value) << name;
    ++tours;
  }
  EXPECT_EQ(tours, 38);
}

TEST(GtsplibSharedData, ExactSolverAndLnsFindTheOptimaTheyCanReach) {
  if (!fs::exists(kShared / "OPTIMA.tsv"))
    GTEST_SKIP() << "shared GTSPLIB data not found at " << kShared << " (a fresh clone has none)";
  for (const auto& [name, optimum] : readOptima()) {
    if (optimum.clusters > 16) continue;
    const Instance instance = readGtsplib((kShared / (name + ".gtsp")).string());
    SolveOptions options;
    options.solver = Solver::kExact;
    const SolveResult exact = solve(instance, options);
    ASSERT_EQ(exact.status, SolveStatus::kOptimal) << name << ": " << exact.stop_reason;
    EXPECT_EQ(exact.cost, optimum.value) << name;
    options.solver = Solver::kLns;
    options.time_limit_s = 60.0;  // ends by the restart rule: independent of machine speed
    const SolveResult lns = solve(instance, options);
    EXPECT_EQ(lns.cost, exact.cost) << name;
  }
}

TEST(GtsplibSharedData, WriterOutputReadsBackIdentically) {
  if (!fs::exists(kShared / "4br17.gtsp"))
    GTEST_SKIP() << "shared GTSPLIB data not found at " << kShared << " (a fresh clone has none)";
  for (const char* name : {"4br17", "11eil51", "3burma14"}) {
    const Instance instance = readGtsplib((kShared / (std::string(name) + ".gtsp")).string());
    const Instance back = parseGtsplib(writeGtsplib(instance), name);
    EXPECT_EQ(back.costs(), instance.costs()) << name;
    EXPECT_EQ(back.clusters(), instance.clusters()) << name;
  }
}

}  // namespace
}  // namespace bi::gtsp
