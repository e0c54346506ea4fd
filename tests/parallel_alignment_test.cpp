#include "hexswarm/behaviors/parallel_alignment.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "helpers.hpp"

namespace hexswarm {
namespace {

TEST(ParallelAlignment, SweepsBoustrophedonLanes) {
  const Scenario s = testing::scenario_from("map: {width: 4, height: 5}\nrobots: {count: 2, start: line}\n");
  const HexMap map = build_map(s);
  ParallelAlignment pa;
  pa.reset({map, start_cells(s, map)});
  EXPECT_EQ(pa.steps(), 3 * 4);  // lanes of 2 rows: rows 0-1, 2-3, 4
  EXPECT_EQ(pa.slot(0, 0), map.id({0, 0}));
  EXPECT_EQ(pa.slot(1, 3), map.id({3, 1}));
  EXPECT_EQ(pa.slot(0, 4), map.id({3, 2}));  // second lane runs west
  EXPECT_EQ(pa.slot(1, 7), map.id({0, 3}));
  EXPECT_EQ(pa.slot(0, 8), map.id({0, 4}));
  EXPECT_EQ(pa.slot(1, 8), kNoCell);  // the last lane is one row: the spare robot idles
  EXPECT_EQ(pa.slot(2, 0), kNoCell);
}

// With knowledge crossing the line at once, the lockstep is exact: every column waits for its slowest
// cell, then one tick to move; a lane change costs n ticks.
Tick exact_lockstep(const Scenario& s) {
  const HexMap map = build_map(s);
  const auto times = explore_times(s, map);
  const int n = s.robot_count();
  Tick total = 0;
  const int lanes = (s.height + n - 1) / n;
  for (int lane = 0; lane < lanes; ++lane) {
    for (int col = 0; col < s.width; ++col) {
      int slowest = 0;
      for (int row = lane * n; row < std::min(s.height, (lane + 1) * n); ++row)
        slowest = std::max(slowest, times[map.id({col, row})]);
      total += slowest;
    }
    total += s.width - 1 + (lane + 1 < lanes ? n : 0);
  }
  return total;
}

TEST(ParallelAlignment, LockstepIsExactOnThePaperScenario) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Scenario s = testing::shipped("paper_fig4.yaml");
    s.seed = seed;
    const RunResult r = testing::run(s, "parallel_alignment");
    ASSERT_TRUE(r.completed);
    EXPECT_EQ(r.completion_time, exact_lockstep(s)) << "seed " << seed;
    EXPECT_EQ(r.overlap_cells, 0);
    EXPECT_DOUBLE_EQ(r.connected_fraction, 1.0);  // the line never breaks
  }
}

TEST(ParallelAlignment, MeanIsWithinTenPercentOfTheLockstepExpectation) {
  const Scenario base = testing::shipped("paper_fig4.yaml");
  double sum = 0;
  const int runs = 30;
  for (int i = 0; i < runs; ++i) {
    Scenario s = base;
    s.seed = base.seed + static_cast<std::uint64_t>(i);
    sum += testing::run(s, "parallel_alignment").completion_time;
  }
  const double expected = expected_lockstep_time(20, 20, 10, 1, 30);
  EXPECT_NEAR(sum / runs, expected, 0.1 * expected);
  EXPECT_NEAR(expected_max_uniform(1, 1, 30), 15.5, 1e-9);
  EXPECT_NEAR(expected_max_uniform(2, 1, 2), 1.75, 1e-9);
}

TEST(ParallelAlignment, WalksRoundBlockedCells) {
  const Scenario s = testing::scenario_from(
      "map: {width: 6, height: 4, explore_time: [1, 4], blocked: [[2, 1], [3, 2]]}\nrobots: {count: 2, start: line}\n");
  const RunResult r = testing::run(s, "parallel_alignment");
  EXPECT_TRUE(r.completed);
  EXPECT_EQ(r.cells_explored, 22);
}

}  // namespace
}  // namespace hexswarm
