#pragma once
// Seeded GTSP instances of four families, so the solvers are tested and tuned on more than the
// shared GTSPLIB set. Every cost is an integer (the rounded length of a flight in a plane of
// about 100 units between neighbouring clusters), and the generator uses only integer
// arithmetic, + - * / and sqrt, so the same family, size and seed give the same instance on
// every machine.
//
//   euclid    symmetric; uniform points, clustered GTSPLIB-style: m farthest-apart centres,
//             every point in the cluster of its nearest centre (about 5 nodes a cluster).
//   blobs     symmetric; points in dense clumps (m/3 of them), clustered the same way: a
//             clump splits into a few clusters, the hops between clumps dominate.
//   sweep     asymmetric, bridge-like: a cluster is a surface (a segment at some height), its
//             nodes the ways of sweeping it (either direction, at one or two stand-offs); an
//             edge costs the sweep plus the flight from its exit to the next entry plus a
//             climb penalty (climbing costs more than descending).
//   pruned    sweep with the planner's kind of pruning: a flight longer than a sensor range, or
//             crossing one of a few walls, is forbidden (except the edges of one greedy tour,
//             so a tour always exists).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gtsp/instance.hpp"

namespace bi::gtsp {

enum class GeneratedFamily { kEuclid, kBlobs, kSweep, kPruned };

struct GeneratorSpec {
  GeneratedFamily family = GeneratedFamily::kEuclid;
  int clusters = 10;  // 2 .. 1000
  std::uint64_t seed = 1;
};

// The instance (named by generatedName). Throws std::invalid_argument for a cluster count
// outside 2 .. 1000.
Instance generateInstance(const GeneratorSpec& spec);

// "<family>-<clusters, 3 digits>-s<seed>", e.g. "sweep-050-s1".
std::string generatedName(const GeneratorSpec& spec);
// The inverse of generatedName; nullopt if `name` is not of that form.
std::optional<GeneratorSpec> parseGeneratedName(std::string_view name);

std::string_view toString(GeneratedFamily family);
std::optional<GeneratedFamily> parseGeneratedFamily(std::string_view text);

// The benchmark set, seed 1: every family at 10, 15, 20, 30, 40, 50, 80 and 120 clusters, and
// pruned at 300 (33 instances; best-known costs in bench/gtsp/generated_best_known.tsv).
std::vector<GeneratorSpec> generatedSuite();

}  // namespace bi::gtsp
