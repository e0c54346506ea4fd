#pragma once
// A comparison, as `hexswarm compare` and Python's hexswarm.compare make it: strategies at levels over
// paired seeds, their statistics and the coverage chart.
#include <functional>
#include <string>
#include <vector>

#include "hexswarm/api/registry.hpp"
#include "hexswarm/api/scenario.hpp"
#include "hexswarm/api/series.hpp"
#include "hexswarm/engine/batch.hpp"
#include "hexswarm/io/report.hpp"
#include "hexswarm/io/scenario_reader.hpp"
#include "hexswarm/usecases/run.hpp"

namespace hexswarm::usecases {

struct CompareRequest {
  std::vector<std::string> strategies;
  std::vector<std::string> levels = {"grid"};
  int runs = 30;
  unsigned threads = 1;
  bool traces = false;  // each run's trace, for hexswarm view
  const std::atomic<bool>* stop = nullptr;
  std::function<void(int, int)> progress;  // (runs done, runs in all), from one thread at a time
};

// Throws ScenarioError naming the flag when a strategy or level is unknown, missing or named twice.
void check_compare(const Registry& registry, const CompareRequest& request);
// The most runs the comparison holds in memory at once (its threads, at most its runs).
int runs_at_once(const CompareRequest& request);

struct Comparison {
  std::vector<Variant> variants;  // strategies x levels, in that order
  std::vector<std::string> labels;
  std::vector<std::vector<RunResult>> results;  // results[v][i]: variants[v] on seed + i
  CompareHeadlines headlines;
  std::string json;  // compare.json
  std::vector<CoverageBand> bands;
  std::string coverage_csv;  // coverage_mean.csv
};

// Runs the comparison (check_compare first); with request.traces, each run's trace to
// TRACES_DIR/<variant>-s<seed>/trace.jsonl.gz.
Comparison compare(const Registry& registry, const LoadedScenario& sc, const CompareRequest& request,
                   const std::string& traces_dir = "");

// `hexswarm compare`: loads, checks the names and the memory, compares, and writes into `out`:
// compare.json, coverage_mean.csv and the chart coverage.png, and traces/ when asked; the traces are
// staged in `out` while the runs last, and nothing is written when they do not all end.
Comparison compare_into(const Registry& registry, const ScenarioRequest& scenario, const CompareRequest& request,
                        const std::string& out);

}  // namespace hexswarm::usecases
