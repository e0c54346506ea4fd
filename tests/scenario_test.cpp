#include <gtest/gtest.h>

#include "helpers.hpp"

namespace hexswarm {
namespace {

std::string error_of(const std::string& yaml, const std::vector<Override>& overrides = {}) {
  try {
    testing::scenario_from(yaml, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

const char* kGood = "map: {width: 8, height: 6}\nrobots: {count: 3}\n";
const char* kTyped = "map: {width: 8, height: 6}\nrobots: [{type: digger, count: 7}, {type: medic, count: 1}]\n";

TEST(Scenario, ReadsTheContractKeys) {
  const Scenario s = testing::shipped("paper_fig4.yaml");
  EXPECT_EQ(s.name, "paper-fig4");
  EXPECT_EQ(s.width, 20);
  EXPECT_EQ(s.robot_count(), 10);
  EXPECT_EQ(s.start, StartMode::Line);
  EXPECT_EQ(s.explore_max, 30);
  EXPECT_EQ(s.comm.range, 1);
  EXPECT_EQ(s.comm.share, Share::Network);
  EXPECT_EQ(s.strategy, "gebea");
}

TEST(Scenario, UnknownKeyNamesLineColumnAndSuggests) {
  const std::string e = error_of("map: {width: 8, height: 6}\nrobots:\n  count: 3\n  strat: line\n");
  EXPECT_EQ(e, "test.yaml:4:3: error: robots.strat: unknown key 'strat'; did you mean 'start'?");
  EXPECT_EQ(error_of(std::string(kGood) + "comm: {rnage: 2}\n"),
            "test.yaml:3:8: error: comm.rnage: unknown key 'rnage'; did you mean 'range'?");
}

TEST(Scenario, KeyInTheWrongSectionSuggestsTheSectionThatHasIt) {
  EXPECT_EQ(error_of(std::string(kGood) + "explore_time: [1, 5]\n"),
            "test.yaml:3:1: error: explore_time: unknown key 'explore_time'; did you mean 'map.explore_time'?");
  EXPECT_EQ(error_of(std::string(kGood) + "comm: {consult: off}\n"),
            "test.yaml:3:8: error: comm.consult: unknown key 'consult'; did you mean 'gebea.consult'?");
  // A near spelling in the same section comes first; a key no section has gets no suggestion.
  EXPECT_EQ(error_of(std::string(kGood) + "comm: {rnage: 2}\n"),
            "test.yaml:3:8: error: comm.rnage: unknown key 'rnage'; did you mean 'range'?");
  EXPECT_EQ(error_of(std::string(kGood) + "comm: {zzzzzz: 2}\n"),
            "test.yaml:3:8: error: comm.zzzzzz: unknown key 'zzzzzz'");
}

TEST(Scenario, AQuotedNumberOrFlagIsTextAndRefused) {
  EXPECT_EQ(error_of("map: {width: \"8\", height: 6}\nrobots: {count: 3}\n"),
            "test.yaml:1:14: error: map.width: expected an integer, got the quoted text \"8\"; write it without quotes");
  EXPECT_EQ(error_of(std::string(kGood) + "comm: {loss: '0.1'}\n"),
            "test.yaml:3:14: error: comm.loss: expected a number, got the quoted text \"0.1\"; write it without quotes");
  EXPECT_EQ(error_of(kGood, {parse_override("render.cell_ids=\"true\"")}),
            "--set render.cell_ids: error: expected true or false, got the quoted text \"true\"; write it without quotes");
  // Unquoted, each is what it says; a quoted word stays a word.
  EXPECT_EQ(testing::scenario_from("map: {width: 8, height: 6}\nrobots: {count: 3}\nname: \"42\"\n").name, "42");
}

TEST(Scenario, EveryBadKeyOfTheSectionsIsReportedAtOnce) {
  EXPECT_EQ(error_of("map: {width: 8, heigth: 6}\nrobots: {count: 3}\ncomm: {range: 0, loss: 2}\n"
                     "gebea: {consult: maybe}\n"),
            "test.yaml:1:17: error: map.heigth: unknown key 'heigth'; did you mean 'height'?\n"
            "test.yaml:1:6: error: map.height: missing required key\n"
            "test.yaml:3:15: error: comm.range: must be between 1 and 64, got 0\n"
            "test.yaml:3:24: error: comm.loss: must be at least 0 and below 1, got 2\n"
            "test.yaml:4:18: error: gebea.consult: unknown value 'maybe'; expected one of: off, alarm, alarm_at_target");
  // Overrides are named as such among them.
  EXPECT_EQ(error_of(kGood, {parse_override("comm.range=0"), parse_override("render.every=x")}),
            "--set comm.range: error: must be between 1 and 64, got 0\n"
            "--set render.every: error: expected an integer");
}

TEST(Scenario, AKeyGivenTwiceIsAnErrorNamingBothLines) {
  EXPECT_EQ(error_of("map: {width: 8, height: 6}\nrobots: {count: 3}\nmap: {width: 9, height: 6}\n"),
            "test.yaml:3:1: error: map: given twice, here and on line 1");
  EXPECT_EQ(error_of("map:\n  width: 8\n  height: 6\n  width: 9\nrobots: {count: 3}\n"),
            "test.yaml:4:3: error: map.width: given twice, here and on line 2");
  EXPECT_EQ(error_of("map: {width: 8, height: 6}\nrobots: [{type: digger, count: 3}]\n"
                     "tasks: [{cell: [1, 1], needs: {digger: 1, digger: 2}}]\n"),
            "test.yaml:3:43: error: tasks.needs.digger: given twice, here and on line 3");
  EXPECT_EQ(error_of(std::string(kGood) + "? [a, b]\n: 1\n"), "test.yaml:3:3: error: a key must be a single word");
}

TEST(Scenario, ATaskThatNoTeamCouldSolveIsRefusedAtLoad) {
  const std::string team = "map: {width: 8, height: 6}\nrobots: [{type: digger, count: 1}, {type: medic, count: 2}]\n";
  // A type no group declares is a typo: the nearest declared type is suggested.
  EXPECT_EQ(error_of(team + "tasks: [{cell: [1, 1], needs: {diger: 1}}]\n"),
            "test.yaml:3:32: error: tasks.needs: no robot group has the type 'diger'; did you mean 'digger'?");
  EXPECT_EQ(error_of(team + "tasks: [{cell: [1, 1], needs: {wizard: 1}}]\n"),
            "test.yaml:3:32: error: tasks.needs: no robot group has the type 'wizard'; the team's types: digger, "
            "medic");
  // More robots of a type than the whole team has.
  EXPECT_EQ(error_of(team + "tasks: [{cell: [1, 1], needs: {digger: 2}}]\n"),
            "test.yaml:3:40: error: tasks.needs: needs 2 robots of type 'digger', but the team has 1: the task "
            "could never be solved");
  EXPECT_EQ(error_of(team + "random_tasks: {count: 2, needs: {medic: 3}}\n"),
            "test.yaml:3:41: error: random_tasks.needs: needs 3 robots of type 'medic', but the team has 2: the "
            "task could never be solved");
  EXPECT_EQ(error_of(team + "tasks: [{cell: [1, 1], needs: {digger: 1, medic: 2}}]\n"), "");
}

TEST(Scenario, AReversedRangeAndAnUnclosedBracketAreSaidAsSuch) {
  EXPECT_EQ(error_of("map: {width: 8, height: 6, explore_time: [20, 1]}\nrobots: {count: 3}\n"),
            "test.yaml:1:47: error: map.explore_time: the max, 1, is below the min, 20: write [min, max]");
  // yaml-cpp notices the missing brace on the next line; the message says where it was opened.
  EXPECT_EQ(error_of("map: {width: 8, height: 6}\nrobots: {count: 3\ncomm: {range: 2}\n"),
            "test.yaml:3:5: error: end of map flow not found; the '{' opened at line 2, column 9 is not closed");
  // Brackets inside quotes and comments do not count.
  EXPECT_EQ(error_of("name: \"a {b\"  # [c\nmap: {width: 8, height: 6}\nrobots: {count: 3\ncomm: {range: 2}\n"),
            "test.yaml:4:5: error: end of map flow not found; the '{' opened at line 3, column 9 is not closed");
}

TEST(Scenario, BadValuesAreNamed) {
  EXPECT_EQ(error_of("map: {width: -3, height: 6}\nrobots: {count: 3}\n"),
            "test.yaml:1:14: error: map.width: must be between 1 and 4096, got -3");
  EXPECT_EQ(error_of("map: {width: ten, height: 6}\nrobots: {count: 3}\n"),
            "test.yaml:1:14: error: map.width: expected an integer");
  EXPECT_EQ(error_of(std::string(kGood) + "strategy: gebae\n"),
            "test.yaml:3:11: error: strategy: unknown value 'gebae'; did you mean 'gebea'?");
  EXPECT_EQ(error_of(std::string(kGood) + "comm: {loss: 1.5}\n"),
            "test.yaml:3:14: error: comm.loss: must be at least 0 and below 1, got 1.5");
  EXPECT_NE(error_of("map: {width: 8, height: 6, explore_time: [5, 2]}\nrobots: {count: 3}\n").find("map.explore_time"),
            std::string::npos);
  EXPECT_NE(error_of("map: {width: 2, height: 2}\nrobots: {count: 5}\n").find("do not fit"), std::string::npos);
  EXPECT_NE(error_of("map: {width: 8, height: 6}\nrobots: {count: 2, start: [[0, 0]]}\n").find("lists 1 cells for 2"),
            std::string::npos);
  EXPECT_NE(error_of("map: {width: 8, height: 6, blocked: [[9, 1]]}\nrobots: {count: 2}\n").find("map.blocked"),
            std::string::npos);
  EXPECT_NE(error_of("robots: {count: 2}\n").find("missing required key 'map'"), std::string::npos);
  EXPECT_EQ(error_of(std::string(kGood) + "name: [1, [2]]\n"),
            "test.yaml:3:7: error: name: expected a single word or number");
}

TEST(Scenario, SyntaxErrorHasLineAndColumn) {
  const std::string e = error_of("map: {width: 8, height: 6\nrobots: {count: 3}\n");
  EXPECT_EQ(e.rfind("test.yaml:", 0), 0U) << e;
  EXPECT_NE(e.find(": error: "), std::string::npos);
}

TEST(Scenario, TasksAreReadAndBadOnesNamed) {
  const Scenario s = testing::scenario_from(std::string(kTyped) +
                                            "tasks: [{cell: [3, 2], needs: {digger: 2, medic: 1}, duration: 5}]\n");
  ASSERT_EQ(s.tasks.size(), 1U);
  EXPECT_EQ(s.tasks[0].cell, (Offset{3, 2}));
  EXPECT_EQ(s.tasks[0].size(), 3);
  EXPECT_EQ(s.tasks[0].duration, 5);
  EXPECT_EQ(s.tasks[0].appears, 0);  // there from the start unless told
  EXPECT_EQ(testing::scenario_from(std::string(kTyped) + "tasks: [{cell: [3, 2], needs: {digger: 1}, appears: 40}]\n")
                .tasks[0]
                .appears,
            40);
  EXPECT_NE(error_of(std::string(kTyped) + "tasks: [{cell: [3, 2], needs: {digger: 1}, appears: -1}]\n")
                .find("tasks.appears"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kTyped) + "random_tasks: {count: 2, needs: {digger: 1}, appears: [50, 10]}\n")
                .find("random_tasks.appears"),
            std::string::npos);
  EXPECT_NE(
      error_of(std::string(kTyped) + "tasks: [{cell: [1, 1], duration: 5}]\n").find("a task needs cell and needs"),
      std::string::npos);
  EXPECT_NE(error_of(std::string(kTyped) + "tasks: [{cell: [1, 1], needs: {digger: 2}, durations: 5}]\n")
                .find("did you mean 'duration'?"),
            std::string::npos);
  // A corner cell's site holds the cell and its 2 or 3 neighbours: 7 robots cannot work there.
  EXPECT_NE(error_of(std::string(kTyped) + "tasks: [{cell: [0, 0], needs: {digger: 7}}]\n")
                .find("tasks.needs: needs 7 robots, but the site of this cell"),
            std::string::npos);
}

TEST(Scenario, OverridesApplyAndAreNamedInErrors) {
  const Scenario s =
      testing::scenario_from(kGood, {parse_override("robots.count=5"), parse_override("comm.share=global"),
                                     parse_override("map.explore_time=[2, 4]")});
  EXPECT_EQ(s.robot_count(), 5);
  EXPECT_EQ(s.comm.share, Share::Global);
  EXPECT_EQ(s.explore_min, 2);
  EXPECT_EQ(error_of(kGood, {parse_override("map.widht=4")}),
            "--set map.widht: error: unknown key 'widht'; did you mean 'width'?");
  EXPECT_EQ(error_of(kGood, {parse_override("map.width=0")}),
            "--set map.width: error: must be between 1 and 4096, got 0");
  EXPECT_THROW(parse_override("novalue"), ScenarioError);
}

TEST(Scenario, UnreachableCellsAreRejected) {
  // Cell (0,0) walled in by its two neighbours: such a scenario is not read at all.
  EXPECT_THROW(testing::scenario_from(
                   "map: {width: 6, height: 6, blocked: [[1, 0], [0, 1]]}\nrobots: {count: 2, start: center}\n"),
               ScenarioError);
}

TEST(Scenario, ARunRefusesTheSiteOfAnotherMapOrTeam) {
  // The site comes with the scenario read; a scenario changed after reading needs a new one.
  const LoadedScenario loaded = parse_scenario("map: {width: 6, height: 4}\nrobots: {count: 3}\n", "test.yaml", {},
                                               testing::components());
  EXPECT_EQ(loaded.site->starts, start_cells(loaded.scenario, loaded.site->map));
  EXPECT_NO_THROW(check_site_fits(loaded.scenario, *loaded.site));
  Scenario wider = loaded.scenario;
  wider.width = 7;
  EXPECT_THROW(check_site_fits(wider, *loaded.site), std::logic_error);
  Scenario bigger_team = loaded.scenario;
  bigger_team.groups.front().count = 4;
  EXPECT_TRUE(testing::run(bigger_team, "gebea").completed);  // on a site of its own
  auto st = make_strategy(testing::components(), bigger_team, "gebea");
  EXPECT_THROW(run_grid(bigger_team, *loaded.site, *st), std::logic_error);
}

TEST(Scenario, StartModes) {
  const Scenario line = testing::scenario_from("map: {width: 5, height: 3}\nrobots: {count: 4, start: line}\n");
  const HexMap m = build_map(line);
  EXPECT_EQ(start_cells(line, m), (std::vector<CellId>{0, 5, 10, 1}));  // down the west edge, then the next column
  const Scenario corner = testing::scenario_from("map: {width: 5, height: 3}\nrobots: {count: 3}\n");
  const auto c = start_cells(corner, m);
  EXPECT_EQ(c.front(), 0);
  for (CellId x : c) EXPECT_LE(m.distance(0, x), 1);
  const Scenario center = testing::scenario_from("map: {width: 5, height: 3}\nrobots: {count: 1, start: center}\n");
  EXPECT_EQ(start_cells(center, m), (std::vector<CellId>{m.id({2, 1})}));
}

TEST(Scenario, ATypedTeamChoosesItsStartForTheTeamOrPerGroup) {
  // The whole team's start, with its groups listed under it.
  const Scenario team = testing::scenario_from(
      "map: {width: 5, height: 3}\nrobots: {start: line, groups: [{type: scout, count: 2}, {type: medic, count: "
      "2}]}\n");
  const HexMap m = build_map(team);
  EXPECT_EQ(team.robot_type(3), "medic");
  EXPECT_EQ(start_cells(team, m), (std::vector<CellId>{0, 5, 10, 1}));  // as one line
  // A start per group: the scouts in the centre, the medics in the corner, the diggers in a line.
  const Scenario own = testing::scenario_from(
      "map: {width: 5, height: 3}\nrobots: [{type: scout, count: 1, start: center}, {type: medic, count: 2},\n"
      "  {type: digger, count: 2, start: line}]\n");
  const auto cells = start_cells(own, m);
  ASSERT_EQ(cells.size(), 5U);
  EXPECT_EQ(cells[0], m.id({2, 1}));
  EXPECT_EQ(cells[1], 0);   // the corner, for the team's default start
  EXPECT_EQ(cells[3], 5);   // the line, without cell 0 (taken) and
  EXPECT_EQ(cells[4], 10);  // the corner's second cell
  EXPECT_NE(cells[2], 5);
  // Listed cells, one per robot of the group.
  const Scenario listed = testing::scenario_from(
      "map: {width: 5, height: 3}\nrobots: [{type: scout, count: 2, start: [[4, 2], [3, 2]]}, {type: medic, count: "
      "1}]\n");
  EXPECT_EQ(start_cells(listed, m), (std::vector<CellId>{m.id({4, 2}), m.id({3, 2}), 0}));
  EXPECT_EQ(error_of("map: {width: 5, height: 3}\nrobots: [{type: scout, count: 2, start: [[4, 2]]}]\n"),
            "test.yaml:2:41: error: robots.start: lists 1 cells for 2 robots");
  EXPECT_EQ(error_of("map: {width: 5, height: 3}\nrobots: {count: 2, groups: [{type: scout, count: 1}]}\n"),
            "test.yaml:2:9: error: robots: give either count and type, or groups, not both");
  // --set on a list of groups says how a typed team gives its start.
  EXPECT_EQ(error_of("map: {width: 5, height: 3}\nrobots: [{type: scout, count: 2}]\n", {{"robots.start", "line"}}),
            "--set robots.start: error: robots is a list, so it has no key 'start'; a typed team gives its start as "
            "robots: {start: line, groups: [...]}, or a start in each group");
  const Scenario set = testing::scenario_from(
      "map: {width: 5, height: 3}\nrobots: {groups: [{type: scout, count: 2}]}\n", {{"robots.start", "line"}});
  EXPECT_EQ(set.start, StartMode::Line);
}

// map.terrain: each character a cell, the legend its explore time or blocked.
const char* const kTerrain = R"(map:
  width: 4
  height: 3
  terrain:
    legend: {'.': [1, 1], '#': blocked, b: [40, 50]}
    rows:
      - "..bb"
      - ".#b."
      - "...."
robots: {count: 2}
)";

TEST(Scenario, TerrainGivesEachCellItsExploreTimeOrBlocksIt) {
  const Scenario s = testing::scenario_from(kTerrain);
  const HexMap map = build_map(s);
  EXPECT_EQ(map.passable_count(), 11);
  EXPECT_TRUE(map.blocked(map.id({1, 1})));
  const std::vector<int> times = explore_times(s, map);
  for (CellId c = 0; c < map.cell_count(); ++c) {
    if (map.blocked(c)) continue;
    const Offset o = map.offset(c);
    const bool b = (o.row == 0 && o.col >= 2) || (o.row == 1 && o.col == 2);
    if (b) {
      EXPECT_GE(times[c], 40) << o.col << "," << o.row;
      EXPECT_LE(times[c], 50) << o.col << "," << o.row;
    } else {
      EXPECT_EQ(times[c], 1) << o.col << "," << o.row;
    }
  }
  // The generous tick bound counts the slowest cell the terrain allows, not map.explore_time's default.
  EXPECT_EQ(default_max_ticks(s), 12 * (50 + 4 + 3) + 1000);
}

TEST(Scenario, ATerrainOfOneRangeDrawsWhatMapExploreTimeDraws) {
  // The same stream per cell: a terrain of one class is map.explore_time written cell by cell.
  const Scenario plain = testing::scenario_from("map: {width: 4, height: 3, explore_time: [3, 30]}\nrobots: {count: 2}\n");
  const Scenario drawn = testing::scenario_from(
      "map:\n  width: 4\n  height: 3\n  terrain:\n    legend: {x: [3, 30]}\n    rows: [xxxx, xxxx, xxxx]\n"
      "robots: {count: 2}\n");
  EXPECT_EQ(explore_times(plain, build_map(plain)), explore_times(drawn, build_map(drawn)));
}

TEST(Scenario, BadTerrainIsNamed) {
  auto with_rows = [](const std::string& legend, const std::string& rows) {
    return "map:\n  width: 4\n  height: 2\n  terrain:\n    legend: " + legend + "\n    rows: " + rows +
           "\nrobots: {count: 2}\n";
  };
  EXPECT_EQ(error_of(with_rows("{'.': [1, 1]}", "[\"....\", \"..x.\"]")),
            "test.yaml:6:20: error: map.terrain.rows: row 1, column 2: 'x' is not in the legend");
  EXPECT_EQ(error_of(with_rows("{'.': [1, 1]}", "[\"....\", \"...\"]")),
            "test.yaml:6:20: error: map.terrain.rows: row 1 has 3 characters, expected 4 (map.width)");
  EXPECT_EQ(error_of(with_rows("{'.': [1, 1]}", "[\"....\"]")),
            "test.yaml:6:11: error: map.terrain.rows: expected a list of 2 rows (map.height), got 1");
  EXPECT_EQ(error_of(with_rows("{'..': [1, 1]}", "[\"....\", \"....\"]")),
            "test.yaml:5:14: error: map.terrain.legend: '..' is not one printable character");
  EXPECT_EQ(error_of(with_rows("{'.': [5, 1]}", "[\"....\", \"....\"]")),
            "test.yaml:5:23: error: map.terrain.legend: the max, 1, is below the min, 5: write [min, max]");
  EXPECT_EQ(error_of(with_rows("{'.': wall}", "[\"....\", \"....\"]")),
            "test.yaml:5:19: error: map.terrain.legend: unknown value 'wall'; expected one of: blocked");
  EXPECT_EQ(error_of("map:\n  width: 4\n  height: 1\n  explore_time: [1, 2]\n  terrain: {legend: {a: [1, 1]}, rows: [aaaa]}\n"
                     "robots: {count: 2}\n"),
            "test.yaml:4:17: error: map.explore_time: map.terrain's legend gives every cell its explore time; drop "
            "one of the two");
  EXPECT_EQ(error_of("map:\n  width: 4\n  height: 1\n  terrain: {legend: {a: [1, 1]}, row: [aaaa]}\nrobots: {count: 2}\n"),
            "test.yaml:4:34: error: map.terrain.row: unknown key 'row'; did you mean 'rows'?");
}

}  // namespace
}  // namespace hexswarm
