#include "hexswarm/usecases/compare.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <set>

#include "hexswarm/core/files.hpp"
#include "hexswarm/engine/runner.hpp"
#include "hexswarm/io/trace.hpp"
#include "hexswarm/render/chart.hpp"
#include "hexswarm/usecases/checks.hpp"
#include "hexswarm/usecases/output_dir.hpp"

namespace hexswarm::usecases {
namespace fs = std::filesystem;

void check_compare(const Registry& registry, const CompareRequest& request) {
  if (request.levels.empty()) throw ScenarioError("--levels: error: name at least one level");
  for (const auto& level : request.levels) check_level("--levels", level);
  check_distinct("--levels", request.levels);
  if (request.strategies.empty()) throw ScenarioError("--strategies: error: name at least one strategy");
  for (const auto& s : request.strategies) check_strategy(registry, "--strategies", s);
  check_distinct("--strategies", request.strategies);
}

int runs_at_once(const CompareRequest& request) {
  return static_cast<int>(
      std::min<std::size_t>(request.threads, request.strategies.size() * request.levels.size() * request.runs));
}

Comparison compare(const Registry& registry, const LoadedScenario& loaded, const CompareRequest& request,
                   const std::string& traces_dir) {
  const Scenario& sc = loaded.scenario;
  const Site& site = *loaded.site;  // every run's: seeds and strategies do not change it
  check_compare(registry, request);
  Comparison c;
  for (const auto& s : request.strategies)
    for (const auto& level : request.levels) {
      c.variants.push_back({s, level});
      c.labels.push_back(c.variants.back().label());
    }
  auto run_variant = [&](const Scenario& s, const Variant& v) {
    RunOptions options;
    options.stop = request.stop;
    if (!request.traces) return run_registered(registry, v.level, s, site, v.strategy, options);
    const fs::path dir = fs::path(traces_dir) / (v.label() + "-s" + std::to_string(s.seed));
    fs::create_directories(dir);
    TraceWriter trace(
        (dir / "trace.jsonl.gz").string(),
        TraceInfo{s.name, v.strategy, v.level, s.seed, default_traced_beliefs(s.robot_count()), 1, s.provenance});
    options.trace = &trace;
    RunResult r = run_registered(registry, v.level, s, site, v.strategy, options);
    trace.close();
    return r;
  };
  c.results = run_paired(sc, c.variants, request.runs, run_variant, request.threads, request.progress);
  c.headlines = compare_headlines(c.labels, c.results);
  c.json = compare_json(sc.name, c.labels, c.results);
  c.bands = coverage_bands(c.results);
  c.coverage_csv = compare_coverage_csv(c.labels, c.bands);
  return c;
}

namespace {

// The chart's series: one per variant, a reconstructed strategy labelled so.
std::vector<render::CoverageSeries> chart_series(const Registry& registry, const Comparison& c) {
  std::vector<render::CoverageSeries> out;
  for (std::size_t v = 0; v < c.variants.size(); ++v) {
    const bool reconstructed = registry.strategy(c.variants[v].strategy)->description.rfind("reconstruction", 0) == 0;
    out.push_back({c.labels[v] + (reconstructed ? " (reconstruction)" : ""), c.bands[v]});
  }
  return out;
}

}  // namespace

Comparison compare_into(const Registry& registry, const ScenarioRequest& scenario, const CompareRequest& request,
                        const std::string& out) {
  check_compare(registry, request);
  const LoadedScenario loaded = load(registry, scenario);
  const Scenario& sc = loaded.scenario;
  scenario.warn_all(unused_sections(registry, sc, request.strategies, request.levels));
  const bool motion = std::find(request.levels.begin(), request.levels.end(), "motion") != request.levels.end();
  if (!scenario.force) check_run_memory(scenario.file, sc, motion ? "motion" : "grid", false, runs_at_once(request));
  const OutputDir claim(out, {"compare.json", "coverage_mean.csv", "coverage.png"}, {"traces"});
  std::optional<StagingDir> traces;
  if (request.traces) traces.emplace(fs::path(out) / ".traces.tmp");
  Comparison c = compare(registry, loaded, request, traces ? traces->path().string() : "");
  const std::string chart = render::coverage_chart_png(
      chart_series(registry, c), sc.name + ": coverage over " + std::to_string(request.runs) + " paired runs");
  write_files_atomically(out,
                         {{"compare.json", c.json}, {"coverage_mean.csv", c.coverage_csv}, {"coverage.png", chart}});
  if (traces) traces->move_to(fs::path(out) / "traces");
  std::set<std::string> written = {"compare.json", "coverage_mean.csv", "coverage.png"};
  if (traces) written.insert("traces");
  claim.remove_stale(written);
  return c;
}

}  // namespace hexswarm::usecases
