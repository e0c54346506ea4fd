// Buildings that burn (rcrs-server's resq-fire on the hex map): one step against a hand-computed case,
// the rays, the fire's steady spread on an open map, fires as tasks a crew puts out, and the section off
// leaving a run as it was.
#include "hexswarm/engine/fire.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "helpers.hpp"

namespace hexswarm {
namespace {

using testing::scenario_from;

// Two full one-floor buildings side by side, cell (0, 0) alight, without the burn rate's noise.
const std::string kPair =
    "seed: 3\nmap: {width: 2, height: 1}\nrobots: {count: 1}\n"
    "fire: {enabled: true, starts: [[0, 0]], burn_rate_sd: 0}\n";

TEST(Fire, OneStepIsResqFiresStepByHand) {
  // A 10 m cell's hexagon holds 86.6025 m^2: 259.808 m^3 of building, heat capacity 285.788, fuel
  // 623,538. Lit at 1.5 times its ignition point (70.5 degrees) it burns 0.15 * 0.0705 of its fuel
  // (6,593.9), gives (93.57 degrees) 25.98 a degree to its air (35.09 degrees the air over 3.46 samples),
  // then radiates 1,324.3 of what it has left, a sixth of it (its rays east) to its neighbour.
  const Scenario sc = scenario_from(kPair);
  const HexMap map = build_map(sc);
  Fire fire(sc, map);
  ASSERT_EQ(fire.burning(), 1);
  EXPECT_NEAR(fire.temperature(0), 70.5, 1e-9);
  std::vector<CellId> lit;
  fire.step(lit);
  EXPECT_TRUE(lit.empty());
  EXPECT_NEAR(fire.fuel_left(0), 0.98942500, 1e-8);
  EXPECT_NEAR(fire.temperature(0), 80.432236, 1e-6);
  EXPECT_NEAR(fire.air_temperature(0), 35.089773, 1e-6);
  EXPECT_NEAR(fire.temperature(1), 0.77231320, 1e-8);
  EXPECT_EQ(fire.fieryness(0), Fieryness::Heating);
  EXPECT_EQ(fire.fieryness(1), Fieryness::Unburnt);
}

TEST(Fire, RaysReachTheNearestBuildingsAndPassOverRoads) {
  // On an open map a building's rays all end in its six neighbours, a sixth each.
  const Scenario open = scenario_from("map: {width: 7, height: 7}\nrobots: {count: 1}\nfire: {enabled: true}\n");
  const HexMap map = build_map(open);
  Fire fire(open, map);
  const auto& links = fire.links(map.id({3, 3}));
  ASSERT_EQ(links.size(), 6U);
  for (const auto& l : links) EXPECT_NEAR(l.share, 1.0 / 6, 1e-12);
  // With the cells east of it roads (terrain '.', no building), its rays east go over the road to the
  // buildings across it, and those that leave the three rows are lost.
  const Scenario street = scenario_from(
      "map: {width: 7, height: 3, terrain: {legend: {'.': [1, 1], 'b': [2, 2]}, rows: [bbb.bbb, bbb.bbb, bbb.bbb]}}\n"
      "robots: {count: 1}\nfire: {enabled: true, buildings: {b: 50}}\n");
  const HexMap row = build_map(street);
  Fire across(street, row);
  EXPECT_FALSE(across.building(row.id({3, 1})));
  double west = 0, east = 0;
  for (const auto& l : across.links(row.id({2, 1}))) {
    const CellId to = across.cell_of(l.to);
    ASSERT_TRUE(across.building(to));
    (row.offset(to).col < 3 ? west : east) += l.share;
    if (row.offset(to).col > 3) {
      EXPECT_GE(row.distance(to, row.id({2, 1})), 2) << "across the street";
    }
  }
  EXPECT_NEAR(west, 0.5, 1e-12) << "its three western neighbours, a sixth each";
  EXPECT_GT(east, 0.1);
  EXPECT_LT(east, 0.5);
}

TEST(Fire, AWholeBuildingBurnsAsOne) {
  // A building over three cells and one over a cell, a cell of street between: lit on its middle cell,
  // the first burns on all three, with one heat (its capacity that of its 200 m^2), and its rays from
  // each cell go over the street to the other, never to itself.
  const Scenario sc = scenario_from(
      "map: {width: 5, height: 1}\nrobots: {count: 1}\n"
      "fire: {enabled: true, starts: [[1, 0]], whole_buildings: [{cells: [[0, 0], [1, 0], [2, 0]], floor: 200, walls: 60},"
      " {cells: [[4, 0]], floor: 50}]}\n");
  const HexMap map = build_map(sc);
  Fire fire(sc, map);
  EXPECT_FALSE(fire.building(map.id({3, 0})));
  for (const int col : {0, 1, 2}) {
    EXPECT_EQ(fire.fieryness(map.id({col, 0})), Fieryness::Heating) << col;
    EXPECT_EQ(fire.task_cell(map.id({col, 0})), map.id({0, 0})) << "its fire's task stands on its first cell";
  }
  EXPECT_EQ(fire.fieryness(map.id({4, 0})), Fieryness::Unburnt);
  EXPECT_EQ(fire.burning(), 1);
  EXPECT_EQ(fire.burning_cells(), (std::vector<CellId>{map.id({0, 0})}));
  const auto& links = fire.links(map.id({0, 0}));
  ASSERT_EQ(links.size(), 1U);
  EXPECT_EQ(fire.cell_of(links[0].to), map.id({4, 0}));
  EXPECT_GT(links[0].share, 0.0);
  EXPECT_LT(links[0].share, 1.0 / 6);
  // 200 m^2 hold 600 m^3, a heat capacity of 660: lit at 70.5 degrees it holds 46,530.
  std::vector<CellId> lit;
  fire.pour(map.id({2, 0}), 46530.0 / 20 * 2);  // water on any of its cells cools the whole
  fire.step(lit);
  EXPECT_EQ(fire.burning(), 0);
  for (const int col : {0, 1, 2}) EXPECT_EQ(fire.fieryness(map.id({col, 0})), Fieryness::WaterDamage) << col;
}

TEST(Fire, OnAnOpenMapTheBurntAreaGrowsSteadily) {
  // After it takes hold, a fire on an open map of wooden buildings spreads at a steady speed: the side
  // of the area it has reached grows by the same amount in equal times (0.32 cells a step on this map).
  const Scenario sc = scenario_from(
      "seed: 3\nmap: {width: 81, height: 81}\nrobots: {count: 1}\nfire: {enabled: true, starts: [[40, 40]]}\n");
  const HexMap map = build_map(sc);
  Fire fire(sc, map);
  std::vector<CellId> lit;
  std::vector<double> side;  // sqrt(cells reached / 3), every 40 steps
  int reached = 1;
  for (int step = 1; step <= 160; ++step) {
    lit.clear();
    fire.step(lit);
    reached += static_cast<int>(lit.size());
    if (step % 40 == 0) side.push_back(std::sqrt(reached / 3.0));
  }
  ASSERT_EQ(side.size(), 4U);
  const double early = side[2] - side[1], late = side[3] - side[2];
  EXPECT_GT(early, 8.0) << "it spreads";
  EXPECT_NEAR(late / early, 1.0, 0.05) << "steadily: " << early << " then " << late << " cells in 40 steps";
  EXPECT_LT(side[3] * side[3] * 3, map.cell_count()) << "the front is still inside the map";
}

TEST(Fire, WaterPutsAFireOut) {
  const Scenario sc = scenario_from(kPair);
  const HexMap map = build_map(sc);
  Fire fire(sc, map);
  // 20 a unit of water: 1,000 units take 20,000 of the 20,148 its heat is, more with its neighbour's
  // share; it ends the step below its ignition point.
  fire.pour(0, 2000);
  std::vector<CellId> lit;
  fire.step(lit);
  EXPECT_EQ(fire.burning(), 0);
  EXPECT_EQ(fire.fieryness(0), Fieryness::WaterDamage) << "put out before it burnt any fuel";
  EXPECT_EQ(fire.result().unburnt, 2);
}

// A brigade and two scouts; `extra` adds to the scenario.
std::string crew_scenario(const std::string& extra) {
  return "seed: 5\nmap: {width: 8, height: 6, explore_time: [1, 2]}\n"
         "robots: [{type: brigade, count: 1}, {type: scout, count: 2}]\nstrategy: gebea\ntask_allocation: roaming\n"
         "fire: {enabled: true, starts: [[2, 2]], needs: {brigade: 1}}\n" + extra;
}

TEST(Fire, ABrigadePutsOutWhatWouldBurnDown) {
  // A brigade near the fire puts it out before it spreads; when the brigade fails at the start the fire
  // is a task nobody can work, and the buildings burn down.
  const RunResult fought = testing::run(scenario_from(crew_scenario("")), "gebea");
  ASSERT_TRUE(fought.buildings.has_value());
  EXPECT_TRUE(fought.completed) << fought.status;
  ASSERT_GE(fought.tasks->tasks.size(), 1U);
  const TaskOutcome& first = fought.tasks->tasks[0];
  EXPECT_EQ(first.kind, TaskKind::Fire);
  EXPECT_GE(first.found_at, 0);
  EXPECT_GE(first.solved_at, first.found_at);
  EXPECT_EQ(fought.buildings->burning, 0);
  EXPECT_GE(fought.buildings->extinguished + fought.buildings->unburnt, 40);
  const RunResult left = testing::run(scenario_from(crew_scenario("failures: [{robot: 0, at: 0}]\n")), "gebea");
  ASSERT_TRUE(left.buildings.has_value());
  EXPECT_EQ(left.status, "unsolvable_tasks");
  EXPECT_GE(left.buildings->burnt_out, 40);
  EXPECT_GT(fought.buildings->score, left.buildings->score + 0.5);
  const auto j = testing::summary(left);
  EXPECT_EQ(j["buildings"]["burnt_out"], left.buildings->burnt_out);
  EXPECT_EQ(j["tasks"][0]["kind"], "fire");
}

TEST(Fire, OffLeavesARunAsItWas) {
  const std::string base = "seed: 4\nmap: {width: 9, height: 7}\nrobots: {count: 4}\nstrategy: gebea\n";
  const RunResult without = testing::run(scenario_from(base), "gebea");
  const RunResult off = testing::run(scenario_from(base + "fire: {enabled: false, starts: [[3, 3]]}\n"), "gebea");
  EXPECT_FALSE(off.buildings.has_value());
  EXPECT_EQ(testing::results_json(without), testing::results_json(off));
}

TEST(Fire, BadSectionsNameTheirKey) {
  const std::string base =
      "map: {width: 5, height: 1, terrain: {legend: {'.': [1, 1], 'b': [2, 2], '#': blocked}, rows: [bb.b#]}}\n"
      "robots: {count: 1}\n";
  auto error = [&](const std::string& fire) {
    try {
      scenario_from(base + fire);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("fire: {enabled: true, buildings: {b: 40}, starts: [[2, 0]]}").find("fire.starts"), std::string::npos);
  EXPECT_NE(error("fire: {enabled: true, buildings: {x: 40}}").find("fire.buildings"), std::string::npos);
  EXPECT_NE(error("fire: {enabled: true, buildings: {'#': 40}}").find("blocked"), std::string::npos);
  EXPECT_NE(error("fire: {enabled: true, buildings: {b: 40}, random_starts: 4}").find("fire.random_starts"),
            std::string::npos);
  EXPECT_EQ(error("fire: {enabled: true, buildings: {b: 40}, random_starts: 3}"), "no error");
  EXPECT_NE(error("fire: {enabled: true, whole_buildings: [{cells: [[0, 0], [1, 0]], floor: 9}, {cells: [[1, 0]], floor: 9}]}")
                .find("fire.whole_buildings.cells"),
            std::string::npos);
  EXPECT_NE(error("fire: {enabled: true, whole_buildings: [{cells: [[4, 0]], floor: 9}]}").find("blocked"), std::string::npos);
  EXPECT_NE(error("fire: {enabled: true, whole_buildings: [{cells: [[0, 0]]}]}").find("fire.whole_buildings.floor"),
            std::string::npos);
  EXPECT_NE(error("fire: {enabled: true, buildings: {b: 40}, whole_buildings: [{cells: [[0, 0]], floor: 9}]}").find("not both"),
            std::string::npos);
  EXPECT_NE(error("fire: {enabled: true, random_starts: 2, whole_buildings: [{cells: [[0, 0], [1, 0]], floor: 9}]}")
                .find("more fires than buildings, of which there are 1"),
            std::string::npos);
}

}  // namespace
}  // namespace hexswarm
