#pragma once
// A scenario file (YAML) turned into a validated, typed Scenario. Every rejection names the file, line
// and column (or, for a --set override, the key path) and the key, and suggests the nearest valid key
// when a key is unknown.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "hexswarm/sim/hex.hpp"

namespace hexswarm {

enum class Share { Network, Global };
enum class StartMode { Line, Corner, Center, Cells };
// The router consult (section 4.3): Off; Alarm, a neighbour alarms when the departing robot is its only
// router (the paper's words); AlarmAtTarget, a neighbour alarms only when the robot's move to its
// destination would leave some robot of the network without a route (the paper's "its navigation to a
// new unexplored cell may cause ... to lose connection", judged at the destination).
enum class Consult { Off, Alarm, AlarmAtTarget };

struct CommConfig {
  int range = 1;
  int hop_latency = 0;
  double loss = 0.0;
  int hello_timeout = 5;
  Share share = Share::Network;
};

// What a GEBEA robot does when it has no expansion (the paper is silent): Frontier, go to the nearest
// cell it believes unexplored and free; Regroup, when it hears nobody, first walk to where it last heard
// a robot (as the paper's reconnection rule walks to a failed robot's cell), and go frontier otherwise.
enum class Stall { Frontier, Regroup };

struct GebeaConfig {
  Consult consult = Consult::Alarm;
  Stall stall = Stall::Frontier;
  // Ticks a robot keeps waiting on a standing alarm before it leaves anyway; 0 waits for as long as the
  // alarm stands.
  int consult_patience = 0;
  // A robot that has heard nobody since it was deployed (a stray) runs the asterisk search: rays along
  // the six hex directions from its start cell, out this many cells and back, doubling after each full
  // asterisk: the paper's "estimated distance to the main group".
  int asterisk_radius = 6;
};

struct RenderConfig {
  int every = 10;  // ticks between frames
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

// The motion level (DESIGN.md): metres, seconds, and the robots' bodies. A grid step (one move, one tick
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
  double safety_margin = 0.03;  // m the avoidance keeps clear beyond touching
  bool avoidance = true;        // false: robots drive straight at their waypoints (motion.avoidance: none)
  double rubble_density = 0.0;  // chance per passable cell of a rubble piece, from the seed
  std::vector<Offset> rubble;   // cells that get a rubble piece whatever the density

  double step_seconds() const;  // seconds_per_step, resolved
};

struct RobotGroup {
  std::string type;
  int count = 0;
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

struct Scenario {
  std::string source;  // the file it came from
  std::string name;
  std::uint64_t seed = 1;
  int width = 20;
  int height = 20;
  int explore_min = 1;
  int explore_max = 30;
  std::vector<Offset> blocked;
  std::vector<RobotGroup> groups;
  StartMode start = StartMode::Corner;
  std::vector<Offset> start_cells;  // with StartMode::Cells
  std::string strategy = "gebea";
  CommConfig comm;
  GebeaConfig gebea;
  RenderConfig render;
  FailureConfig failures;
  MotionConfig motion;
  std::vector<TaskSpec> tasks;
  RandomTasks random_tasks;
  std::string task_allocation = "roaming";  // one of task_allocation_names()
  int max_ticks = 0;                        // 0: a generous bound derived from the map (see default_max_ticks)

  int robot_count() const;
  // Robot r's group (ids run through the groups in the order they are listed) and that group's type.
  int robot_group(RobotId r) const;
  const std::string& robot_type(RobotId r) const { return groups[robot_group(r)].type; }
};

// Who hires robots for tasks: "roaming" (the paper's sub-task period roaming over the ad hoc network)
// or "oracle" (the reference: global knowledge, no messages).
inline std::vector<std::string> task_allocation_names() { return {"roaming", "oracle"}; }

// A --set override: "key.path=value", the value parsed as YAML.
struct Override {
  std::string path;
  std::string value;
};

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `strategies` lists the strategy names the caller can run; `strategy:` must be one of them.
Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides,
                       const std::vector<std::string>& strategies);
Scenario parse_scenario(const std::string& text, const std::string& source, const std::vector<Override>& overrides,
                        const std::vector<std::string>& strategies);
Override parse_override(const std::string& arg);

HexMap build_map(const Scenario& s);
int default_max_ticks(const Scenario& s);

// The closest of `candidates` to `word` by edit distance, or "" when none is reasonably close.
std::string nearest_word(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace hexswarm
