// Grid-level benchmarks: one paper run per strategy, and the 30-run, 3-strategy paired compare that
// `hexswarm compare scenarios/paper_fig4.yaml --runs 30` performs. Larger teams and maps are timed by
// bench/scale.sh, one process per size, so that peak memory is measured too.
#include <benchmark/benchmark.h>

#include <thread>

#include "hexswarm/behaviors/components.hpp"
#include "hexswarm/engine/batch.hpp"
#include "hexswarm/engine/grid_run.hpp"
#include "hexswarm/io/scenario_reader.hpp"

namespace hs = hexswarm;

namespace {

hs::LoadedScenario paper() {
  return hs::load_scenario(std::string(HEXSWARM_SOURCE_DIR) + "/scenarios/paper_fig4.yaml", {},
                           hs::shipped_components());
}

void PaperRun(benchmark::State& state, const std::string& strategy) {
  const hs::LoadedScenario paper_fig4 = paper();
  const hs::Scenario& s = paper_fig4.scenario;
  for (auto _ : state) {
    auto st = hs::make_strategy(hs::shipped_components(), s, strategy);
    benchmark::DoNotOptimize(hs::run_grid(s, *paper_fig4.site, *st).completion_time);
  }
}
BENCHMARK_CAPTURE(PaperRun, gebea, std::string("gebea"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(PaperRun, parallel_alignment, std::string("parallel_alignment"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(PaperRun, frontier, std::string("frontier"))->Unit(benchmark::kMillisecond);

void PaperCompare30(benchmark::State& state) {
  const hs::LoadedScenario paper_fig4 = paper();
  const unsigned threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state) {
    auto runs = hs::run_paired(
        paper_fig4.scenario, {{"gebea"}, {"parallel_alignment"}, {"frontier"}}, 30,
        [&](const hs::Scenario& sc, const hs::Variant& v) {
          return hs::run_grid(sc, *paper_fig4.site, *hs::make_strategy(hs::shipped_components(), sc, v.strategy));
        },
        threads);
    benchmark::DoNotOptimize(runs.front().front().completion_time);
  }
}
BENCHMARK(PaperCompare30)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Gossip under hop_latency 1, relaying a packet per packet that brought news (the model runs use) or
// once per tick (KnowledgeModel::RelayedPerTick, the same beliefs): 300 robots from a corner of
// large.yaml's 100 x 100 cells, the whole run; `messages` is the run's count of broadcasts.
void GossipRelay(benchmark::State& state, hs::KnowledgeModel model) {
  const hs::LoadedScenario large =
      hs::load_scenario(std::string(HEXSWARM_SOURCE_DIR) + "/scenarios/large.yaml",
                        {hs::parse_override("robots.count=300"), hs::parse_override("robots.start=corner"),
                         hs::parse_override("comm.hop_latency=1")},
                        hs::shipped_components());
  hs::RunOptions options;
  options.knowledge = model;
  for (auto _ : state) {
    auto st = hs::make_strategy(hs::shipped_components(), large.scenario, "gebea");
    const hs::RunResult r = hs::run_grid(large.scenario, *large.site, *st, options);
    state.counters["messages"] = static_cast<double>(r.messages);
    state.counters["deliveries"] = static_cast<double>(r.profile.radio.deliveries);
    state.counters["completion"] = static_cast<double>(r.completion_time);
  }
}
BENCHMARK_CAPTURE(GossipRelay, per_packet, hs::KnowledgeModel::Gossip)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(GossipRelay, per_tick, hs::KnowledgeModel::RelayedPerTick)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
