// Buried civilians whose health runs out (rcrs-server's misc simulator on the hex map): the damage
// rule against hand-computed cases, rescue and death as tasks that close, the score, and the section
// off leaving a run as it was.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>

#include "helpers.hpp"

namespace hexswarm {
namespace {

using testing::scenario_from;

const std::string kTeam =
    "seed: 3\n"
    "map: {width: 6, height: 4, explore_time: [2, 6]}\n"
    "robots: [{type: digger, count: 2}, {type: scout, count: 1}]\n"
    "strategy: gebea\n"
    "task_allocation: roaming\n";

// Critically injured civilians (`where`: "count: N" or "cells: [...]") with `hp` hit points, each needing a
// digger for `buriedness` steps, their damage from 100 growing by k d^2 + l a step, without noise.
std::string critical(const std::string& where, int hp, int buriedness, double k, double l) {
  return "civilians: {enabled: true, " + where + ", needs: {digger: 1}, hp: " + std::to_string(hp) +
         ", buriedness: [" + std::to_string(buriedness) + ", " + std::to_string(buriedness) +
         "], slight: 0, serious: 0, critical: 1, critical_damage: 100, damage_k: " + std::to_string(k) +
         ", damage_l: " + std::to_string(l) + ", noise_mean: 0, noise_sd: 0}\n";
}

// One civilian buried too deep to be dug out in time: from 100, its damage growing by 10 a step, it
// takes 110, 120, ... off 1,000 hit points, 980 after step 7 and 1,160 after step 8, so it dies at the
// end of grid step 8.
const std::string kDoomed = critical("count: 1", 1000, 100000, 0, 10);

TEST(Civilians, ACivilianDiesAtTheStepItsHitPointsRunOut) {
  for (const bool motion : {false, true}) {
    const Scenario s = scenario_from(kTeam + kDoomed);
    const RunResult r = motion ? testing::run_motion(s, "gebea") : testing::run(s, "gebea");
    ASSERT_TRUE(r.civilians.has_value());
    ASSERT_EQ(r.tasks->tasks.size(), 1U);
    EXPECT_EQ(r.tasks->tasks[0].expired_at, 8) << (motion ? "motion level" : "grid level");
    EXPECT_LT(r.tasks->tasks[0].solved_at, 0);
    EXPECT_EQ(r.civilians->dead, 1);
    EXPECT_EQ(r.civilians->saved, 0);
    EXPECT_EQ(r.civilians->score, 0.0);
    // The rescue is over with its civilian: the run ends once the map is explored.
    EXPECT_TRUE(r.completed) << r.status;
  }
}

TEST(Civilians, TheDamageGrowsQuadraticallyAsRcrsServersDoes) {
  // With damage_k the growth is d + k d^2: from 100 with k = 0.001, the damages are 110, 122.1, 137.0,
  // 155.8 (rounded 110, 122, 137, 156: 525 after four steps, 366 after three): 500 hit points last 4 steps.
  const Scenario s = scenario_from(kTeam + critical("count: 1", 500, 100000, 0.001, 0));
  const RunResult r = testing::run(s, "gebea");
  EXPECT_EQ(r.tasks->tasks[0].expired_at, 4);
}

TEST(Civilians, RescuedCiviliansKeepTheirHitPointsAndTheScoreIsRcrsServersFormula) {
  // Two civilians losing 100 hit points a step from 10,000, two steps of digging each: the diggers save
  // what they reach in time; a saved civilian keeps what it had when its rescue ended.
  const Scenario s = scenario_from(kTeam + critical("count: 2", 10000, 2, 0, 0));
  const RunResult r = testing::run(s, "gebea");
  ASSERT_TRUE(r.completed) << r.status;
  ASSERT_EQ(r.civilians->total, 2);
  double hp = 0;
  int alive = 0;
  for (const TaskOutcome& t : r.tasks->tasks) {
    ASSERT_NE(t.solved_at >= 0, t.expired_at >= 0) << "each rescue ends once, saved or dead";
    if (t.expired_at >= 0) {
      EXPECT_EQ(t.expired_at, 100);
      continue;
    }
    ++alive;
    hp += 10000 - 100 * (t.solved_at - 1);  // the step its rescue ended takes nothing
    EXPECT_GE(t.solved_at - t.found_at, 2);
  }
  EXPECT_GE(alive, 1);
  EXPECT_EQ(r.civilians->saved, alive);
  EXPECT_DOUBLE_EQ(r.civilians->hp_sum, hp);
  EXPECT_NEAR(r.civilians->score, alive * std::exp(-5.0 * (1.0 - hp / 20000.0)), 1e-12);
  const auto j = testing::summary(r);
  EXPECT_EQ(j["civilians"]["saved"], alive);
  EXPECT_NEAR(j["score"].get<double>(), r.civilians->score, 1e-12);
  // coverage.csv counts them over time: none dead before step 100, the dead from it on, the saved from
  // the step each rescue ended.
  std::istringstream csv(coverage_csv(r));
  std::string line;
  std::getline(csv, line);
  EXPECT_NE(line.find(",civilians_saved,civilians_dead"), std::string::npos);
  while (std::getline(csv, line)) {
    const Tick step = std::stoi(line);
    int saved_by = 0, dead_by = 0;
    for (const TaskOutcome& t : r.tasks->tasks) {
      saved_by += t.solved_at >= 0 && t.solved_at <= step;
      dead_by += t.expired_at >= 0 && t.expired_at <= step;
    }
    ASSERT_TRUE(line.ends_with("," + std::to_string(saved_by) + "," + std::to_string(dead_by))) << line;
    if (step < 100) {
      ASSERT_EQ(dead_by, 0);
    }
  }
}

TEST(Civilians, EveryRescueEndsSavedOrDeadUnderTheRoamingAllocation) {
  // Ten civilians with rcrs-server's default injuries on the earthquake map, beside its tasks.
  const Scenario s = testing::shipped(
      "earthquake.yaml", {{"civilians.enabled", "true"}, {"civilians.count", "10"}, {"civilians.needs", "{medic: 1}"}});
  const RunResult r = testing::run(s, "gebea");
  ASSERT_TRUE(r.completed) << r.status;
  ASSERT_EQ(r.civilians->total, 10);
  EXPECT_EQ(r.civilians->saved + r.civilians->dead, 10);
  int closed = 0;
  for (const TaskOutcome& t : r.tasks->tasks) closed += t.expired_at >= 0;
  EXPECT_EQ(closed, r.civilians->dead);
  // The listed tasks are solved as before: the civilians' rescues are tasks beside them.
  EXPECT_EQ(r.tasks->tasks.size(), 22U);
}

TEST(Civilians, ListedCellsComeFirstAndTheDrawnOnesAvoidThem) {
  const Scenario s = scenario_from(kTeam + "civilians: {enabled: true, cells: [[5, 3], [0, 3]], count: 20}\n");
  const RunResult r = testing::run(s, "gebea");
  ASSERT_EQ(r.civilians->total, 22);
  ASSERT_EQ(r.tasks->tasks.size(), 22U);
  EXPECT_EQ(r.tasks->tasks[0].cell, (Offset{5, 3}));
  EXPECT_EQ(r.tasks->tasks[1].cell, (Offset{0, 3}));
  std::set<std::pair<int, int>> cells;
  for (const TaskOutcome& t : r.tasks->tasks) cells.insert({t.cell.col, t.cell.row});
  EXPECT_EQ(cells.size(), 22U) << "one civilian a cell";
}

TEST(Civilians, DrawnTasksLeaveTheCiviliansCellsAlone) {
  // Twenty drawn tasks on the 24 cells, two civilians listed: every task on a cell of its own.
  const Scenario s = scenario_from(kTeam +
                                   "random_tasks: {count: 20, needs: {digger: 1}}\n"
                                   "civilians: {enabled: true, cells: [[5, 3], [0, 3]], needs: {digger: 1}}\n");
  const RunResult r = testing::run(s, "gebea");
  ASSERT_EQ(r.tasks->tasks.size(), 22U);
  std::set<std::pair<int, int>> cells;
  for (const TaskOutcome& t : r.tasks->tasks) cells.insert({t.cell.col, t.cell.row});
  EXPECT_EQ(cells.size(), 22U);
}

TEST(Civilians, RankedByUrgencyTheOracleDigsOutTheDyingFirst) {
  // A line of five cells; two scouts find a listed task at (3, 0) and a civilian at (4, 0) at the same tick;
  // the one digger, three cells away, can serve one at a time. Found at once, the listed task comes
  // first by its index; by urgency the civilian, whose finder judged it 100 steps from death.
  const std::string line =
      "seed: 1\nmap: {width: 5, height: 1, explore_time: [1, 1]}\n"
      "robots: [{type: digger, count: 1, start: [[0, 0]]}, {type: scout, count: 2, start: [[3, 0], [4, 0]]}]\n"
      "task_allocation: oracle\ntasks: [{cell: [3, 0], needs: {digger: 1}, duration: 5}]\n" +
      critical("cells: [[4, 0]]", 10000, 3, 0, 0);
  for (const char* rank : {"found", "urgency"}) {
    const RunResult r = testing::run(scenario_from(line + "oracle: {rank: " + rank + "}\n"), "gebea");
    ASSERT_TRUE(r.completed) << rank << ": " << r.status;
    const TaskOutcome &listed = r.tasks->tasks[0], &civilian = r.tasks->tasks[1];
    ASSERT_EQ(listed.found_at, civilian.found_at) << rank;
    if (std::string(rank) == "found")
      EXPECT_LT(listed.solved_at, civilian.solved_at);
    else
      EXPECT_LT(civilian.solved_at, listed.solved_at);
  }
}

TEST(Civilians, ASectionThatIsOffLeavesTheRunAsItWas) {
  auto results_only = [](const RunResult& r) {
    auto j = testing::summary(r);
    j.erase("provenance");
    j.erase("profile");
    return j.dump();
  };
  const std::string base = kTeam + "tasks: [{cell: [4, 1], needs: {digger: 2}, duration: 7}]\n";
  const RunResult plain = testing::run(scenario_from(base), "gebea");
  const RunResult off = testing::run(scenario_from(base + "civilians: {enabled: false, count: 3}\n"), "gebea");
  EXPECT_FALSE(off.civilians.has_value());
  EXPECT_EQ(results_only(plain), results_only(off));
}

TEST(Civilians, BadSectionsAreRefusedWithTheirKey) {
  auto error = [](const std::string& section) {
    try {
      scenario_from(kTeam + section);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(error("civilians: {enabled: true, count: 1, slight: 0.5, serious: 0.5, critical: 0.1}\n")
                .find("civilians: the chances slight, serious and critical sum to more than 1"),
            std::string::npos);
  EXPECT_NE(error("civilians: {enabled: true, count: 1, needs: {medic: 1}}\n").find("civilians.needs"),
            std::string::npos);
  EXPECT_NE(error("civilians: {enabled: true, count: 1000}\n").find("civilians.count"), std::string::npos);
  EXPECT_NE(error("civilians: {enabled: true, hp: 20000}\n").find("civilians.hp"), std::string::npos);
  EXPECT_NE(error("civilians: {enabled: true, cells: [[1, 1], [1, 1]]}\n").find("civilians.cells: the cell already holds"),
            std::string::npos);
  EXPECT_NE(error("civilians: {enabled: true, cells: [[9, 1]]}\n").find("civilians.cells"), std::string::npos);
}

}  // namespace
}  // namespace hexswarm
