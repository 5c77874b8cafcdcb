// Runs the solver (default settings unless told otherwise) on two sets for several seeds and
// prints the tables recorded in docs/benchmarks.md (GTSP section): every GTSPLIB instance of
// the shared data folder against its optimum, and the generated set (gtsp/generate.hpp)
// against the best-known costs of bench/gtsp/generated_best_known.tsv. Both report how many
// runs ended on the clock ("capped") instead of by the search's own rules.
//
//   gtsp_suite [--set gtsplib|generated|all] [--data DIR] [--best-known TSV] [--seeds N]
//              [--first-seed S] [--solver auto|exact|lns] [--time-limit S]
//              [--only SUBSTR[,SUBSTR...]] [--max-clusters M] [tuning: --memetic 0|1
//              --population N --population-growth F --stall-generations N --stall-populations N
//              --min-restarts N ...]
//   gtsp_suite --write-generated DIR   # the generated set as GTSPLIB files, then exit

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "gtsp/generate.hpp"
#include "gtsp/gtsplib.hpp"
#include "gtsp/solve.hpp"

namespace {

struct Row {
  std::string name;
  int clusters = 0;
  int nodes = 0;
  double optimum = 0.0;  // GTSPLIB: the optimum; generated: the best-known cost
};

// The first four tab-separated columns (name, clusters, nodes, cost) after a header line.
std::vector<Row> readReferenceTable(const std::string& path) {
  std::ifstream in(path);
  std::vector<Row> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    Row row;
    std::string clusters, nodes, optimum;
    std::getline(fields, row.name, '\t');
    std::getline(fields, clusters, '\t');
    std::getline(fields, nodes, '\t');
    std::getline(fields, optimum, '\t');
    if (row.name.empty()) continue;
    row.clusters = std::atoi(clusters.c_str());
    row.nodes = std::atoi(nodes.c_str());
    row.optimum = std::atof(optimum.c_str());
    rows.push_back(row);
  }
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return a.nodes < b.nodes || (a.nodes == b.nodes && a.name < b.name);
  });
  return rows;
}

// `filter` is a comma-separated list of name substrings.
bool matchesAny(const std::string& name, const std::string& filter) {
  std::istringstream parts(filter);
  std::string part;
  while (std::getline(parts, part, ','))
    if (!part.empty() && name.find(part) != std::string::npos) return true;
  return false;
}

struct Totals {
  int runs = 0, capped = 0;
};

// One set: a table row per instance, then the summary and the scaling by cluster count.
// `load` gives the instance of a row.
template <class Load>
Totals runSet(const std::string& title, const std::vector<Row>& rows, const Load& load, int seeds,
              int first_seed, int max_clusters, const std::string& only, bi::gtsp::SolveOptions options,
              const char* reference_name) {
  std::printf("### %s\n\n", title.c_str());
  std::printf("| instance | m | n | %s | mean cost | best cost | mean gap %% | worst gap %% | "
              "mean time s | max time s | mean time to best s | hits | capped | solver |\n",
              reference_name);
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  double total_time = 0.0, gap_sum = 0.0, worst_gap = 0.0, below_reference = 0.0;
  int runs = 0, hits_total = 0, instances = 0, all_hit = 0, capped_total = 0;
  struct Bucket {
    double time = 0.0, gap = 0.0, max_time = 0.0;
    int runs = 0;
  };
  std::map<int, Bucket> scaling;  // by cluster-count bucket
  std::vector<double> per_seed_time(static_cast<std::size_t>(seeds), 0.0);
  for (const Row& row : rows) {
    if (!only.empty() && !matchesAny(row.name, only)) continue;
    if (row.clusters > max_clusters) continue;
    const bi::gtsp::Instance instance = load(row);
    double cost_sum = 0.0, best = 1e300, time_sum = 0.0, max_time = 0.0, ttb_sum = 0.0, gsum = 0.0,
           gworst = -1e300;
    int hits = 0;
    int capped = 0;  // runs ended by the time cap rather than by the search's own stop rules
    std::string solver;
    for (int s = 0; s < seeds; ++s) {
      options.seed = static_cast<std::uint64_t>(first_seed + s);
      const auto result = bi::gtsp::solve(instance, options);
      const double gap = 100.0 * (result.cost - row.optimum) / row.optimum;
      cost_sum += result.cost;
      best = std::min(best, result.cost);
      time_sum += result.time_s;
      max_time = std::max(max_time, result.time_s);
      ttb_sum += result.time_to_best_s;
      gsum += gap;
      gworst = std::max(gworst, gap);
      if (result.cost <= row.optimum + 1e-9) ++hits;
      if (result.cost < row.optimum - 1e-9) below_reference += 1.0;
      if (result.stop_reason.rfind("time limit", 0) == 0) ++capped;
      solver = std::string(bi::gtsp::toString(result.solver));
      per_seed_time[static_cast<std::size_t>(s)] += result.time_s;
      const int bucket = row.clusters < 50 ? 0 : row.clusters < 100 ? 1 : row.clusters < 150 ? 2
                                                 : row.clusters <= 217 ? 3 : 4;
      Bucket& b = scaling[bucket];
      b.time += result.time_s;
      b.max_time = std::max(b.max_time, result.time_s);
      b.gap += gap;
      b.runs += 1;
    }
    std::printf("| %s | %d | %d | %.0f | %.1f | %.0f | %.4f | %.4f | %.3f | %.3f | %.3f | %d/%d | %d | %s |\n",
                row.name.c_str(), row.clusters, instance.nodeCount(), row.optimum, cost_sum / seeds, best,
                gsum / seeds, gworst, time_sum / seeds, max_time, ttb_sum / seeds, hits, seeds, capped,
                solver.c_str());
    std::fflush(stdout);
    total_time += time_sum;
    gap_sum += gsum;
    worst_gap = std::max(worst_gap, gworst);
    runs += seeds;
    hits_total += hits;
    ++instances;
    if (hits == seeds) ++all_hit;
    capped_total += capped;
  }
  std::printf("\n%s: %d instances x %d seeds: mean gap %.5f %%, worst run %.4f %%, %s reached in %d/%d "
              "runs (%.1f %%), %d/%d instances on every seed, %d runs ended by the time cap, %d runs "
              "below the %s, total time %.1f s (%.1f s per pass)\n",
              title.c_str(), instances, seeds, runs ? gap_sum / runs : 0.0, worst_gap, reference_name,
              hits_total, runs, runs ? 100.0 * hits_total / runs : 0.0, all_hit, instances, capped_total,
              static_cast<int>(below_reference), reference_name, total_time, seeds ? total_time / seeds : 0.0);
  std::printf("per-seed pass times (s):");
  for (double t : per_seed_time) std::printf(" %.1f", t);
  std::printf("\n\n| clusters | runs | mean time s | max time s | mean gap %% |\n|---|---:|---:|---:|---:|\n");
  const char* labels[] = {"2-49", "50-99", "100-149", "150-217", "218-300"};
  for (const auto& [bucket, b] : scaling)
    std::printf("| %s | %d | %.3f | %.3f | %.4f |\n", labels[bucket], b.runs, b.time / b.runs, b.max_time,
                b.gap / b.runs);
  std::printf("\n");
  std::fflush(stdout);
  return {runs, capped_total};
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = std::string(BI_SHARED_DATA_DIR) + "/gtsplib";
  std::string best_known = std::string(BI_SOURCE_DIR) + "/bench/gtsp/generated_best_known.tsv";
  std::string set = "all";
  std::string write_generated;
  int seeds = 5;
  int first_seed = 1;
  int max_clusters = 1 << 30;
  std::string only;
  bi::gtsp::SolveOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--data" && has_value) data = argv[++i];
    else if (arg == "--set" && has_value) set = argv[++i];
    else if (arg == "--best-known" && has_value) best_known = argv[++i];
    else if (arg == "--write-generated" && has_value) write_generated = argv[++i];
    else if (arg == "--seeds" && has_value) seeds = std::atoi(argv[++i]);
    else if (arg == "--first-seed" && has_value) first_seed = std::atoi(argv[++i]);
    else if (arg == "--only" && has_value) only = argv[++i];
    else if (arg == "--memetic" && has_value) options.lns.memetic = std::atoi(argv[++i]) != 0;
    else if (arg == "--min-restarts" && has_value) options.lns.min_restarts = std::atoi(argv[++i]);
    else if (arg == "--stall-restarts" && has_value) options.lns.stall_restarts = std::atoi(argv[++i]);
    else if (arg == "--stall-populations" && has_value) options.lns.stall_populations = std::atoi(argv[++i]);
    else if (arg == "--warm" && has_value) options.lns.warm_restarts = std::atoi(argv[++i]) != 0;
    else if (arg == "--neighbours" && has_value) options.lns.neighbours = std::atoi(argv[++i]);
    else if (arg == "--intensify" && has_value) options.lns.intensify_steps = std::atoi(argv[++i]);
    else if (arg == "--anneal-after" && has_value) options.lns.anneal_trials_after = std::atoi(argv[++i]);
    else if (arg == "--population" && has_value) options.lns.population = std::atoi(argv[++i]);
    else if (arg == "--stall-generations" && has_value) options.lns.stall_generations = std::atoi(argv[++i]);
    else if (arg == "--population-growth" && has_value) options.lns.population_growth = std::atof(argv[++i]);
    else if (arg == "--max-clusters" && has_value) max_clusters = std::atoi(argv[++i]);
    else if (arg == "--time-limit" && has_value) options.time_limit_s = std::atof(argv[++i]);
    else if (arg == "--solver" && has_value) {
      const auto solver = bi::gtsp::parseSolver(argv[++i]);
      if (!solver) {
        std::fprintf(stderr, "unknown solver %s\n", argv[i]);
        return 2;
      }
      options.solver = *solver;
    } else {
      std::fprintf(stderr, "usage: gtsp_suite [--set gtsplib|generated|all] [--data DIR] [--best-known TSV] "
                           "[--seeds N] [--first-seed S] [--solver auto|exact|lns] [--time-limit S] "
                           "[--only SUBSTR[,SUBSTR...]] [--max-clusters M] [--memetic 0|1] [--population N] "
                           "[--stall-generations N] [--population-growth F] [--stall-populations N] [--min-restarts N] "
                           "[--write-generated DIR]\n");
      return 2;
    }
  }
  if (!write_generated.empty()) {
    for (const auto& spec : bi::gtsp::generatedSuite()) {
      const auto instance = bi::gtsp::generateInstance(spec);
      const std::string path = write_generated + "/" + instance.name() + ".gtsp";
      try {
        bi::gtsp::writeGtsplibFile(instance, path, bi::gtsp::ForbiddenAs::kInfinity);
      } catch (const bi::gtsp::ParseError& error) {
        std::fprintf(stderr, "%s\n", error.what());
        return 2;
      }
      std::printf("%s\n", path.c_str());
    }
    return 0;
  }
  if (set != "all" && set != "gtsplib" && set != "generated") {
    std::fprintf(stderr, "--set must be gtsplib, generated or all, got %s\n", set.c_str());
    return 2;
  }
  Totals totals[2];
  if (set != "generated") {
    const auto rows = readReferenceTable(data + "/OPTIMA.tsv");
    if (rows.empty()) {
      std::fprintf(stderr, "no instances: %s/OPTIMA.tsv not found or empty\n", data.c_str());
      return 2;
    }
    totals[0] = runSet("GTSPLIB", rows, [&](const Row& row) { return bi::gtsp::readGtsplib(data + "/" + row.name + ".gtsp"); },
                       seeds, first_seed, max_clusters, only, options, "optimum");
  }
  if (set != "gtsplib") {
    auto rows = readReferenceTable(best_known);
    if (rows.empty()) {
      std::fprintf(stderr, "no instances: %s not found or empty\n", best_known.c_str());
      return 2;
    }
    std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
      return a.clusters < b.clusters || (a.clusters == b.clusters && a.name < b.name);
    });
    const auto load = [](const Row& row) {
      const auto spec = bi::gtsp::parseGeneratedName(row.name);
      if (!spec) {
        std::fprintf(stderr, "%s: not a generated instance name\n", row.name.c_str());
        std::exit(2);
      }
      return bi::gtsp::generateInstance(*spec);
    };
    totals[1] = runSet("generated", rows, load, seeds, first_seed, max_clusters, only, options, "best known");
  }
  std::printf("runs ended by the time cap: GTSPLIB %d of %d, generated %d of %d\n", totals[0].capped,
              totals[0].runs, totals[1].capped, totals[1].runs);
  return 0;
}
