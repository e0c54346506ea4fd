// Differential tests of the knowledge models: on small random scenarios (maps with blocked cells,
// teams with failures and tasks, every exploring strategy, ranges, timeouts and hop latencies), a model
// runs in lockstep with an oracle of the same meaning, and every belief a strategy reads is compared with
// the oracle's (make_checked_knowledge), so a difference is caught at the tick and robot it appears.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "helpers.hpp"

namespace hexswarm {
namespace {

// A random small scenario; `latency` picks the radio (0 for zero latency and loss).
std::string random_scenario(std::uint64_t seed, int latency) {
  std::mt19937_64 rng(seed);
  auto pick = [&](int lo, int hi) { return lo + static_cast<int>(rng() % static_cast<unsigned>(hi - lo + 1)); };
  const int width = pick(5, 12), height = pick(4, 10);
  std::ostringstream y;
  y << "seed: " << seed << "\nmax_ticks: 3000\nmap: {width: " << width << ", height: " << height
    << ", explore_time: [1, " << pick(1, 12) << "]";
  // A few blocked cells away from the corner and the west edge, where the robots start.
  const int blocked = pick(0, width * height / 12);
  if (blocked > 0) {
    y << ", blocked: [";
    for (int i = 0; i < blocked; ++i) y << (i ? ", " : "") << "[" << pick(2, width - 1) << ", " << pick(1, height - 1) << "]";
    y << "]";
  }
  y << "}\n";
  const bool tasks = pick(0, 3) == 0;
  const char* starts[] = {"line", "corner", "center"};
  const char* start = starts[pick(0, 2)];
  if (tasks)
    y << "robots:\n  groups: [{type: scout, count: " << pick(1, 5) << "}, {type: digger, count: " << pick(1, 4)
      << "}]\n  start: " << start << "\nrandom_tasks: {count: " << pick(1, 4)
      << ", needs: {digger: 1}, duration: [1, 8], appears: [0, 60]}\n";
  else
    y << "robots: {count: " << pick(2, 12) << ", start: " << start << "}\n";
  const char* strategies[] = {"gebea", "frontier", "parallel_alignment", "cohesive"};
  y << "strategy: " << strategies[pick(0, 3)] << "\ngebea: {consult: " << (pick(0, 1) ? "alarm" : "off") << "}\n";
  y << "comm: {range: " << pick(1, 2) << ", hello_timeout: " << pick(2, 6) << ", hop_latency: " << latency << "}\n";
  if (pick(0, 2) == 0) y << "failures: [{rate: 0.00" << pick(1, 8) << "}]\n";
  return y.str();
}

// Runs `scenarios` random scenarios with `model` checked against `oracle`; returns how many ran (a
// random scenario the reader refuses, such as one whose blocked cells wall a start in, is skipped).
int run_against_oracle(int scenarios, std::uint64_t first_seed, int latency, KnowledgeModel model,
                       KnowledgeModel oracle) {
  int ran = 0;
  for (std::uint64_t seed = first_seed; seed < first_seed + static_cast<std::uint64_t>(scenarios); ++seed) {
    const std::string yaml = random_scenario(seed, latency == 0 ? 0 : 1 + static_cast<int>(seed % 3));
    Scenario s;
    try {
      s = testing::scenario_from(yaml);
    } catch (const ScenarioError&) {
      continue;
    }
    RunOptions checked;
    checked.knowledge = model;
    checked.oracle = oracle;
    RunOptions plain;
    plain.knowledge = oracle;
    try {
      const RunResult r = testing::run(s, s.strategy, checked);
      // The same beliefs make the same decisions, so the runs are the same; but cohesive's answer to
      // "is my lane done" is kept per belief object and layout, which a claim does not change: robots
      // of one network share an object and reuse a "not yet" drawn before a mate's claim of the same
      // tick, robots with beliefs of their own do not, so its runs differ between the two models
      // (docs/design/knowledge-as-causal-history.md, "A decision that reads the object").
      if (s.strategy != "cohesive" || model == KnowledgeModel::RelayedPerTick) {
        const RunResult o = testing::run(s, s.strategy, plain);
        EXPECT_EQ(r.completion_time, o.completion_time) << yaml;
        EXPECT_EQ(r.overlap_cells, o.overlap_cells) << yaml;
        EXPECT_EQ(r.delistings, o.delistings) << yaml;
        EXPECT_EQ(r.strategy_counters, o.strategy_counters) << yaml;
      }
    } catch (const std::logic_error& e) {
      ADD_FAILURE() << e.what() << "\nin the scenario\n" << yaml;
      return ran;
    }
    ++ran;
  }
  return ran;
}

TEST(KnowledgeOracle, NetworkBeliefsAreTheGossipOnesAtEveryReadingWithoutLatencyOrLoss) {
  EXPECT_GT(run_against_oracle(300, 1, 0, KnowledgeModel::Automatic, KnowledgeModel::Gossip), 250);
}

TEST(KnowledgeOracle, RelayingOncePerTickGivesTheSameBeliefsUnderLatency) {
  EXPECT_GT(run_against_oracle(300, 1001, 1, KnowledgeModel::RelayedPerTick, KnowledgeModel::Gossip), 250);
}

TEST(KnowledgeOracle, TheCheckCatchesABeliefThatDiffers) {
  // Under loss two models of different loss draws are not of one meaning: the lockstep check says so.
  Scenario s = testing::shipped("lossy_radio.yaml");
  RunOptions checked;
  checked.knowledge = KnowledgeModel::RelayedPerTick;  // other broadcasts, so other draws of the loss
  checked.oracle = KnowledgeModel::Gossip;
  EXPECT_THROW(testing::run(s, "gebea", checked), std::logic_error);
}

}  // namespace
}  // namespace hexswarm
