#pragma once
// The world's side of the tasks during a run (private to sim/): discovery, hiring through the
// allocator, the crews' commands, work on site, and the figures for the summary.
#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hexswarm/sim/grid_run.hpp"
#include "hexswarm/sim/strategy.hpp"
#include "hexswarm/sim/tasks.hpp"

namespace hexswarm {

class TaskBoard {
 public:
  TaskBoard(const Scenario& sc, const HexMap& map, TaskAllocator* allocator, int ticks_per_step)
      : map_(map), tasks_(make_tasks(sc, map)), allocator_(allocator), k_(ticks_per_step), paths_(map) {
    if (!tasks_.empty() && !allocator_)
      throw std::logic_error("the scenario has tasks, but the run was given no task allocator");
    const int n = sc.robot_count();
    for (RobotId r = 0; r < n; ++r) types_.push_back(sc.robot_type(r));
    robot_task_.assign(static_cast<std::size_t>(n), -1);
    task_at_.assign(static_cast<std::size_t>(map.cell_count()), -1);
    for (int i = 0; i < static_cast<int>(tasks_.size()); ++i) task_at_[tasks_[i].cell] = i;
  }

  bool empty() const { return tasks_.empty(); }

  // For frames: each task's state, and how much of its crew stands on its slots.
  std::vector<TaskMark> marks(const std::vector<CellId>& cells) const {
    std::vector<TaskMark> out;
    for (const Task& t : tasks_) {
      const TaskState state = t.unsolvable       ? TaskState::Unsolvable
                              : t.solved_at >= 0 ? TaskState::Solved
                              : t.found_at >= 0  ? TaskState::Found
                                                 : TaskState::Hidden;
      int on_site = 0;
      for (std::size_t i = 0; i < t.crew.size(); ++i) on_site += cells[t.crew[i]] == t.slots[i];
      out.push_back({t.cell, state, on_site, t.size()});
    }
    return out;
  }
  bool hired(RobotId r) const { return robot_task_[r] >= 0; }
  // The site cell a hired robot works on.
  CellId slot(RobotId r) const {
    const Task& task = tasks_[robot_task_[r]];
    for (std::size_t k = 0; k < task.crew.size(); ++k)
      if (task.crew[k] == r) return task.slots[k];
    return kNoCell;
  }

  // Robot r finished exploring `cell` at tick t: a task there is found.
  void explored(RobotId r, CellId cell, Tick t) {
    const int i = task_at_[cell];
    if (i < 0 || tasks_[i].found_at >= 0) return;
    tasks_[i].found_at = t;
    tasks_[i].finder = r;
  }

  // Once per tick, before decisions: tasks that can no longer be solved, then new hires.
  void plan(const std::vector<CellId>& cells, const std::vector<char>& alive) {
    if (tasks_.empty()) return;
    std::map<std::string, int> live;
    for (std::size_t r = 0; r < types_.size(); ++r) live[types_[r]] += alive[r];
    for (Task& task : tasks_) {
      if (!task.open()) continue;
      for (const auto& [type, count] : task.needs)
        if (live[type] < count) task.unsolvable = true;
      if (task.unsolvable) release(task);
    }
    for (const Hire& h : allocator_->plan({map_, tasks_, cells, alive, types_, robot_task_})) {
      if (robot_task_[h.robot] >= 0 || !tasks_[h.task].open())
        throw std::logic_error("allocator " + allocator_->name() + " hired a busy robot or for a closed task");
      tasks_[h.task].crew.push_back(h.robot);
      tasks_[h.task].slots.push_back(h.slot);
      robot_task_[h.robot] = h.task;
    }
  }

  // What a hired robot does instead of exploring: go to its slot, then wait there while the crew works.
  Command command(RobotId r, CellId here) {
    const CellId slot = this->slot(r);
    if (here == slot) return Command::wait(slot);
    return Command::move(slot, paths_.path(here, slot));
  }

  // After the tick's actions: every open task whose full crew stands on its slots works one tick.
  // Returns the robots released by tasks solved now.
  std::vector<RobotId> work(Tick t, const std::vector<CellId>& cells, const std::vector<char>& waiting) {
    std::vector<RobotId> released;
    for (Task& task : tasks_) {
      if (!task.open() || static_cast<int>(task.crew.size()) < task.size()) continue;
      bool on_site = true;
      for (std::size_t i = 0; i < task.crew.size(); ++i)
        on_site = on_site && cells[task.crew[i]] == task.slots[i] && waiting[task.crew[i]];
      if (!on_site || ++task.progress < task.duration * k_) continue;
      task.solved_at = t + 1;
      released.insert(released.end(), task.crew.begin(), task.crew.end());
      release(task);
    }
    return released;
  }

  // Per robot-tick: free (exploring), hired on its way (approaching), on its slot (solving).
  void count_periods(const std::vector<CellId>& cells, const std::vector<char>& alive) {
    for (std::size_t r = 0; r < robot_task_.size(); ++r) {
      if (!alive[r]) continue;
      if (robot_task_[r] < 0)
        ++exploring_;
      else if (cells[r] == slot(static_cast<RobotId>(r)))
        ++solving_;
      else
        ++approaching_;
    }
  }

  void failed(RobotId r) {
    const int i = robot_task_[r];
    if (i < 0) return;
    Task& task = tasks_[i];
    for (std::size_t k = 0; k < task.crew.size(); ++k)
      if (task.crew[k] == r) {
        task.crew.erase(task.crew.begin() + static_cast<std::ptrdiff_t>(k));
        task.slots.erase(task.slots.begin() + static_cast<std::ptrdiff_t>(k));
        break;
      }
    robot_task_[r] = -1;
    task.progress = 0;  // the crew is short: the work starts again once it is whole
  }

  // Nothing left to do: every task solved or unsolvable (tasks not found yet are not finished).
  bool finished() const {
    return std::all_of(tasks_.begin(), tasks_.end(), [](const Task& t) { return t.solved_at >= 0 || t.unsolvable; });
  }
  bool any_unsolvable() const {
    return std::any_of(tasks_.begin(), tasks_.end(), [](const Task& t) { return t.unsolvable; });
  }

  void report(RunResult& res) const {
    if (tasks_.empty()) return;
    TaskResult out;
    out.allocator = allocator_->name();
    for (const Task& t : tasks_) {
      TaskOutcome o{map_.offset(t.cell), t.size(), t.duration, t.found_at, t.solved_at, t.unsolvable, t.finder};
      // In grid steps, at both levels.
      if (o.found_at >= 0) o.found_at /= k_;
      if (o.solved_at >= 0) o.solved_at = (o.solved_at + k_ - 1) / k_;
      out.tasks.push_back(o);
    }
    const double total = exploring_ + approaching_ + solving_;
    out.period_share = {{"exploring", total > 0 ? exploring_ / total : 0.0},
                        {"approaching", total > 0 ? approaching_ / total : 0.0},
                        {"solving", total > 0 ? solving_ / total : 0.0}};
    res.tasks = std::move(out);
  }

 private:
  void release(Task& task) {
    for (RobotId m : task.crew) robot_task_[m] = -1;
    task.crew.clear();
    task.slots.clear();
  }

  const HexMap& map_;
  std::vector<Task> tasks_;
  TaskAllocator* allocator_;
  int k_;
  PathFinder paths_;
  std::vector<std::string> types_;
  std::vector<int> robot_task_;
  std::vector<int> task_at_;
  double exploring_ = 0, approaching_ = 0, solving_ = 0;  // robot-ticks
};

}  // namespace hexswarm
