// The grid level's measures: the lower bound, the paired explore-time map, the overlap count.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "hexswarm/api/observer.hpp"

namespace hexswarm {
namespace {

TEST(LowerBound, TheCriticalPathBoundsATeamThatCouldShareTheWork) {
  // A corridor of 10 cells, ten robots on cell 0; the far cell takes 10 steps to explore, the others 1.
  const HexMap map(10, 1);
  std::vector<int> times(10, 1);
  times[9] = 10;
  const std::vector<CellId> starts(10, 0);
  // Shared work: (9 + 10 explore + 9 cells to enter) / 10 robots = 3; the far cell: 9 moves + 10 = 19.
  EXPECT_EQ(lower_bound(map, times, starts), 19);
  // One robot: the shared work, 28, bounds it instead.
  EXPECT_EQ(lower_bound(map, times, {0}), 28);
}

TEST(ExploreTimes, EveryStrategySeesTheSameMapForASeed) {
  // Paired comparisons rest on this: the explore times depend on the seed and the cell only.
  Scenario a = testing::shipped("paper_fig4.yaml");
  for (const std::string& strategy : testing::components().strategy_names()) {
    Scenario b = a;
    b.strategy = strategy;
    EXPECT_EQ(explore_times(a, build_map(a)), explore_times(b, build_map(b))) << strategy;
    EXPECT_EQ(testing::run(b, strategy).lower_bound, testing::run(a, "gebea").lower_bound) << strategy;
  }
  Scenario other = a;
  other.seed = a.seed + 1;
  EXPECT_NE(explore_times(a, build_map(a)), explore_times(other, build_map(other)));
}

// Counts, at the end of a run, the cells explored more than once and the explorations beyond the first.
class OverlapWatch final : public MissionObserver {
 public:
  int cells = 0, extra = 0;
  void finish(Tick, const WorldState& w, RunResult&) override {
    for (int n : w.times_explored) {
      cells += n > 1;
      extra += n > 1 ? n - 1 : 0;
    }
  }
};

TEST(Overlap, CountsCellsExploredMoreThanOnceNotTheExplorations) {
  // A hundred robots from a corner with network sharing fragment, and cells get explored three times.
  const Scenario s = testing::shipped("large.yaml", {{"robots.start", "corner"}});
  OverlapWatch watch;
  RunOptions options;
  options.observers = {&watch};
  const RunResult r = testing::run(s, "gebea", options);
  ASSERT_GT(watch.extra, watch.cells) << "no cell was explored three times: the test would not tell";
  EXPECT_EQ(r.overlap_cells, watch.cells);
}

}  // namespace
}  // namespace hexswarm
