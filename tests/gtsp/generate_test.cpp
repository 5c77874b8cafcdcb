// The instance generator: deterministic by seed, each family what it says it is, readable as
// GTSPLIB, and the recorded best-known costs belong to the instances it generates today.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "gtsp/generate.hpp"
#include "gtsp/gtsplib.hpp"
#include "gtsp/solve.hpp"
#include "gtsp/tour.hpp"

namespace bi::gtsp {
namespace {

const std::filesystem::path kBestKnown =
    std::filesystem::path(BI_SOURCE_DIR) / "bench" / "gtsp" / "generated_best_known.tsv";

constexpr GeneratedFamily kFamilies[] = {GeneratedFamily::kEuclid, GeneratedFamily::kBlobs,
                                         GeneratedFamily::kSweep, GeneratedFamily::kPruned};

bool sameInstance(const Instance& a, const Instance& b) {
  if (a.nodeCount() != b.nodeCount() || a.clusters() != b.clusters()) return false;
  for (int i = 0; i < a.nodeCount(); ++i)
    for (int j = 0; j < a.nodeCount(); ++j)
      if (a.clusterOf(i) != a.clusterOf(j) && a.cost(i, j) != b.cost(i, j)) return false;
  return true;
}

TEST(Generator, SameSpecSameInstanceOtherSeedAnother) {
  for (GeneratedFamily family : kFamilies) {
    const Instance a = generateInstance({family, 40, 7});
    const Instance b = generateInstance({family, 40, 7});
    const Instance c = generateInstance({family, 40, 8});
    EXPECT_TRUE(sameInstance(a, b)) << toString(family);
    EXPECT_FALSE(sameInstance(a, c)) << toString(family);
    EXPECT_EQ(a.name(), std::string(toString(family)) + "-040-s7");
  }
}

TEST(Generator, EachFamilyHasItsShape) {
  for (int m : {10, 120}) {
    for (GeneratedFamily family : kFamilies) {
      const Instance instance = generateInstance({family, m, 3});
      const std::string what = instance.name();
      ASSERT_EQ(instance.validate(), "") << what;
      EXPECT_EQ(instance.clusterCount(), m) << what;
      EXPECT_TRUE(instance.integral()) << what;
      const bool symmetric = family == GeneratedFamily::kEuclid || family == GeneratedFamily::kBlobs;
      EXPECT_EQ(instance.symmetric(), symmetric) << what;
      EXPECT_EQ(instance.hasForbiddenEdges(), family == GeneratedFamily::kPruned) << what;
      for (const auto& cluster : instance.clusters()) EXPECT_FALSE(cluster.empty()) << what;
    }
  }
}

TEST(Generator, PrunedInstancesForbidMostHopsYetHaveATour) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Instance instance = generateInstance({GeneratedFamily::kPruned, 12, seed});
    int forbidden = 0, between = 0;
    for (int i = 0; i < instance.nodeCount(); ++i)
      for (int j = 0; j < instance.nodeCount(); ++j)
        if (instance.clusterOf(i) != instance.clusterOf(j)) {
          ++between;
          forbidden += instance.allowed(i, j) ? 0 : 1;
        }
    EXPECT_GT(forbidden, between / 4) << instance.name();
    SolveOptions options;
    options.solver = Solver::kExact;
    const SolveResult result = solve(instance, options);
    EXPECT_EQ(result.status, SolveStatus::kOptimal) << instance.name() << ": " << result.stop_reason;
    EXPECT_EQ(checkTour(instance, result.tour, options), "") << instance.name();
  }
}

TEST(Generator, WrittenAsGtsplibReadsBackTheSameForbiddenEdgesIncluded) {
  const Instance instance = generateInstance({GeneratedFamily::kPruned, 15, 2});
  const Instance back = parseGtsplib(writeGtsplib(instance, ForbiddenAs::kInfinity), "pruned.gtsp");
  EXPECT_TRUE(sameInstance(instance, back));
  EXPECT_TRUE(back.hasForbiddenEdges());
  EXPECT_EQ(back.name(), instance.name());
  // The GLNS form has no infinity: forbidden edges come back as the finite penalty.
  EXPECT_FALSE(parseGtsplib(writeGtsplib(instance), "pruned.gtsp").hasForbiddenEdges());
}

TEST(Generator, NamesRoundTripAndBadOnesAreRefused) {
  for (const GeneratorSpec& spec : generatedSuite()) {
    const auto parsed = parseGeneratedName(generatedName(spec));
    ASSERT_TRUE(parsed) << generatedName(spec);
    EXPECT_EQ(generatedName(*parsed), generatedName(spec));
  }
  for (const char* bad : {"", "euclid", "euclid-10-s1", "tsp-010-s1", "sweep-010-sx", "sweep-001-s1", "sweep-010"})
    EXPECT_FALSE(parseGeneratedName(bad)) << bad;
  EXPECT_THROW(generateInstance({GeneratedFamily::kSweep, 1, 1}), std::invalid_argument);
  EXPECT_THROW(generateInstance({GeneratedFamily::kSweep, 1001, 1}), std::invalid_argument);
}

std::map<std::string, double> readBestKnown() {
  std::ifstream in(kBestKnown);
  std::map<std::string, double> out;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string name, clusters, nodes, cost;
    std::getline(fields, name, '\t');
    std::getline(fields, clusters, '\t');
    std::getline(fields, nodes, '\t');
    std::getline(fields, cost, '\t');
    if (!name.empty()) out[name] = std::stod(cost);
  }
  return out;
}

TEST(Generator, TheRecordedSetIsTheGeneratedSuiteWithItsSizes) {
  const auto best = readBestKnown();
  ASSERT_GE(best.size(), 30U) << kBestKnown;
  const auto suite = generatedSuite();
  EXPECT_EQ(best.size(), suite.size());
  for (const GeneratorSpec& spec : suite) EXPECT_TRUE(best.count(generatedName(spec))) << generatedName(spec);
}

// The small recorded instances, solved with the defaults, reach their recorded best-known cost
// (proven optimal by the exact solver): a generator that drifted, or a
// solver that got worse, fails here.
TEST(Generator, DefaultSolveReachesTheRecordedBestKnownOnTheSmallInstances) {
  const auto best = readBestKnown();
  int checked = 0;
  for (const GeneratorSpec& spec : generatedSuite()) {
    if (spec.clusters > 20) continue;
    const auto it = best.find(generatedName(spec));
    ASSERT_NE(it, best.end()) << generatedName(spec);
    const Instance instance = generateInstance(spec);
    const SolveResult result = solve(instance, SolveOptions{});
    EXPECT_EQ(result.cost, it->second) << it->first << " (" << result.stop_reason << ")";
    EXPECT_EQ(result.stop_reason.find("time limit"), std::string::npos) << it->first;
    ++checked;
  }
  EXPECT_EQ(checked, 12);
}

}  // namespace
}  // namespace bi::gtsp
