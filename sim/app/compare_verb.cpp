// `hexswarm compare`: strategies at levels over paired seeds; writes DIR/compare.json,
// DIR/coverage_mean.csv and the chart DIR/coverage.png.
#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

#include "hexswarm/core/words.hpp"
#include "hexswarm/usecases/compare.hpp"
#include "verbs.hpp"

namespace hexswarm::app {
namespace {

const std::string kCompareSuffix = "-compare";

struct CompareArgs {
  ScenarioArgs scenario;
  usecases::CompareRequest request;
};

// A line on stderr at every tenth of the runs.
std::function<void(int, int)> progress_tenths() {
  auto start = std::chrono::steady_clock::now();
  auto last_shown = std::make_shared<int>(-1);
  return [start, last_shown](int done, int total) {
    const int tenth = done * 10 / total;
    if (tenth == *last_shown && done != total) return;
    *last_shown = tenth;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "compare: " << done << "/" << total << " runs, " << s << " s\n";
  };
}

void print_comparison(const usecases::Comparison& c, int runs) {
  for (const VariantHeadline& h : c.headlines.variants)
    std::cout << h.label << ": completion " << h.completion.mean << " +- " << h.completion.ci95
              << " (95% CI) grid steps over " << runs << " runs, /lower bound " << h.over_bound.mean << ", connected "
              << h.connected.mean * 100 << "%\n";
  for (const PairedRatio& r : c.headlines.ratios)
    std::cout << r.name << ": " << r.ratio.mean << " +- " << r.ratio.ci95 << " (95% CI, paired)\n";
}

int run(CompareArgs a) {
  a.request.stop = &stop_requested();
  a.request.progress = progress_tenths();
  const std::string out = out_dir(a.scenario, kCompareSuffix);
  const usecases::Comparison c = usecases::compare_into(registry(), a.scenario.resolved(), a.request, out);
  print_comparison(c, a.request.runs);
  std::cout << "wrote " << out << "/compare.json, " << out << "/coverage_mean.csv and " << out << "/coverage.png\n";
  if (a.request.traces)
    std::cout << "wrote a trace of each run to " << out << "/traces/ (hexswarm view " << out << ")\n";
  bool all_completed = true;
  for (const VariantHeadline& h : c.headlines.variants) all_completed = all_completed && h.completed == h.runs;
  return all_completed ? 0 : 1;
}

}  // namespace

Verb add_compare(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  a->request.strategies = {"gebea", "parallel_alignment", "frontier"};
  a->request.threads = std::max(1U, std::thread::hardware_concurrency());
  CLI::App* cmd = app.add_subcommand("compare", "paired seeds across strategies; writes DIR/compare.json");
  add_scenario_args(cmd, a->scenario, kCompareSuffix.c_str(), false);
  cmd->add_option("--strategies", a->request.strategies,
                  "comma-separated strategies: " + join(registry().strategy_names()))
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--levels", a->request.levels, "comma-separated levels: grid, motion")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--runs", a->request.runs, "paired runs per strategy: seeds seed .. seed+runs-1")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--threads", a->request.threads, "worker threads")->check(CLI::Range(1, 256))->capture_default_str();
  cmd->add_flag("--trace", a->request.traces,
                "also write DIR/traces/<strategy>-s<seed>/trace.jsonl.gz for hexswarm view");
  return {cmd, [a] { return run(*a); }};
}

}  // namespace hexswarm::app
