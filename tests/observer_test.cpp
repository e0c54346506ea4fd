// Observers of the mission loop: what they are told, and that the run's profile adds up.
#include "hexswarm/api/observer.hpp"

#include <gtest/gtest.h>

#include "helpers.hpp"

namespace hexswarm {
namespace {

class Recorder final : public MissionObserver {
 public:
  int starts = 0, ticks = 0, finishes = 0;
  Tick last_tick = -1, finished_at = -1;
  std::vector<std::pair<RobotId, Tick>> failures;
  bool failed_robot_alive_when_told = false;
  int explored_at_end = -1;
  void start(const WorldState&) override { ++starts; }
  void failed(RobotId r, Tick t, const WorldState& w) override {
    failures.emplace_back(r, t);
    failed_robot_alive_when_told = w.alive[r] != 0;
  }
  void after_tick(Tick t, const WorldState&) override {
    EXPECT_EQ(t, last_tick + 1);  // every tick, in order
    last_tick = t;
    ++ticks;
  }
  void finish(Tick t, const WorldState& w, RunResult&) override {
    ++finishes;
    finished_at = t;
    explored_at_end = w.explored_cells;
  }
};

TEST(Observers, AreToldOfEveryTickEveryFailureAndTheEnd) {
  const Scenario s = testing::scenario_from(
      "map: {width: 10, height: 8, explore_time: [1, 5]}\nrobots: {count: 4}\nfailures: [{robot: 2, at: 7}]\n");
  Recorder rec;
  RunOptions options;
  options.observers = {&rec};
  const RunResult r = testing::run(s, "gebea", options);
  ASSERT_TRUE(r.completed) << r.status;
  EXPECT_EQ(rec.starts, 1);
  EXPECT_EQ(rec.finishes, 1);
  EXPECT_EQ(rec.ticks, r.completion_time);  // the grid level: one tick per step
  EXPECT_EQ(rec.finished_at, r.completion_time);
  ASSERT_EQ(rec.failures.size(), 1U);
  EXPECT_EQ(rec.failures[0], (std::pair<RobotId, Tick>{2, 7}));
  EXPECT_TRUE(rec.failed_robot_alive_when_told);
  EXPECT_EQ(rec.explored_at_end, r.cells_total);
  EXPECT_EQ(r.robots_failed, 1);
}

TEST(Observers, TheProfilesPhasesFitInItsTotal) {
  const RunResult r = testing::run(testing::shipped("paper_fig4.yaml"), "gebea");
  const RunProfile& p = r.profile;
  for (double s : {p.failures_s, p.radio_s, p.decide_s, p.act_s, p.observe_s}) EXPECT_GE(s, 0.0);
  EXPECT_GT(p.radio_s + p.decide_s + p.act_s, 0.0);
  EXPECT_LE(p.failures_s + p.radio_s + p.decide_s + p.act_s + p.observe_s, p.total_s);
}

}  // namespace
}  // namespace hexswarm
