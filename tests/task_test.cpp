// Tasks (paper 4.4) under the oracle allocation: discovery by exploring, crews on site, completion,
// unsolvable tasks, replacement after a failure. The roaming allocation is in roaming_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "helpers.hpp"
#include "hexswarm/api/observer.hpp"
#include "hexswarm/behaviors/oracle_allocation.hpp"
#include "hexswarm/io/report.hpp"

namespace hexswarm {
namespace {

using testing::scenario_from;

// Three robots in a row on a 6 x 4 map; one digger task at (4, 1).
const char* kTeam =
    "seed: 3\n"
    "map: {width: 6, height: 4, explore_time: [2, 6]}\n"
    "robots: [{type: digger, count: 2}, {type: scout, count: 1}]\n"
    "strategy: gebea\n"
    "task_allocation: oracle\n";

TEST(Tasks, AreFoundByExploringTheirCellAndSolvedByTheirCrewOnSite) {
  const Scenario s = scenario_from(std::string(kTeam) + "tasks: [{cell: [4, 1], needs: {digger: 2}, duration: 7}]\n");
  const RunResult r = testing::run(s, "gebea");
  ASSERT_TRUE(r.tasks.has_value());
  ASSERT_EQ(r.tasks->tasks.size(), 1U);
  const TaskOutcome& t = r.tasks->tasks[0];
  EXPECT_TRUE(r.completed) << r.status;
  // Nobody can have explored (4, 1) before walking there from the corner and spending its explore time.
  const HexMap map = build_map(s);
  const auto times = explore_times(s, map);
  const CellId cell = map.id({4, 1});
  const auto dist = PathFinder(map).distances_from(start_cells(s, map));
  EXPECT_GE(t.found_at, dist[cell] + times[cell] - 1);
  // The crew must walk there and work its 7 steps together.
  EXPECT_GE(t.solved_at - t.found_at, 7);
  EXPECT_GE(r.completion_time, t.solved_at);
  EXPECT_EQ(r.tasks->allocator, "oracle");
  const auto j = testing::summary(r);
  EXPECT_EQ(j["tasks_total"], 1);
  EXPECT_EQ(j["tasks_solved"], 1);
  EXPECT_EQ(j["task_latency"]["max"].get<double>(), t.solved_at - t.found_at);
}

TEST(Tasks, ATaskNoRobotCanSolveIsReportedAndTheRunStillEnds) {
  // The team's only medic fails at the start: the task can no longer be solved, and the run says so.
  const Scenario s = scenario_from(
      "seed: 3\nmap: {width: 6, height: 4, explore_time: [2, 6]}\n"
      "robots: [{type: digger, count: 2}, {type: scout, count: 1}, {type: medic, count: 1}]\n"
      "failures: [{robot: 3, at: 0}]\ntasks: [{cell: [2, 2], needs: {medic: 1}, duration: 3}]\n");
  const RunResult r = testing::run(s, "gebea");
  EXPECT_FALSE(r.completed);
  EXPECT_EQ(r.status, "unsolvable_tasks");
  EXPECT_EQ(r.cells_explored, r.cells_total);
  ASSERT_TRUE(r.tasks.has_value());
  EXPECT_TRUE(r.tasks->tasks[0].unsolvable);
  EXPECT_EQ(testing::summary(r)["tasks_unsolvable"], 1);
}

TEST(Tasks, ACrewMemberThatFailsIsReplaced) {
  const std::string task = "tasks: [{cell: [4, 1], needs: {digger: 1}, duration: 30}]\n";
  const RunResult calm = testing::run(scenario_from(std::string(kTeam) + task), "gebea");
  const TaskOutcome& before = calm.tasks->tasks[0];
  ASSERT_GE(before.solved_at, 0);
  // Fail every digger but one in turn halfway through the work: whichever was hired, the other takes over.
  for (RobotId digger : {0, 1}) {
    const Tick at = (before.found_at + before.solved_at) / 2;
    const Scenario s = scenario_from(std::string(kTeam) + task + "failures: [{robot: " + std::to_string(digger) +
                                     ", at: " + std::to_string(at) + "}]\n");
    const RunResult r = testing::run(s, "gebea");
    EXPECT_TRUE(r.completed) << "digger " << digger << " failed: " << r.status;
    EXPECT_GE(r.tasks->tasks[0].solved_at, 0);
  }
}

TEST(Tasks, TheOracleHiresTheNearestFreeRobotsOfTheNeededTypes) {
  const HexMap map(8, 1);
  std::vector<Task> tasks = {Task{}};
  tasks[0].cell = 7;
  tasks[0].site = {7, 6};
  tasks[0].needs = {{"digger", 1}, {"medic", 1}};
  tasks[0].found_at = 0;
  const std::vector<CellId> cells = {0, 5, 6, 2};  // robot 2 is nearest, but a scout; robot 1 is hired
  testing::AllocationRig rig(map, cells, {"digger", "digger", "scout", "medic"});
  OracleAllocation oracle;
  std::vector<Assignment> as(4);
  oracle.plan(rig.view(0, tasks), as);
  EXPECT_FALSE(as[0].hired());
  EXPECT_EQ(as[1].task, 0);
  EXPECT_FALSE(as[2].hired());
  EXPECT_EQ(as[3].task, 0);
  EXPECT_NE(as[1].slot, as[3].slot);
  EXPECT_EQ(as[1].period, Period::Approaching);
  // Without a medic the crew cannot be whole, and nobody is hired: no crew waits for a member that
  // is not there while holding robots another task needs.
  testing::AllocationRig no_medic(map, cells, {"digger", "digger", "scout", "scout"});
  std::vector<Assignment> none(4);
  oracle.plan(no_medic.view(0, tasks), none);
  EXPECT_TRUE(std::none_of(none.begin(), none.end(), [](const Assignment& a) { return a.hired(); }));
}

// The whole 6 x 4 map is explored within about 40 steps; a task appears at step 150 on a cell searched
// long before. Exploring the cell did not find it; a robot that comes back to the cell (the allocators'
// patrol, once everything is explored) does.
TEST(Tasks, ATaskThatAppearsInASearchedCellIsFoundByARobotThatComesBack) {
  for (const char* allocation : {"oracle", "roaming"}) {
    const Scenario s =
        scenario_from(std::string(kTeam) + "tasks: [{cell: [4, 1], needs: {digger: 1}, duration: 5, appears: 150}]\n",
                      {{"task_allocation", allocation}});
    const RunResult r = testing::run(s, "gebea");
    ASSERT_TRUE(r.completed) << allocation << ": " << r.status;
    const auto all_explored = std::find_if(r.coverage.begin(), r.coverage.end(),
                                           [](const CoverageSample& c) { return c.explored_fraction == 1.0; });
    ASSERT_NE(all_explored, r.coverage.end());
    EXPECT_LT(all_explored->time, 150 * r.ticks_per_step) << allocation;
    const TaskOutcome& t = r.tasks->tasks[0];
    EXPECT_EQ(t.appears, 150);
    EXPECT_GE(t.found_at, 150) << allocation;
    EXPECT_GE(t.solved_at - t.found_at, 5) << allocation;
    EXPECT_GT(r.tasks->counters.at("patrols"), 0U) << allocation;
    const auto j = testing::summary(r);
    EXPECT_EQ(j["task_detection"]["mean"].get<double>(), t.found_at - 150) << allocation;
    EXPECT_EQ(j["tasks"][0]["appears"], 150);
  }
}

// A task that appears while nobody has searched its cell yet is found by exploring the cell, as any
// task: exploring a cell before the task is there finds nothing, exploring it after does.
TEST(Tasks, ATaskIsFoundByExploringItsCellOnlyOnceItHasAppeared) {
  const std::string task = "tasks: [{cell: [5, 3], needs: {digger: 1}, duration: 2";
  const RunResult early = testing::run(scenario_from(std::string(kTeam) + task + "}]\n"), "gebea");
  const Tick explored_at = early.tasks->tasks[0].found_at;  // when (5, 3) is explored (the map is the same)
  const RunResult late = testing::run(
      scenario_from(std::string(kTeam) + task + ", appears: " + std::to_string(explored_at + 1) + "}]\n"), "gebea");
  ASSERT_TRUE(late.completed) << late.status;
  EXPECT_GT(late.tasks->tasks[0].found_at, explored_at);
}

// Drawn tasks appear at steps drawn from their own stream: asking for appearances moves no task.
TEST(Tasks, RandomTasksAppearWithinTheirRangeAtTheSameCells) {
  const std::string drawn = "random_tasks: {count: 5, needs: {digger: 1}, duration: [2, 4]";
  const Scenario at_once = scenario_from(std::string(kTeam) + drawn + "}\n");
  const Scenario later = scenario_from(std::string(kTeam) + drawn + ", appears: [20, 60]}\n");
  const HexMap map = build_map(at_once);
  const auto a = make_tasks(at_once, map), b = make_tasks(later, map);
  ASSERT_EQ(a.size(), 5U);
  ASSERT_EQ(b.size(), 5U);
  std::set<int> steps;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].cell, b[i].cell);
    EXPECT_EQ(a[i].duration, b[i].duration);
    EXPECT_EQ(a[i].appears, 0);
    EXPECT_GE(b[i].appears, 20);
    EXPECT_LE(b[i].appears, 60);
    steps.insert(b[i].appears);
  }
  EXPECT_GT(steps.size(), 1U);
  const RunResult r = testing::run(later, "gebea");
  ASSERT_TRUE(r.completed) << r.status;
  for (const TaskOutcome& t : r.tasks->tasks) EXPECT_GE(t.found_at, t.appears);
}

TEST(Tasks, EarthquakeSolvesEveryTaskTheSameWayTwice) {
  const Scenario s = testing::shipped("earthquake.yaml");
  const RunResult a = testing::run(s, "gebea"), b = testing::run(s, "gebea");
  EXPECT_TRUE(a.completed) << a.status;
  EXPECT_EQ(testing::summary(a)["tasks_solved"], 12);
  EXPECT_EQ(testing::results_json(a), testing::results_json(b));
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

}  // namespace
}  // namespace hexswarm
