#include "gtsp/lns_search.hpp"

#include "gtsp/exact.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace bi::gtsp::detail {
namespace {

// Position q in a cycle of `len`, for -len <= q < 2 len (avoids integer division in hot loops).
inline int wrap(int q, int len) {
  if (q < 0) return q + len;
  if (q >= len) return q - len;
  return q;
}

}  // namespace

LnsSearch::LnsSearch(const LnsProblem& problem, std::uint64_t seed)
    : p_(problem), rng_(seed), noise_state_(seed * 0x9e3779b97f4a7c15ULL + 0x632be59bd9b4e019ULL) {
  const std::size_t m = static_cast<std::size_t>(p_.m);
  const std::size_t n = static_cast<std::size_t>(p_.n);
  pos_.assign(m, -1);
  removed_.reserve(m);
  key_.assign(m, 0.0);
  order_.reserve(m);
  best_delta_.assign(m, 0.0);
  best_node_.assign(m, 0);
  best_after_.assign(m, 0);
  dist_.assign(n, 0.0);
  parent_.assign(n, 0);
  offset_.assign(m + 1, 0);
  rotated_.reserve(m);
  scratch_.reserve(m);
  active_.assign(m, 0);
  queue_.reserve(m);
  inserted_.reserve(m);
  chosen_.assign(m, -1);
}

double LnsSearch::cost(const std::vector<int>& tour) const {
  const std::size_t len = tour.size();
  if (len < 2) return 0.0;
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < len; ++i) total += p_.c(tour[i], tour[i + 1]);
  return total + p_.c(tour[len - 1], tour[0]);
}

double LnsSearch::noisy(double delta, double noise) const {
  if (noise <= 0.0) return delta;
  // xorshift64*: cheap enough to call for every candidate insertion.
  noise_state_ ^= noise_state_ >> 12;
  noise_state_ ^= noise_state_ << 25;
  noise_state_ ^= noise_state_ >> 27;
  const std::uint64_t bits = (noise_state_ * 2685821657736338717ULL) >> 11;
  const double u = static_cast<double>(bits) * (1.0 / 9007199254740992.0);
  return delta + noise * edge_scale_ * (2.0 * u - 1.0);
}

void LnsSearch::indexPositions(const std::vector<int>& tour) {
  for (std::size_t i = 0; i < tour.size(); ++i)
    pos_[static_cast<std::size_t>(p_.cluster_of[static_cast<std::size_t>(tour[i])])] = static_cast<int>(i);
}

std::vector<int> LnsSearch::initialTour() {
  std::vector<int> tour;
  tour.reserve(static_cast<std::size_t>(p_.m));
  removed_.resize(static_cast<std::size_t>(p_.m));
  std::iota(removed_.begin(), removed_.end(), 0);
  std::fill(pos_.begin(), pos_.end(), -1);
  insertClusters(tour, Insertion::kRandom, 0.0);
  const double c = cost(tour);
  if (c < p_.penalty && !tour.empty()) edge_scale_ = std::max(1e-12, c / static_cast<double>(tour.size()));
  eps_ = 1e-9 * edge_scale_;
  localSearch(tour);
  return tour;
}

void LnsSearch::destroyRepair(std::vector<int>& tour, Removal removal, Insertion insertion,
                              double noise, int k) {
  removeClusters(tour, removal, k);
  inserted_.assign(removed_.begin(), removed_.end());
  insertClusters(tour, insertion, noise);
  indexPositions(tour);
  const int len = static_cast<int>(tour.size());
  for (int c : inserted_) {
    const int q = pos_[static_cast<std::size_t>(c)];
    activate(c);
    activateNode(tour[static_cast<std::size_t>((q + 1) % len)]);
    activateNode(tour[static_cast<std::size_t>((q + len - 1) % len)]);
  }
  settle(tour);
}

void LnsSearch::removeClusters(std::vector<int>& tour, Removal removal, int k) {
  const int len = static_cast<int>(tour.size());
  k = std::clamp(k, 1, std::max(1, len - 1));
  removed_.clear();
  order_.clear();
  auto cl = [&](int node) { return p_.cluster_of[static_cast<std::size_t>(node)]; };
  switch (removal) {
    case Removal::kRandom: {
      for (int i = 0; i < len; ++i) order_.push_back(i);
      for (int i = 0; i < k; ++i) {
        const int j = i + below(len - i);
        std::swap(order_[static_cast<std::size_t>(i)], order_[static_cast<std::size_t>(j)]);
        removed_.push_back(cl(tour[static_cast<std::size_t>(order_[static_cast<std::size_t>(i)])]));
      }
      break;
    }
    case Removal::kSegment: {
      const int start = below(len);
      for (int i = 0; i < k; ++i) removed_.push_back(cl(tour[static_cast<std::size_t>((start + i) % len)]));
      break;
    }
    case Removal::kWorst:
    case Removal::kDistance: {
      if (removal == Removal::kWorst) {
        for (int i = 0; i < len; ++i) {
          const int a = tour[static_cast<std::size_t>((i + len - 1) % len)];
          const int x = tour[static_cast<std::size_t>(i)];
          const int b = tour[static_cast<std::size_t>((i + 1) % len)];
          key_[static_cast<std::size_t>(i)] = -(p_.c(a, x) + p_.c(x, b) - p_.c(a, b));
        }
      } else {
        const int seed_node = tour[static_cast<std::size_t>(below(len))];
        for (int i = 0; i < len; ++i) {
          const int v = tour[static_cast<std::size_t>(i)];
          key_[static_cast<std::size_t>(i)] = v == seed_node ? -1e300 : std::min(p_.c(seed_node, v), p_.c(v, seed_node));
        }
      }
      for (int i = 0; i < len; ++i) order_.push_back(i);
      std::sort(order_.begin(), order_.end(), [&](int x, int y) {
        return key_[static_cast<std::size_t>(x)] < key_[static_cast<std::size_t>(y)];
      });
      // Ropke–Pisinger style bias: mostly the best-ranked, sometimes further down.
      const double power = removal == Removal::kWorst ? 5.0 : 8.0;
      for (int i = 0; i < k; ++i) {
        const int remaining = len - i;
        int pick = static_cast<int>(std::pow(uniform(), power) * remaining);
        pick = std::min(pick, remaining - 1);
        if (removal == Removal::kDistance && i == 0) pick = 0;
        removed_.push_back(cl(tour[static_cast<std::size_t>(order_[static_cast<std::size_t>(pick)])]));
        order_.erase(order_.begin() + pick);
      }
      break;
    }
    case Removal::kCount: break;
  }
  for (int c : removed_) pos_[static_cast<std::size_t>(c)] = -1;
  indexPositions(tour);  // marks survivors; removed stay -1 only if we reset them below
  for (int c : removed_) pos_[static_cast<std::size_t>(c)] = -1;
  std::size_t out = 0;
  for (std::size_t i = 0; i < tour.size(); ++i)
    if (pos_[static_cast<std::size_t>(cl(tour[i]))] >= 0) tour[out++] = tour[i];
  tour.resize(out);
  indexPositions(tour);
}

void LnsSearch::bestInsertion(const std::vector<int>& tour, int cluster, double noise,
                              double& delta, int& node, int& after) const {
  const auto& members = p_.clusters[static_cast<std::size_t>(cluster)];
  const std::size_t len = tour.size();
  delta = 1e300;
  node = members.front();
  after = -1;
  if (len == 0) {
    delta = 0.0;
    return;
  }
  auto tryEdge = [&](std::size_t i) {
    const int u = tour[i];
    const int w = tour[i + 1 == len ? 0 : i + 1];
    const double base = p_.c(u, w);
    for (int y : members) {
      const double d = noisy(p_.c(u, y) + p_.c(y, w) - base, noise);
      if (d < delta) {
        delta = d;
        node = y;
        after = u;
      }
    }
  };
  // Only the edges beside the cluster's nearest clusters that are in the tour: a good insertion
  // point is next to a near neighbour. Without any in the tour, every edge.
  bool any = false;
  if (len > 2 * p_.near[static_cast<std::size_t>(cluster)].size()) {
    for (int nc : p_.near[static_cast<std::size_t>(cluster)]) {
      const int q = pos_[static_cast<std::size_t>(nc)];
      if (q < 0) continue;
      any = true;
      tryEdge(static_cast<std::size_t>(q));
      tryEdge(static_cast<std::size_t>(q == 0 ? static_cast<int>(len) - 1 : q - 1));
    }
  }
  if (!any)
    for (std::size_t i = 0; i < len; ++i) tryEdge(i);
}

void LnsSearch::insertClusters(std::vector<int>& tour, Insertion insertion, double noise) {
  auto place = [&](int node, int after) {
    if (after < 0) {
      tour.push_back(node);
    } else {
      const auto it = std::find(tour.begin(), tour.end(), after);
      tour.insert(it + 1, node);
    }
    indexPositions(tour);  // bestInsertion looks up neighbours' positions
  };
  if (removed_.empty()) return;
  if (tour.empty()) {  // start from a random node of a random removed cluster
    const int pick = below(static_cast<int>(removed_.size()));
    const int c = removed_[static_cast<std::size_t>(pick)];
    const auto& members = p_.clusters[static_cast<std::size_t>(c)];
    tour.push_back(members[static_cast<std::size_t>(below(static_cast<int>(members.size())))]);
    removed_.erase(removed_.begin() + pick);
    indexPositions(tour);
  }
  if (insertion == Insertion::kRandom) {
    std::shuffle(removed_.begin(), removed_.end(), rng_);
    for (int c : removed_) {
      double d;
      int node, after;
      bestInsertion(tour, c, noise, d, node, after);
      place(node, after);
    }
    removed_.clear();
    return;
  }
  if (insertion == Insertion::kNearest || insertion == Insertion::kFarthest) {
    // Distance to the partial tour through the cluster's near neighbours that are in it (all
    // tour nodes only when none is).
    for (int c : removed_) {
      double best = 1e300;
      bool any = false;
      for (int nc : p_.near[static_cast<std::size_t>(c)]) {
        const int q = pos_[static_cast<std::size_t>(nc)];
        if (q < 0) continue;
        any = true;
        const int t = tour[static_cast<std::size_t>(q)];
        for (int y : p_.clusters[static_cast<std::size_t>(c)]) best = std::min(best, std::min(p_.c(y, t), p_.c(t, y)));
      }
      if (!any)
        for (int y : p_.clusters[static_cast<std::size_t>(c)])
          for (int t : tour) best = std::min(best, std::min(p_.c(y, t), p_.c(t, y)));
      key_[static_cast<std::size_t>(c)] = best;
    }
    const bool nearest = insertion == Insertion::kNearest;
    while (!removed_.empty()) {
      std::size_t pick = 0;
      for (std::size_t i = 1; i < removed_.size(); ++i) {
        const double ki = key_[static_cast<std::size_t>(removed_[i])];
        const double kp = key_[static_cast<std::size_t>(removed_[pick])];
        if (nearest ? ki < kp : ki > kp) pick = i;
      }
      const int c = removed_[pick];
      removed_.erase(removed_.begin() + static_cast<std::ptrdiff_t>(pick));
      double d;
      int node, after;
      bestInsertion(tour, c, noise, d, node, after);
      place(node, after);
      for (int r : removed_) {
        double& k = key_[static_cast<std::size_t>(r)];
        for (int y : p_.clusters[static_cast<std::size_t>(r)]) k = std::min(k, std::min(p_.c(y, node), p_.c(node, y)));
      }
    }
    return;
  }
  // Cheapest: the removed cluster whose best insertion is cheapest goes first; cached bests are
  // refreshed only where the split edge was the cached one.
  for (int c : removed_) {
    bestInsertion(tour, c, noise, best_delta_[static_cast<std::size_t>(c)],
                  best_node_[static_cast<std::size_t>(c)], best_after_[static_cast<std::size_t>(c)]);
  }
  while (!removed_.empty()) {
    std::size_t pick = 0;
    for (std::size_t i = 1; i < removed_.size(); ++i)
      if (best_delta_[static_cast<std::size_t>(removed_[i])] < best_delta_[static_cast<std::size_t>(removed_[pick])]) pick = i;
    const int c = removed_[pick];
    removed_.erase(removed_.begin() + static_cast<std::ptrdiff_t>(pick));
    const int node = best_node_[static_cast<std::size_t>(c)];
    const int after = best_after_[static_cast<std::size_t>(c)];
    const auto it = std::find(tour.begin(), tour.end(), after);
    const int next = (it + 1 == tour.end()) ? tour.front() : *(it + 1);
    place(node, after);
    for (int r : removed_) {
      const std::size_t rs = static_cast<std::size_t>(r);
      if (best_after_[rs] == after) {
        bestInsertion(tour, r, noise, best_delta_[rs], best_node_[rs], best_after_[rs]);
        continue;
      }
      for (int y : p_.clusters[rs]) {
        const double d1 = noisy(p_.c(after, y) + p_.c(y, node) - p_.c(after, node), noise);
        if (d1 < best_delta_[rs]) {
          best_delta_[rs] = d1;
          best_node_[rs] = y;
          best_after_[rs] = after;
        }
        const double d2 = noisy(p_.c(node, y) + p_.c(y, next) - p_.c(node, next), noise);
        if (d2 < best_delta_[rs]) {
          best_delta_[rs] = d2;
          best_node_[rs] = y;
          best_after_[rs] = node;
        }
      }
    }
  }
}

void LnsSearch::activate(int cluster) {
  char& flag = active_[static_cast<std::size_t>(cluster)];
  if (!flag) {
    flag = 1;
    queue_.push_back(cluster);
  }
}

void LnsSearch::activateNode(int node) { activate(p_.cluster_of[static_cast<std::size_t>(node)]); }

void LnsSearch::reverseSegment(std::vector<int>& tour, int from, int to) {
  const int len = static_cast<int>(tour.size());
  int count = ((to - from) % len + len) % len + 1;
  if (2 * count > len) {  // the complement is shorter and gives the same (symmetric) cycle
    const int f = to + 1;
    to = from - 1;
    from = f;
    count = len - count;
  }
  for (int t = 0; t < count / 2; ++t) {
    const std::size_t x = static_cast<std::size_t>(((from + t) % len + len) % len);
    const std::size_t y = static_cast<std::size_t>(((to - t) % len + len) % len);
    std::swap(tour[x], tour[y]);
    pos_[static_cast<std::size_t>(p_.cluster_of[static_cast<std::size_t>(tour[x])])] = static_cast<int>(x);
    pos_[static_cast<std::size_t>(p_.cluster_of[static_cast<std::size_t>(tour[y])])] = static_cast<int>(y);
  }
}

bool LnsSearch::tryTwoOpt(std::vector<int>& tour, int i) {
  const int len = static_cast<int>(tour.size());
  auto at = [&](int q) { return tour[static_cast<std::size_t>(wrap(q, len))]; };
  const int a = at(i);
  for (int nc : p_.near[static_cast<std::size_t>(p_.cluster_of[static_cast<std::size_t>(a)])]) {
    const int j = pos_[static_cast<std::size_t>(nc)];
    const int c = at(j);
    {  // successors: (a,b) (c,d) -> (a,c) (b,d)
      const int b = at(i + 1), d = at(j + 1);
      if (c != b && d != a) {
        const double gain = p_.c(a, b) + p_.c(c, d) - p_.c(a, c) - p_.c(b, d);
        if (gain > eps_) {
          last_gain_ = gain;
          reverseSegment(tour, i + 1, j);
          activateNode(a), activateNode(b), activateNode(c), activateNode(d);
          return true;
        }
      }
    }
    {  // predecessors: (b,a) (d,c) -> (b,d) (a,c)
      const int b = at(i - 1), d = at(j - 1);
      if (c != b && d != a) {
        const double gain = p_.c(b, a) + p_.c(d, c) - p_.c(a, c) - p_.c(b, d);
        if (gain > eps_) {
          last_gain_ = gain;
          reverseSegment(tour, i, j - 1);
          activateNode(a), activateNode(b), activateNode(c), activateNode(d);
          return true;
        }
      }
    }
  }
  return false;
}

bool LnsSearch::tryOrOpt(std::vector<int>& tour, int p, int s) {
  const int len = static_cast<int>(tour.size());
  if (s + 2 > len) return false;
  auto at = [&](int i) { return tour[static_cast<std::size_t>(wrap(i, len))]; };
  auto cl = [&](int node) { return p_.cluster_of[static_cast<std::size_t>(node)]; };
  const int f = at(p), l = at(p + s - 1), a = at(p - 1), b = at(p + s);
  const double gain = p_.c(a, f) + p_.c(l, b) - p_.c(a, b);
  auto inSegment = [&](int node) {
    const int q = pos_[static_cast<std::size_t>(cl(node))];
    return wrap(q - wrap(p, len), len) < s;
  };
  double best = gain - eps_;
  int best_u = -1, best_node = -1;
  bool best_rev = false;
  // Reversing a segment changes its inner cost unless the instance is symmetric.
  double reversal_extra = 0.0;
  if (!p_.symmetric && s >= 2) {
    for (int r = 0; r + 1 < s; ++r) {
      const int x = at(p + r), y = at(p + r + 1);
      reversal_extra += p_.c(y, x) - p_.c(x, y);
    }
  }
  if (s == 1) {
    for (int y : p_.clusters[static_cast<std::size_t>(cl(f))]) {  // same place, other node
      const double d = p_.c(a, y) + p_.c(y, b) - p_.c(a, b);
      if (d < best) {
        best = d;
        best_u = a;
        best_node = y;
      }
    }
  }
  for (int end = 0; end < (s == 1 ? 1 : 2); ++end) {
    const int anchor = end == 0 ? f : l;
    for (int nc : p_.near[static_cast<std::size_t>(cl(anchor))]) {
      const int q = pos_[static_cast<std::size_t>(nc)];
      for (int side = 0; side < 2; ++side) {
        const int u = side == 0 ? at(q) : at(q - 1);
        const int w = side == 0 ? at(q + 1) : at(q);
        if (inSegment(u) || inSegment(w)) continue;
        const double base = p_.c(u, w);
        if (s == 1) {
          for (int y : p_.clusters[static_cast<std::size_t>(cl(f))]) {
            const double d = p_.c(u, y) + p_.c(y, w) - base;
            if (d < best) {
              best = d;
              best_u = u;
              best_node = y;
            }
          }
        } else {
          const double fwd = p_.c(u, f) + p_.c(l, w) - base;
          if (fwd < best) {
            best = fwd;
            best_u = u;
            best_rev = false;
          }
          {
            const double rev = p_.c(u, l) + p_.c(f, w) - base + reversal_extra;
            if (rev < best) {
              best = rev;
              best_u = u;
              best_rev = true;
            }
          }
        }
      }
    }
  }
  if (best_u < 0) return false;
  last_gain_ = gain - best;
  activateNode(a), activateNode(b), activateNode(f), activateNode(l);
  if (s == 1 && best_u == a) {
    tour[static_cast<std::size_t>(wrap(p, len))] = best_node;
    return true;
  }
  const int u_next = at(pos_[static_cast<std::size_t>(cl(best_u))] + 1);
  activateNode(best_u), activateNode(u_next);
  // Rebuild the cycle starting after the segment, dropping it and re-inserting after u.
  scratch_.clear();
  for (int t = 0; t < len - s; ++t) {
    const int v = at(p + s + t);
    scratch_.push_back(v);
    if (v == best_u) {
      if (s == 1) {
        scratch_.push_back(best_node);
      } else if (best_rev) {
        for (int r = s - 1; r >= 0; --r) scratch_.push_back(at(p + r));
      } else {
        for (int r = 0; r < s; ++r) scratch_.push_back(at(p + r));
      }
    }
  }
  tour.assign(scratch_.begin(), scratch_.end());
  indexPositions(tour);
  return true;
}

std::optional<double> LnsSearch::tryMove(std::vector<int>& tour, int cluster, Move move) {
  const int len = static_cast<int>(tour.size());
  if (len < 3) return std::nullopt;
  indexPositions(tour);
  const int i = pos_[static_cast<std::size_t>(cluster)];
  if (i < 0) return std::nullopt;
  bool applied = false;
  switch (move) {
    case Move::kTwoOpt: applied = p_.symmetric && len >= 5 && tryTwoOpt(tour, i); break;
    case Move::kOrOpt1: applied = tryOrOpt(tour, i, 1); break;
    case Move::kOrOpt2: applied = tryOrOpt(tour, i, 2); break;
    case Move::kOrOpt3: applied = tryOrOpt(tour, i, 3); break;
  }
  // The moves leave cluster flags for the local search's queue: clear them.
  for (int c : queue_) active_[static_cast<std::size_t>(c)] = 0;
  queue_.clear();
  if (!applied) return std::nullopt;
  return last_gain_;
}

bool LnsSearch::improveFrom(std::vector<int>& tour, int cluster) {
  const int len = static_cast<int>(tour.size());
  const int i = pos_[static_cast<std::size_t>(cluster)];
  if (p_.symmetric && len >= 5 && tryTwoOpt(tour, i)) return true;
  for (int s = 1; s <= 3; ++s)
    if (tryOrOpt(tour, i, s)) return true;
  return false;
}

void LnsSearch::drainQueue(std::vector<int>& tour) {
  indexPositions(tour);
  while (!queue_.empty()) {
    const int cluster = queue_.back();
    queue_.pop_back();
    active_[static_cast<std::size_t>(cluster)] = 0;
    if (tour.size() < 3) continue;
    if (improveFrom(tour, cluster)) activate(cluster);
  }
}

bool LnsSearch::reselectNodes(std::vector<int>& tour) {
  const int len = static_cast<int>(tour.size());
  if (len < 2) return false;
  auto size_of = [&](int node) {
    return p_.clusters[static_cast<std::size_t>(p_.cluster_of[static_cast<std::size_t>(node)])].size();
  };
  int q = 0;
  for (int i = 1; i < len; ++i)
    if (size_of(tour[static_cast<std::size_t>(i)]) < size_of(tour[static_cast<std::size_t>(q)])) q = i;
  rotated_.clear();
  for (int i = 0; i < len; ++i) rotated_.push_back(p_.cluster_of[static_cast<std::size_t>(tour[static_cast<std::size_t>((q + i) % len)])]);
  offset_[0] = 0;
  for (int i = 0; i < len; ++i)
    offset_[static_cast<std::size_t>(i) + 1] = offset_[static_cast<std::size_t>(i)] + static_cast<int>(p_.clusters[static_cast<std::size_t>(rotated_[static_cast<std::size_t>(i)])].size());
  const double current = cost(tour);
  double best_total = current - eps_;
  bool found = false;
  for (int s : p_.clusters[static_cast<std::size_t>(rotated_[0])]) {
    for (int i = 1; i < len; ++i) {
      const auto& here = p_.clusters[static_cast<std::size_t>(rotated_[static_cast<std::size_t>(i)])];
      const int base = offset_[static_cast<std::size_t>(i)];
      if (i == 1) {
        for (std::size_t y = 0; y < here.size(); ++y) {
          dist_[static_cast<std::size_t>(base) + y] = p_.c(s, here[y]);
          parent_[static_cast<std::size_t>(base) + y] = -1;
        }
        continue;
      }
      const auto& prev = p_.clusters[static_cast<std::size_t>(rotated_[static_cast<std::size_t>(i) - 1])];
      const int pbase = offset_[static_cast<std::size_t>(i) - 1];
      for (std::size_t y = 0; y < here.size(); ++y) {
        double best = 1e300;
        int arg = 0;
        for (std::size_t x = 0; x < prev.size(); ++x) {
          const double d = dist_[static_cast<std::size_t>(pbase) + x] + p_.c(prev[x], here[y]);
          if (d < best) {
            best = d;
            arg = static_cast<int>(x);
          }
        }
        dist_[static_cast<std::size_t>(base) + y] = best;
        parent_[static_cast<std::size_t>(base) + y] = arg;
      }
    }
    const auto& last = p_.clusters[static_cast<std::size_t>(rotated_[static_cast<std::size_t>(len) - 1])];
    const int lbase = offset_[static_cast<std::size_t>(len) - 1];
    for (std::size_t x = 0; x < last.size(); ++x) {
      const double total = dist_[static_cast<std::size_t>(lbase) + x] + p_.c(last[x], s);
      if (total < best_total) {
        best_total = total;
        found = true;
        scratch_.assign(static_cast<std::size_t>(len), 0);
        scratch_[0] = s;
        int idx = static_cast<int>(x);
        for (int i = len - 1; i >= 1; --i) {
          const auto& layer = p_.clusters[static_cast<std::size_t>(rotated_[static_cast<std::size_t>(i)])];
          scratch_[static_cast<std::size_t>(i)] = layer[static_cast<std::size_t>(idx)];
          idx = parent_[static_cast<std::size_t>(offset_[static_cast<std::size_t>(i)] + idx)];
        }
      }
    }
  }
  if (found) tour.assign(scratch_.begin(), scratch_.end());
  return found;
}

void LnsSearch::localSearch(std::vector<int>& tour) {
  for (std::size_t i = 0; i < tour.size(); ++i) activateNode(tour[i]);
  settle(tour);
}

void LnsSearch::localSearchAround(std::vector<int>& tour, const std::vector<int>& clusters) {
  for (int c : clusters) activate(c);
  settle(tour);
}

void LnsSearch::settle(std::vector<int>& tour) {
  for (int round = 0; round < 100; ++round) {
    drainQueue(tour);
    for (int v : tour) chosen_[static_cast<std::size_t>(p_.cluster_of[static_cast<std::size_t>(v)])] = v;
    if (!reselectNodes(tour)) break;
    // Re-selection usually changes a few nodes: only their surroundings can offer new moves
    // (re-examining every cluster made each iteration cost O(m) and dominated the run time).
    const int len = static_cast<int>(tour.size());
    for (int i = 0; i < len; ++i) {
      const int v = tour[static_cast<std::size_t>(i)];
      if (chosen_[static_cast<std::size_t>(p_.cluster_of[static_cast<std::size_t>(v)])] == v) continue;
      activateNode(v);
      activateNode(tour[static_cast<std::size_t>(wrap(i - 1, len))]);
      activateNode(tour[static_cast<std::size_t>(wrap(i + 1, len))]);
    }
  }
}

bool LnsSearch::windowPolish(std::vector<int>& tour, int width) {
  const int len = static_cast<int>(tour.size());
  if (width < 2 || len < width + 3) return false;
  bool improved = false;
  std::vector<std::vector<int>> clusters;
  std::vector<int> global;  // local node -> LnsProblem node
  for (int start = 0; start < len; start += std::max(1, width / 2)) {
    // Re-order and re-choose the `width` clusters after position `start`, between fixed anchors.
    const int a = tour[static_cast<std::size_t>(start)];
    const int b = tour[static_cast<std::size_t>(wrap(start + width + 1, len))];
    clusters.clear();
    global.clear();
    clusters.push_back({0});
    global.push_back(a);
    double current = 0.0;
    int prev = a;
    for (int i = 1; i <= width; ++i) {
      const int v = tour[static_cast<std::size_t>(wrap(start + i, len))];
      current += p_.c(prev, v);
      prev = v;
      std::vector<int> members;
      for (int u : p_.clusters[static_cast<std::size_t>(p_.cluster_of[static_cast<std::size_t>(v)])]) {
        members.push_back(static_cast<int>(global.size()));
        global.push_back(u);
      }
      clusters.push_back(std::move(members));
    }
    current += p_.c(prev, b);
    clusters.push_back({static_cast<int>(global.size())});
    global.push_back(b);
    const Instance window = Instance::fromClusters(clusters, [&](int from, int to) {
      return p_.c(global[static_cast<std::size_t>(from)], global[static_cast<std::size_t>(to)]);
    });
    SolveOptions options;
    options.shape = TourShape::kPath;
    options.start_cluster = 0;
    options.end_cluster = width + 1;
    const SolveResult exact = solveExactBelow(window, options, current - eps_);
    if (exact.status != SolveStatus::kOptimal || !(exact.cost < current - eps_)) continue;
    for (int i = 1; i <= width; ++i)
      tour[static_cast<std::size_t>(wrap(start + i, len))] =
          global[static_cast<std::size_t>(exact.tour[static_cast<std::size_t>(i)])];
    improved = true;
  }
  if (improved) indexPositions(tour);
  return improved;
}

}  // namespace bi::gtsp::detail
