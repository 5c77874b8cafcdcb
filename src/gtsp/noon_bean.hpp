#pragma once
// Noon & Bean (1993): a GTSP becomes an asymmetric TSP on the same nodes. Inside each cluster the
// nodes are chained in a zero-cost cycle; an arc u -> w between clusters costs
// cost(next(u), w) + M, where next(u) is u's successor in its cluster's cycle, so an optimal ATSP
// tour enters a cluster at v, walks the whole cycle and leaves from v's predecessor paying
// cost(v, w). M exceeds any tour's spread, so every optimal ATSP tour enters each cluster once and
// ATSP optimum = GTSP optimum + m * M. Cycles only.

#include <vector>

#include "gtsp/instance.hpp"

namespace bi::gtsp {

struct NoonBean {
  Instance atsp;        // n nodes, each its own cluster (a plain ATSP as a GTSP)
  double big_m = 0.0;   // the M added to every inter-cluster arc
  int clusters = 0;     // m of the original GTSP
  // The original ATSP-cost offset: atsp tour cost = gtsp tour cost + clusters * big_m.
  double offset() const { return big_m * clusters; }
};

NoonBean noonBeanTransform(const Instance& gtsp);
// An ATSP tour (all n nodes, as a cycle) back to a GTSP tour: the node where the ATSP tour
// enters each cluster, in visiting order.
std::vector<int> noonBeanTourToGtsp(const Instance& gtsp, const std::vector<int>& atsp_tour);

}  // namespace bi::gtsp
