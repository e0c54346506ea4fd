#pragma once
// Tasks (paper 4.4) as the world knows them, and the seam for whoever allocates robots to them. A task
// is found only when a robot explores its cell; it is worked on while robots hired for it, of every needed
// type, stand on its site (the cell and its passable neighbours, one robot per cell), until they have
// worked its duration.
#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "hexswarm/api/scenario.hpp"
#include "hexswarm/core/hex.hpp"
#include "hexswarm/radio/courier.hpp"
#include "hexswarm/radio/knowledge.hpp"
#include "hexswarm/radio/topology.hpp"
#include "hexswarm/robots/belief.hpp"

namespace hexswarm {

// A scenario's task (listed or drawn), a buried civilian's rescue, or a burning building.
enum class TaskKind : std::uint8_t { Listed, Rescue, Fire };

struct Task {
  CellId cell = kNoCell;
  std::vector<CellId> site;  // the cell, then its passable neighbours
  std::vector<std::pair<std::string, int>> needs;
  int duration = 1;  // grid steps
  int appears = 0;   // grid step from which it is there to be found
  Tick found_at = -1;
  RobotId finder = kNoRobot;
  Tick solved_at = -1;
  bool unsolvable = false;  // a needed type has fewer live robots than the task needs
  int progress = 0;         // ticks a full group has worked on site, in all
  // When there was nothing left to do there without its being solved: the tick a rescue's civilian died
  // (hexswarm/engine's civilians), or a fire burnt out or went out with nobody's water; -1 until then, and
  // for every other task.
  Tick expired_at = -1;
  // The tick by which its finder judged, from what it saw of the civilian (hit points over damage), that
  // the civilian would die; -1 for a task without a deadline.
  Tick judged_deadline = -1;
  TaskKind kind = TaskKind::Listed;

  bool open() const { return found_at >= 0 && solved_at < 0 && !unsolvable && expired_at < 0; }
  // Nothing left to do on its site, as a robot standing there sees: solved, its civilian dead, its fire out.
  bool closed() const { return solved_at >= 0 || expired_at >= 0; }
  bool appeared(Tick now, int ticks_per_step) const { return now >= static_cast<Tick>(appears) * ticks_per_step; }
  int size() const;
  int needs_of(const std::string& type) const;
  bool on_site(CellId c) const { return std::find(site.begin(), site.end(), c) != site.end(); }
};

// How many robots can work a task on `cell`: the cell and its passable neighbours.
int site_size(const HexMap& map, CellId cell);

// A task on `cell`, its site built from the map; not found yet.
Task make_task(const HexMap& map, CellId cell, std::vector<std::pair<std::string, int>> needs, int duration,
               int appears = 0);

// The scenario's tasks, then random_tasks drawn from the stream "tasks" (distinct passable cells that
// hold no listed task nor a listed civilian), their appearances from the stream "task_appearances".
std::vector<Task> make_tasks(const Scenario& s, const HexMap& map);

// The order in which tasks claim robots: by when they were found (the paper's), or by urgency, the
// deadline their finders judged first (tasks without one after every task with one), then when found.
enum class TaskRank { Found, Urgency };
TaskRank task_rank(const std::string& word);  // "found" or "urgency"
// An allocator's section with its one option, `rank`.
OptionSchema task_rank_schema();
// A smaller key ranks first; callers break ties between tasks by their own rule (index, cell).
std::pair<Tick, Tick> rank_key(const Task& t, TaskRank rank);

// A robot's part in the tasks, as its allocator decided: its sub-task period and, while it works for a
// task, which one, on which cell of the site, and who leads it there. A free robot (task -1) given a
// slot goes there instead of following its strategy (to look for others, say).
struct Assignment {
  Period period = Period::Exploring;
  int task = -1;
  CellId slot = kNoCell;
  RobotId leader = kNoRobot;
  bool hired() const { return task >= 0; }
};

// What an allocator is given each tick. `tasks` is the world's truth: an allocator that models robots
// deciding on their own view reads of it only what they sense (a task in the cell one explored, the
// state of a task whose site one stands on); the robots' beliefs and the network are in `knowledge`,
// `topology` and `courier`.
struct TaskView {
  Tick now;
  int ticks_per_step;
  const HexMap& map;
  const std::vector<Task>& tasks;
  const std::vector<CellId>& robot_cells;
  const std::vector<char>& alive;
  const std::vector<std::string>& robot_types;
  const Topology& topology;
  const Knowledge& knowledge;
  Courier& courier;
  Tick hop_latency;  // ticks per hop
  std::uint64_t seed;
};

class TaskAllocator {
 public:
  virtual ~TaskAllocator() = default;
  virtual std::string name() const = 0;
  // Called every tick, before the robots act: brings `assignments` (one per robot) up to date. A failed
  // robot's entry no longer matters. The world checks each hire: a slot on its task's site.
  virtual void plan(const TaskView& view, std::vector<Assignment>& assignments) = 0;
  // Counts of the allocator's own events for the summary (e.g. hand-overs, pre-emptions).
  virtual std::map<std::string, std::uint64_t> counters() const { return {}; }
};

}  // namespace hexswarm
