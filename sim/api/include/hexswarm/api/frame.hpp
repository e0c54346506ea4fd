#pragma once
// What a picture of the world needs, taken from the executor every render.every ticks. The renderer
// (render/) reads it; nothing in the simulation depends on the renderer.
#include <string>
#include <utility>
#include <vector>

#include "hexswarm/robots/belief.hpp"

namespace hexswarm {

class Knowledge;

// Reexploring: explored already, and a robot that did not hear of it explores it again (overlap).
enum class CellState : std::uint8_t { Unknown, Exploring, Explored, Blocked, Reexploring };

struct RobotMark {
  CellId cell;
  Activity activity;
  bool failed = false;
  CellId target = kNoCell;  // the cell it explores or heads for
  // At the motion level: the body's pose, in cell radii from cell (0, 0)'s centre (y grows with rows).
  bool placed = false;
  float x = 0, y = 0, heading = 0;
  int group = 0;                      // index into Frame::groups: the robot's type
  Period period = Period::Exploring;  // its sub-task period, when the scenario has tasks
};

enum class TaskState : std::uint8_t { Hidden, Found, Solved, Unsolvable };

// A building's fire as frames show it (hexswarm/engine/fire.hpp has the states behind it).
enum class FireMark : std::uint8_t { None, Burning, PutOut, BurntOut };

struct TaskMark {
  CellId cell;
  TaskState state;
  int crew_on_site = 0;  // hired robots standing on their site cells
  int needs = 0;
  float health = -1;  // a buried civilian's hit points, of the 10,000 most; -1: the task is no rescue
};

// A static obstacle's outline (rubble), in the same units as RobotMark's pose.
using Outline = std::vector<std::pair<float, float>>;

struct Frame {
  Tick time = 0;
  int width = 0;  // map size in cells
  int height = 0;
  std::vector<CellState> cells;
  std::vector<RobotMark> robots;
  std::vector<std::pair<RobotId, RobotId>> links;  // radio links, each once
  double explored_fraction = 0;
  int networks = 0;
  double seconds = -1;     // at the motion level, the simulated time
  float robot_radius = 0;  // at the motion level, in cell radii
  std::vector<Outline> rubble;
  std::vector<TaskMark> tasks;
  std::vector<FireMark> fire;  // per cell, with a scenario's fire; empty without
  std::vector<std::string> groups;  // robot types, in the order the scenario lists its groups
  // The robots' beliefs, for a trace; set only while a trace's sink is called, and only valid then.
  const Knowledge* knowledge = nullptr;
};

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void frame(const Frame& f) = 0;
};

}  // namespace hexswarm
