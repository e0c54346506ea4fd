// Importing RoboCup Rescue cities: a small city written for the test (tests/rcrs/small: a road, three
// buildings, a refuge, civilians, a fire, two kinds hexswarm has no counterpart for) gives exactly the
// cells, explore-time classes, robots and tasks worked out by hand below; the scenario it writes loads and
// runs; malformed files are named with their line; cut-off parts are dropped and said.
#include <gtest/gtest.h>

#include <fstream>

#include <cmath>

#include "helpers.hpp"
#include "hexswarm/io/rcrs_import.hpp"

namespace fs = std::filesystem;

namespace hexswarm {
namespace {

using testing::hexswarm_cli;
using testing::scratch;
using testing::scratch_file;
using testing::slurp;

const std::string kSmall = std::string(HEXSWARM_SOURCE_DIR) + "/tests/rcrs/small/";

bool has_note(const RcrsImport& city, const std::string& part) {
  for (const std::string& n : city.notes)
    if (n.find(part) != std::string::npos) return true;
  return false;
}

// The small city at 10 m cells: cell (0, 0)'s centre is half a cell in from the north-west corner, at
// (5, 25) m; a row is 8.66 m further south, odd rows 5 m further east; 6 columns and 3 rows have their
// first centre on the map (x 0-58, y 0-30). Row 0's centres at x = 5, 15, 25 lie in building 200
// (x 0-30), x = 35, 45, 55 in building 201 (x 30-58, two floors); row 1's at x = 10 ... 50 on the road
// (x 0-58), x = 60 off the map; row 2's at x = 5, 15 in building 202, the others outside every area. Floor area in a cell: a hexagon is 86.60 m^2; row 0's lose 1.04 m^2 at
// each of their tips (outside y 20-30), 84.53 m^2: at 5 m^2 a step, 17 steps (class h, [16, 22]) on one
// floor and 34 (j, [32, 44]) on two; (5, 0) also loses the strip x 58-60 (13.86 m^2): 2 x 70.67 m^2, 28
// steps (i, [23, 31]); row 2's lose 20.13 m^2 north of y = 10: 66.47 m^2, 13 steps (g, [11, 15]).
TEST(RcrsImport, SmallCityGivesTheCellsWorkedOutByHand) {
  const RcrsImport city = import_rcrs(kSmall + "map.gml", kSmall + "scenario.xml", RcrsOptions{});
  EXPECT_EQ(city.name, "small");
  ASSERT_EQ(city.width, 6);
  ASSERT_EQ(city.height, 3);
  EXPECT_EQ(city.rows, (std::vector<std::string>{"hhhjji", ".....#", "gg####"}));
  std::map<char, std::pair<int, int>> legend;
  for (const TerrainClass& t : city.legend) legend[t.symbol] = t.blocked ? std::pair{0, 0} : std::pair{t.min, t.max};
  EXPECT_EQ(legend, (std::map<char, std::pair<int, int>>{
                        {'.', {1, 1}}, {'#', {0, 0}}, {'g', {11, 15}}, {'h', {16, 22}}, {'i', {23, 31}}, {'j', {32, 44}}}));
  EXPECT_EQ(city.road_cells, 5);
  EXPECT_EQ(city.building_cells, 8);
  EXPECT_EQ(city.blocked_cells, 5);
  EXPECT_EQ(city.dropped_cells, 0);
}

// Agents start where scenario.xml puts them, on distinct cells: the road's centroid (29, 15) is nearest
// (2, 1); the second fire brigade and the police force take the nearest free cells from there (lowest id
// first among equals); the ambulance team starts in building 202 (its two cells equally near its
// centroid: the lower id). Tasks, one per area in the order the file first names it: building 200's two
// civilians (one ambulance team, the whole team; 2 x 10 steps), the road's civilian, building 201's fire
// (two fire brigades, 30 steps).
TEST(RcrsImport, SmallCityGivesTheRobotsAndTasksWorkedOutByHand) {
  const RcrsImport city = import_rcrs(kSmall + "map.gml", kSmall + "scenario.xml", RcrsOptions{});
  ASSERT_EQ(city.groups.size(), 3U);
  EXPECT_EQ(city.groups[0].type, "fire_brigade");
  EXPECT_EQ(city.groups[0].start, (std::vector<Offset>{{2, 1}, {2, 0}}));
  EXPECT_EQ(city.groups[1].type, "police_force");
  EXPECT_EQ(city.groups[1].start, (std::vector<Offset>{{3, 0}}));
  EXPECT_EQ(city.groups[2].type, "ambulance_team");
  EXPECT_EQ(city.groups[2].start, (std::vector<Offset>{{0, 2}}));
  ASSERT_EQ(city.tasks.size(), 3U);
  using Needs = std::vector<std::pair<std::string, int>>;
  EXPECT_EQ(city.tasks[0].cell, (Offset{1, 0}));
  EXPECT_EQ(city.tasks[0].needs, (Needs{{"ambulance_team", 1}}));
  EXPECT_EQ(city.tasks[0].duration, 20);
  EXPECT_EQ(city.tasks[1].cell, (Offset{2, 1}));
  EXPECT_EQ(city.tasks[1].duration, 10);
  EXPECT_EQ(city.tasks[2].cell, (Offset{4, 0}));
  EXPECT_EQ(city.tasks[2].needs, (Needs{{"fire_brigade", 2}}));
  EXPECT_EQ(city.tasks[2].duration, 30);
  // The fire station and the hydrant have no counterpart: listed, not dropped silently.
  EXPECT_TRUE(has_note(city, "not imported, no counterpart in hexswarm: 1 firestation, 1 hydrant"));
}

// With --civilians buried the fire stays a task, and the civilians lie one a cell, in the file's order:
// building 200's first on its cell (1, 0), the road's on its cell (2, 1), building 200's second on the
// nearest free cell to (1, 0), (0, 0) (lowest id of the free neighbours); each for one ambulance team.
TEST(RcrsImport, BuriedCiviliansLieOneACellNearTheirArea) {
  RcrsOptions options;
  options.buried_civilians = true;
  const RcrsImport city = import_rcrs(kSmall + "map.gml", kSmall + "scenario.xml", options);
  ASSERT_EQ(city.tasks.size(), 1U);
  EXPECT_EQ(city.tasks[0].cell, (Offset{4, 0}));
  ASSERT_EQ(city.civilians.size(), 3U);
  EXPECT_EQ(city.civilians[0].cell, (Offset{1, 0}));
  EXPECT_EQ(city.civilians[1].cell, (Offset{2, 1}));
  EXPECT_EQ(city.civilians[2].cell, (Offset{0, 0}));
  EXPECT_EQ(city.civilians[2].origin, "building 200");
  EXPECT_EQ(city.civilian_needs, (std::vector<std::pair<std::string, int>>{{"ambulance_team", 1}}));
  // The scenario written loads with them as its civilians, and every rescue ends, saved or dead.
  const Scenario s = testing::scenario_from(scenario_text(city, {"made by the test"}));
  EXPECT_EQ(s.civilians.cells, (std::vector<Offset>{{1, 0}, {2, 1}, {0, 0}}));
  const RunResult r = testing::run(s, "gebea");
  ASSERT_TRUE(r.civilians.has_value());
  EXPECT_EQ(r.civilians->total, 3);
  EXPECT_EQ(r.civilians->saved + r.civilians->dead, 3);
}

// With --fires spread building 201's fire is no task but a fire started on the building cell nearest
// its area's, (4, 0), for one fire brigade; the fire: section names the building characters with their
// cells' floor area, and the scenario written loads and burns.
TEST(RcrsImport, SpreadingFiresStartInTheirBuildings) {
  RcrsOptions options;
  options.spreading_fires = true;
  options.fire_starts = 1;
  const RcrsImport city = import_rcrs(kSmall + "map.gml", kSmall + "scenario.xml", options);
  ASSERT_TRUE(city.fire.has_value());
  for (const ImportedTask& t : city.tasks)
    for (const auto& [type, n] : t.needs) EXPECT_NE(type, "fire_brigade") << "the fire is no task";
  ASSERT_EQ(city.fire->starts.size(), 1U);
  EXPECT_EQ(city.fire->starts[0].first, (Offset{4, 0}));
  EXPECT_EQ(city.fire->starts[0].second, "building 201");
  ASSERT_FALSE(city.fire->buildings.empty());
  for (const ImportedBuilding& b : city.fire->buildings) {
    EXPECT_FALSE(b.cells.empty());
    EXPECT_GT(b.floor, 0.0);
    EXPECT_GT(b.walls, 0.0) << b.origin;
  }
  EXPECT_FALSE(has_note(city, "burning as wood")) << "the small city is all wood";
  const Scenario s = testing::scenario_from(scenario_text(city, {"made by the test"}));
  EXPECT_EQ(s.fire.starts, (std::vector<Offset>{{4, 0}}));
  EXPECT_EQ(s.fire.random_starts, 1);
  EXPECT_EQ(s.fire.needs, (std::vector<std::pair<std::string, int>>{{"fire_brigade", 1}}));
  const RunResult r = testing::run(s, "gebea");
  ASSERT_TRUE(r.buildings.has_value());
  EXPECT_GE(r.buildings->total - r.buildings->unburnt, 2);
}

// A building of steel or concrete burns as wood, and the import says so.
TEST(RcrsImport, BuildingsNotOfWoodAreNoted) {
  std::string gml = slurp(kSmall + "map.gml");
  gml.replace(gml.find("rcr:buildingcode=\"0\""), 20, "rcr:buildingcode=\"2\"");
  const fs::path dir = scratch("rcrs-concrete");
  fs::create_directories(dir);
  std::ofstream(dir / "map.gml") << gml;
  RcrsOptions options;
  options.spreading_fires = true;
  const RcrsImport city = import_rcrs((dir / "map.gml").string(), "", options);
  EXPECT_TRUE(has_note(city, "1 building of steel or concrete (rcr:buildingcode 1 or 2), burning as wood"));
}

// --config DIR: the sections take the folder's misc.cfg, resq-fire.cfg and ignition.cfg values, through
// their !include lines; a line that is no `key: value` is an error naming its file and line.
TEST(RcrsImport, AConfigFolderSetsTheCiviliansAndFiresParameters) {
  const fs::path dir = scratch("rcrs-config");
  fs::create_directories(dir);
  auto write = [&](const char* name, const std::string& text) { std::ofstream(dir / name) << text; };
  write("common.cfg", "# shared\nresq-fire.gamma: 0.3\n");
  write("misc.cfg", "!include common.cfg\nmisc.buriedness.wood.partial.value: 10\nmisc.buriedness.wood.all.value: 40\n"
                    "misc.injury.bury.critical: 200\n");
  write("resq-fire.cfg", "!include common.cfg\nresq-fire.wooden_ignition: 50.0\nresq-fire.cell_size: 4000\n");
  write("ignition.cfg", "ignition.random.lambda: 0.5\n");
  RcrsOptions options;
  options.buried_civilians = options.spreading_fires = true;
  options.config_dir = dir.string();
  const RcrsImport city = import_rcrs(kSmall + "map.gml", kSmall + "scenario.xml", options);
  const Scenario s = testing::scenario_from(scenario_text(city, {"made by the test"}));
  EXPECT_EQ(s.civilians.buriedness_min, 10);
  EXPECT_EQ(s.civilians.buriedness_max, 40);
  EXPECT_EQ(s.civilians.injury_damage[2], 200);
  EXPECT_EQ(s.civilians.injury_damage[0], 3) << "keys the folder does not set keep their defaults";
  EXPECT_EQ(s.fire.ignition_point, 50.0);
  EXPECT_EQ(s.fire.air_cell_size, 4.0) << "resq-fire's mm, as m";
  EXPECT_EQ(s.fire.gamma, 0.3) << "through !include";
  EXPECT_EQ(s.fire.ignition_lambda, 0.5);
  write("ignition.cfg", "ignition.random.lambda 0.5\n");
  try {
    import_rcrs(kSmall + "map.gml", kSmall + "scenario.xml", options);
    ADD_FAILURE() << "a bad line was taken";
  } catch (const ImportError& e) {
    EXPECT_NE(std::string(e.what()).find("ignition.cfg:1: error: expected 'key: value'"), std::string::npos) << e.what();
  }
}

TEST(RcrsImport, RefugesCanBeTheStart) {
  RcrsOptions o;
  o.start = RcrsStart::Refuges;
  const RcrsImport city = import_rcrs(kSmall + "map.gml", kSmall + "scenario.xml", o);
  // Building 202, the refuge, stands for (0, 2); then the nearest free cells, nearest first and lowest
  // id among equals: (0, 1) and (1, 2) one step away, (0, 0) of the three two steps away.
  std::vector<Offset> starts;
  for (const ImportedGroup& g : city.groups) starts.insert(starts.end(), g.start.begin(), g.start.end());
  EXPECT_EQ(starts, (std::vector<Offset>{{0, 2}, {0, 1}, {1, 2}, {0, 0}}));
}

TEST(RcrsImport, TheTeamCanStartInALineForParallelAlignment) {
  RcrsOptions o;
  o.start = RcrsStart::Line;
  const RcrsImport city = import_rcrs(kSmall + "map.gml", kSmall + "scenario.xml", o);
  const Scenario s = testing::scenario_from(scenario_text(city, {}));
  EXPECT_EQ(s.start, StartMode::Line);
  ASSERT_EQ(s.groups.size(), 3U);
  EXPECT_EQ(s.groups[0].count, 2);
  EXPECT_FALSE(s.groups[0].own_start);
}

// --clip keeps a window of the map: building 202 (south of y = 10) and what stands on it are left out.
TEST(RcrsImport, ClipKeepsAWindowAndSaysWhatItLeftOut) {
  RcrsOptions o;
  o.clip = MapWindow{0, 12, 58, 30};
  const RcrsImport city = import_rcrs(kSmall + "map.gml", kSmall + "scenario.xml", o);
  EXPECT_EQ(city.rows, (std::vector<std::string>{"hhhjji", ".....#"}));
  EXPECT_EQ(city.buildings, 2);
  EXPECT_TRUE(has_note(city, "outside --clip, not imported: 1 ambulanceteam, 1 refuge")) << city.notes.front();
  // Without an ambulance team the civilians cannot be rescued: said, not made into unsolvable tasks.
  EXPECT_TRUE(has_note(city, "3 civilians not imported: the team has no ambulance team"));
  ASSERT_EQ(city.tasks.size(), 1U);
  EXPECT_EQ(city.tasks[0].needs, (std::vector<std::pair<std::string, int>>{{"fire_brigade", 2}}));
  o.clip = MapWindow{100, 0, 200, 10};
  EXPECT_THROW(import_rcrs(kSmall + "map.gml", "", o), ImportError);
}

// The scenario file loads with the ordinary reader: its terrain gives each cell its class's explore
// time, its blocked cells are blocked, and a run finishes with every task solved.
TEST(RcrsImport, TheScenarioLoadsAndRuns) {
  const RcrsImport city = import_rcrs(kSmall + "map.gml", kSmall + "scenario.xml", RcrsOptions{});
  const Scenario s = testing::scenario_from(scenario_text(city, {"made by the test"}));
  EXPECT_EQ(s.robot_count(), 4);
  EXPECT_EQ(s.tasks.size(), 3U);
  const HexMap map = build_map(s);
  EXPECT_EQ(map.passable_count(), 13);
  const std::vector<int> times = explore_times(s, map);
  EXPECT_EQ(times[map.id({0, 1})], 1);
  EXPECT_GE(times[map.id({3, 0})], 32);
  EXPECT_LE(times[map.id({3, 0})], 44);
  EXPECT_GE(times[map.id({0, 2})], 11);
  EXPECT_LE(times[map.id({0, 2})], 15);
  // The motion level is in the city's metres: 10 m between cell centres.
  EXPECT_NEAR(s.motion.cell_radius * std::sqrt(3.0), 10.0, 1e-4);
  const RunResult r = testing::run(s, "gebea");
  EXPECT_TRUE(r.completed);
  const auto j = testing::summary(r);
  EXPECT_EQ(j["tasks_solved"].get<int>(), 3) << j["tasks"].dump();
}

// Two buildings 30 m apart: at 10 m cells the smaller one's cells are cut off, dropped and said.
TEST(RcrsImport, CutOffPartsAreDroppedAndSaid) {
  const std::string gml = R"(<?xml version="1.0"?>
<rcr:map xmlns:rcr="urn:roborescue:map:gml" xmlns:gml="http://www.opengis.net/gml" xmlns:xlink="http://www.w3.org/1999/xlink">
  <rcr:nodelist>
    <gml:Node gml:id="1"><gml:pointProperty><gml:Point><gml:coordinates>0,0</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="2"><gml:pointProperty><gml:Point><gml:coordinates>40,0</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="3"><gml:pointProperty><gml:Point><gml:coordinates>40,30</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="4"><gml:pointProperty><gml:Point><gml:coordinates>0,30</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="5"><gml:pointProperty><gml:Point><gml:coordinates>70,0</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="6"><gml:pointProperty><gml:Point><gml:coordinates>80,0</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="7"><gml:pointProperty><gml:Point><gml:coordinates>80,10</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
    <gml:Node gml:id="8"><gml:pointProperty><gml:Point><gml:coordinates>70,10</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>
  </rcr:nodelist>
  <rcr:edgelist>
    <gml:Edge gml:id="11"><gml:directedNode orientation="-" xlink:href="#1"/><gml:directedNode orientation="+" xlink:href="#2"/></gml:Edge>
    <gml:Edge gml:id="12"><gml:directedNode orientation="-" xlink:href="#2"/><gml:directedNode orientation="+" xlink:href="#3"/></gml:Edge>
    <gml:Edge gml:id="13"><gml:directedNode orientation="-" xlink:href="#3"/><gml:directedNode orientation="+" xlink:href="#4"/></gml:Edge>
    <gml:Edge gml:id="14"><gml:directedNode orientation="-" xlink:href="#4"/><gml:directedNode orientation="+" xlink:href="#1"/></gml:Edge>
    <gml:Edge gml:id="15"><gml:directedNode orientation="-" xlink:href="#5"/><gml:directedNode orientation="+" xlink:href="#6"/></gml:Edge>
    <gml:Edge gml:id="16"><gml:directedNode orientation="-" xlink:href="#6"/><gml:directedNode orientation="+" xlink:href="#7"/></gml:Edge>
    <gml:Edge gml:id="17"><gml:directedNode orientation="-" xlink:href="#7"/><gml:directedNode orientation="+" xlink:href="#8"/></gml:Edge>
    <gml:Edge gml:id="18"><gml:directedNode orientation="-" xlink:href="#8"/><gml:directedNode orientation="+" xlink:href="#5"/></gml:Edge>
  </rcr:edgelist>
  <rcr:buildinglist>
    <rcr:building gml:id="100"><gml:Face rcr:floors="1">
      <gml:directedEdge orientation="+" xlink:href="#11"/><gml:directedEdge orientation="+" xlink:href="#12"/>
      <gml:directedEdge orientation="+" xlink:href="#13"/><gml:directedEdge orientation="+" xlink:href="#14"/>
    </gml:Face></rcr:building>
    <rcr:building gml:id="101"><gml:Face rcr:floors="1">
      <gml:directedEdge orientation="-" xlink:href="#18"/><gml:directedEdge orientation="-" xlink:href="#17"/>
      <gml:directedEdge orientation="-" xlink:href="#16"/><gml:directedEdge orientation="-" xlink:href="#15"/>
    </gml:Face></rcr:building>
  </rcr:buildinglist>
  <rcr:roadlist/>
</rcr:map>
)";
  const RcrsImport city = import_rcrs(scratch_file("cut.gml", gml).string(), "", RcrsOptions{});
  EXPECT_GT(city.dropped_cells, 0);
  EXPECT_TRUE(has_note(city, "dropped 1 part cut off from the largest")) << city.notes.front();
  // Which part: building 101 (x 70-80, y 0-10); the grid's first centre is at (5, 25), a row 8.66 m further
  // south, so its only cell centres are those of row 2 (y = 7.68) at x = 75.
  EXPECT_TRUE(has_note(city, "the parts dropped: 1 cell from (75, 8) m")) << city.notes[1];
  // Every kept cell is in building 100 (x 0-40), none east of it.
  int kept = 0;
  for (const std::string& row : city.rows)
    for (std::size_t col = 0; col < row.size(); ++col)
      if (row[col] != '#') {
        ++kept;
        EXPECT_LT(col, 5U) << row;
      }
  EXPECT_EQ(kept, city.building_cells);
  EXPECT_TRUE(has_note(city, "no agents were placed"));
}

// A malformed file is named with the line of the fault.
std::string import_error(const std::string& gml, const std::string& scenario = "") {
  const fs::path map = scratch_file("bad.gml", gml);
  const fs::path placement = scenario.empty() ? fs::path() : scratch_file("bad.xml", scenario);
  try {
    import_rcrs(map.string(), placement.string(), RcrsOptions{});
  } catch (const ImportError& e) {
    return e.what();
  }
  return "no error";
}

TEST(RcrsImport, MalformedFilesAreNamedWithTheirLine) {
  const std::string small = slurp(kSmall + "map.gml");
  const std::string bad = scratch("bad.gml").string();
  EXPECT_EQ(import_error("<?xml version=\"1.0\"?>\n<rcr:map>\n  <rcr:nodelist>\n</rcr:map>\n"),
            bad + ":4: error: not well-formed XML: Start-end tags mismatch");
  EXPECT_EQ(import_error("<?xml version=\"1.0\"?>\n<Topology>\n</Topology>\n"),
            bad + ":2: error: this is the RCRSGML 1.0 layout of 2010 (root <Topology>); hexswarm reads the <rcr:map> "
                  "layout of rcrs-server's maps/<city>/map/map.gml");
  // An outline whose edges do not join: building 200's second edge replaced by one elsewhere.
  std::string broken = small;
  const std::string second = "<gml:directedEdge orientation=\"+\" xlink:href=\"#1001\"/>";
  const std::size_t at = broken.find(second);
  ASSERT_NE(at, std::string::npos);
  broken.replace(at, second.size(), "<gml:directedEdge orientation=\"+\" xlink:href=\"#1008\"/>");
  const int line = 1 + static_cast<int>(std::count(broken.begin(), broken.begin() + static_cast<long>(at), '\n'));
  const std::string message = import_error(broken);
  EXPECT_EQ(message.rfind(bad + ":" + std::to_string(line) + ": error: the outline is broken: edge 1008", 0), 0U)
      << message;
  // A scenario entity on an id the map does not have.
  const std::string scenario =
      "<?xml version=\"1.0\"?>\n<scenario:scenario xmlns:scenario=\"urn:roborescue:map:scenario\">\n"
      "  <scenario:civilian scenario:location=\"200\"/>\n  <scenario:civilian scenario:location=\"999\"/>\n"
      "</scenario:scenario>\n";
  EXPECT_EQ(import_error(small, scenario), scratch("bad.xml").string() +
                                               ":4: error: civilian at 999: no building, road or space of " + bad +
                                               " has that id");
}

// The shipped cities run to the end with every strategy: every cell explored, every task solved.
TEST(RcrsImport, ShippedCitiesCompleteWithEveryStrategy) {
  for (const char* city : {"rcrs/test.yaml", "rcrs/sakae.yaml"}) {
    for (const auto& strategy : testing::components().strategy_names()) {
      const Scenario s = testing::shipped(city);
      const RunResult r = testing::run(s, strategy);
      EXPECT_TRUE(r.completed) << city << " " << strategy << ": " << r.status;
      EXPECT_EQ(r.cells_explored, r.cells_total) << city << " " << strategy;
      EXPECT_GE(r.completion_time, r.lower_bound) << city << " " << strategy;
      const auto j = testing::summary(r);
      EXPECT_EQ(j["tasks_solved"], j["tasks_total"]) << city << " " << strategy;
    }
  }
}

// The binary: a scenario file written whole, and for a bad input exit 2 with nothing written.
TEST(RcrsImport, TheTestCitysBuriedCiviliansAreSavedOrDeadWithEveryStrategyAndAllocation) {
  for (const char* allocation : {"roaming", "oracle"}) {
    for (const auto& strategy : testing::components().strategy_names()) {
      const Scenario s = testing::shipped("rcrs/test_civilians.yaml", {{"task_allocation", allocation}});
      const RunResult r = testing::run(s, strategy);
      const std::string what = strategy + " under " + allocation;
      EXPECT_TRUE(r.completed) << what << ": " << r.status;
      ASSERT_TRUE(r.civilians.has_value()) << what;
      EXPECT_EQ(r.civilians->total, 5) << what;
      EXPECT_EQ(r.civilians->saved + r.civilians->dead, 5) << what;
      // A rescue ends once, saved or dead; one that ends saved, after its discovery.
      for (const TaskOutcome& t : r.tasks->tasks) {
        EXPECT_NE(t.solved_at >= 0, t.expired_at >= 0) << what;
        if (t.solved_at >= 0) {
          EXPECT_GE(t.solved_at, t.found_at) << what;
        }
      }
    }
  }
}

TEST(RcrsImport, TheTestCitysFiresEndWithEveryStrategyAndAllocation) {
  for (const char* allocation : {"roaming", "oracle"}) {
    for (const auto& strategy : testing::components().strategy_names()) {
      const Scenario s = testing::shipped("rcrs/test_disaster.yaml", {{"task_allocation", allocation}});
      ASSERT_EQ(s.fire.random_starts, 2);
      const RunResult r = testing::run(s, strategy);
      const std::string what = strategy + " under " + allocation;
      EXPECT_TRUE(r.completed) << what << ": " << r.status;
      ASSERT_TRUE(r.buildings.has_value()) << what;
      EXPECT_EQ(r.buildings->burning, 0) << what << ": a run ends once no building burns";
      EXPECT_GE(r.buildings->total - r.buildings->unburnt, 2) << what;
      int fires = 0;
      for (const TaskOutcome& t : r.tasks->tasks) {
        if (t.kind != TaskKind::Fire) continue;
        ++fires;
        EXPECT_NE(t.solved_at >= 0, t.expired_at >= 0) << what << ": a fire's task ends once, put out or not";
        if (t.solved_at >= 0) {
          EXPECT_GE(t.solved_at, t.found_at) << what;
        }
      }
      EXPECT_GE(fires, 2) << what;
      EXPECT_EQ(r.civilians->saved + r.civilians->dead, 5) << what;
    }
  }
}

TEST(RcrsImport, CommandLineWritesTheScenarioOrNothing) {
  const fs::path out = scratch("small.yaml");
  const auto ok = hexswarm_cli("import rcrs " + kSmall + "map.gml --scenario " + kSmall + "scenario.xml --out " +
                               out.string());
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.err.find("import: not imported, no counterpart in hexswarm: 1 firestation, 1 hydrant"),
            std::string::npos)
      << ok.err;
  const std::string text = slurp(out);
  EXPECT_NE(text.find("BSD 3-Clause License"), std::string::npos);
  EXPECT_NE(text.find("# What the import noted:"), std::string::npos);
  const auto run = hexswarm_cli("run " + out.string() + " --out " + scratch("small-run").string());
  EXPECT_EQ(run.code, 0) << run.err;
  // And at the motion level, with no contact.
  const auto valid = hexswarm_cli("validate " + out.string());
  EXPECT_EQ(valid.code, 0) << valid.out << valid.err;

  const fs::path bad_out = scratch("bad.yaml");
  const fs::path bad = scratch_file("bad.gml", "<?xml version=\"1.0\"?>\n<rcr:map>\n");
  const auto refused = hexswarm_cli("import rcrs " + bad.string() + " --out " + bad_out.string());
  EXPECT_EQ(refused.code, 2);
  EXPECT_EQ(refused.err.rfind(bad.string() + ":", 0), 0U) << refused.err;
  EXPECT_FALSE(fs::exists(bad_out));
  EXPECT_FALSE(fs::exists(bad_out.string() + ".tmp"));
}

TEST(RcrsImport, AGzippedMapIsReadAsRcrsServerShipsIt) {
  // The shipped sources are gzipped: the import reads map.gml.gz as the same map as its gunzipped text.
  const fs::path dir = scratch("gz_city");
  fs::create_directories(dir);
  const std::string gz = std::string(HEXSWARM_SOURCE_DIR) + "/scenarios/rcrs/sources/test/map.gml.gz";
  ASSERT_EQ(std::system(("gunzip -c '" + gz + "' > '" + (dir / "map.gml").string() + "'").c_str()), 0);
  const testing::Outcome a = hexswarm_cli("import rcrs " + gz + " --cell 5 --name test");
  const testing::Outcome b = hexswarm_cli("import rcrs " + (dir / "map.gml").string() + " --cell 5 --name test");
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  auto uncommented = [](const std::string& text) {
    std::string out;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
      if (line.rfind("#", 0) != 0) out += line + "\n";
    return out;
  };
  EXPECT_FALSE(uncommented(a.out).empty());
  EXPECT_EQ(uncommented(a.out), uncommented(b.out));
}

}  // namespace
}  // namespace hexswarm
