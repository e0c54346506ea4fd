// `hexswarm compare`: strategies at levels over paired seeds; writes DIR/compare.json,
// DIR/coverage_mean.csv and the chart DIR/coverage.png.
#include <chrono>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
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

// A mean and its interval in words: none without values, no interval from one.
std::string stat_text(const Stat& s, const char* one) {
  std::ostringstream os;
  if (s.n == 0) return "none";
  os << s.mean;
  if (s.n == 1)
    os << " (" << one << ", no CI)";
  else
    os << " +- " << s.ci95 << " (95% CI)";
  return os.str();
}

std::string why_not(const std::map<std::string, int>& not_completed) {
  std::string out;
  for (const auto& [status, n] : not_completed) out += (out.empty() ? "" : ", ") + std::to_string(n) + " " + status;
  return out;
}

// Every figure with what it is over; runs that did not complete are said so, and counted where they
// can be (the restricted mean and the median).
void print_comparison(const usecases::Comparison& c) {
  for (const VariantHeadline& h : c.headlines.variants) {
    std::cout << h.label << ": ";
    if (h.completed == h.runs) {
      std::cout << "completion " << stat_text(h.completion, "one run") << " grid steps, all " << h.runs
                << " runs completed";
    } else {
      std::cout << h.completed << " of " << h.runs << " runs completed (" << why_not(h.not_completed)
                << "): completion " << stat_text(h.completion, "one run")
                << " grid steps over those completed; over all " << h.runs << ", restricted mean "
                << stat_text(h.censored.restricted, "one run") << " up to step " << h.censored.step_limit
                << ", median ";
      if (h.censored.median)
        std::cout << *h.censored.median;
      else
        std::cout << "above step " << h.censored.step_limit;
    }
    if (h.over_bound.n > 0) std::cout << "; /lower bound " << h.over_bound.mean;
    std::cout << "; connected " << h.connected.mean * 100 << "%\n";
  }
  for (const PairedRatio& r : c.headlines.ratios)
    std::cout << r.name << ": " << stat_text(r.ratio, "one pair") << ", paired over the " << r.pairs
              << (r.pairs == 1 ? " seed" : " seeds") << " both completed\n";
}

// Whether every run completed; when not, says which did not on stderr.
bool all_completed(const usecases::Comparison& c) {
  int runs = 0, not_completed = 0;
  std::string which;
  for (const VariantHeadline& h : c.headlines.variants) {
    runs += h.runs;
    not_completed += h.runs - h.completed;
    if (h.completed < h.runs) which += (which.empty() ? "" : "; ") + h.label + " " + why_not(h.not_completed);
  }
  if (not_completed == 0) return true;
  std::cerr << "compare: " << not_completed << " of " << runs << " runs did not complete (" << which
            << "): the completion figures and ratios leave them out, the restricted mean and the median count "
               "them (docs/outputs.md)\n";
  return false;
}

int run(CompareArgs a) {
  a.request.stop = &stop_requested();
  a.request.progress = progress_tenths();
  const std::string out = out_dir(a.scenario, kCompareSuffix);
  const usecases::Comparison c = usecases::compare_into(registry(), a.scenario.resolved(), a.request, out);
  print_comparison(c);
  std::cout << "wrote " << out << "/compare.json, " << out << "/coverage_mean.csv and " << out << "/coverage.png\n";
  if (a.request.traces)
    std::cout << "wrote a trace of each run to " << out << "/traces/ (hexswarm view " << out << ")\n";
  return all_completed(c) ? 0 : 1;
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
