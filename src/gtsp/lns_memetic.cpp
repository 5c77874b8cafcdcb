#include "gtsp/lns_memetic.hpp"

#include <algorithm>
#include <cmath>

namespace bi::gtsp::detail {
namespace {

// Costs this close are taken as the same tour (duplicates) or as no progress.
bool tie(double a, double b) { return std::fabs(a - b) <= 1e-12 * std::max(1.0, std::fabs(a)); }

struct Member {
  double cost = 0.0;
  std::vector<int> tour;
};

}  // namespace

Memetic::Memetic(LnsSearch& search, const LnsProblem& problem)
    : search_(search),
      p_(problem),
      taken_(static_cast<std::size_t>(problem.m), 0),
      next1_(static_cast<std::size_t>(problem.m), -1),
      next2_(static_cast<std::size_t>(problem.m), -1) {
  junctions_.reserve(static_cast<std::size_t>(problem.m));
}

void Memetic::collectJunctions(const std::vector<int>& first, const std::vector<int>& second,
                               const std::vector<int>& child) {
  const std::size_t len = child.size();
  auto cl = [&](int node) { return p_.cluster_of[static_cast<std::size_t>(node)]; };
  for (std::size_t i = 0; i < len; ++i) {
    next1_[static_cast<std::size_t>(cl(first[i]))] = cl(first[(i + 1) % len]);
    next2_[static_cast<std::size_t>(cl(second[i]))] = cl(second[(i + 1) % len]);
  }
  junctions_.clear();
  for (std::size_t i = 0; i < len; ++i) {
    const int a = cl(child[i]);
    const int b = cl(child[(i + 1) % len]);
    auto has = [&](const std::vector<int>& next) {
      return next[static_cast<std::size_t>(a)] == b || (p_.symmetric && next[static_cast<std::size_t>(b)] == a);
    };
    if (has(next1_) || has(next2_)) continue;
    junctions_.push_back(a);
    junctions_.push_back(b);
  }
}

double Memetic::intensify(std::vector<int>& tour, double cost, int steps) {
  const int len = static_cast<int>(tour.size());
  const int max_removal = std::max(std::min(len - 1, 6), static_cast<int>(0.3 * len));
  for (int step = 0; step < steps; ++step) {
    candidate_ = tour;
    const auto removal = static_cast<Removal>(search_.below(static_cast<int>(Removal::kCount)));
    const auto insertion = static_cast<Insertion>(search_.below(static_cast<int>(Insertion::kCount)));
    search_.destroyRepair(candidate_, removal, insertion, search_.below(2) == 0 ? 0.0 : 0.25,
                          1 + search_.below(max_removal));
    const double c = search_.cost(candidate_);
    if (c <= cost) {  // equal cost too: drifting on a plateau finds its exits
      std::swap(tour, candidate_);
      cost = c;
    }
  }
  return cost;
}

int Memetic::pickParent(int size) {
  // Uniform, not fitness-biased: biased picks made every population converge on the same local
  // optimum (201pr1002: 2 of 4 seeds optimal against 4 of 4 with uniform picks); the elite
  // survival is selection enough.
  return search_.below(size);
}

void Memetic::crossover(const std::vector<int>& first, const std::vector<int>& second,
                        std::vector<int>& child) {
  const int len = static_cast<int>(first.size());
  auto cl = [&](int node) { return static_cast<std::size_t>(p_.cluster_of[static_cast<std::size_t>(node)]); };
  child.clear();
  std::fill(taken_.begin(), taken_.end(), 0);
  const int start = search_.below(len);
  const int length = 1 + search_.below(len - 1);
  for (int t = 0; t < length; ++t) {
    const int v = first[static_cast<std::size_t>((start + t) % len)];
    child.push_back(v);
    taken_[cl(v)] = 1;
  }
  // The rest in the second parent's cyclic order, from just after the segment's last cluster
  // there, so the junction keeps one of the second parent's edges when it can.
  const std::size_t last = cl(child.back());
  int from = 0;
  for (int i = 0; i < len; ++i)
    if (cl(second[static_cast<std::size_t>(i)]) == last) from = i;
  for (int t = 1; t <= len; ++t) {
    const int v = second[static_cast<std::size_t>((from + t) % len)];
    if (taken_[cl(v)]) continue;
    child.push_back(v);
    taken_[cl(v)] = 1;
  }
}

MemeticOutcome Memetic::run(const MemeticSettings& settings, std::int64_t children_before,
                            const std::vector<std::vector<int>>& seeds, const std::function<double()>& elapsed) {
  MemeticOutcome out;
  const int size = std::max(4, settings.population);
  const int elite = std::max(2, size / 3);
  std::vector<Member> population(static_cast<std::size_t>(size)), next(static_cast<std::size_t>(size));
  std::vector<int> scratch;
  auto consider = [&](const std::vector<int>& tour, double cost) {
    if (cost < out.best_cost) {
      out.best_cost = cost;
      out.best = tour;
      out.time_to_best_s = elapsed();
      return true;
    }
    return false;
  };
  auto capsHit = [&] {
    if (elapsed() > settings.time_cap_s) {
      out.stopped_by_clock = true;
      return true;
    }
    if (settings.max_children > 0 && children_before + out.children >= settings.max_children) {
      out.stopped_by_cap = true;
      return true;
    }
    return false;
  };
  int filled = 0;
  for (; filled < size; ++filled) {
    if (filled >= 2 && capsHit()) break;
    Member& member = population[static_cast<std::size_t>(filled)];
    if (static_cast<std::size_t>(filled) < seeds.size()) member.tour = seeds[static_cast<std::size_t>(filled)];
    else member.tour = search_.initialTour();
    member.cost = search_.cost(member.tour);
    consider(member.tour, member.cost);
  }
  population.resize(static_cast<std::size_t>(filled));
  auto byCost = [](const Member& a, const Member& b) { return a.cost < b.cost; };
  std::sort(population.begin(), population.end(), byCost);
  if (out.stopped_by_clock || out.stopped_by_cap) return out;

  const int removal_max = std::max(2, static_cast<int>(p_.m) / 10);
  int stale = 0;
  while (stale < settings.stall_generations) {
    ++out.generations;
    const double before = out.best_cost;
    const int pop = static_cast<int>(population.size());
    next.resize(population.size());
    // Survivors: the best distinct tours (equal cost is taken as the same tour).
    int kept = 0;
    for (int i = 0; i < pop && kept < elite; ++i) {
      if (kept > 0 && tie(population[static_cast<std::size_t>(i)].cost, next[static_cast<std::size_t>(kept) - 1].cost))
        continue;
      next[static_cast<std::size_t>(kept)].cost = population[static_cast<std::size_t>(i)].cost;
      next[static_cast<std::size_t>(kept)].tour = population[static_cast<std::size_t>(i)].tour;
      ++kept;
    }
    bool stop = false;
    for (int k = kept; k < pop; ++k) {
      if (capsHit()) {
        stop = true;
        next.resize(static_cast<std::size_t>(k));
        break;
      }
      const int a = pickParent(pop);
      int b = pickParent(pop);
      if (b == a) b = (a + 1 + search_.below(pop - 1)) % pop;
      Member& child = next[static_cast<std::size_t>(k)];
      crossover(population[static_cast<std::size_t>(a)].tour, population[static_cast<std::size_t>(b)].tour, child.tour);
      collectJunctions(population[static_cast<std::size_t>(a)].tour, population[static_cast<std::size_t>(b)].tour,
                       child.tour);
      search_.localSearchAround(child.tour, junctions_);
      child.cost = search_.cost(child.tour);
      ++out.children;
      bool duplicate = false;
      for (int j = 0; j < k && !duplicate; ++j)
        duplicate = tie(next[static_cast<std::size_t>(j)].cost, child.cost);
      if (duplicate || search_.uniform() < 0.1) {
        search_.destroyRepair(child.tour, Removal::kRandom, Insertion::kCheapest, 0.0,
                              1 + search_.below(removal_max));
        child.cost = search_.cost(child.tour);
      }
      if (child.cost < out.best_cost && !tie(child.cost, out.best_cost) && settings.polish_width > 0 && out.generations > 1) {
        scratch = child.tour;
        if (search_.windowPolish(scratch, settings.polish_width)) {
          search_.localSearch(scratch);
          const double polished = search_.cost(scratch);
          if (polished < child.cost) {
            child.tour = scratch;
            child.cost = polished;
          }
        }
      }
      consider(child.tour, child.cost);
    }
    std::swap(population, next);
    std::sort(population.begin(), population.end(), byCost);
    if (settings.intensify_steps > 0 && !population.empty()) {
      Member& top = population.front();
      top.cost = intensify(top.tour, top.cost, settings.intensify_steps);
      out.children += settings.intensify_steps;
      consider(top.tour, top.cost);
    }
    if (stop) break;
    stale = out.best_cost < before && !tie(out.best_cost, before) ? 0 : stale + 1;
  }
  return out;
}

}  // namespace bi::gtsp::detail
