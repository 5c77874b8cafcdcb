#pragma once
// Seeded random GTSP instances and tour shapes for the referee tests (exact, LNS, moves).

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "gtsp/instance.hpp"
#include "gtsp/solve_types.hpp"

namespace bi::gtsp::test {

struct RandomSpec {
  int clusters = 4;
  int max_cluster_size = 3;
  bool symmetric = false;
  double forbidden_probability = 0.0;
  bool real_costs = false;
};

inline Instance randomInstance(const RandomSpec& spec, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> size(1, spec.max_cluster_size);
  std::vector<std::vector<int>> clusters(static_cast<std::size_t>(spec.clusters));
  int n = 0;
  for (auto& members : clusters) {
    const int k = size(rng);
    for (int i = 0; i < k; ++i) members.push_back(n++);
  }
  std::uniform_int_distribution<int> integer(0, 100);
  std::uniform_real_distribution<double> real(0.0, 100.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::size_t nn = static_cast<std::size_t>(n);
  std::vector<double> costs(nn * nn, 0.0);
  for (std::size_t i = 0; i < nn; ++i)
    for (std::size_t j = spec.symmetric ? i + 1 : 0; j < nn; ++j) {
      if (i == j) continue;
      double c = spec.real_costs ? real(rng) : integer(rng);
      if (unit(rng) < spec.forbidden_probability) c = kForbidden;
      costs[i * nn + j] = c;
      if (spec.symmetric) costs[j * nn + i] = c;
    }
  return Instance::fromClusters(clusters, std::move(costs));
}

// `clusters` clusters of 1..`max_cluster_size` nodes whose kind cycles with the seed:
// symmetric every third, real costs every fourth, forbidden edges (dense or sparse) on two of
// every five.
inline RandomSpec variedSpec(std::uint64_t seed, int clusters, int max_cluster_size) {
  RandomSpec spec;
  spec.clusters = clusters;
  spec.max_cluster_size = max_cluster_size;
  spec.symmetric = seed % 3 == 0;
  spec.real_costs = seed % 4 == 1;
  spec.forbidden_probability = seed % 5 == 2 ? 0.5 : (seed % 5 == 3 ? 0.15 : 0.0);
  return spec;
}

constexpr int kShapeVariants = 5;

// Variant 0 a cycle, 1 an open path, 2 a path from a fixed start cluster, 3 to a fixed end
// cluster, 4 both (the clusters picked from the seed). nullopt when the variant needs more
// clusters than `clusters`.
inline std::optional<SolveOptions> shapeVariant(std::uint64_t seed, int clusters, int variant) {
  SolveOptions options;
  if (variant == 0) return options;
  options.shape = TourShape::kPath;
  const auto m = static_cast<std::uint64_t>(clusters);
  if (variant == 2 || variant == 4) options.start_cluster = static_cast<int>(seed % m);
  if (variant == 3 || variant == 4) {
    if (clusters < 2) return std::nullopt;
    options.end_cluster = static_cast<int>((seed + 1) % m);
  }
  return options;
}

// The variant picked by the seed, falling back to a cycle.
inline SolveOptions variedShape(std::uint64_t seed, int clusters) {
  return shapeVariant(seed, clusters, static_cast<int>(seed % kShapeVariants)).value_or(SolveOptions{});
}

}  // namespace bi::gtsp::test
