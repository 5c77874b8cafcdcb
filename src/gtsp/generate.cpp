#include "gtsp/generate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace bi::gtsp {
namespace {

// splitmix64: tiny, fast and defined bit for bit (std:: distributions are not, across
// standard libraries).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed * 0x9E3779B97F4A7C15ULL + 0x632BE59BD9B4E019ULL) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  int below(int k) { return static_cast<int>(next() % static_cast<std::uint64_t>(k)); }
  int between(int lo, int hi) { return lo + below(hi - lo + 1); }  // inclusive
  // Zero mean, unit variance, bell-shaped (Irwin-Hall of 4): no log or cos, whose last bit
  // may differ between C libraries.
  double bell() { return (uniform() + uniform() + uniform() + uniform() - 2.0) * 1.7320508075688772; }

 private:
  std::uint64_t state_;
};

// Clusters sit about this far apart: integer costs then resolve a few percent of a hop.
constexpr double kSpacing = 100.0;

struct Point {
  double x = 0.0, y = 0.0, z = 0.0;
};

double distance(const Point& a, const Point& b) {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

double rounded(double c) { return std::floor(c + 0.5); }

std::vector<std::vector<int>> clustersOf(const std::vector<int>& cluster_of, int m) {
  std::vector<std::vector<int>> clusters(static_cast<std::size_t>(m));
  for (std::size_t v = 0; v < cluster_of.size(); ++v)
    clusters[static_cast<std::size_t>(cluster_of[v])].push_back(static_cast<int>(v));
  return clusters;
}

Instance fromPoints(const std::vector<Point>& points, const std::vector<std::vector<int>>& clusters) {
  return Instance::fromClusters(clusters, [&](int a, int b) {
    return rounded(distance(points[static_cast<std::size_t>(a)], points[static_cast<std::size_t>(b)]));
  });
}

// GTSPLIB's clustering (Fischetti, Salazar and Toth): m centres chosen farthest-first, every
// point joins its nearest centre.
std::vector<std::vector<int>> nearestCentreClusters(const std::vector<Point>& points, int m) {
  const std::size_t n = points.size();
  std::vector<double> nearest(n);
  std::vector<int> cluster_of(n, 0);
  for (std::size_t v = 0; v < n; ++v) nearest[v] = distance(points[0], points[v]);
  for (int c = 1; c < m; ++c) {
    const auto far = static_cast<std::size_t>(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
    for (std::size_t v = 0; v < n; ++v) {
      const double d = distance(points[far], points[v]);
      if (d < nearest[v]) {
        nearest[v] = d;
        cluster_of[v] = c;
      }
    }
  }
  return clustersOf(cluster_of, m);
}

// Uniform points, 5 per cluster.
Instance euclid(int m, Rng& rng) {
  const double side = kSpacing * std::sqrt(static_cast<double>(m));
  std::vector<Point> points(static_cast<std::size_t>(5 * m));
  for (Point& p : points) p = {side * rng.uniform(), side * rng.uniform(), 0.0};
  return fromPoints(points, nearestCentreClusters(points, m));
}

// Points in m/3 dense clumps (DIMACS's clustered TSP instances), 2-6 per cluster on average;
// a clump splits into a few clusters and the hops between clumps dominate the tour.
Instance blobs(int m, Rng& rng) {
  int n = 0;
  for (int c = 0; c < m; ++c) n += rng.between(2, 6);
  const int clumps = std::max(2, m / 3);
  const double side = kSpacing * std::sqrt(static_cast<double>(m));
  const double spread = 0.15 * side / std::sqrt(static_cast<double>(clumps));
  std::vector<Point> centres(static_cast<std::size_t>(clumps));
  for (Point& c : centres) c = {side * rng.uniform(), side * rng.uniform(), 0.0};
  std::vector<Point> points(static_cast<std::size_t>(n));
  for (Point& p : points) {
    const Point& c = centres[static_cast<std::size_t>(rng.below(clumps))];
    p = {c.x + spread * rng.bell(), c.y + spread * rng.bell(), 0.0};
  }
  return fromPoints(points, nearestCentreClusters(points, m));
}

// One way of sweeping a surface: enter, sweep (cost), exit.
struct Sweep {
  Point entry, exit;
  double cost = 0.0;
};

// Surfaces as segments: two in three horizontal (girders, decks) at a height, one in three
// vertical (columns). Each is swept in either direction, at one or (half of them) two
// stand-offs; the closer stand-off is slower, so it costs 20 % more.
std::vector<std::vector<Sweep>> surfaces(int m, Rng& rng) {
  const double side = kSpacing * std::sqrt(static_cast<double>(m));
  std::vector<std::vector<Sweep>> out(static_cast<std::size_t>(m));
  for (auto& ways : out) {
    const Point centre{side * rng.uniform(), side * rng.uniform(), 60.0 * rng.uniform()};
    const double length = 30.0 + 50.0 * rng.uniform();
    const bool vertical = rng.below(3) == 0;
    Point along{0.0, 0.0, 1.0}, across{1.0, 0.0, 0.0};
    if (!vertical) {
      double dx = 0.0, dy = 0.0, norm = 0.0;
      do {
        dx = 2.0 * rng.uniform() - 1.0;
        dy = 2.0 * rng.uniform() - 1.0;
        norm = std::sqrt(dx * dx + dy * dy);
      } while (norm < 0.1 || norm > 1.0);
      along = {dx / norm, dy / norm, 0.0};
      across = {-along.y, along.x, 0.0};
    }
    const int standoffs = rng.between(1, 2);
    for (int s = 0; s < standoffs; ++s) {
      const double offset = 10.0 * (s + 1);
      const Point mid{centre.x + offset * across.x, centre.y + offset * across.y, centre.z + offset * across.z};
      const Point a{mid.x - 0.5 * length * along.x, mid.y - 0.5 * length * along.y, mid.z - 0.5 * length * along.z};
      const Point b{mid.x + 0.5 * length * along.x, mid.y + 0.5 * length * along.y, mid.z + 0.5 * length * along.z};
      const double cost = length * (s == 0 ? 1.2 : 1.0);
      ways.push_back({a, b, cost});
      ways.push_back({b, a, cost});
    }
  }
  return out;
}

// 2-D segment crossing (proper or touching), by orientation signs only.
bool crosses(const Point& p1, const Point& p2, const Point& q1, const Point& q2) {
  auto orient = [](const Point& a, const Point& b, const Point& c) {
    const double v = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    return (v > 0.0) - (v < 0.0);
  };
  const int d1 = orient(q1, q2, p1), d2 = orient(q1, q2, p2);
  const int d3 = orient(p1, p2, q1), d4 = orient(p1, p2, q2);
  return d1 * d2 <= 0 && d3 * d4 <= 0 && !(d1 == 0 && d2 == 0);
}

// A flight costs its length plus as much again for every metre climbed: lifting the vehicle
// costs energy, descending does not give it back.
double flight(const Point& from, const Point& to) { return distance(from, to) + std::max(0.0, to.z - from.z); }

Instance sweep(int m, Rng& rng, bool pruned) {
  const auto ways = surfaces(m, rng);
  std::vector<Sweep> nodes;
  std::vector<std::vector<int>> clusters(static_cast<std::size_t>(m));
  for (int c = 0; c < m; ++c)
    for (const Sweep& w : ways[static_cast<std::size_t>(c)]) {
      clusters[static_cast<std::size_t>(c)].push_back(static_cast<int>(nodes.size()));
      nodes.push_back(w);
    }
  const std::size_t n = nodes.size();
  std::vector<int> cluster_of(n);
  for (int c = 0; c < m; ++c)
    for (int v : clusters[static_cast<std::size_t>(c)]) cluster_of[static_cast<std::size_t>(v)] = c;
  std::vector<double> costs(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j) costs[i * n + j] = rounded(nodes[i].cost + flight(nodes[i].exit, nodes[j].entry));
  if (pruned) {
    // The planner forbids a transition that leaves the sensors' range of the structure or
    // passes through it; here: hops longer than 2.5 cluster spacings, or crossing a wall.
    const double range = 2.5 * kSpacing;
    const double side = kSpacing * std::sqrt(static_cast<double>(m));
    std::vector<std::array<Point, 2>> walls(static_cast<std::size_t>(std::max(1, m / 20)));
    for (auto& wall : walls) {
      const Point a{side * rng.uniform(), side * rng.uniform(), 0.0};
      const double length = kSpacing * (2.0 + 2.0 * rng.uniform());
      const bool along_x = rng.below(2) == 0;
      wall = {a, Point{a.x + (along_x ? length : 0.0), a.y + (along_x ? 0.0 : length), 0.0}};
    }
    std::vector<double> allowed_cost = costs;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        if (i == j || cluster_of[i] == cluster_of[j]) continue;
        const Point& from = nodes[i].exit;
        const Point& to = nodes[j].entry;
        bool blocked = distance(from, to) > range;
        for (std::size_t w = 0; w < walls.size() && !blocked; ++w)
          blocked = crosses(from, to, walls[w][0], walls[w][1]);
        if (blocked) costs[i * n + j] = kForbidden;
      }
    // A greedy tour (nearest allowed node of an unvisited cluster, else the nearest at all)
    // keeps its edges, so every instance has a tour.
    std::vector<char> visited(static_cast<std::size_t>(m), 0);
    const std::size_t first = 0;
    std::size_t at = first;
    visited[static_cast<std::size_t>(cluster_of[at])] = 1;
    for (int step = 1; step < m; ++step) {
      std::size_t best = n, best_any = n;
      for (std::size_t j = 0; j < n; ++j) {
        if (visited[static_cast<std::size_t>(cluster_of[j])]) continue;
        if (best_any == n || allowed_cost[at * n + j] < allowed_cost[at * n + best_any]) best_any = j;
        if (costs[at * n + j] < kForbidden && (best == n || costs[at * n + j] < costs[at * n + best])) best = j;
      }
      const std::size_t next = best < n ? best : best_any;
      costs[at * n + next] = allowed_cost[at * n + next];
      visited[static_cast<std::size_t>(cluster_of[next])] = 1;
      at = next;
    }
    costs[at * n + first] = allowed_cost[at * n + first];
  }
  return Instance::fromClusterOfNode(std::move(cluster_of), std::move(costs));
}

constexpr std::array<std::string_view, 4> kFamilyNames{"euclid", "blobs", "sweep", "pruned"};

}  // namespace

std::string_view toString(GeneratedFamily family) { return kFamilyNames[static_cast<std::size_t>(family)]; }

std::optional<GeneratedFamily> parseGeneratedFamily(std::string_view text) {
  for (std::size_t i = 0; i < kFamilyNames.size(); ++i)
    if (text == kFamilyNames[i]) return static_cast<GeneratedFamily>(i);
  return std::nullopt;
}

std::string generatedName(const GeneratorSpec& spec) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%s-%03d-s%llu", std::string(toString(spec.family)).c_str(), spec.clusters,
                static_cast<unsigned long long>(spec.seed));
  return buffer;
}

std::optional<GeneratorSpec> parseGeneratedName(std::string_view name) {
  const auto dash = name.find('-');
  const auto seed_at = name.rfind("-s");
  if (dash == std::string_view::npos || seed_at == std::string_view::npos || seed_at <= dash) return std::nullopt;
  const auto family = parseGeneratedFamily(name.substr(0, dash));
  if (!family) return std::nullopt;
  auto number = [](std::string_view digits) -> std::optional<std::uint64_t> {
    if (digits.empty() || digits.size() > 18) return std::nullopt;
    std::uint64_t v = 0;
    for (char ch : digits) {
      if (ch < '0' || ch > '9') return std::nullopt;
      v = 10 * v + static_cast<std::uint64_t>(ch - '0');
    }
    return v;
  };
  const auto clusters = number(name.substr(dash + 1, seed_at - dash - 1));
  const auto seed = number(name.substr(seed_at + 2));
  if (!clusters || !seed || *clusters < 2 || *clusters > 1000) return std::nullopt;
  GeneratorSpec spec{*family, static_cast<int>(*clusters), *seed};
  if (generatedName(spec) != name) return std::nullopt;  // e.g. "euclid-10-s1" (not 3 digits)
  return spec;
}

Instance generateInstance(const GeneratorSpec& spec) {
  if (spec.clusters < 2 || spec.clusters > 1000)
    throw std::invalid_argument("generated GTSP instance: clusters must be within 2 .. 1000, got " +
                                std::to_string(spec.clusters));
  // The family and size join the seed, so sweep-050-s1 and sweep-080-s1 are unrelated draws.
  Rng rng(spec.seed ^ (static_cast<std::uint64_t>(spec.family) << 56) ^
          (static_cast<std::uint64_t>(spec.clusters) << 40));
  Instance instance;
  switch (spec.family) {
    case GeneratedFamily::kEuclid: instance = euclid(spec.clusters, rng); break;
    case GeneratedFamily::kBlobs: instance = blobs(spec.clusters, rng); break;
    case GeneratedFamily::kSweep: instance = sweep(spec.clusters, rng, false); break;
    case GeneratedFamily::kPruned: instance = sweep(spec.clusters, rng, true); break;
  }
  instance.setName(generatedName(spec));
  return instance;
}

std::vector<GeneratorSpec> generatedSuite() {
  std::vector<GeneratorSpec> out;
  for (GeneratedFamily family : {GeneratedFamily::kEuclid, GeneratedFamily::kBlobs, GeneratedFamily::kSweep,
                                 GeneratedFamily::kPruned})
    for (int m : {10, 15, 20, 30, 40, 50, 80, 120}) out.push_back({family, m, 1});
  // One bridge-like instance at the size of a large structure (300 surfaces): the largest
  // that a default pass of the suite can afford five seeds of.
  out.push_back({GeneratedFamily::kPruned, 300, 1});
  return out;
}

}  // namespace bi::gtsp
