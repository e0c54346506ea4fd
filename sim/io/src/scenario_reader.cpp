#include "hexswarm/io/scenario_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "hexswarm/api/registry.hpp"
#include "hexswarm/core/sha256.hpp"
#include "hexswarm/engine/grid_run.hpp"
#include "hexswarm/engine/motion_world.hpp"
#include "yaml_reader.hpp"

namespace hexswarm {
namespace {

// The scenario's own sections. Ranges and defaults live here once: the reader reads every scalar key
// through its spec, and `hexswarm keys` prints the same specs.
std::vector<SchemaSection> core_schema(const Registry& registry) {
  const auto strategies = registry.strategy_names(), allocators = registry.allocator_names(),
             pilots = registry.pilot_names();
  if (strategies.empty() || allocators.empty() || pilots.empty())
    throw std::logic_error("the registry needs at least one strategy, one allocator and one pilot");
  std::vector<SchemaSection> out;
  OptionSchema top;
  top.structured("name", "text", "the file's path", "", "the scenario's name in outputs and frame captions")
      .integer("seed", 1, 0, 1LL << 62, "the seed of every random stream; run i of a compare uses seed + i")
      .section("map", "the hex map")
      .section("robots", "the team: {count, start, type}, or a list of typed groups [{type, count}, ...]")
      .choice("strategy", strategies.front(), strategies, "the exploring strategy (hexswarm list)")
      .section("comm", "the radio and how knowledge travels")
      .section("render", "PNG frames (run --frames)")
      .integer("max_ticks", 0, 0, 2000000000,
               "grid steps after which a run stops unfinished; 0: a generous bound from the map's size")
      .structured("failures", "list", "[]", "",
                  "robots that stop for good: [{robot: ID, at: STEP}, ...] and at most one {rate: P}")
      .structured("tasks", "list", "[]", "", "tasks found by exploring their cell: [{cell, needs, duration, appears}]")
      .section("motion", "the motion level's bodies, physics and sensors")
      .section("random_tasks", "tasks drawn from the seed")
      .section("civilians", "buried civilians whose health runs out: rescues with a deadline (docs/rcrs.md)")
      .section("fire", "buildings that burn and spread fire, put out by robots: tasks that grow (docs/rcrs.md)")
      .choice("task_allocation", allocators.front(), allocators, "who hires robots for tasks (hexswarm list)");
  out.push_back({"", std::move(top)});
  OptionSchema map;
  map.integer("width", 20, 1, 4096, "columns of pointy-top hexagons, odd rows shifted right").required();
  map.integer("height", 20, 1, 4096, "rows").required();
  map.structured("explore_time", "[min, max]", "[1, 30]", "1..1000000, min <= max",
                 "grid steps to explore a cell, drawn uniformly per cell from the seed and the cell id");
  map.structured("blocked", "list of [col, row]", "[]", "cells on the map",
                 "impassable cells; not counted for coverage");
  map.structured("terrain", "{legend, rows}", "none", "-",
                 "cells drawn as text, one character per cell: its explore time, or blocked (docs/guide-first-scenario.md)");
  out.push_back({"map", std::move(map)});
  OptionSchema terrain;
  terrain
      .structured("legend", "{character: [min, max] | blocked}", "required", "single characters",
                  "what each character of rows stands for")
      .structured("rows", "list of text", "required", "height rows of width characters",
                  "row 0 first, column 0 first; each character a cell");
  out.push_back({"map.terrain", std::move(terrain)});
  OptionSchema robots;
  robots.integer("count", 1, 1, 1000000, "robots in the team (required unless groups is given)");
  robots.structured("groups", "list of {type, count, start}", "", "",
                    "a typed team: its groups, with start giving the whole team's start");
  robots.structured("start", "line|corner|center|list of [col, row]", "corner", "one cell per robot for a list",
                    "where the robots start: a line at the west edge, a cluster in a corner or the centre, or cells");
  robots.text("type", "robot", "the robots' type, as tasks' needs name it");
  out.push_back({"robots", std::move(robots)});
  OptionSchema group;
  group.text("type", "robot", "the group's robot type, as tasks' needs name it")
      .integer("count", 1, 1, 1000000, "robots in the group")
      .required();
  group.structured("start", "line|corner|center|list of [col, row]", "the team's", "one cell per robot for a list",
                   "where this group starts, after the groups listed before it have taken their cells");
  out.push_back({"robots[]", std::move(group)});
  OptionSchema comm;
  comm.integer("range", 1, 1, 64, "hex distance within which two robots hear each other (1: the six neighbours)")
      .integer("hop_latency", 0, 0, 1000, "grid steps per radio hop; 0: across the whole network within the step")
      .real("loss", 0.0, 0.0, 1.0, "chance that one hop of a message is lost")
      .integer("hello_timeout", 5, 1, 1000000, "grid steps without a hello after which a robot is de-listed")
      .choice("share", "network", {"network", "global"},
              "network: knowledge travels only over the ad hoc network; global: an ideal channel to everyone");
  out.push_back({"comm", std::move(comm)});
  OptionSchema render;
  render
      .integer("every", 10, 1, 1000000000, "between frames: grid steps at the grid level, seconds at the motion level")
      .structured("size", "[width, height]", "[1280, 720]", "64..8192", "frame size in pixels")
      .boolean("cell_ids", false, "print each cell's id on it");
  out.push_back({"render", std::move(render)});
  OptionSchema failure;
  failure.integer("robot", 0, 0, 999999, "the robot's id (ids run 0..n-1 in the order robots are listed)")
      .integer("at", 0, 0, 2000000000, "the grid step at which it fails")
      .real("rate", 0.0, 0.0, 1.0, "chance per live robot per grid step, from the robot's own stream");
  out.push_back({"failures[]", std::move(failure)});
  OptionSchema task;
  task.structured("cell", "[col, row]", "required", "a passable cell", "where the task is")
      .structured("needs", "{type: count}", "required", "1..7 robots in all",
                  "robots of each type that must stand on the site (the cell and its neighbours) together")
      .integer("duration", 1, 1, 1000000, "grid steps the full group works on site")
      .integer("appears", 0, 0, 100000000, "the grid step from which the task is there to be found");
  out.push_back({"tasks[]", std::move(task)});
  OptionSchema random;
  random.integer("count", 0, 0, 100000000, "tasks on distinct passable cells drawn from the seed").required();
  random.structured("needs", "{type: count}", "required", "1..7 robots in all", "as tasks[].needs, for every task")
      .structured("duration", "[min, max]", "[1, 1]", "1..1000000", "grid steps, uniform per task")
      .structured("appears", "[min, max]", "[0, 0]", "0..100000000", "the grid step it appears, uniform per task");
  out.push_back({"random_tasks", std::move(random)});
  // Defaults are rcrs-server's (maps/*/config/misc.cfg, the bury injury of a partly collapsed building).
  OptionSchema civilians;
  civilians.boolean("enabled", false, "buried civilians on the map, each a rescue task that ends when it dies")
      .structured("cells", "list of [col, row]", "[]", "distinct passable cells without a listed task",
                  "where civilians lie, one a cell (import rcrs --civilians buried writes scenario.xml's)")
      .integer("count", 0, 0, 100000000, "civilians more, on distinct passable cells free of tasks and civilians, from the seed")
      .structured("needs", "{type: count}", "{first type: 1}", "1..7 robots in all", "the rescue crew, as tasks[].needs")
      .integer("hp", 10000, 1, 10000, "hit points at the start (rcrs-server: a human's 10000, the score's most)")
      .structured("buriedness", "[min, max]", "[20, 60]", "1..1000000",
                  "grid steps one robot digs to free it, uniform per civilian; a crew shares them (misc.buriedness.*)")
      .real_upto("slight", 0.4, 0.0, 1.0, "chance of a slight injury (misc.injury.bury.*.slight)")
      .real_upto("serious", 0.5, 0.0, 1.0, "chance of a serious injury; the chances sum to at most 1, the rest uninjured")
      .real_upto("critical", 0.1, 0.0, 1.0, "chance of a critical injury")
      .real_upto("slight_damage", 3, 0.0, 1e9, "the damage a slight injury starts with (misc.injury.bury.slight)")
      .real_upto("serious_damage", 15, 0.0, 1e9, "the damage a serious injury starts with")
      .real_upto("critical_damage", 100, 0.0, 1e9, "the damage a critical injury starts with")
      .real_upto("damage_k", 0.000035, 0.0, 1.0, "damage grows by damage_k * damage^2 a step (misc.injury.bury.k)")
      .real_upto("damage_l", 0.01, 0.0, 1e6, "and by damage_l a step (misc.injury.bury.l)")
      .real_upto("noise_mean", 0.1, -1e6, 1e6, "and by a Gaussian noise of this mean (misc.injury.bury.noise.mean)")
      .real_upto("noise_sd", 0.01, 0.0, 1e6, "and this standard deviation (misc.injury.bury.noise.sd)");
  out.push_back({"civilians", std::move(civilians)});
  // Defaults are rcrs-server's (maps/sakae/config/resq-fire.cfg and ignition.cfg, wooden buildings).
  OptionSchema fire;
  fire.boolean("enabled", false, "buildings that burn, each fire a task while it burns")
      .structured("starts", "list of [col, row]", "[]", "building cells", "cells set alight at step 0")
      .integer("random_starts", 0, 0, 100000000, "building cells more set alight at step 0, from the seed")
      .real_upto("ignition_lambda", 0.0, 0.0, 1000.0, "new fires a step, a Poisson mean (ignition.random.lambda)")
      .structured("needs", "{type: count}", "{first type: 1}", "1..7 robots in all", "the crew of a fire, as tasks[].needs")
      .real("cell_size", 10.0, 0.1, 1000.0, "m between neighbouring cell centres (import rcrs --cell)")
      .structured("buildings", "{character: m^2}", "every passable cell", "terrain characters",
                  "which terrain characters are buildings, with the m^2 of floor a cell of theirs holds")
      .structured("whole_buildings", "list of {cells, floor, walls}", "[]", "passable cells, each in one",
                  "buildings of several cells, each burning as one: its cells, m^2 of floor, m of outline (import rcrs)")
      .real("energy", 2400.0, 0.001, 1e9, "fuel per m^3 of building (resq-fire.wooden_energy)")
      .real("capacity", 1.1, 0.001, 1e9, "heat capacity per m^3 (resq-fire.wooden_capacity)")
      .real("ignition_point", 47.0, 0.001, 1e6, "degrees at which a building burns (resq-fire.wooden_ignition)")
      .real_upto("burn_rate_mean", 0.15, 0.0, 1.0, "share of fuel a step at 1000 degrees (resq-fire.burn-rate-average)")
      .real_upto("burn_rate_sd", 0.02, 0.0, 1.0, "its Gaussian deviation a building-step (resq-fire.burn-rate-variance)")
      .real_upto("radiation_coefficient", 0.011, 0.0, 1e6, "resq-fire.radiation_coefficient")
      .real_upto("air_to_building_flow", 0.0015, 0.0, 1e6, "resq-fire.air_to_building_flow")
      .real_upto("air_to_air_flow", 1.0, 0.0, 1.0, "resq-fire.air_to_air_flow")
      .real("air_cell_heat_capacity", 0.004, 1e-9, 1e6, "resq-fire.air_cell_heat_capacity")
      .real("air_cell_size", 5.0, 0.01, 1000.0, "m, the side of an air sample (resq-fire.cell_size, in mm there)")
      .real_upto("energy_loss", 0.86, 0.0, 1.0, "share of the air's heat kept a step (resq-fire.energy_loss)")
      .real("max_ray_distance", 200.0, 0.01, 1e6, "m a building's heat rays reach (resq-fire.max_ray_distance)")
      .integer("rays", 60, 6, 3600, "heat rays a building casts, evenly round its centre")
      .real_upto("water", 12000.0, 0.0, 1e12, "water a robot pours a step (resq-fire.max_extinguish_power_sum)")
      .real_upto("water_thermal_capacity", 20.0, 0.0, 1e6, "heat a unit of water takes (resq-fire.water_thermal_capacity)")
      .real_upto("gamma", 0.2, 0.0, 1.0, "water's share of that on a building not burning (resq-fire.gamma)");
  out.push_back({"fire", std::move(fire)});
  OptionSchema whole;
  whole.structured("cells", "list of [col, row]", "required", "passable cells", "the cells the building covers")
      .real("floor", 0.0, 0.001, 1e9, "m^2 of floor, all its floors")
      .real("walls", 0.0, 0.001, 1e9, "m of its outline; a hexagon's of its ground area if not given");
  out.push_back({"fire.whole_buildings[]", std::move(whole)});
  OptionSchema motion;
  motion.real("cell_radius", 1.0, 0.05, 1000.0, "m, a cell's centre to its corner")
      .real("robot_radius", 0.15, 0.001, 1000.0, "m; at most a quarter of cell_radius")
      .real("wheel_base", 0.25, 0.001, 1000.0, "m between the wheels")
      .real("max_speed", 0.5, 0.001, 1000.0, "m/s, per wheel and forward")
      .real("max_accel", 1.0, 0.001, 10000.0, "m/s^2, per wheel")
      .real("time_step", 0.05, 0.001, 1.0, "s, the fixed physics step")
      .real("seconds_per_step", 0.0, 0.0, 1e6, "s one grid step lasts; 0: the time to cross a cell at max_speed")
      .integer("decisions_per_step", 8, 1, 1000, "decision rounds per grid step")
      .real("sensor_range", 1.0, 0.01, 1000.0, "m, for the range rays and for sensing other robots")
      .integer("rays", 8, 0, 360, "range-finder rays, spread evenly around the robot")
      .integer("sense_every", 1, 1, 1000, "physics steps between sensor readings")
      .integer("actuation_latency", 0, 0, 1,
               "physics steps from a reading to the command made from it; 1 runs sensing beside the physics")
      .real("safety_margin", 0.03, 0.0, 1000.0, "m the avoidance keeps clear beyond touching")
      .choice("avoidance", pilots.front(), pilots, "the pilot that steers the bodies (hexswarm list)")
      .choice("engine", physics_engines().front(), physics_engines(),
              "the physics engine under the bodies: Box2D 2.4.1 (Debian's) or v3.1.1 (vendored); docs/benchmarks.md")
      .real_upto("rubble_density", 0.0, 0.0, 1.0, "chance per passable cell of a rubble piece, from the seed")
      .structured("rubble", "list of [col, row]", "[]", "cells on the map",
                  "cells that get a rubble piece whatever the density")
      .structured("obstacles", "list of [x0, y0, x1, y1]", "[]", "x0 < x1, y0 < y1",
                  "solid boxes in m, cell (0, 0)'s centre at the origin and y growing with the row number: an imported "
                  "map's occupied ground (docs/maps.md)");
  out.push_back({"motion", std::move(motion)});
  return out;
}

}  // namespace

namespace reading {

void apply_override(YAML::Node& root, const Override& o) {
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(o.error(o.path, "value is not valid YAML: " + e.msg));
  }
  YAML::Node node;
  node.reset(root);
  std::stringstream parts(o.path);
  std::string part;
  std::vector<std::string> keys;
  while (std::getline(parts, part, '.')) keys.push_back(part);
  // A key under a list cannot be named by a path; say which part is a list, and for the robots how a
  // typed team gives its start.
  auto not_a_mapping = [&](std::size_t depth) {
    std::string parent;
    for (std::size_t k = 0; k < depth; ++k) parent += (k ? "." : "") + keys[k];
    std::string msg = parent + " is " + (node.IsSequence() ? "a list" : "a single value") + ", so it has no key '" +
                      keys[depth] + "'";
    if (parent == "robots" && node.IsSequence())
      msg += "; a typed team gives its start as robots: {start: line, groups: [...]}, or a start in each group";
    return ScenarioError(o.error(o.path, msg));
  };
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    if (node.IsDefined() && !node.IsNull() && !node.IsMap()) throw not_a_mapping(i);
    YAML::Node child = node[keys[i]];
    if (!child.IsDefined() || child.IsNull()) {
      node[keys[i]] = YAML::Node(YAML::NodeType::Map);
      child = node[keys[i]];
    }
    node.reset(child);
  }
  if (!node.IsMap()) throw not_a_mapping(keys.size() - 1);
  node[keys.back()] = value;
}

}  // namespace reading

namespace {

using reading::item_schema;
using reading::Reader;

// A site is the task's cell and its six neighbours: at most 7 robots can work on a task.
constexpr int kSiteCells = 7;

// A task's needs: robot types the team declares, each at most as many as the team has.
std::vector<std::pair<std::string, int>> read_needs(const Reader& rd, const YAML::Node& n, const std::string& key,
                                                    const Scenario& s) {
  if (!n || !n.IsMap() || n.size() == 0) rd.fail(n, key, "expected a mapping of robot type to count, e.g. {digger: 2}");
  rd.check_unique(n, key);
  std::map<std::string, int> team;
  std::vector<std::string> types;
  for (const RobotGroup& g : s.groups) {
    if (team[g.type] == 0) types.push_back(g.type);
    team[g.type] += g.count;
  }
  std::vector<std::pair<std::string, int>> out;
  int total = 0;
  for (const auto& kv : n) {
    const std::string type = kv.first.Scalar();
    const int count = rd.integer32(kv.second, key, 1, kSiteCells);
    if (team.count(type) == 0) {
      rd.fail(
          kv.first, key,
          "no robot group has the type '" + type + "'" + suggestion(type, types, "; the team's types: " + join(types)));
    }
    if (count > team[type])
      rd.fail(kv.second, key,
              "needs " + std::to_string(count) + " robots of type '" + type + "', but the team has " +
                  std::to_string(team[type]) + ": the task could never be solved");
    out.emplace_back(type, count);
    total += count;
  }
  if (total > kSiteCells)
    rd.fail(n, key,
            "needs " + std::to_string(total) + " robots, but a site (the cell and its neighbours) holds at most " +
                std::to_string(kSiteCells));
  return out;
}

void read_tasks(const Reader& rd, const YAML::Node& root, Scenario& s, const HexMap& m) {
  if (const YAML::Node t = root["tasks"]) {
    if (!t.IsSequence())
      rd.fail(t, "tasks", "expected a list of {cell: [col, row], needs: {type: count}, duration: N}");
    for (const auto& item : t) {
      rd.check_keys(item, "tasks", "tasks[]");
      if (!item["cell"] || !item["needs"]) rd.fail(item, "tasks", "a task needs cell and needs");
      TaskSpec task;
      task.cell = rd.cell(item["cell"], "tasks.cell", s.width, s.height);
      if (m.blocked(m.id(task.cell))) rd.fail(item["cell"], "tasks.cell", "the task's cell is blocked");
      task.needs = read_needs(rd, item["needs"], "tasks.needs", s);
      const int site = site_size(m, m.id(task.cell));
      if (task.size() > site)
        rd.fail(item["needs"], "tasks.needs",
                "needs " + std::to_string(task.size()) + " robots, but the site of this cell (the cell and its " +
                    "passable neighbours) holds " + std::to_string(site));
      const Options given = rd.section(item, "tasks", "tasks[]");
      task.duration = static_cast<int>(given.integer("duration"));
      task.appears = static_cast<int>(given.integer("appears"));
      for (const TaskSpec& other : s.tasks)
        if (other.cell == task.cell) rd.fail(item["cell"], "tasks.cell", "two tasks in one cell");
      s.tasks.push_back(std::move(task));
    }
  }
  if (const YAML::Node r = root["random_tasks"]) {
    rd.check_keys(r, "random_tasks", "random_tasks");
    RandomTasks& g = s.random_tasks;
    if (!r["count"] || !r["needs"]) rd.fail(r, "random_tasks", "needs count and needs");
    g.count = rd.integer32(r["count"], "random_tasks.count", 0, m.passable_count());
    g.needs = read_needs(rd, r["needs"], "random_tasks.needs", s);
    if (const YAML::Node d = r["duration"]) {
      if (!d.IsSequence() || d.size() != 2) rd.fail(d, "random_tasks.duration", "expected [min, max]");
      g.duration_min = rd.integer32(d[0], "random_tasks.duration", 1, 1000000);
      g.duration_max = rd.ordered_max(d[1], "random_tasks.duration", g.duration_min, 1000000);
    }
    if (const YAML::Node a = r["appears"]) {
      if (!a.IsSequence() || a.size() != 2) rd.fail(a, "random_tasks.appears", "expected [min, max] in steps");
      g.appears_min = rd.integer32(a[0], "random_tasks.appears", 0, 100000000);
      g.appears_max = rd.ordered_max(a[1], "random_tasks.appears", g.appears_min, 100000000);
    }
    if (g.count + static_cast<int>(s.tasks.size()) > m.passable_count())
      rd.fail(r["count"], "random_tasks.count", "more tasks than passable cells");
  }
}

// A dynamic's crew: its section's `needs`, or one robot of the team's first type.
std::vector<std::pair<std::string, int>> read_crew(const Reader& rd, const YAML::Node& section, const std::string& name,
                                                   const Scenario& s) {
  if (const YAML::Node n = section["needs"]) return read_needs(rd, n, name + ".needs", s);
  return {{s.groups.front().type, 1}};
}

void read_civilians(const Reader& rd, const YAML::Node& root, Scenario& s, const HexMap& m) {
  const YAML::Node c = root["civilians"];
  if (!c) return;
  rd.check_keys(c, "civilians", "civilians");
  const Options o = rd.section(c, "civilians", "civilians");
  CivilianConfig& g = s.civilians;
  g.enabled = o.boolean("enabled");
  g.count = static_cast<int>(o.integer("count"));
  g.hp = static_cast<int>(o.integer("hp"));
  g.needs = read_crew(rd, c, "civilians", s);
  if (const YAML::Node cells = c["cells"]) {
    if (!cells.IsSequence()) rd.fail(cells, "civilians.cells", "expected a list of [col, row] cells");
    int crew = 0;
    for (const auto& [type, n] : g.needs) crew += n;
    std::set<std::pair<int, int>> taken;
    for (const TaskSpec& t : s.tasks) taken.insert({t.cell.col, t.cell.row});
    for (const auto& cell : cells) {
      const Offset at = rd.cell(cell, "civilians.cells", s.width, s.height);
      const CellId id = m.id(at);
      if (!m.passable(id)) rd.fail(cell, "civilians.cells", "the cell is blocked");
      if (!taken.insert({at.col, at.row}).second)
        rd.fail(cell, "civilians.cells", "the cell already holds a task or a civilian: one a cell");
      const int site = site_size(m, id);
      if (site < crew)
        rd.fail(cell, "civilians.cells",
                "its site (the cell and its passable neighbours) holds " + std::to_string(site) + " robots, but the crew is " +
                    std::to_string(crew));
      g.cells.push_back(at);
    }
  }
  if (const YAML::Node b = c["buriedness"]) {
    if (!b.IsSequence() || b.size() != 2) rd.fail(b, "civilians.buriedness", "expected [min, max] in grid steps");
    g.buriedness_min = rd.integer32(b[0], "civilians.buriedness", 1, 1000000);
    g.buriedness_max = rd.ordered_max(b[1], "civilians.buriedness", g.buriedness_min, 1000000);
  }
  g.injury_chance = {o.real("slight"), o.real("serious"), o.real("critical")};
  if (g.injury_chance[0] + g.injury_chance[1] + g.injury_chance[2] > 1.0 + 1e-9)
    rd.fail(c, "civilians", "the chances slight, serious and critical sum to more than 1");
  g.injury_damage = {o.real("slight_damage"), o.real("serious_damage"), o.real("critical_damage")};
  g.damage_k = o.real("damage_k");
  g.damage_l = o.real("damage_l");
  g.noise_mean = o.real("noise_mean");
  g.noise_sd = o.real("noise_sd");
  if (g.enabled &&
      g.count + static_cast<int>(g.cells.size() + s.tasks.size()) + s.random_tasks.count > m.passable_count())
    rd.fail(c["count"] ? c["count"] : c, "civilians.count", "more civilians and tasks than passable cells");
}

// The m^2 of floor of each building cell: `buildings` names terrain characters (the rows were checked).
std::vector<double> read_floor_areas(const Reader& rd, const YAML::Node& buildings, const YAML::Node& root,
                                     const Scenario& s) {
  const YAML::Node rows = root["map"]["terrain"]["rows"];
  if (!rows) rd.fail(buildings, "fire.buildings", "names terrain characters, but the map has no terrain");
  if (!buildings.IsMap()) rd.fail(buildings, "fire.buildings", "expected a mapping of character to m^2 of floor");
  rd.check_unique(buildings, "fire.buildings");
  std::map<char, double> area;
  for (const auto& kv : buildings) {
    const std::string ch = kv.first.Scalar();
    const YAML::Node legend = root["map"]["terrain"]["legend"];
    if (ch.size() != 1 || !legend[ch]) rd.fail(kv.first, "fire.buildings", "'" + ch + "' is not a character of the terrain's legend");
    if (legend[ch].IsScalar()) rd.fail(kv.first, "fire.buildings", "'" + ch + "' stands for blocked cells, which cannot burn");
    area[ch[0]] = rd.real(kv.second, "fire.buildings", 0.0, 1e9, false);
  }
  std::vector<double> out(static_cast<std::size_t>(s.width) * s.height, 0.0);
  for (int row = 0; row < s.height; ++row) {
    const std::string line = rows[row].Scalar();
    for (int col = 0; col < s.width; ++col)
      if (const auto it = area.find(line[col]); it != area.end()) out[static_cast<std::size_t>(row) * s.width + col] = it->second;
  }
  return out;
}

// fire.whole_buildings: each {cells: [[col, row], ...], floor: m^2, walls: m}; returns, per cell,
// whether a building holds it.
std::vector<char> read_whole_buildings(const Reader& rd, const YAML::Node& list, const Scenario& s, const HexMap& m,
                                       std::vector<FireConfig::Building>& out) {
  if (!list.IsSequence()) rd.fail(list, "fire.whole_buildings", "expected a list of {cells, floor, walls}");
  std::vector<char> taken(static_cast<std::size_t>(m.cell_count()), 0);
  for (const auto& item : list) {
    rd.check_keys(item, "fire.whole_buildings", "fire.whole_buildings[]");
    FireConfig::Building b;
    const YAML::Node cells = item["cells"];
    if (!cells || !cells.IsSequence() || cells.size() == 0)
      rd.fail(item, "fire.whole_buildings.cells", "expected a list of one or more [col, row] cells");
    for (const auto& cell : cells) {
      const Offset at = rd.cell(cell, "fire.whole_buildings.cells", s.width, s.height);
      if (!m.passable(m.id(at))) rd.fail(cell, "fire.whole_buildings.cells", "the cell is blocked");
      if (taken[m.id(at)]) rd.fail(cell, "fire.whole_buildings.cells", "the cell is in another building already");
      taken[m.id(at)] = 1;
      b.cells.push_back(at);
    }
    if (!item["floor"]) rd.fail(item, "fire.whole_buildings.floor", "needs floor, its m^2 of floor");
    b.floor = rd.real(item["floor"], "fire.whole_buildings.floor", 0.001, 1e9, false);
    if (item["walls"]) b.walls = rd.real(item["walls"], "fire.whole_buildings.walls", 0.001, 1e9, false);
    out.push_back(std::move(b));
  }
  return taken;
}

void read_fire(const Reader& rd, const YAML::Node& root, Scenario& s, const HexMap& m) {
  const YAML::Node f = root["fire"];
  if (!f) return;
  rd.check_keys(f, "fire", "fire");
  const Options o = rd.section(f, "fire", "fire");
  FireConfig& g = s.fire;
  g.enabled = o.boolean("enabled");
  g.random_starts = static_cast<int>(o.integer("random_starts"));
  g.ignition_lambda = o.real("ignition_lambda");
  g.needs = read_crew(rd, f, "fire", s);
  g.cell_size = o.real("cell_size");
  if (const YAML::Node b = f["buildings"]) g.floor_area = read_floor_areas(rd, b, root, s);
  std::vector<char> in_whole;
  if (const YAML::Node w = f["whole_buildings"]) {
    if (f["buildings"]) rd.fail(w, "fire.whole_buildings", "give buildings or whole_buildings, not both");
    in_whole = read_whole_buildings(rd, w, s, m, g.whole_buildings);
  }
  auto building = [&](CellId c) {
    if (!in_whole.empty()) return in_whole[c] != 0;
    return m.passable(c) && (g.floor_area.empty() || g.floor_area[c] > 0);
  };
  if (const YAML::Node starts = f["starts"]) {
    if (!starts.IsSequence()) rd.fail(starts, "fire.starts", "expected a list of [col, row] cells");
    for (const auto& cell : starts) {
      const Offset at = rd.cell(cell, "fire.starts", s.width, s.height);
      if (!building(m.id(at))) rd.fail(cell, "fire.starts", "the cell is no building (fire.buildings), so it cannot burn");
      g.starts.push_back(at);
    }
  }
  int buildings = static_cast<int>(g.whole_buildings.size());
  if (in_whole.empty())
    for (CellId c = 0; c < m.cell_count(); ++c) buildings += building(c);
  if (g.enabled && g.random_starts + static_cast<int>(g.starts.size()) > buildings)
    rd.fail(f["random_starts"] ? f["random_starts"] : f, "fire.random_starts",
            "more fires than buildings, of which there are " + std::to_string(buildings));
  g.energy = o.real("energy");
  g.capacity = o.real("capacity");
  g.ignition_point = o.real("ignition_point");
  g.burn_rate_mean = o.real("burn_rate_mean");
  g.burn_rate_sd = o.real("burn_rate_sd");
  g.radiation_coefficient = o.real("radiation_coefficient");
  g.air_to_building_flow = o.real("air_to_building_flow");
  g.air_to_air_flow = o.real("air_to_air_flow");
  g.air_cell_heat_capacity = o.real("air_cell_heat_capacity");
  g.air_cell_size = o.real("air_cell_size");
  g.energy_loss = o.real("energy_loss");
  g.max_ray_distance = o.real("max_ray_distance");
  g.rays = static_cast<int>(o.integer("rays"));
  g.water = o.real("water");
  g.water_thermal_capacity = o.real("water_thermal_capacity");
  g.gamma = o.real("gamma");
}

// map.terrain: a legend of characters and the map drawn with them, one character per cell. Cells drawn
// blocked join map.blocked; every other cell takes its character's explore-time range.
void read_terrain(const Reader& rd, const YAML::Node& t, Scenario& s) {
  rd.check_keys(t, "map.terrain", "map.terrain");
  if (!t["legend"] || !t["rows"]) rd.fail(t, "map.terrain", "needs legend and rows");
  const YAML::Node legend = t["legend"];
  if (!legend.IsMap() || legend.size() == 0)
    rd.fail(legend, "map.terrain.legend", "expected a mapping of character to [min, max] or blocked, e.g. {'.': [1, 1]}");
  rd.check_unique(legend, "map.terrain.legend");
  constexpr ExploreRange kBlocked{0, 0};
  std::map<char, ExploreRange> meaning;
  for (const auto& kv : legend) {
    const std::string ch = kv.first.Scalar();
    if (ch.size() != 1 || ch[0] < '!' || ch[0] > '~')
      rd.fail(kv.first, "map.terrain.legend", "'" + ch + "' is not one printable character");
    const YAML::Node v = kv.second;
    if (v.IsScalar()) {
      rd.word(v, "map.terrain.legend", {"blocked"});
      meaning[ch[0]] = kBlocked;
      continue;
    }
    if (!v.IsSequence() || v.size() != 2) rd.fail(v, "map.terrain.legend", "expected [min, max] or blocked");
    ExploreRange r;
    r.min = rd.integer32(v[0], "map.terrain.legend", 1, 1000000);
    r.max = rd.ordered_max(v[1], "map.terrain.legend", r.min, 1000000);
    meaning[ch[0]] = r;
  }
  const YAML::Node rows = t["rows"];
  if (!rows.IsSequence() || static_cast<int>(rows.size()) != s.height)
    rd.fail(rows, "map.terrain.rows",
            "expected a list of " + std::to_string(s.height) + " rows (map.height)" +
                (rows.IsSequence() ? ", got " + std::to_string(rows.size()) : ""));
  s.terrain.assign(static_cast<std::size_t>(s.width) * s.height, ExploreRange{});
  for (int row = 0; row < s.height; ++row) {
    const std::string line = rd.text(rows[row], "map.terrain.rows");
    if (static_cast<int>(line.size()) != s.width)
      rd.fail(rows[row], "map.terrain.rows",
              "row " + std::to_string(row) + " has " + std::to_string(line.size()) + " characters, expected " +
                  std::to_string(s.width) + " (map.width)");
    for (int col = 0; col < s.width; ++col) {
      const auto it = meaning.find(line[col]);
      if (it == meaning.end())
        rd.fail(rows[row], "map.terrain.rows",
                "row " + std::to_string(row) + ", column " + std::to_string(col) + ": '" + line[col] +
                    "' is not in the legend");
      if (it->second.max == 0)
        s.blocked.push_back({col, row});
      else
        s.terrain[static_cast<std::size_t>(row) * s.width + col] = it->second;
    }
  }
}

// Bounds on robot_radius + safety_margin, in cell radii (check_drivable).
constexpr double kMaxBody = 0.35;
constexpr double kMaxBodyInRubble = 0.32;
void check_drivable(const Reader& rd, const YAML::Node& m, const Scenario& s);

void read_motion(const Reader& rd, const YAML::Node& m, Scenario& s) {
  const Options o = rd.section(m, "motion", "motion");
  MotionConfig& c = s.motion;
  auto real = [&](const char* key) { return o.real(key); };
  auto integer = [&](const char* key) { return static_cast<int>(o.integer(key)); };
  c.cell_radius = real("cell_radius");
  c.robot_radius = real("robot_radius");
  c.wheel_base = real("wheel_base");
  c.max_speed = real("max_speed");
  c.max_accel = real("max_accel");
  c.time_step = real("time_step");
  c.seconds_per_step = real("seconds_per_step");
  c.decisions_per_step = integer("decisions_per_step");
  c.sensor_range = real("sensor_range");
  c.rays = integer("rays");
  c.sense_every = integer("sense_every");
  c.actuation_latency = integer("actuation_latency");
  c.safety_margin = real("safety_margin");
  c.avoidance = o.word("avoidance");
  c.engine = o.word("engine");
  c.rubble_density = real("rubble_density");
  if (!m) return;
  if (const YAML::Node r = m["rubble"]) {
    if (!r.IsSequence()) rd.fail(r, "motion.rubble", "expected a list of [col, row] cells");
    for (const auto& cell : r) s.motion.rubble.push_back(rd.cell(cell, "motion.rubble", s.width, s.height));
  }
  if (const YAML::Node boxes = m["obstacles"]) {
    if (!boxes.IsSequence()) rd.fail(boxes, "motion.obstacles", "expected a list of boxes [x0, y0, x1, y1]");
    for (const auto& b : boxes) {
      if (!b.IsSequence() || b.size() != 4) rd.fail(b, "motion.obstacles", "expected a box as [x0, y0, x1, y1] in m");
      std::array<double, 4> box{};
      for (std::size_t i = 0; i < 4; ++i) box[i] = rd.real(b[i], "motion.obstacles", -1e7, 1e7, true);
      if (!(box[0] < box[2] && box[1] < box[3])) rd.fail(b, "motion.obstacles", "a box needs x0 < x1 and y0 < y1");
      s.motion.obstacles.push_back(box);
    }
  }
  // A robot must fit beside another one inside a cell, or passing and exploring side by side is impossible.
  if (c.robot_radius > 0.25 * c.cell_radius)
    rd.fail(m["robot_radius"] ? m["robot_radius"] : m, "motion.robot_radius",
            "must be at most a quarter of motion.cell_radius so that two robots fit in one cell");
  if (c.sensor_range < 2 * c.robot_radius + c.safety_margin)
    rd.fail(m["sensor_range"] ? m["sensor_range"] : m, "motion.sensor_range",
            "must reach beyond a neighbouring robot's body (2 robot radii plus the safety margin)");
  check_drivable(rd, m, s);
}

// What the motion level needs to drive any crowd without contact or a stranded robot (docs/crowds.md):
// combinations outside these bounds are refused here, not discovered an hour into a run.
void check_drivable(const Reader& rd, const YAML::Node& m, const Scenario& s) {
  const MotionConfig& c = s.motion;
  // The key to point at: the first of `keys` the section gives, else the section.
  auto at = [&](std::initializer_list<const char*> keys) -> std::pair<YAML::Node, std::string> {
    for (const char* k : keys)
      if (m[k]) return {m[k], std::string("motion.") + k};
    return {m, std::string("motion.") + *keys.begin()};
  };
  auto fail = [&](std::initializer_list<const char*> keys, const std::string& msg) {
    const auto [node, key] = at(keys);
    rd.fail(node, key, msg);
  };
  auto num = [](double v) {
    std::ostringstream os;
    os << std::setprecision(3) << v;
    return os.str();
  };
  const double body = c.robot_radius + c.safety_margin;
  // A robot passes one standing on a cell's centre within 2 (radius + margin) + 0.1 cell radii of it
  // (the crowd protocol), and that must stay well inside the cell (its inscribed circle is 0.87 radii).
  if (body > kMaxBody * c.cell_radius)
    fail({"safety_margin", "robot_radius"},
         "robot_radius + safety_margin is " + num(body) + " m, more than " + num(kMaxBody) + " of motion.cell_radius (" +
             num(kMaxBody * c.cell_radius) +
             " m): a robot could not pass another one standing on a cell's centre without leaving the cell");
  // Rubble pieces sit between the lanes from a cell's centre to its neighbours', clear of them by a body.
  if ((c.rubble_density > 0 || !c.rubble.empty() || !c.obstacles.empty()) && body > kMaxBodyInRubble * c.cell_radius)
    fail({"rubble_density", "rubble", "obstacles"},
         "rubble needs robot_radius + safety_margin (" + num(body) + " m) of at most " + num(kMaxBodyInRubble) +
             " of motion.cell_radius (" + num(kMaxBodyInRubble * c.cell_radius) +
             " m): a rubble piece would not fit between a cell's lanes");
  // The governor's guarantee: two robots driving at each other at full speed, first sensed when their
  // centres are sensor_range + robot_radius apart, each brake to a stop within half the gap left
  // between them (a robot new in view is sensed up to sense_every physics steps late, and acted on
  // actuation_latency steps after that).
  const int reaction_steps = c.sense_every + c.actuation_latency;
  const double stop = c.max_speed * reaction_steps * c.time_step + c.max_speed * c.max_speed / (2 * c.max_accel);
  const double half_gap = (c.sensor_range - body) / 2;
  if (stop > half_gap)
    fail({"max_speed"}, "a robot at " + num(c.max_speed) + " m/s needs " + num(stop) +
                            " m to stop (reacting within sense_every + actuation_latency physics steps, braking at max_accel), more than " +
                            num(half_gap) +
                            " m, half the gap at which it first senses another robot: lower motion.max_speed or "
                            "raise motion.max_accel or motion.sensor_range");
}

}  // namespace

std::string Override::error(const std::string& key, const std::string& msg) const {
  return where.empty() ? "--set " + key + ": error: " + msg : where + ": error: " + key + ": " + msg;
}

Override parse_override(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0) throw ScenarioError("--set " + arg + ": error: expected key.path=value");
  Override o{arg.substr(0, eq), arg.substr(eq + 1)};
  if (o.path.front() == '.' || o.path.back() == '.' || o.path.find("..") != std::string::npos)
    throw ScenarioError("--set " + o.path + ": error: malformed key path");
  return o;
}

LoadedScenario load_scenario(const std::string& path, const std::vector<Override>& overrides,
                             const Registry& registry) {
  return parse_scenario(reading::read_input(path), path, overrides, registry);
}

std::vector<SchemaSection> scenario_schema(const Registry& registry) {
  std::vector<SchemaSection> out = core_schema(registry);
  for (const Registry::Section& c : registry.sections()) {
    out.front().schema.section(c.name, "options of " + c.name + " (hexswarm list)");
    out.push_back({c.name, *c.schema});
  }
  return out;
}

LoadedScenario parse_scenario(const std::string& text, const std::string& source,
                              const std::vector<Override>& overrides, const Registry& registry) {
  LoadedScenario loaded = reading::read_scenario(reading::load_yaml(text, source), source, overrides, registry);
  loaded.scenario.provenance.sha256 = sha256_hex(text);
  return loaded;
}

std::string resolved_scenario(const std::string& path, const std::vector<Override>& overrides,
                              const Registry& registry) {
  load_scenario(path, overrides, registry);  // what is printed is a scenario that reads
  YAML::Node root = reading::load_yaml(reading::read_input(path), path);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  for (const auto& o : overrides) reading::apply_override(root, o);
  return reading::emitted(root);
}

namespace {

void read_map(const Reader& rd, const YAML::Node& root, Scenario& s) {
  if (!root["map"]) rd.fail(root, "map", "missing required key 'map'");
  const YAML::Node map = root["map"];
  const Options m_opts = rd.section(map, "map", "map");
  s.width = static_cast<int>(m_opts.integer("width"));
  s.height = static_cast<int>(m_opts.integer("height"));
  if (const YAML::Node et = map["explore_time"]) {
    if (!et.IsSequence() || et.size() != 2) rd.fail(et, "map.explore_time", "expected [min, max]");
    s.explore_min = rd.integer32(et[0], "map.explore_time", 1, 1000000);
    s.explore_max = rd.ordered_max(et[1], "map.explore_time", s.explore_min, 1000000);
  }
  if (const YAML::Node bl = map["blocked"]) {
    if (!bl.IsSequence()) rd.fail(bl, "map.blocked", "expected a list of [col, row] cells");
    for (const auto& c : bl) s.blocked.push_back(rd.cell(c, "map.blocked", s.width, s.height));
  }
  if (const YAML::Node t = map["terrain"]) {
    if (map["explore_time"])
      rd.fail(map["explore_time"], "map.explore_time",
              "map.terrain's legend gives every cell its explore time; drop one of the two");
    read_terrain(rd, t, s);
  }

}

// The team: its groups, then where they start, on the map `m` their cells must be passable in.
void read_robots(const Reader& rd, const YAML::Node& root, Scenario& s, const HexMap& m) {
  const YAML::Node robots = root["robots"];
  // Three forms: one untyped or typed group {count, type, start}; a list of groups, each with its own
  // start or none; or {groups: [...], start: ...}, a list of groups with the whole team's start.
  std::vector<YAML::Node> group_nodes;
  YAML::Node team_start;  // a default Node is a null one, which tests true: has_team_start says
  bool has_team_start = false;
  if (robots.IsSequence()) {
    for (const auto& g : robots) group_nodes.push_back(g);
  } else {
    rd.check_keys(robots, "robots", "robots");
    if (robots["groups"]) {
      if (robots["count"] || robots["type"])
        rd.fail(robots, "robots", "give either count and type, or groups, not both");
      const YAML::Node groups = robots["groups"];
      if (!groups.IsSequence()) rd.fail(groups, "robots.groups", "expected a list of {type, count} groups");
      for (const auto& g : groups) group_nodes.push_back(g);
    } else {
      if (!robots["count"]) rd.fail(robots, "robots.count", "missing required key");
      group_nodes.push_back(robots);
    }
    // reset, not operator=: yaml-cpp's = would write into the tree; and reset refuses a missing key.
    has_team_start = static_cast<bool>(robots["start"]);
    if (has_team_start) team_start.reset(robots["start"]);
  }
  if (group_nodes.empty()) rd.fail(robots, "robots", "needs at least one robot group");
  const bool single = !robots.IsSequence() && !robots["groups"];
  for (const YAML::Node& g : group_nodes) {
    const Options group = rd.section(g, "robots", single ? "robots" : "robots[]");
    RobotGroup read;
    read.type = group.word("type");
    read.count = static_cast<int>(group.integer("count"));
    s.groups.push_back(std::move(read));
  }
  // A start: a mode, or one cell per robot it places.
  auto read_start = [&](const YAML::Node& node, int robots_placed, StartMode& mode, std::vector<Offset>& cells) {
    if (node.IsSequence()) {
      mode = StartMode::Cells;
      for (const auto& c : node) {
        const Offset o = rd.cell(c, "robots.start", s.width, s.height);
        if (m.blocked(m.id(o))) rd.fail(c, "robots.start", "start cell is blocked");
        cells.push_back(o);
      }
      if (static_cast<int>(cells.size()) != robots_placed)
        rd.fail(node, "robots.start",
                "lists " + std::to_string(cells.size()) + " cells for " + std::to_string(robots_placed) + " robots");
      return;
    }
    const std::string w = rd.word(node, "robots.start", {"line", "corner", "center"});
    mode = w == "line" ? StartMode::Line : w == "center" ? StartMode::Center : StartMode::Corner;
  };
  if (has_team_start) read_start(team_start, s.robot_count(), s.start, s.start_cells);
  if (!single)
    for (std::size_t i = 0; i < group_nodes.size(); ++i)
      if (const YAML::Node own = group_nodes[i]["start"]) {
        RobotGroup& g = s.groups[i];
        g.own_start = true;
        read_start(own, g.count, g.start, g.start_cells);
      }
  if (s.robot_count() > m.passable_count())
    rd.fail(robots, "robots.count",
            std::to_string(s.robot_count()) + " robots do not fit on " + std::to_string(m.passable_count()) +
                " passable cells");

}

void read_comm(const Reader& rd, const YAML::Node& root, Scenario& s) {
  const Options comm = rd.section(root["comm"], "comm", "comm");
  s.comm.range = static_cast<int>(comm.integer("range"));
  s.comm.hop_latency = static_cast<int>(comm.integer("hop_latency"));
  s.comm.loss = comm.real("loss");
  s.comm.hello_timeout = static_cast<int>(comm.integer("hello_timeout"));
  s.comm.share = comm.word("share") == "global" ? Share::Global : Share::Network;

}

void read_render(const Reader& rd, const YAML::Node& root, Scenario& s) {
  const YAML::Node r = root["render"];
  const Options render = rd.section(r, "render", "render");
  s.render.every = static_cast<int>(render.integer("every"));
  s.render.cell_ids = render.boolean("cell_ids");
  if (r && r["size"]) {
    const YAML::Node size = r["size"];
    if (!size.IsSequence() || size.size() != 2) rd.fail(size, "render.size", "expected [width, height] in pixels");
    s.render.width = rd.integer32(size[0], "render.size", 64, 8192);
    s.render.height = rd.integer32(size[1], "render.size", 64, 8192);
  }

}

void read_failures(const Reader& rd, const YAML::Node& root, Scenario& s) {
  const YAML::Node f = root["failures"];
  if (!f) return;
  // A list of {robot, at} (scheduled) and at most one {rate} (random), e.g. [{robot: 3, at: 120}, {rate: 0.001}].
  if (!f.IsSequence()) rd.fail(f, "failures", "expected a list of {robot: ID, at: TICK} and {rate: P}");
  bool has_rate = false;
  for (const auto& item : f) {
    const Options failure = rd.section(item, "failures", "failures[]");
    if (item["rate"]) {
      if (has_rate || item["robot"] || item["at"]) rd.fail(item, "failures.rate", "give one {rate: P} on its own");
      s.failures.rate = failure.real("rate");
      has_rate = true;
      continue;
    }
    if (!item["robot"] || !item["at"]) rd.fail(item, "failures", "a scheduled failure needs robot and at");
    s.failures.scheduled.push_back({rd.integer32(item["robot"], "failures.robot", 0, s.robot_count() - 1),
                                    static_cast<Tick>(failure.integer("at"))});
  }
}

// Several errors, a line each, as one ScenarioError; one error is left to the reading proper, which
// stops at it as it always has.
void report(const std::vector<std::string>& errors) {
  if (errors.size() < 2) return;
  std::string all;
  for (const std::string& e : errors) all += (all.empty() ? "" : "\n") + e;
  throw ScenarioError(all);
}

// The sections of plain keys (the top level, map, comm, render, motion, the components' and a team's
// groups), each read on its own: a file with several bad keys is told of all of them at once. What
// depends on other keys (cells on the map, the team's start, tasks) is checked after, and stops at the
// first error, as a later error may only follow from an earlier one.
void report_every_section_error(const Reader& rd, const YAML::Node& root, const Registry& registry) {
  std::vector<std::string> errors = rd.section_errors(root, "", "");
  auto add = [&](const YAML::Node& node, const std::string& path, const std::string& schema_key) {
    if (!node || !node.IsMap()) return;  // the reading proper says what a section that is no mapping is
    for (std::string& e : rd.section_errors(node, path, schema_key)) errors.push_back(std::move(e));
  };
  if (root.IsMap()) {
    for (const char* section : {"map", "comm", "render", "motion"}) add(root[section], section, section);
    for (const Registry::Section& c : registry.sections()) add(root[c.name], c.name, c.name);
    // A key the file lacks reads as an invalid node, which tests false and must not be asked its type.
    const YAML::Node robots = root["robots"];
    if (robots && robots.IsMap() && !robots["groups"]) add(robots, "robots", "robots");
    if (robots && robots.IsSequence())
      for (const auto& g : robots) add(g, "robots", "robots[]");
  }
  report(errors);
}

}  // namespace

LoadedScenario reading::read_scenario(YAML::Node root, const std::string& source,
                                      const std::vector<Override>& overrides, const Registry& registry) {
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  for (const auto& o : overrides) reading::apply_override(root, o);
  const Reader rd(source, overrides, scenario_schema(registry));
  report_every_section_error(rd, root, registry);
  const Options top = rd.section(root, "", "");

  Scenario s;
  s.source = source;
  s.provenance.path = source;
  for (const auto& o : overrides) s.provenance.overrides.push_back(o.path + "=" + o.value);
  s.provenance.resolved_sha256 = sha256_hex(emitted(root));
  s.name = root["name"] ? rd.text(root["name"], "name") : source;
  s.seed = static_cast<std::uint64_t>(top.integer("seed"));
  s.strategy = top.word("strategy");
  s.task_allocation = top.word("task_allocation");
  s.max_ticks = static_cast<int>(top.integer("max_ticks"));
  read_map(rd, root, s);
  if (!root["robots"]) rd.fail(root, "robots", "missing required key 'robots'");
  HexMap m = build_map(s);
  read_robots(rd, root, s, m);
  read_comm(rd, root, s);
  read_render(rd, root, s);
  read_failures(rd, root, s);
  read_motion(rd, root["motion"], s);
  read_tasks(rd, root, s, m);
  read_civilians(rd, root, s, m);
  read_fire(rd, root, s, m);
  for (const Registry::Section& c : registry.sections())
    s.components.emplace(c.name, rd.section(root[c.name], c.name, c.name));
  for (const auto& kv : root)
    if (s.components.count(kv.first.Scalar())) s.sections_given.push_back(kv.first.Scalar());
  // Read means runnable: make_site throws when the robots do not fit or cannot reach every cell.
  auto site = std::make_shared<const Site>(make_site(s, std::move(m)));
  return {std::move(s), std::move(site)};
}

namespace {

// A key's path as `hexswarm keys` prints it: "comm.range", "tasks[].cell", "seed".
std::string key_path(const std::string& section, const std::string& key) {
  return section.empty() ? key : section + "." + key;
}

struct KeyRow {
  std::string path, type, fallback, range, doc;
};

std::vector<KeyRow> key_rows(const Registry& registry, const std::string& only) {
  std::vector<KeyRow> rows;
  bool found = only.empty();
  for (const SchemaSection& sec : scenario_schema(registry)) {
    // A list's items belong to the list's section: `keys tasks` lists tasks[].cell.
    const std::string name = item_schema(sec.path) ? sec.path.substr(0, sec.path.size() - 2) : sec.path;
    if (!only.empty() && name != only) continue;
    found = true;
    for (const OptionSpec& spec : sec.schema.specs()) {
      if (spec.type == OptionType::Section) continue;  // its keys follow under its own name
      rows.push_back(
          {key_path(sec.path, spec.key), spec.type_text(), spec.default_as_text(), spec.range_as_text(), spec.doc});
    }
  }
  if (!found) {
    // A registered component without options has no section: say that, rather than suggest another.
    if (registry.strategy(only) || registry.allocator(only) || registry.pilot(only))
      throw ScenarioError("keys: error: '" + only + "' has no options, so no section of its own (hexswarm list)");
    std::vector<std::string> names;
    for (const SchemaSection& sec : scenario_schema(registry))
      if (!sec.path.empty() && !item_schema(sec.path)) names.push_back(sec.path);
    throw ScenarioError("keys: error: no section '" + only + "'" + suggestion(only, names));
  }
  return rows;
}

}  // namespace

std::string keys_listing(const Registry& registry, const std::string& section) {
  const auto rows = key_rows(registry, section);
  std::size_t w[4] = {0, 0, 0, 0};
  for (const KeyRow& r : rows) {
    w[0] = std::max(w[0], r.path.size());
    w[1] = std::max(w[1], r.type.size());
    w[2] = std::max(w[2], r.fallback.size());
    w[3] = std::max(w[3], r.range.size());
  }
  std::string out;
  for (const KeyRow& r : rows) {
    const std::string* cols[4] = {&r.path, &r.type, &r.fallback, &r.range};
    for (int i = 0; i < 4; ++i) out += *cols[i] + std::string(w[i] - cols[i]->size() + 2, ' ');
    out += r.doc + "\n";
  }
  return out;
}

std::string keys_markdown(const Registry& registry) {
  std::string out =
      "# Scenario keys\n\n"
      "Every key a scenario file may hold, with its type, default, range or choices. Generated by\n"
      "`hexswarm keys --markdown`; a test fails when this page and the program differ. A key written\n"
      "`tasks[].cell` is a key of each item of the list `tasks`. Unknown keys are an error.\n\n"
      "| key | type | default | range or choices | meaning |\n|---|---|---|---|---|\n";
  auto cell = [](std::string text) {
    std::string escaped;
    for (char c : text) escaped += c == '|' ? std::string("\\|") : std::string(1, c);
    return escaped;
  };
  for (const KeyRow& r : key_rows(registry, ""))
    out += "| `" + r.path + "` | " + cell(r.type) + " | " + cell(r.fallback) + " | " + cell(r.range) + " | " +
           cell(r.doc) + " |\n";
  return out;
}

}  // namespace hexswarm
