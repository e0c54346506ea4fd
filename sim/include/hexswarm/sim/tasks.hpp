#pragma once
// Tasks (paper 4.4) as the world knows them, and the seam for whoever allocates robots to them. A task
// is found only when a robot explores its cell; it is solved once robots of every needed type stand on
// its site (the cell and its passable neighbours, one robot per cell) together for its duration.
#include <string>
#include <utility>
#include <vector>

#include "hexswarm/sim/hex.hpp"
#include "hexswarm/sim/scenario.hpp"

namespace hexswarm {

struct Task {
  CellId cell = kNoCell;
  std::vector<CellId> site;  // the cell, then its passable neighbours
  std::vector<std::pair<std::string, int>> needs;
  int duration = 1;  // grid steps
  Tick found_at = -1;
  RobotId finder = kNoRobot;
  Tick solved_at = -1;
  bool unsolvable = false;  // a needed type has fewer live robots than the task needs
  int progress = 0;         // ticks the full crew has worked on site
  std::vector<RobotId> crew;
  std::vector<CellId> slots;  // crew[i] works on slots[i]

  bool open() const { return found_at >= 0 && solved_at < 0 && !unsolvable; }
  int size() const;
};

// The scenario's tasks, then random_tasks drawn from the stream "tasks" (distinct passable cells that
// hold no listed task).
std::vector<Task> make_tasks(const Scenario& s, const HexMap& map);

// What an allocator sees. Robots of `robot_task` -1 are free; the others are hired by that task.
struct TaskView {
  const HexMap& map;
  const std::vector<Task>& tasks;
  const std::vector<CellId>& robot_cells;
  const std::vector<char>& alive;
  const std::vector<std::string>& robot_types;
  const std::vector<int>& robot_task;
};

struct Hire {
  RobotId robot;
  int task;
  CellId slot;
};

class TaskAllocator {
 public:
  virtual ~TaskAllocator() = default;
  virtual std::string name() const = 0;
  // Called every tick: new hires for open tasks (each to a free slot of its task, each robot free).
  virtual std::vector<Hire> plan(const TaskView& view) = 0;
};

}  // namespace hexswarm
