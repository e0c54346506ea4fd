// Robots that fail (paper section 4.3): nobody is told, neighbours notice by missing hellos, what the
// failed robot held is released, and the mission still completes while one robot is alive.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "hexswarm/api/observer.hpp"
#include "hexswarm/behaviors/gebea.hpp"
#include "hexswarm/radio/knowledge.hpp"
#include "hexswarm/io/report.hpp"

namespace hexswarm {
namespace {

void expect_failure_noticed_after_timeout(KnowledgeModel model) {
  HexMap m(10, 3);
  CommConfig comm;
  comm.hello_timeout = 5;
  auto k = make_knowledge(comm, m.cell_count(), 2, 1, model);
  Topology topo(m);
  const CellId claim = m.id({6, 1});
  std::vector<TableEntry> selves{{m.id({0, 0}), kNoCell, 0, 0, Activity::Idle, Period::Exploring, true},
                                 {m.id({1, 0}), claim, 0, 0, Activity::Moving, Period::Exploring, true}};
  for (Tick t = 0; t <= 20; ++t) {
    const bool failed = t >= 10;  // robot 1 fails at tick 10: last heard at tick 9
    if (t == 10) k->on_failed(1);
    topo.rebuild({m.id({0, 0}), failed ? kNoCell : m.id({1, 0})}, 1);
    for (auto& s : selves) s.heard = t;
    k->exchange(t, topo, selves);
    const bool listed = k->view(0).entry(1).listed;
    EXPECT_EQ(listed, t < 14) << "tick " << t;  // 9 + hello_timeout
    EXPECT_EQ(k->view(0).claimed_by_other(claim, 0), t < 14) << "tick " << t;
  }
  EXPECT_EQ(k->false_delistings(), 0U);
}

TEST(Failures, NoticedOnlyAfterTheTimeoutSharedModel) {
  expect_failure_noticed_after_timeout(KnowledgeModel::Automatic);
}
TEST(Failures, NoticedOnlyAfterTheTimeoutGossipModel) { expect_failure_noticed_after_timeout(KnowledgeModel::Gossip); }

TEST(Failures, ReconnectionGoesToTheLastHeardRobotsCell) {
  // gebea.stall: regroup is the paper's reconnection rule: a robot that hears nobody any more (its
  // router failed and was de-listed) walks to the cell where it last heard a robot.
  const Scenario s =
      testing::scenario_from("map: {width: 12, height: 8}\nrobots: {count: 3}\ngebea: {stall: regroup}\n");
  const HexMap map = build_map(s);
  Gebea g(s.options("gebea"));
  g.reset({map, {0, 1, 2}});
  Belief b(map.cell_count(), 3);
  const CellId here = map.id({2, 2}), failed_at = map.id({6, 5}), older = map.id({10, 1});
  b.learn(0, {here, kNoCell, 20, 0, Activity::Idle, Period::Exploring, true});
  b.learn(1,
          {failed_at, kNoCell, 14, 0, Activity::Exploring, Period::Exploring, false});  // de-listed: heard last at 14
  b.learn(2, {older, kNoCell, 3, 0, Activity::Idle, Period::Exploring, false});
  b.mark_explored(here);
  testing::FakeSensors sensors;
  const Command c = g.decide({0, here, false, b, sensors});
  ASSERT_EQ(c.kind, Command::Kind::Move);
  EXPECT_EQ(c.target, failed_at);
  EXPECT_EQ(g.counters().at("regroups"), 1);
}

TEST(Strays, AsteriskRaysGoOutAndBackAlongTheSixDirections) {
  const Scenario s =
      testing::scenario_from("map: {width: 15, height: 15}\nrobots: {count: 2}\ngebea: {asterisk_radius: 2}\n");
  const HexMap map = build_map(s);
  const CellId origin = map.id({7, 7});
  Gebea g(s.options("gebea"));
  g.reset({map, {origin, 0}});
  Belief b(map.cell_count(), 2);  // robot 0 has heard nobody: not even robot 1
  b.learn(0, {origin, kNoCell, 0, 0, Activity::Idle, Period::Exploring, true});
  testing::FakeSensors sensors;
  CellId at = origin;
  for (int ray = 0; ray < 6; ++ray) {
    const Command out = g.decide({0, at, false, b, sensors});
    ASSERT_EQ(out.kind, Command::Kind::Move);
    const Axial a = map.axial(origin);
    EXPECT_EQ(map.axial(out.target), (Axial{a.q + 2 * kDirections[ray].q, a.r + 2 * kDirections[ray].r})) << ray;
    at = out.target;
    const Command back = g.decide({0, at, false, b, sensors});
    EXPECT_EQ(back.target, origin) << ray;
    at = origin;
  }
  // The next round reaches twice as far.
  EXPECT_EQ(map.distance(origin, g.decide({0, at, false, b, sensors}).target), 4);
  // Once it hears a robot, the search is over for good.
  b.learn(1, {map.id({0, 0}), kNoCell, 1, 0, Activity::Idle, Period::Exploring, true});
  b.mark_explored(origin);
  EXPECT_NE(map.distance(origin, g.decide({0, origin, false, b, sensors}).target), 4);
}

// The first tick at which a robot is in the largest network: a stray's join time by its definition.
class JoinWatch final : public MissionObserver {
 public:
  explicit JoinWatch(RobotId robot) : robot_(robot) {}
  Tick joined = -1;
  void after_tick(Tick t, const WorldState& w) override {
    if (joined < 0 && w.topology.component(robot_) == w.topology.largest_component()) joined = t;
  }

 private:
  RobotId robot_;
};

TEST(Strays, AStrayFindsTheGroup) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Scenario s = testing::shipped("strays.yaml");
    s.seed = seed;
    JoinWatch watch(9);  // strays.yaml: robot 9 is deployed far to the east
    RunOptions options;
    options.observers = {&watch};
    const RunResult r = testing::run(s, "gebea", options);
    EXPECT_TRUE(r.completed) << seed;
    EXPECT_EQ(r.strays, 1) << seed;
    EXPECT_EQ(r.strays_joined, 1) << seed;
    ASSERT_EQ(r.stray_join_times.size(), 1U) << seed;
    EXPECT_GT(watch.joined, 0) << seed;
    EXPECT_EQ(r.stray_join_times[0], watch.joined) << seed;  // grid steps: one tick each
    EXPECT_GT(r.strategy_counters.at("asterisk_moves"), 0) << seed;
  }
  // Without strays nothing is counted.
  EXPECT_EQ(testing::run(testing::shipped("paper_fig4.yaml"), "gebea").strays, 0);
}

TEST(Failures, ScheduledFailureWhileExploringIsExploredAgain) {
  // Robot 0 explores its start cell for 10 ticks and fails after 3: that cell must be explored again.
  for (const char* strategy : {"gebea", "parallel_alignment", "frontier"}) {
    const Scenario s = testing::scenario_from(
        "map: {width: 8, height: 6, explore_time: [10, 10]}\nrobots: {count: 3, start: line}\n"
        "failures: [{robot: 0, at: 3}]\n");
    const RunResult r = testing::run(s, strategy);
    EXPECT_TRUE(r.completed) << strategy;
    EXPECT_EQ(r.cells_explored, 48) << strategy;
    EXPECT_EQ(r.robots_failed, 1) << strategy;
    EXPECT_EQ(r.explorations_interrupted, 1) << strategy;
  }
}

TEST(Failures, NoCellLeftUnexploredWhileARobotLives) {
  for (const char* rate : {"0.0005", "0.002", "0.01"}) {
    for (const char* strategy : {"gebea", "parallel_alignment"}) {
      for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        Scenario s = testing::shipped("paper_fig4.yaml", {{"failures", std::string("[{rate: ") + rate + "}]"}});
        s.seed = seed;
        const RunResult r = testing::run(s, strategy);
        if (r.robots_failed < s.robot_count()) {
          EXPECT_TRUE(r.completed) << rate << " " << strategy << " " << seed << " " << r.status;
          EXPECT_EQ(r.cells_explored, r.cells_total);
        } else {
          EXPECT_EQ(r.status, "all_failed");
          EXPECT_FALSE(r.completed);
        }
      }
    }
  }
}

TEST(Failures, ReconnectionIsTimedFromTheFailure) {
  // Robot 1 is the only router between robots 0 and 2; it fails at tick 2, cutting them apart until
  // they meet again.
  const Scenario s = testing::scenario_from(
      "map: {width: 6, height: 6, explore_time: [1, 3]}\nrobots: {count: 3, start: [[0, 0], [0, 1], [0, 2]]}\n"
      "failures: [{robot: 1, at: 2}]\ngebea: {consult: off, stall: regroup}\n");
  const RunResult r = testing::run(s, "gebea");
  EXPECT_EQ(r.robots_failed, 1);
  ASSERT_EQ(r.reconnect_times.size() + static_cast<std::size_t>(r.never_reconnected), 1U);
  if (!r.reconnect_times.empty()) {
    EXPECT_GT(r.reconnect_times.front(), 0);
  }
}

TEST(Failures, EveryRobotLostEndsTheRunClearly) {
  const Scenario s = testing::shipped("paper_fig4.yaml", {{"failures", "[{rate: 0.2}]"}});
  const RunResult r = testing::run(s, "gebea");
  EXPECT_EQ(r.status, "all_failed");
  EXPECT_EQ(r.robots_failed, 10);
  EXPECT_LT(r.cells_explored, r.cells_total);
}

TEST(Failures, DeterministicWithFailuresAndLoss) {
  const Scenario s = testing::shipped("lossy_radio.yaml", {{"failures", "[{rate: 0.001}, ]"}});
  const RunResult first = testing::run(s, "gebea");
  ASSERT_GT(first.robots_failed, 0) << "no robot failed: the test would not tell";
  ASSERT_GT(first.false_delistings, 0U) << "no hello was lost: the test would not tell";
  EXPECT_EQ(testing::results_json(first), testing::results_json(testing::run(s, "gebea")));
}

TEST(Failures, FalseDelistingsComeFromLossNotFromDistance) {
  // With a perfect radio a robot is de-listed only when no route to it exists; with lossy hops live
  // robots in the same network get de-listed too.
  Scenario perfect = testing::shipped("paper_fig4.yaml");
  EXPECT_GT(testing::run(perfect, "gebea").delistings, 0U);
  EXPECT_EQ(testing::run(perfect, "gebea").false_delistings, 0U);
  Scenario lossy = testing::shipped("paper_fig4.yaml", {{"comm.loss", "0.3"}});
  EXPECT_GT(testing::run(lossy, "gebea").false_delistings, 0U);
}

}  // namespace
}  // namespace hexswarm
