// Whole runs of every shipped scenario: every cell explored with every consult setting and strategy,
// nobody below the lower bound, and the invariants the executor enforces (one explorer per cell, paths
// of adjacent passable cells) never broken: a broken one throws and fails the test.
#include <gtest/gtest.h>

#include <filesystem>

#include "helpers.hpp"

namespace hexswarm {
namespace {

using testing::scenario_from;

std::vector<std::string> shipped_scenarios() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(HEXSWARM_SOURCE_DIR) + "/scenarios"))
    if (e.path().extension() == ".yaml") out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(EndToEnd, EveryShippedScenarioCompletesWithEveryConsult) {
  const auto files = shipped_scenarios();
  ASSERT_GE(files.size(), 4U);
  for (const auto& file : files) {
    for (const char* consult : {"off", "alarm", "alarm_at_target"}) {
      for (const auto& strategy : testing::components().strategy_names()) {
        const Scenario s = testing::shipped(file, {{"gebea.consult", consult}});
        const RunResult r = testing::run(s, strategy);
        EXPECT_TRUE(r.completed) << file << " " << strategy << " " << consult << ": " << r.status;
        EXPECT_EQ(r.cells_explored, r.cells_total) << file << " " << strategy;
        EXPECT_GE(r.completion_time, r.lower_bound) << file << " " << strategy;
        EXPECT_EQ(r.coverage.back().explored_fraction, 1.0);
      }
    }
  }
}

TEST(EndToEnd, NoCellLostAcrossSeedsAndRadios) {
  // A property over seeds, loss and latency: the mission always ends with every passable cell explored,
  // with one coverage sample per tick that reaches 1 exactly at the end.
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    for (const char* loss : {"0", "0.3"}) {
      for (const char* latency : {"0", "2"}) {
        Scenario s = testing::shipped("corner.yaml", {{"comm.loss", loss}, {"comm.hop_latency", latency}});
        s.seed = seed;
        const RunResult r = testing::run(s, "gebea");
        ASSERT_TRUE(r.completed) << seed << " " << loss << " " << latency;
        EXPECT_EQ(r.cells_explored, r.cells_total);
        ASSERT_EQ(r.coverage.size(), static_cast<std::size_t>(r.completion_time) + 1);
        EXPECT_EQ(r.coverage.back().explored_fraction, 1.0);
        EXPECT_LT(r.coverage[r.coverage.size() - 2].explored_fraction, 1.0);
      }
    }
  }
}

TEST(EndToEnd, FrontierAndGlobalSharingNeverOverlap) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Scenario s = testing::shipped("blocked.yaml", {{"comm.share", "global"}});
    s.seed = seed;
    EXPECT_EQ(testing::run(s, "frontier").overlap_cells, 0);
    EXPECT_EQ(testing::run(s, "gebea").overlap_cells, 0);
  }
}

TEST(EndToEnd, ARobotBoxedInAtItsStartWaitsWhileTheOthersFinish) {
  // Cell (0, 0) is enclosed by blocked cells and robot 0 starts on it (the stall hunt's map 2064): it
  // can go nowhere. Parallel alignment and cohesive once sent it along a path that does not exist,
  // which the executor refuses ("a move whose path does not end at its target").
  const Scenario s = scenario_from(R"(
name: boxed-in
seed: 2064
map: {width: 10, height: 6, explore_time: [1, 30], blocked: [[0, 1], [0, 3], [1, 0], [3, 2], [4, 4], [5, 2], [5, 3], [5, 4], [7, 0], [8, 1]]}
robots: {count: 17, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
)");
  for (const char* strategy : {"gebea", "frontier", "parallel_alignment", "cohesive"}) {
    const RunResult r = testing::run(s, strategy);
    EXPECT_TRUE(r.completed) << strategy << ": " << r.status;
    EXPECT_EQ(r.cells_explored, r.cells_total) << strategy;
  }
}

// FNV-1a over bytes.
std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

TEST(EndToEnd, TheShippedPaperRunHasOneFixedHash) {
  // As Box2D's determinism test asserts one hash: the paper scenario's results (summary.json without its
  // wall-time profile, and coverage.csv) for gebea on seed 1. A change that alters any result, anywhere,
  // changes this number; if the change is meant, say so in its commit and put the new value here.
  const RunResult r = testing::run(testing::shipped("paper_fig4.yaml"), "gebea");
  const std::uint64_t hash = fnv1a(testing::results_json(r) + coverage_csv(r));
  EXPECT_EQ(hash, 0x9e154ebd81140958ULL) << std::hex << "0x" << hash;
}

}  // namespace
}  // namespace hexswarm
