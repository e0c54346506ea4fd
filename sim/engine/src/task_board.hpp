#pragma once
// The world's side of the tasks during a run (private to sim/): discovery, the allocator's assignments
// (checked), the hired robots' commands, work on site, and the figures for the summary.
#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hexswarm/api/strategy.hpp"
#include "hexswarm/api/tasks.hpp"
#include "hexswarm/engine/grid_run.hpp"
#include "civilians.hpp"
#include "hexswarm/engine/fire.hpp"

namespace hexswarm {

class TaskBoard {
 public:
  // `comm` as the run uses it, with its timings in ticks.
  TaskBoard(const Scenario& sc, const HexMap& map, TaskAllocator* allocator, int ticks_per_step, const CommConfig& comm)
      : map_(map),
        tasks_(make_tasks(sc, map)),
        allocator_(allocator),
        k_(ticks_per_step),
        hop_latency_(comm.share == Share::Global ? 0 : comm.hop_latency),
        paths_(map),
        courier_(comm, sc.seed),
        seed_(sc.seed) {
    if (sc.civilians.enabled) civilians_.emplace(sc, map, tasks_);
    task_at_.assign(static_cast<std::size_t>(map.cell_count()), -1);
    for (int i = 0; i < static_cast<int>(tasks_.size()); ++i) task_at_[tasks_[i].cell] = i;
    if (sc.fire.enabled) {
      fire_.emplace(sc, map);
      fire_task_at_.assign(static_cast<std::size_t>(map.cell_count()), -1);
      for (const CellId c : fire_->burning_cells()) add_fire(c, 0);
    }
    if (!tasks_.empty() && !allocator_)
      throw std::logic_error("the scenario has tasks, but the run was given no task allocator");
    const int n = sc.robot_count();
    for (RobotId r = 0; r < n; ++r) types_.push_back(sc.robot_type(r));
    assignments_.resize(static_cast<std::size_t>(n));
  }

  bool empty() const { return tasks_.empty(); }

  // For frames: each task that has appeared by tick `now`, its state, and how many robots hired for it
  // stand on its site.
  std::vector<TaskMark> marks(Tick now, const std::vector<CellId>& cells) const {
    std::vector<TaskMark> out;
    for (int i = 0; i < static_cast<int>(tasks_.size()); ++i) {
      const Task& t = tasks_[i];
      if (!t.appeared(now, k_)) continue;
      // A rescue whose civilian died is drawn as a task that can no longer be solved.
      const TaskState state = t.unsolvable || t.expired_at >= 0 ? TaskState::Unsolvable
                              : t.solved_at >= 0                ? TaskState::Solved
                              : t.found_at >= 0                 ? TaskState::Found
                                                                : TaskState::Hidden;
      int on_site = 0;
      for (std::size_t r = 0; r < assignments_.size(); ++r)
        on_site += assignments_[r].task == i && cells[r] != kNoCell && t.on_site(cells[r]);
      out.push_back({t.cell, state, on_site, t.size(), civilians_ ? civilians_->health(i) : -1.0f});
    }
    return out;
  }
  // For frames: per cell, its building's fire; empty without the scenario's fire.
  std::vector<FireMark> fire_marks() const {
    std::vector<FireMark> out;
    if (!fire_) return out;
    out.resize(static_cast<std::size_t>(map_.cell_count()), FireMark::None);
    for (CellId c = 0; c < map_.cell_count(); ++c) {
      const Fieryness f = fire_->fieryness(c);
      out[c] = on_fire(f)                    ? FireMark::Burning
               : f == Fieryness::BurntOut    ? FireMark::BurntOut
               : f >= Fieryness::MinorDamage ? FireMark::PutOut
                                             : FireMark::None;
    }
    return out;
  }
  bool hired(RobotId r) const { return assignments_[r].hired(); }
  // Hired, or sent somewhere by the allocator: either way it follows command(), not the strategy.
  bool directed(RobotId r) const { return assignments_[r].slot != kNoCell; }
  CellId slot(RobotId r) const { return assignments_[r].slot; }
  Period period(RobotId r) const { return assignments_[r].period; }

  // Robot r finished exploring `cell` at tick t: a task that is there is found.
  void explored(RobotId r, CellId cell, Tick t) {
    const int i = task_at_[cell];
    if (i < 0 || tasks_[i].found_at >= 0 || !tasks_[i].appeared(t, k_)) return;
    found(i, r, t);
  }

  // After tick t's actions: a task that appeared in a cell already searched (`searched[c]` > 0) is found
  // by the lowest-id live robot standing on that cell. A searched cell is not searched again; whoever
  // stands on it sees what is new there.
  // A fire is seen by the lowest-id live robot on or beside its building: flames show (sense_fires).
  void sense(Tick t, const std::vector<CellId>& cells, const std::vector<int>& searched) {
    if (fire_) sense_fires(t, cells);
    for (int i = 0; i < static_cast<int>(tasks_.size()); ++i) {
      const Task& task = tasks_[i];
      if (task.kind == TaskKind::Fire) continue;
      if (task.found_at >= 0 || searched[task.cell] == 0 || !task.appeared(t, k_)) continue;
      const auto on = std::find(cells.begin(), cells.end(), task.cell);
      if (on == cells.end()) continue;
      found(i, static_cast<RobotId>(on - cells.begin()), t);
    }
  }

  // Once per tick, before decisions: tasks that can no longer be solved, then the allocator's turn.
  void plan(Tick t, const std::vector<CellId>& cells, const std::vector<char>& alive, const Topology& topology,
            const Knowledge& knowledge) {
    if (tasks_.empty()) return;
    std::map<std::string, int> live;
    for (std::size_t r = 0; r < types_.size(); ++r) live[types_[r]] += alive[r];
    for (Task& task : tasks_)
      if (task.open())
        for (const auto& [type, count] : task.needs)
          if (live[type] < count) task.unsolvable = true;
    allocator_->plan({t, k_, map_, tasks_, cells, alive, types_, topology, knowledge, courier_, hop_latency_, seed_},
                     assignments_);
    for (std::size_t r = 0; r < assignments_.size(); ++r) {
      const Assignment& a = assignments_[r];
      if (!a.hired() || !alive[r]) {
        if (alive[r] && a.slot != kNoCell && !map_.passable(a.slot))
          throw std::logic_error("allocator " + allocator_->name() + " sent robot " + std::to_string(r) +
                                 " to a cell it cannot stand on");
        continue;
      }
      if (a.task >= static_cast<int>(tasks_.size()) || !tasks_[a.task].on_site(a.slot))
        throw std::logic_error("allocator " + allocator_->name() + " hired robot " + std::to_string(r) +
                               " for a cell off its task's site");
    }
  }

  // What a directed robot does instead of exploring: go to its slot, then wait there.
  Command command(RobotId r, CellId here) {
    const CellId slot = this->slot(r);
    if (here == slot) return Command::wait(slot);
    return Command::move(slot, paths_.path(here, slot));
  }

  // After the tick's actions: every open task works one tick while robots hired for it stand waiting on
  // distinct cells of its site, as many of every needed type as it needs. A fire's crew pours its water,
  // a tick's share of a step's, and the fire's task ends when it burns no more (burn).
  void work(Tick t, const std::vector<CellId>& cells, const std::vector<char>& waiting) {
    for (int i = 0; i < static_cast<int>(tasks_.size()); ++i) {
      Task& task = tasks_[i];
      if (!task.open()) continue;
      std::map<std::string, int> present;
      std::vector<CellId> taken;
      for (std::size_t r = 0; r < assignments_.size(); ++r) {
        const CellId c = cells[r];
        if (assignments_[r].task != i || c == kNoCell || !waiting[r] || !task.on_site(c)) continue;
        if (std::find(taken.begin(), taken.end(), c) != taken.end()) continue;
        taken.push_back(c);
        ++present[types_[r]];
      }
      const bool whole = std::all_of(task.needs.begin(), task.needs.end(),
                                     [&](const auto& need) { return present[need.first] >= need.second; });
      if (!whole) continue;
      ++task.progress;
      if (task.kind == TaskKind::Fire)
        fire_->pour(task.cell, static_cast<double>(taken.size()) * fire_->config().water / k_);
      else if (task.progress >= task.duration * k_)
        task.solved_at = t + 1;
    }
    if ((t + 1) % k_ != 0) return;
    if (civilians_) civilians_->step(t + 1, tasks_);
    if (fire_) burn(t + 1);
  }

  // What robots sense of the tasks after tick t, for their status maps ("tasks seen"): every live robot
  // on the site of a task that has been found sees it, and sees whether it is closed.
  // In task order, then robot order. Each robot looks up the found tasks whose site holds its cell (a
  // city on fire has thousands of tasks, a site seven cells).
  std::vector<std::pair<RobotId, TaskSeen>> sensed(const std::vector<CellId>& cells) const {
    std::vector<std::pair<int, RobotId>> seen;
    if (found_on_.empty()) return {};
    for (std::size_t r = 0; r < cells.size(); ++r)
      if (cells[r] != kNoCell)
        for (const int i : found_on_[cells[r]]) seen.emplace_back(i, static_cast<RobotId>(r));
    std::sort(seen.begin(), seen.end());
    std::vector<std::pair<RobotId, TaskSeen>> out;
    out.reserve(seen.size());
    for (const auto& [i, r] : seen) out.emplace_back(r, TaskSeen{tasks_[i].cell, tasks_[i].found_at, tasks_[i].closed()});
    return out;
  }

  // Per live robot-tick: its period; and, for robots approaching a live leader, whether they are in the
  // leader's network (what hiring through the network does to connectivity, measured).
  void count_periods(const std::vector<char>& alive, const Topology& topology) {
    for (std::size_t r = 0; r < assignments_.size(); ++r) {
      if (!alive[r]) continue;
      const Assignment& a = assignments_[r];
      ++period_ticks_[static_cast<int>(a.period)];
      if (a.period != Period::Approaching || a.leader == kNoRobot || !alive[a.leader]) continue;
      ++approach_ticks_;
      approach_connected_ += topology.component(static_cast<RobotId>(r)) == topology.component(a.leader);
    }
  }

  // Nothing left to do: every task closed or unsolvable (tasks not found yet are not finished). A rescue
  // whose civilian died is over; the run still completes, and counts the dead (civilians in the summary).
  // While a building burns, more fires may come of it.
  bool finished() const {
    return std::all_of(tasks_.begin(), tasks_.end(), [](const Task& t) { return t.closed() || t.unsolvable; }) &&
           (!fire_ || fire_->burning() == 0);
  }
  bool any_unsolvable() const {
    return std::any_of(tasks_.begin(), tasks_.end(), [](const Task& t) { return t.unsolvable; });
  }

  void report(RunResult& res) const {
    if (fire_) res.buildings = fire_->result();
    if (tasks_.empty()) return;
    TaskResult out;
    out.allocator = allocator_->name();
    for (const Task& t : tasks_) {
      TaskOutcome o{map_.offset(t.cell), t.size(),    t.duration,   t.appears,    t.found_at,
                    t.solved_at,         t.unsolvable, t.finder,    t.expired_at, t.kind};
      // In grid steps, at both levels.
      if (o.found_at >= 0) o.found_at /= k_;
      if (o.expired_at >= 0) o.expired_at /= k_;
      if (o.solved_at >= 0) o.solved_at = (o.solved_at + k_ - 1) / k_;
      out.tasks.push_back(o);
    }
    double total = 0;
    for (const double n : period_ticks_) total += n;
    for (int p = 0; p < kPeriods; ++p)
      out.period_share[period_name(static_cast<Period>(p))] = total > 0 ? period_ticks_[p] / total : 0.0;
    out.approach_connected_fraction = approach_ticks_ > 0 ? approach_connected_ / approach_ticks_ : 1.0;
    out.messages = courier_.counts();
    out.counters = allocator_->counters();
    res.tasks = std::move(out);
    if (civilians_) res.civilians = civilians_->result(tasks_);
  }

 private:
  // The fires not yet seen whose building a live robot stands on or beside, each seen by the lowest id of
  // them (a building of many cells shows its flames along all of them).
  void sense_fires(Tick t, const std::vector<CellId>& cells) {
    std::map<int, RobotId> seen;  // by task, in task order
    std::array<CellId, 6> around{};
    for (RobotId r = static_cast<RobotId>(cells.size()) - 1; r >= 0; --r) {
      if (cells[r] == kNoCell) continue;
      const int n = map_.neighbours(cells[r], around);
      for (int k = -1; k < n; ++k) {
        const CellId at = fire_->task_cell(k < 0 ? cells[r] : around[k]);
        const int i = at == kNoCell ? -1 : fire_task_at_[at];
        if (i < 0 || tasks_[i].found_at >= 0 || tasks_[i].closed() || !tasks_[i].appeared(t, k_)) continue;
        seen[i] = r;
      }
    }
    for (const auto& [i, r] : seen) found(i, r, t);
  }

  // Robot r finds task i at tick t, and sees what its civilian, if any, has left.
  void found(int i, RobotId r, Tick t) {
    if (found_on_.empty()) found_on_.resize(static_cast<std::size_t>(map_.cell_count()));
    for (const CellId c : tasks_[i].site) found_on_[c].push_back(i);
    tasks_[i].found_at = t;
    tasks_[i].finder = r;
    if (civilians_) tasks_[i].judged_deadline = civilians_->judged_deadline(i, t, k_);
  }

  // Step `now` of the fire: each building newly alight becomes a fire task (appearing now), and each fire
  // that burns no more ends its task: solved if its crew's water put it out, else expired.
  void burn(Tick now) {
    std::vector<CellId> lit;
    fire_->step(lit);
    for (const CellId c : lit) add_fire(c, static_cast<int>(now / k_));
    for (Task& task : tasks_) {
      const Fieryness state = fire_->fieryness(task.cell);
      if (task.kind != TaskKind::Fire || task.closed() || on_fire(state)) continue;
      if (task.progress > 0 && state != Fieryness::BurntOut)
        task.solved_at = now;
      else
        task.expired_at = now;
    }
  }
  // A building alight is a task of its own unless its cell holds another (a rescue in a burning building
  // is still a rescue), its fire's task is still open, or its site is too small for the crew. A building
  // that burns again after its fire ended is a new task there.
  void add_fire(CellId c, int step) {
    if (task_at_[c] >= 0 || (fire_task_at_[c] >= 0 && !tasks_[fire_task_at_[c]].closed())) return;
    Task t = make_task(map_, c, fire_->config().needs, 1, step);
    if (static_cast<int>(t.site.size()) < t.size()) return;
    t.kind = TaskKind::Fire;
    fire_task_at_[c] = static_cast<int>(tasks_.size());
    tasks_.push_back(std::move(t));
  }

  const HexMap& map_;
  std::vector<Task> tasks_;
  std::optional<Civilians> civilians_;  // their rescues are among tasks_
  std::optional<Fire> fire_;            // and so are its fires, from the first tick each burns
  std::vector<int> fire_task_at_;  // per cell: its fire's task, -1 for none
  // Per cell: the found tasks whose site holds it, in order found; empty until a task is found.
  std::vector<std::vector<int>> found_on_;
  TaskAllocator* allocator_;
  int k_;
  Tick hop_latency_;
  PathFinder paths_;
  Courier courier_;
  std::uint64_t seed_;
  std::vector<std::string> types_;
  std::vector<Assignment> assignments_;
  std::vector<int> task_at_;
  std::array<double, kPeriods> period_ticks_{};  // live robot-ticks per period
  double approach_ticks_ = 0, approach_connected_ = 0;
};

}  // namespace hexswarm
