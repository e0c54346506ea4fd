// Rules that whole-run tests did not pin down: each test here fails on a plausible one-line bug that
// the rest of the suite let through (bench/mutants.txt lists them; bench/mutate.sh runs the campaign).
#include <gtest/gtest.h>

#include <set>

#include "helpers.hpp"
#include "hexswarm/sim/observer.hpp"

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

// Counts the ticks at which at least `needed` live robots of one type stand waiting on distinct cells of
// a task's site.
class CrewWatch final : public MissionObserver {
 public:
  CrewWatch(std::vector<CellId> site, std::set<RobotId> crew_type, int needed)
      : site_(std::move(site)), of_type_(std::move(crew_type)), needed_(needed) {}
  int full_crew_ticks = 0;
  void after_tick(Tick, const WorldState& w) override {
    std::set<CellId> cells;
    for (RobotId r : of_type_)
      if (w.alive[r] && w.robots[r].activity == Activity::Waiting &&
          std::find(site_.begin(), site_.end(), w.robots[r].cell) != site_.end())
        cells.insert(w.robots[r].cell);
    if (static_cast<int>(cells.size()) >= needed_) ++full_crew_ticks;
  }

 private:
  std::vector<CellId> site_;
  std::set<RobotId> of_type_;
  int needed_;
};

TEST(Tasks, WorkStartsOnlyOnceTheWholeCrewIsOnSite) {
  // Two diggers, one on the task's cell (it finds the task at once), one far east: the task's 15 steps of work may
  // start only when the second digger has arrived, so the full crew stands on the site for at least 15 steps before it
  // is solved.
  const Scenario s = testing::scenario_from(
      "map: {width: 14, height: 3, explore_time: [1, 2]}\n"
      "robots: {count: 2, type: digger, start: [[1, 1], [13, 1]]}\n"
      "tasks: [{cell: [1, 1], needs: {digger: 2}, duration: 15}]\n");
  const HexMap map = build_map(s);
  std::vector<CellId> site = {map.id({1, 1})};
  map.for_each_within(site[0], 1, [&](CellId c) {
    if (c != site[0] && map.passable(c)) site.push_back(c);
  });
  CrewWatch watch(site, {0, 1}, 2);
  RunOptions options;
  options.observers = {&watch};
  const RunResult r = testing::run(s, "gebea", options);
  ASSERT_TRUE(r.completed) << r.status;
  ASSERT_TRUE(r.tasks && r.tasks->tasks.size() == 1U);
  const TaskOutcome& task = r.tasks->tasks[0];
  ASSERT_GE(task.solved_at, 0);
  EXPECT_GE(watch.full_crew_ticks, 15);
  // The far digger needs 11 moves to come at least: work begun with one digger would end before that.
  EXPECT_GE(task.solved_at - task.found_at, 11 + 15) << "found " << task.found_at << ", solved " << task.solved_at;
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
