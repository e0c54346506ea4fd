// cohesive (docs/cohesive.md): its leap rule keeps the front in radio range and never freezes it, on
// fronts made up by hand; a robot alone with nothing to do heads back; runs finish on every shipped
// scenario; the team stays one network; and its decisions do not depend on what it cannot have heard.
#include "hexswarm/behaviors/cohesive.hpp"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <numeric>
#include <string>

#include "helpers.hpp"
#include "hexswarm/core/rng.hpp"
#include "hexswarm/io/trace.hpp"

namespace hexswarm {
namespace {

using testing::FakeSensors;

TableEntry at(CellId c, CellId target = kNoCell) {
  return TableEntry{c, target, 0, 0, Activity::Idle, Period::Exploring, true};
}

// Whether robots standing on `cells` form one network at radio range 1.
bool one_network(const HexMap& map, const std::vector<CellId>& cells) {
  std::vector<int> parent(cells.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (std::size_t i = 0; i < cells.size(); ++i)
    for (std::size_t j = i + 1; j < cells.size(); ++j)
      if (map.distance(cells[i], cells[j]) <= 1) parent[find(static_cast<int>(i))] = find(static_cast<int>(j));
  for (std::size_t i = 1; i < cells.size(); ++i)
    if (find(static_cast<int>(i)) != find(0)) return false;
  return true;
}

// A front of `rows` x `per_row` robots on a map `width` wide and `rows` high (one lane, eastward), with
// the `blocked` cells (a YAML list), every robot already at its place once (as after the deployment).
struct Front {
  Scenario scenario;
  HexMap map;
  Cohesive cohesive;
  int n;
  Front(int width, int rows, int per_row, const std::string& blocked = "[]")
      : scenario(testing::scenario_from("map: {width: " + std::to_string(width) + ", height: " + std::to_string(rows) +
                                        ", blocked: " + blocked + "}\nrobots: {count: " +
                                        std::to_string(rows * per_row) + "}\n")),
        map(build_map(scenario)),
        n(rows * per_row) {
    std::vector<CellId> starts;
    for (RobotId r = 0; r < n; ++r) starts.push_back(map.id({r % per_row, r / per_row}));
    cohesive.reset({map, starts});
    // Each robot sees itself at its place with its cell explored: it notes that it has been there.
    Belief b(map.cell_count(), n);
    for (RobotId r = 0; r < n; ++r) {
      b.learn(r, at(starts[r]));
      b.mark_explored(starts[r]);
    }
    FakeSensors sensors;
    for (RobotId r = 0; r < n; ++r) cohesive.decide({r, starts[r], false, b, sensors});
  }
};

TEST(Cohesive, TheLanesLeaveTheSlowestRowsTheLeastWork) {
  const Scenario s = testing::shipped("paper_fig4.yaml");
  const HexMap map = build_map(s);
  Cohesive c;
  c.reset({map, std::vector<CellId>(10, 0)});
  EXPECT_EQ(c.lanes(), 2);  // 10 robots on 20 rows: two lanes of a robot per row
  EXPECT_EQ(c.lane_height(), 10);
  EXPECT_EQ(c.map_row(1, 0), 10);
  const Scenario big = testing::scenario_from("map: {width: 300, height: 300}\nrobots: {count: 1000}\n");
  const HexMap big_map = build_map(big);
  c.reset({big_map, std::vector<CellId>(1000, 0)});
  // One lane of 300 rows, 3 or 4 robots a row (3 lanes of 10 a row would leap 10 cells after each).
  EXPECT_EQ(c.lanes(), 1);
  EXPECT_EQ(c.row_of(999), 299);
  EXPECT_EQ(c.rank_of(0), 0);
  EXPECT_EQ(c.rank_of(3), 3);  // the first 100 rows have 4
  EXPECT_EQ(c.row_of(400), 100);
}

TEST(Cohesive, RobotsPerRowLaysTheLanesAsAsked) {
  const Scenario s = testing::shipped("paper_fig4.yaml");
  const HexMap map = build_map(s);
  Options two(Cohesive::option_schema());
  two.set("robots_per_row", 2LL);
  Cohesive c(two);
  c.reset({map, std::vector<CellId>(10, 0)});
  EXPECT_EQ(c.lanes(), 4);  // 10 robots, two a row: lanes of 5 rows
  EXPECT_EQ(c.lane_height(), 5);
  // Three a row: 10 robots fill three rows (the tenth stands with the last row's), so 7 lanes of 3 rows
  // on 20, not 5 of 4.
  Options three(Cohesive::option_schema());
  three.set("robots_per_row", 3LL);
  Cohesive c3(three);
  c3.reset({map, std::vector<CellId>(10, 0)});
  EXPECT_EQ(c3.lane_height(), 3);
  EXPECT_EQ(c3.lanes(), 7);
  EXPECT_EQ(c.row_of(3), 1);
  EXPECT_EQ(c.rank_of(3), 1);
  // No more a row than a third of the map's width (with more, rows among blocked cells stalled on random
  // maps, studies/stall_hunt.py; with more than a row has cells, some robots have no place and the run
  // never ends): 50 asked on the paper's map, 20 wide, give rows of 5 (at most 6), two rows a lane.
  Options many(Cohesive::option_schema());
  many.set("robots_per_row", 50LL);
  Cohesive capped(many);
  capped.reset({map, std::vector<CellId>(10, 0)});
  EXPECT_EQ(capped.lane_height(), 2);
  EXPECT_EQ(capped.lanes(), 10);
  EXPECT_EQ(capped.rank_of(9), 4);
  // On a map 9 wide, 12 robots asked to stand 12 a row take four rows of 3, and finish.
  const Scenario narrow = testing::scenario_from("map: {width: 9, height: 8}\nrobots: {count: 12, start: corner}\n"
                                                 "cohesive: {robots_per_row: 12}\n");
  const HexMap narrow_map = build_map(narrow);
  capped.reset({narrow_map, std::vector<CellId>(12, 0)});
  EXPECT_EQ(capped.lane_height(), 4);
  EXPECT_EQ(capped.rank_of(11), 2);
  EXPECT_TRUE(testing::run(narrow, "cohesive").completed);
  // A team too large for rows of a third of the width takes every row: 10 robots on 5 x 5, two a row.
  const HexMap small_map = build_map(testing::scenario_from("map: {width: 5, height: 5}\nrobots: {count: 10}\n"));
  capped.reset({small_map, std::vector<CellId>(10, 0)});
  EXPECT_EQ(capped.lane_height(), 5);
  EXPECT_EQ(capped.rank_of(9), 1);
}

TEST(Cohesive, WithTwoRobotsARowAFailedRobotDoesNotPartTheFront) {
  // The paper's team loses robot 4 at tick 200. With one robot a row, rows 3 and 5 are two cells apart
  // from then on and the front goes on as two networks; with two a row, robot 4's mate keeps the link.
  // (Not every seed: a failure while the rows turn into the next lane, strung out, parts them; seeds 6
  // and 19 of 1-30 do.)
  for (std::uint64_t seed = 1; seed <= 5; ++seed)
    for (const int per_row : {1, 2}) {
      const Scenario s = testing::scenario_from(
          "map: {width: 20, height: 20, explore_time: [1, 30]}\nrobots: {count: 10, start: line}\n"
          "failures: [{robot: 4, at: 200}]\ncohesive: {robots_per_row: " + std::to_string(per_row) + "}\n",
          {{"seed", std::to_string(seed)}});
      const RunResult r = testing::run(s, "cohesive");
      ASSERT_TRUE(r.completed) << seed;
      if (per_row == 1)
        EXPECT_LT(r.largest_network_share, 0.7) << seed;
      else
        EXPECT_GE(r.largest_network_share, 0.95) << seed;
    }
}

// On fronts drawn at random (connected, each row a block of robots, every cell up to each robot's
// explored): every leap that the rule allows, taken alone or all together in one tick, leaves the team
// one network; and some robot may always leap.
void check_random_fronts(int rows, int per_row, int trials) {
  constexpr int kWidth = 14;
  RandomStream rng(7, "cohesive-fronts", static_cast<std::uint64_t>(rows * 100 + per_row));
  int configurations = 0, leaps = 0;
  for (int trial = 0; trial < trials; ++trial) {
    Front f(kWidth, rows, per_row);
    std::vector<int> back(static_cast<std::size_t>(rows));
    back[0] = static_cast<int>(rng.uniform_int(0, 4));
    for (int k = 1; k < rows; ++k) back[k] = std::max(0, back[k - 1] + static_cast<int>(rng.uniform_int(-1, 1)));
    std::vector<CellId> cells;
    for (RobotId r = 0; r < f.n; ++r) cells.push_back(f.map.id({back[r / per_row] + r % per_row, r / per_row}));
    if (!one_network(f.map, cells)) continue;
    ++configurations;
    Belief b(f.map.cell_count(), f.n);
    for (RobotId r = 0; r < f.n; ++r) {
      b.learn(r, at(cells[r]));
      for (int col = 0; col <= f.map.offset(cells[r]).col; ++col) b.mark_explored(f.map.id({col, r / per_row}));
    }
    FakeSensors sensors;
    std::vector<CellId> together = cells;
    bool any = false;
    for (RobotId r = 0; r < f.n; ++r) {
      const Command c = f.cohesive.decide({r, cells[r], false, b, sensors});
      if (c.kind != Command::Kind::Move) continue;
      any = true;
      ++leaps;
      std::vector<CellId> alone = cells;
      alone[r] = c.target;
      together[r] = c.target;
      EXPECT_TRUE(one_network(f.map, alone)) << "trial " << trial << ": robot " << r << " to " << c.target;
      EXPECT_EQ(f.map.offset(c.target).row, r / per_row) << "a leap stays on its row";
    }
    EXPECT_TRUE(one_network(f.map, together)) << "trial " << trial;
    EXPECT_TRUE(any) << "trial " << trial << ": the front froze";
  }
  EXPECT_GT(configurations, trials / 10);
  EXPECT_GT(leaps, configurations);  // not a rule that only waits
}

TEST(Cohesive, ALeapNeverCutsTheFrontAndSomeRobotCanAlwaysLeapSingleRobots) { check_random_fronts(6, 1, 300); }
TEST(Cohesive, ALeapNeverCutsTheFrontAndSomeRobotCanAlwaysLeapBlocks) { check_random_fronts(5, 3, 300); }

TEST(Cohesive, AMoveThatWouldCutARowOffIsNotTaken) {
  // Two rows of one robot each, level at column 3: row 1 (odd) would lose row 0 one column ahead of it
  // (its neighbours in row 0 are columns 3 and 4 only... of row 0's robot at 3: (2, 1) and (3, 1)).
  Front f(9, 2, 1);
  const CellId r0 = f.map.id({3, 0}), r1 = f.map.id({3, 1});
  Belief b(f.map.cell_count(), 2);
  b.learn(0, at(r0));
  b.learn(1, at(r1));
  for (int col = 0; col <= 3; ++col) {
    b.mark_explored(f.map.id({col, 0}));
    b.mark_explored(f.map.id({col, 1}));
  }
  FakeSensors sensors;
  const Command ahead = f.cohesive.decide({1, r1, false, b, sensors});
  EXPECT_EQ(ahead.kind, Command::Kind::Wait);  // (4, 1) is two cells from (3, 0)
  EXPECT_EQ(f.map.distance(f.map.id({4, 1}), r0), 2);
  const Command lead = f.cohesive.decide({0, r0, false, b, sensors});
  ASSERT_EQ(lead.kind, Command::Kind::Move);
  EXPECT_EQ(lead.target, f.map.id({4, 0}));
  EXPECT_EQ(f.map.distance(lead.target, r1), 1);
}

TEST(Cohesive, RowsBlockedAtAWallGoRoundItTogether) {
  // Five rows of one robot each at column 2, a wall at column 3 over rows 0-2 (rows 3 and 4 pass). At
  // range 1 rows 1 and 3 are linked only through row 2: its robot going round the wall while row 1's
  // robot still explores would leave rows 0-1 cut off from the rest until it is back on its row.
  Front f(8, 5, 1, "[[3, 0], [3, 1], [3, 2]]");
  Belief b(f.map.cell_count(), 5);
  for (RobotId r = 0; r < 5; ++r) {
    TableEntry e = at(f.map.id({2, r}));
    e.heard = 1;
    b.learn(r, e);
    for (int col = 0; col <= 2; ++col)
      if (col < 2 || r != 1) b.mark_explored(f.map.id({col, r}));
  }
  FakeSensors sensors;
  const CellId row2 = f.map.id({2, 2});
  EXPECT_EQ(f.cohesive.decide({2, row2, false, b, sensors}).kind, Command::Kind::Wait);
  b.mark_explored(f.map.id({2, 1}));  // row 1 is ready: rows 0-2 go round together
  const Command round = f.cohesive.decide({2, row2, false, b, sensors});
  ASSERT_EQ(round.kind, Command::Kind::Move);
  EXPECT_EQ(round.target, f.map.id({4, 2}));
}

TEST(Cohesive, ARobotAloneWithNothingBelievedFreeHeadsBackToTheNetwork) {
  // Two rows swept to their ends (a 6 x 2 map, every cell explored): the sweep is over for robot 0. While
  // it hears robot 1 it waits; once robot 1 is de-listed (unheard), it walks to where it last heard it.
  Front f(6, 2, 1);
  const CellId mine = f.map.id({5, 0}), heard_at = f.map.id({2, 1});
  Belief b(f.map.cell_count(), 2);
  for (CellId cell = 0; cell < f.map.cell_count(); ++cell) b.mark_explored(cell);
  TableEntry self = at(mine);
  self.heard = 20;
  b.learn(0, self);
  TableEntry other = at(f.map.id({5, 1}));
  other.heard = 10;
  b.learn(1, other);
  FakeSensors sensors;
  EXPECT_EQ(f.cohesive.decide({0, mine, false, b, sensors}).kind, Command::Kind::Wait);
  other.cell = heard_at;
  other.heard = 12;
  b.learn(1, other);
  ASSERT_EQ(b.delist_unheard_since(15, 0), 1);
  const Command back = f.cohesive.decide({0, mine, false, b, sensors});
  ASSERT_EQ(back.kind, Command::Kind::Move);
  EXPECT_EQ(back.target, heard_at);
  EXPECT_EQ(f.cohesive.counters().at("regroups"), 1);
}

TEST(Cohesive, NeverStallsOnAnyShippedScenario) {
  for (const char* name : {"paper_fig4.yaml", "blocked.yaml", "corner.yaml", "dense.yaml", "failures.yaml",
                           "large.yaml", "lossy_radio.yaml", "strays.yaml", "earthquake.yaml", "aftershock.yaml",
                           "motion_demo.yaml"})
    for (const char* per_row : {"0", "2"})
      for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        Scenario s = testing::shipped(name, {{"cohesive.robots_per_row", per_row}});
        s.seed = seed;
        const RunResult r = testing::run(s, "cohesive");
        EXPECT_EQ(r.status, "completed") << name << " seed " << seed << " robots_per_row " << per_row;
      }
}

TEST(Cohesive, NeverStallsOnOpenMapsOfAnyShapeTeamOrStart) {
  // Rows whose mates decide at different moments: the first to leave a finished lane held the others
  // there for ever (4 of these 100 maps stalled so; studies/stall_hunt.py finds such maps).
  RandomStream rng(7, "open-maps");
  for (int i = 0; i < 100; ++i) {
    const std::int64_t w = rng.uniform_int(6, 16), h = rng.uniform_int(5, 14);
    const std::int64_t robots = rng.uniform_int(3, std::min<std::int64_t>(40, w * h / 3));
    const char* start = std::array{"corner", "line", "center"}[rng.uniform_int(0, 2)];
    const std::int64_t longest = std::array{3, 10, 30}[rng.uniform_int(0, 2)];
    const std::string yaml = "map: {width: " + std::to_string(w) + ", height: " + std::to_string(h) +
                             ", explore_time: [1, " + std::to_string(longest) + "]}\nrobots: {count: " +
                             std::to_string(robots) + ", start: " + start + "}\n";
    const RunResult r = testing::run(testing::scenario_from(yaml, {{"seed", std::to_string(i)}}), "cohesive");
    EXPECT_EQ(r.status, "completed") << yaml;
  }
}

TEST(Cohesive, CompletesEveryMapTheStallHuntOnceFoundStalling) {
  int maps = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(HEXSWARM_SOURCE_DIR) + "/tests/cohesive_stalls")) {
    if (entry.path().extension() != ".yaml") continue;
    ++maps;
    const RunResult r = testing::run(load_scenario(entry.path().string(), {}, testing::components()).scenario, "cohesive");
    EXPECT_EQ(r.status, "completed") << entry.path().filename();
  }
  EXPECT_EQ(maps, 78);
}

TEST(Cohesive, KeepsThePaperTeamOneNetwork) {
  double connected = 0;
  constexpr int kSeeds = 20;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    Scenario s = testing::shipped("paper_fig4.yaml");
    s.seed = seed;
    const RunResult r = testing::run(s, "cohesive");
    ASSERT_TRUE(r.completed) << seed;
    EXPECT_GE(r.largest_network_share, 0.99) << seed;
    EXPECT_GE(r.connected_fraction, 0.95) << seed;
    connected += r.connected_fraction;
  }
  EXPECT_GE(connected / kSeeds, 0.99);
}

// The robots' states in each frame of a run's trace, up to (not including) the first frame in which
// `cell` is being explored (or explored already: a one-step cell).
std::vector<std::string> robots_until(const Scenario& s, CellId cell, Tick& started) {
  const auto path = testing::scratch("cohesive-honesty.jsonl.gz");
  {
    TraceWriter writer(path.string(), TraceInfo{s.name, "cohesive", "grid", s.seed, {}, 1, s.provenance});
    RunOptions options;
    options.trace = &writer;
    testing::run(s, "cohesive", options);
    writer.close();
  }
  std::vector<std::string> out;
  const auto lines = read_trace_lines(path.string());
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto f = nlohmann::json::parse(lines[i]);
    for (const auto& change : f["cells"])
      if (change[0] == cell && change[1] != 0) {  // being explored, or explored within the tick
        started = f["t"].get<Tick>();
        return out;
      }
    out.push_back(f["robots"].dump());
  }
  return out;
}

TEST(Cohesive, DecisionsDoNotChangeWithATruthNoRobotHasHeardOf) {
  // Two maps that differ only in how long one cell takes to explore: the cell the sweep reaches last.
  // Until a robot starts on it, nobody can know; every robot must do the same in both.
  std::string rows;
  for (int r = 0; r < 20; ++r) rows += std::string(r ? ", " : "") + "'" + std::string(20, '.') + "'";
  const std::string base = "seed: 3\nrobots: {count: 10, start: line}\ncomm: {share: network}\nmap:\n  width: 20\n"
                           "  height: 20\n  terrain:\n    legend: {'.': [1, 30], s: [1, 1], l: [200, 200]}\n    rows: [";
  // The cell at column 0 of row 19, at the end of the second lane (westward, rows 10-19).
  std::string slow_rows = rows, quick_rows = rows;
  const std::size_t row19 = rows.rfind("'", rows.size() - 2);  // the opening quote of the last row
  slow_rows[row19 + 1] = 'l';
  quick_rows[row19 + 1] = 's';
  const Scenario slow = testing::scenario_from(base + slow_rows + "]\n");
  const Scenario quick = testing::scenario_from(base + quick_rows + "]\n");
  const HexMap map = build_map(slow);
  const CellId cell = map.id({0, 19});
  Tick started_slow = -1, started_quick = -1;
  const auto a = robots_until(slow, cell, started_slow);
  const auto b = robots_until(quick, cell, started_quick);
  ASSERT_GT(started_slow, 0);
  EXPECT_EQ(started_slow, started_quick);
  EXPECT_EQ(a, b);
  // And the difference is real: the runs end apart.
  EXPECT_NE(testing::run(slow, "cohesive").completion_time, testing::run(quick, "cohesive").completion_time);
}

}  // namespace
}  // namespace hexswarm
