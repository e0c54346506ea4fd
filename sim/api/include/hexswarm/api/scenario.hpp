#pragma once
// A scenario as the simulation uses it: validated and typed (scenario_reader.hpp reads it from YAML).
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "hexswarm/core/hex.hpp"
#include "hexswarm/api/options.hpp"
#include "hexswarm/core/words.hpp"
#include "hexswarm/radio/comm_config.hpp"

namespace hexswarm {

class Registry;
class Strategy;
class TaskAllocator;

enum class StartMode { Line, Corner, Center, Cells };

// The defaults of every config below are those of the scenario's schema (scenario_schema), which the
// reader fills them from; a test checks that the two agree.
struct RenderConfig {
  int every = 10;  // between frames: grid steps at the grid level, simulated seconds at the motion level
  int width = 1280;
  int height = 720;
  bool cell_ids = false;  // print each cell's id on it
};

// A robot that stops for good at a tick: it no longer moves, explores or transmits, and nobody is told.
struct ScheduledFailure {
  RobotId robot = kNoRobot;
  Tick at = 0;
};

struct FailureConfig {
  std::vector<ScheduledFailure> scheduled;
  double rate = 0.0;  // chance per live robot per tick, from the robot's own stream "failure"
};

// The motion level (docs/model.md): metres, seconds, and the robots' bodies. A grid step (one move, one tick
// of exploring) lasts seconds_per_step; the decision layer runs decisions_per_step rounds per step.
struct MotionConfig {
  double cell_radius = 1.0;    // m, centre to corner
  double robot_radius = 0.15;  // m
  double wheel_base = 0.25;    // m between the wheels
  double max_speed = 0.5;      // m/s, per wheel and forward
  double max_accel = 1.0;      // m/s^2, per wheel
  double time_step = 0.05;     // s, the fixed physics step
  // s; 0: the time to cross one cell (centre to centre) at max_speed.
  double seconds_per_step = 0;
  int decisions_per_step = 8;
  double sensor_range = 1.0;    // m, for rays and for sensing other robots
  int rays = 8;                 // range-finder rays, spread evenly around the robot
  int sense_every = 1;          // physics steps between sensor readings
  // Physics steps from a reading to the wheel command made from it: 0, the same step; 1, the next one,
  // which lets sensing and steering run beside Box2D's step on another core (docs/crowds.md).
  int actuation_latency = 0;
  double safety_margin = 0.03;  // m the avoidance keeps clear beyond touching
  std::string avoidance;        // the registered pilot that steers the bodies; empty: the first registered
  std::string engine;           // the physics engine under the bodies (box2d_v2, box2d_v3); empty: the first
  double rubble_density = 0.0;  // chance per passable cell of a rubble piece, from the seed
  std::vector<Offset> rubble;   // cells that get a rubble piece whatever the density
  // Solid boxes [x0, y0, x1, y1] in the world's metres (cell (0, 0)'s centre at the origin, y growing
  // with the row number): an imported map's occupied ground inside passable cells.
  std::vector<std::array<double, 4>> obstacles;

  double step_seconds() const;  // seconds_per_step, resolved
};

struct RobotGroup {
  std::string type;
  int count = 0;
  // A group may choose where it starts; otherwise it starts as the team does (Scenario::start).
  bool own_start = false;
  StartMode start = StartMode::Corner;
  std::vector<Offset> start_cells = {};  // with StartMode::Cells, one per robot of the group
};

// A task (paper 4.4): found only by exploring its cell; solved when robots of the needed types stand on
// its site (the cell and its neighbours, one robot per cell) together for `duration` steps. It is there
// from step `appears` on (the paper's dynamic environment: 0, from the start).
struct TaskSpec {
  Offset cell;
  std::vector<std::pair<std::string, int>> needs;  // type, count; in the order the scenario lists them
  int duration = 1;
  int appears = 0;
  int size() const;
};

// Tasks drawn from the seed (stream "tasks"): `count` distinct passable cells, each task with `needs`
// and a duration uniform in [duration_min, duration_max]; each appears at a step uniform in
// [appears_min, appears_max] (its own stream "task_appearances", so the cells and durations do not
// depend on it).
struct RandomTasks {
  int count = 0;
  std::vector<std::pair<std::string, int>> needs;
  int duration_min = 1;
  int duration_max = 1;
  int appears_min = 0;
  int appears_max = 0;
};

// Buried civilians whose health runs out (rcrs-server's misc simulator, docs/rcrs.md): one on each of
// `cells`, then `count` more on distinct passable cells that hold neither a listed task nor a civilian
// (stream "civilians"), each a rescue task for `needs`.
// A civilian starts with `hp` hit points and a bury injury drawn by its chances (slight, serious,
// critical; none for what they leave), whose damage grows every grid step by damage_k * d^2 + damage_l +
// a Gaussian noise (stream "civilian_damage") and is taken off its hit points; it dies at 0, and is saved
// once its rescuers have dug for its buriedness (in grid steps of one robot, shared by the crew).
struct CivilianConfig {
  bool enabled = false;
  std::vector<Offset> cells;
  int count = 0;
  std::vector<std::pair<std::string, int>> needs;  // empty: one robot of the team's first type
  int hp = 10000;
  int buriedness_min = 20;
  int buriedness_max = 60;
  std::array<double, 3> injury_chance{0.4, 0.5, 0.1};  // slight, serious, critical
  std::array<double, 3> injury_damage{3, 15, 100};
  double damage_k = 0.000035;
  double damage_l = 0.01;
  double noise_mean = 0.1;
  double noise_sd = 0.01;
  bool any() const { return enabled && (count > 0 || !cells.empty()); }
};

// Buildings that burn, heat their neighbours and are put out by robots (a reconstruction of rcrs-server's
// resq-fire on the hex map, docs/rcrs.md): every building cell holds fuel from its floor area, heats up
// by burning it, radiates to the buildings its rays reach and exchanges heat with its cell's air. Fires
// start on `starts`, on `random_starts` more building cells (stream "fire_starts") at step 0, and, every
// step, on as many cells as a Poisson draw of mean `ignition_lambda` says (stream "ignition"). A burning
// building is a task for `needs`, whose crew on site pours `water` a robot a step until it burns no more.
// Parameters keep resq-fire's names and units (energies per m^3, temperatures in degrees Celsius).
struct FireConfig {
  bool enabled = false;
  std::vector<Offset> starts;
  int random_starts = 0;
  double ignition_lambda = 0;
  std::vector<std::pair<std::string, int>> needs;  // empty: one robot of the team's first type
  double cell_size = 10;  // m between neighbouring cell centres
  // Per cell id: m^2 of floor; 0 for a cell that is no building. Empty: every passable cell is a
  // one-floor building filling its hexagon.
  std::vector<double> floor_area;
  // Buildings of several cells each (an imported city's), instead: each burns as one.
  struct Building {
    std::vector<Offset> cells;
    double floor = 0;  // m^2, all floors
    double walls = 0;  // m of outline; 0: a hexagon's of its ground area
  };
  std::vector<Building> whole_buildings;
  double energy = 2400;         // fuel per m^3 (resq-fire.wooden_energy)
  double capacity = 1.1;        // heat capacity per m^3 (resq-fire.wooden_capacity)
  double ignition_point = 47;   // resq-fire.wooden_ignition
  double burn_rate_mean = 0.15; // resq-fire.burn-rate-average
  double burn_rate_sd = 0.02;   // resq-fire.burn-rate-variance, taken as a deviation
  double radiation_coefficient = 0.011;
  double air_to_building_flow = 0.0015;
  double air_to_air_flow = 1.0;
  double air_cell_heat_capacity = 0.004;
  double air_cell_size = 5;     // m (resq-fire.cell_size, in mm there)
  double energy_loss = 0.86;
  double max_ray_distance = 200;  // m
  int rays = 60;                // per building, evenly spread from its centre
  double water = 12000;         // a robot's per step (resq-fire.max_extinguish_power_sum)
  double water_thermal_capacity = 20;
  double gamma = 0.2;  // water's effect on a building not burning, as a share (resq-fire.gamma)
  bool any() const { return enabled && (!starts.empty() || random_starts > 0 || ignition_lambda > 0); }
};

// The grid steps exploring a cell takes, drawn uniformly from [min, max] per cell.
struct ExploreRange {
  int min = 1;
  int max = 30;
};

// Where a scenario came from, for the outputs' provenance (docs/outputs.md): the reader fills it.
struct Provenance {
  std::string path;                    // the file as it was named (or the text's source)
  std::string sha256;                  // of the file's bytes
  std::vector<std::string> overrides;  // KEY.PATH=VALUE, in the order given
  std::string resolved_sha256;         // of the scenario with its overrides (hexswarm run --print-scenario)
};

struct Scenario {
  std::string source;  // the file it came from
  Provenance provenance;
  std::string name;
  std::uint64_t seed = 1;
  int width = 20;
  int height = 20;
  int explore_min = 1;  // map.explore_time: every cell's range, unless terrain gives the cell its own
  int explore_max = 30;
  // map.terrain: one range per cell, indexed by cell id (row-major); empty without terrain. A terrain's
  // blocked cells are in `blocked`, with the others.
  std::vector<ExploreRange> terrain;
  std::vector<Offset> blocked;
  std::vector<RobotGroup> groups;
  StartMode start = StartMode::Corner;
  std::vector<Offset> start_cells;  // with StartMode::Cells
  std::string strategy;             // a registered strategy; the reader sets the first registered by default
  CommConfig comm;
  RenderConfig render;
  FailureConfig failures;
  MotionConfig motion;
  std::vector<TaskSpec> tasks;
  RandomTasks random_tasks;
  CivilianConfig civilians;
  FireConfig fire;
  std::string task_allocation;  // a registered allocator; the reader sets the first registered by default
  int max_ticks = 0;            // 0: a generous bound derived from the map (see default_max_ticks)
  // Each registered component's options (its section, `gebea:` for gebea), defaults where not given.
  std::map<std::string, Options> components;
  // The components whose sections the file (or an override) gave, in the file's order.
  std::vector<std::string> sections_given;
  // Throws std::logic_error for a component without options.
  const Options& options(const std::string& component) const;

  int robot_count() const;
  // Cell c's explore-time range: its terrain's, or map.explore_time's.
  ExploreRange explore_range(CellId c) const;
  // The slowest explore time any cell can draw.
  int slowest_explore_time() const;
  // Robot r's group (ids run through the groups in the order they are listed) and that group's type.
  int robot_group(RobotId r) const;
  const std::string& robot_type(RobotId r) const { return groups[robot_group(r)].type; }
};

// A bad scenario or a bad name on the command line; the message is the whole error line
// (`FILE:LINE:COL: error: ...`, or `--set key: error: ...`).
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The registered strategy `name`, made with the scenario's options for it. Throws ScenarioError for a
// name the registry does not have.
std::unique_ptr<Strategy> make_strategy(const Registry& registry, const Scenario& s, const std::string& name);
// The scenario's task allocator (task_allocation), or none when the scenario has no tasks.
std::unique_ptr<TaskAllocator> make_allocator(const Registry& registry, const Scenario& s);

HexMap build_map(const Scenario& s);
int default_max_ticks(const Scenario& s);

}  // namespace hexswarm
