#pragma once
// Seeded random GTSP instances for the referee tests.

#include <cstdint>
#include <random>
#include <vector>

#include "gtsp/instance.hpp"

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

}  // namespace bi::gtsp::test
