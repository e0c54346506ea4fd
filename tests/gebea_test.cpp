#include "hexswarm/behaviors/gebea.hpp"

#include <gtest/gtest.h>

#include "helpers.hpp"
#include "hexswarm/core/rng.hpp"

namespace hexswarm {
namespace {

using testing::FakeSensors;

TableEntry at(CellId c, Tick t = 0) { return TableEntry{c, kNoCell, t, 0, Activity::Idle, Period::Exploring, true}; }

struct Fixture {
  Scenario scenario = testing::scenario_from("map: {width: 9, height: 9}\nrobots: {count: 2}\n");
  HexMap map = build_map(scenario);
  Gebea gebea;
  Belief belief{map.cell_count(), 2};
  Fixture() { gebea.reset({map, {0, 1}}); }
};

TEST(Gebea, ExpansionNeedsAnotherRobotInRange) {
  Fixture f;
  const CellId self = f.map.id({2, 4});
  const CellId other = f.map.id({6, 4});
  f.belief.learn(0, at(self));
  f.belief.learn(1, at(other));
  // Next to the robot itself only: not its expansion.
  EXPECT_FALSE(f.gebea.is_expansion(f.belief, 0, f.map.id({1, 4})));
  EXPECT_FALSE(f.gebea.is_expansion(f.belief, 0, f.map.id({3, 4})));
  // Next to the other robot: an expansion, however far from the robot itself.
  EXPECT_TRUE(f.gebea.is_expansion(f.belief, 0, f.map.id({5, 4})));
  EXPECT_TRUE(f.gebea.is_expansion(f.belief, 0, f.map.id({7, 4})));
  // The same cell is robot 1's expansion only if robot 0 is near it.
  EXPECT_TRUE(f.gebea.is_expansion(f.belief, 1, f.map.id({3, 4})));
  EXPECT_FALSE(f.gebea.is_expansion(f.belief, 1, f.map.id({7, 4})));
  // Occupied, explored or claimed cells are no expansion.
  EXPECT_FALSE(f.gebea.is_expansion(f.belief, 0, other));
  f.belief.mark_explored(f.map.id({5, 4}));
  EXPECT_FALSE(f.gebea.is_expansion(f.belief, 0, f.map.id({5, 4})));
  TableEntry claiming = at(other, 1);
  claiming.target = f.map.id({7, 4});
  f.belief.learn(1, claiming);
  EXPECT_FALSE(f.gebea.is_expansion(f.belief, 0, f.map.id({7, 4})));
}

TEST(Gebea, TakesTheNearestExpansion) {
  Fixture f;
  const CellId self = f.map.id({2, 4});
  f.belief.learn(0, at(self));
  f.belief.learn(1, at(f.map.id({6, 4})));
  f.belief.mark_explored(self);
  FakeSensors sensors;
  const Command c = f.gebea.decide({0, self, false, f.belief, sensors});
  ASSERT_EQ(c.kind, Command::Kind::Move);
  EXPECT_EQ(f.map.distance(c.target, f.map.id({6, 4})), 1);
  EXPECT_EQ(c.path.size(), static_cast<std::size_t>(f.map.distance(self, c.target)));
  EXPECT_EQ(c.target, f.gebea.nearest_expansion(f.belief, 0, self));
}

TEST(Gebea, ExploresItsOwnUnexploredCellFirst) {
  Fixture f;
  const CellId self = f.map.id({2, 4});
  f.belief.learn(0, at(self));
  f.belief.learn(1, at(f.map.id({6, 4})));
  FakeSensors sensors;
  EXPECT_EQ(f.gebea.decide({0, self, false, f.belief, sensors}).kind, Command::Kind::Explore);
  sensors.taken = true;  // someone is seen exploring it
  EXPECT_EQ(f.gebea.decide({0, self, false, f.belief, sensors}).kind, Command::Kind::Move);
}

TEST(Gebea, AlarmMakesItWaitWithoutHoldingTheCell) {
  Fixture f;
  const CellId self = f.map.id({2, 4});
  f.belief.learn(0, at(self));
  f.belief.learn(1, at(f.map.id({3, 4})));
  f.belief.mark_explored(self);
  FakeSensors sensors;
  sensors.alarm = true;
  const Command c = f.gebea.decide({0, self, false, f.belief, sensors});
  EXPECT_EQ(c.kind, Command::Kind::Wait);
  EXPECT_EQ(c.target, kNoCell);
  EXPECT_EQ(f.gebea.counters().at("consult_waits"), 1);
  // In transit there is no consult: it already left.
  EXPECT_EQ(f.gebea.decide({0, self, true, f.belief, sensors}).kind, Command::Kind::Move);
  sensors.alarm = false;
  EXPECT_EQ(f.gebea.decide({0, self, false, f.belief, sensors}).kind, Command::Kind::Move);
}

TEST(Gebea, PatienceEndsAStandingAlarm) {
  Scenario s = testing::scenario_from("map: {width: 9, height: 9}\nrobots: {count: 2}\ngebea: {consult_patience: 3}\n");
  const HexMap map = build_map(s);
  Gebea g(s.options("gebea"));
  g.reset({map, {0, 1}});
  Belief b(map.cell_count(), 2);
  const CellId self = map.id({2, 4});
  b.learn(0, at(self));
  b.learn(1, at(map.id({3, 4})));
  b.mark_explored(self);
  FakeSensors sensors;
  sensors.alarm = true;
  for (int i = 0; i < 3; ++i) EXPECT_EQ(g.decide({0, self, false, b, sensors}).kind, Command::Kind::Wait);
  EXPECT_EQ(g.decide({0, self, false, b, sensors}).kind, Command::Kind::Move);
  EXPECT_EQ(g.counters().at("consult_overrides"), 1);
}

TEST(Gebea, APairThatOnlyHasEachOtherDoesNotDeadlock) {
  for (const char* consult : {"alarm", "alarm_at_target"}) {
    const Scenario s = testing::scenario_from(std::string("map: {width: 8, height: 8, explore_time: [1, 5]}\n"
                                                          "robots: {count: 2, start: [[0, 0], [1, 0]]}\n"
                                                          "gebea: {consult: ") +
                                              consult + "}\n");
    const RunResult r = testing::run(s, "gebea");
    EXPECT_TRUE(r.completed) << consult;
    EXPECT_EQ(r.cells_explored, 64) << consult;
    EXPECT_EQ(r.strategy_counters.at("consult_overrides"), 0) << consult;
  }
}

TEST(Gebea, LoneRobotFallsBackAndFinishes) {
  const Scenario s = testing::scenario_from("map: {width: 6, height: 6, explore_time: [1, 3]}\nrobots: {count: 1}\n");
  const RunResult r = testing::run(s, "gebea");
  EXPECT_TRUE(r.completed);
  EXPECT_GT(r.strategy_counters.at("stall_fallbacks"), 0);  // it never has an expansion: nobody else exists
}

TEST(Gebea, ConsultTradesSpeedForConnectivity) {
  // Over a few paired seeds of the paper scenario: the consult keeps the team together longer and
  // costs time. Figures for 30 seeds are in the README.
  double off_time = 0, alarm_time = 0, off_conn = 0, alarm_conn = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Scenario off = testing::shipped("paper_fig4.yaml", {{"gebea.consult", "off"}});
    Scenario alarm = testing::shipped("paper_fig4.yaml", {{"gebea.consult", "alarm"}});
    off.seed = alarm.seed = seed;
    const RunResult a = testing::run(off, "gebea"), b = testing::run(alarm, "gebea");
    off_time += a.completion_time;
    alarm_time += b.completion_time;
    off_conn += a.largest_network_share;
    alarm_conn += b.largest_network_share;
  }
  EXPECT_GT(alarm_conn, off_conn);
  EXPECT_GT(alarm_time, off_time);
}

}  // namespace
}  // namespace hexswarm

namespace hexswarm {
namespace {

// The definition, searched the plain way: breadth first over the whole map, testing every cell.
CellId reference_nearest_expansion(const Gebea& g, const HexMap& map, const Belief& b, RobotId self, CellId from) {
  PathFinder pf(map);
  return pf.nearest(from, [&](CellId c, int) { return c != from && g.is_expansion(b, self, c); });
}

TEST(Gebea, FastNearestExpansionMatchesTheDefinition) {
  for (const char* blocked : {"[]", "[[5, 3], [5, 4], [5, 5], [5, 6], [6, 6], [7, 6], [12, 9], [13, 9]]"}) {
    const Scenario s = testing::scenario_from(std::string("map: {width: 18, height: 14, blocked: ") + blocked +
                                              "}\nrobots: {count: 12}\n");
    const HexMap map = build_map(s);
    const std::vector<CellId> passable = testing::passable_cells(map);
    PathFinder pf(map);
    int far = 0;  // cases beyond the local search, which take the candidates path
    for (std::uint64_t trial = 0; trial < 200; ++trial) {
      RandomStream rng(trial, "fast_nearest_test");
      Gebea g;
      g.reset({map, std::vector<CellId>(12, 0)});
      Belief b(map.cell_count(), 12);
      for (int i = 0; i < 220; ++i)
        b.mark_explored(passable[rng.uniform_int(0, static_cast<std::int64_t>(passable.size()) - 1)]);
      const int robots = static_cast<int>(rng.uniform_int(2, 12));
      for (RobotId r = 0; r < robots; ++r) {
        // Some robots share a cell, as robots passing through one another's do.
        const bool shares = r > 0 && rng.chance(0.3);
        TableEntry e{
            shares ? b.entry(r - 1).cell : passable[rng.uniform_int(0, static_cast<std::int64_t>(passable.size()) - 1)],
            kNoCell,
            0,
            0,
            Activity::Idle,
            Period::Exploring,
            true};
        if (rng.chance(0.3)) e.target = passable[rng.uniform_int(0, static_cast<std::int64_t>(passable.size()) - 1)];
        b.learn(r, e);
      }
      for (RobotId self = 0; self < robots; ++self) {
        const CellId from = b.entry(self).cell;
        const CellId expected = reference_nearest_expansion(g, map, b, self, from);
        EXPECT_EQ(g.nearest_expansion(b, self, from), expected)
            << "trial " << trial << " robot " << self << " blocked " << blocked;
        if (expected != kNoCell && pf.path(from, expected).size() > 6) ++far;
      }
    }
    EXPECT_GT(far, 20) << blocked;
  }
}

}  // namespace
}  // namespace hexswarm
