#pragma once
// The decision loop both levels share: failures, the radio round, decisions, actions and metrics, tick
// by tick. How a robot gets from cell to cell is the Locomotion's business: one cell per tick at the
// grid level, Box2D bodies at the motion level. Private to sim/.
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "hexswarm/sim/grid_run.hpp"
#include "hexswarm/sim/knowledge.hpp"
#include "hexswarm/sim/rng.hpp"
#include "hexswarm/sim/topology.hpp"
#include "task_board.hpp"

namespace hexswarm {

class Locomotion {
 public:
  virtual ~Locomotion() = default;
  // Ticks per grid step: 1 at the grid level; the motion level decides several times per step.
  virtual int ticks_per_step() const = 0;
  // Set off along `path` (the current cell excluded, the destination last).
  virtual void start(RobotId r, std::vector<CellId> path) = 0;
  // Stop and stay; while `explore` is a cell, the robot is exploring it and must not leave it.
  virtual void hold(RobotId r, CellId explore) = 0;
  virtual void freeze(RobotId r) = 0;  // failed for good
  // Carries every moving robot on by one tick; afterwards cell() and arrived() tell where each one is.
  virtual void advance(Tick t) = 0;
  virtual CellId cell(RobotId r) const = 0;
  virtual bool arrived(RobotId r) const = 0;
  // An explorer's clock runs only once it has settled in its cell (a body told to explore while still
  // rolling first comes to rest at the cell's centre).
  virtual bool settled(RobotId) const { return true; }
  // Frames: ticks between them for render.every (ticks at the grid level, seconds at the motion level),
  // where a robot is drawn, and whatever else the level shows.
  virtual Tick frame_interval(int every) const { return every; }
  virtual void place(RobotId, RobotMark&) const {}
  virtual void decorate(Tick, Frame&) const {}
  // The level's own results, after the last tick.
  virtual void finish(Tick, RunResult&) {}
};

struct Body {
  CellId cell = kNoCell;
  Activity activity = Activity::Idle;
  CellId target = kNoCell;
  int progress = 0;
};

class Mission final : public Sensors {
 public:
  Mission(const Scenario& sc, const HexMap& map, const std::vector<CellId>& starts, Strategy& strategy,
          Locomotion& locomotion, const RunOptions& options)
      : sc_(sc),
        strategy_(strategy),
        locomotion_(locomotion),
        frames_(options.frames),
        progress_(options.progress),
        map_(map),
        times_(explore_times(sc, map_)),
        starts_(starts),
        comm_(comm_used(sc, strategy)),
        topology_(map_),
        k_(locomotion.ticks_per_step()),
        tasks_(sc, map, options.allocator, k_, in_ticks(comm_, k_)) {
    const int n = static_cast<int>(starts_.size());
    knowledge_ = make_knowledge(in_ticks(comm_, k_), map_.cell_count(), n, sc.seed, options.knowledge);
    bodies_.resize(static_cast<std::size_t>(n));
    selves_.resize(static_cast<std::size_t>(n));
    for (RobotId r = 0; r < n; ++r) {
      bodies_[r].cell = starts_[r];
      selves_[r] = TableEntry{starts_[r], kNoCell, 0, 0, Activity::Idle, Period::Exploring, true};
      failure_streams_.emplace_back(sc.seed, "failure", static_cast<std::uint64_t>(r));
    }
    alive_.assign(static_cast<std::size_t>(n), 1);
    released_.assign(static_cast<std::size_t>(n), 0);
    times_explored_.assign(static_cast<std::size_t>(map_.cell_count()), 0);
    explorer_on_.assign(static_cast<std::size_t>(map_.cell_count()), kNoRobot);
    strategy_.reset({map_, starts_, k_, sc.comm.range});
  }

  bool cell_taken_by_other(RobotId self) const override {
    const RobotId o = explorer_on_[bodies_[self].cell];
    return o != kNoRobot && o != self;
  }
  bool departure_alarm(RobotId self, CellId destination) const override {
    if (destination == kNoCell) return topology_.only_router(self);
    return !topology_.connected_if_moved(self, destination, comm_.range);
  }

  RunResult run() {
    RunResult res;
    res.scenario = sc_.name;
    res.strategy = strategy_.name();
    res.share = comm_.share == Share::Global ? "global" : "network";
    res.seed = sc_.seed;
    res.cells_total = map_.passable_count();
    res.lower_bound = lower_bound(map_, times_, starts_);
    const long long max_steps = sc_.max_ticks > 0 ? sc_.max_ticks : default_max_ticks(sc_);
    const Tick max_ticks = static_cast<Tick>(std::min<long long>(max_steps * k_, 2000000000LL));
    const int n = static_cast<int>(bodies_.size());
    std::vector<CellId> cells(static_cast<std::size_t>(n));
    long long connected_ticks = 0;
    double share_sum = 0;
    res.coverage.push_back({0, 0.0, 0, 0.0});
    Tick t = 0;
    for (;; ++t) {
      if (explored_total_ == map_.passable_count() && tasks_.finished()) {
        // A task that can never be solved (a needed type absent or lost) leaves the mission incomplete.
        res.completed = !tasks_.any_unsolvable();
        res.status = res.completed ? "completed" : "unsolvable_tasks";
        break;
      }
      if (t >= max_ticks) {
        res.status = "tick_limit";
        break;
      }
      fail_robots(t);
      res.robots_failed = failed_;
      if (failed_ == n) {
        res.status = "all_failed";
        break;
      }
      // Sense and hear: who is in range (failed robots transmit nothing), then the radio round.
      for (RobotId r = 0; r < n; ++r) cells[r] = alive_[r] ? bodies_[r].cell : kNoCell;
      topology_.rebuild(cells, comm_.range);
      for (RobotId r = 0; r < n; ++r) selves_[r].heard = t;
      knowledge_->exchange(t, topology_, selves_);
      track_strays(t, res);
      track_reconnections(t, res);
      // Hire for tasks, decide in robot id order (a hired robot follows its task, the others the
      // strategy), then act: one thing per robot per tick; then crews on site work.
      if (!tasks_.empty()) plan_tasks(t, cells);
      for (RobotId r = 0; r < n; ++r) {
        if (tasks_.directed(r)) {
          if (needs_task_command(r)) apply(r, t, tasks_.command(r, bodies_[r].cell));
        } else if (needs_decision(r) || released_[r]) {
          apply(r, t, strategy_.decide({r, bodies_[r].cell, in_transit(r), knowledge_->view(r), *this}));
        }
      }
      locomotion_.advance(t);
      for (RobotId r = 0; r < n; ++r) act(r, t);
      if (!tasks_.empty()) work_on_tasks(t);

      const int largest = topology_.largest_component_size();
      connected_ticks += topology_.component_count() == 1;
      const double share = static_cast<double>(largest) / topology_.live_count();  // of the live robots
      share_sum += share;
      res.max_belief_objects = std::max(res.max_belief_objects, knowledge_->belief_objects());
      res.coverage.push_back(
          {t + 1, static_cast<double>(explored_total_) / map_.passable_count(), topology_.component_count(), share});
      if (frames_ && t % locomotion_.frame_interval(sc_.render.every) == 0) emit_frame(t, res.coverage.back());
      if (progress_) progress_(t + 1, res.coverage.back().explored_fraction);
    }
    if (frames_) emit_frame(t, res.coverage.back());  // the final state
    res.ticks_per_step = k_;
    res.completion_time = (t + k_ - 1) / k_;
    res.cells_explored = explored_total_;
    res.connected_fraction = t > 0 ? static_cast<double>(connected_ticks) / t : 1.0;
    res.largest_network_share = t > 0 ? share_sum / t : 1.0;
    res.overlap_cells = overlap_cells_;
    res.messages = knowledge_->messages();
    res.delistings = knowledge_->delistings();
    res.network_splits = knowledge_->splits();
    res.false_delistings = knowledge_->false_delistings();
    res.explorations_interrupted = interrupted_;
    res.never_reconnected = static_cast<int>(cut_off_.size());
    res.strategy_counters = strategy_.counters();
    tasks_.report(res);
    locomotion_.finish(t, res);
    return res;
  }

 private:
  static CommConfig comm_used(const Scenario& sc, const Strategy& strategy) {
    CommConfig c = sc.comm;
    if (strategy.needs_global_knowledge()) c.share = Share::Global;
    return c;
  }
  // The radio's timings are in grid steps; a tick here is 1/k of one.
  static CommConfig in_ticks(CommConfig c, int k) {
    c.hop_latency *= k;
    c.hello_timeout *= k;
    return c;
  }

  // The world as it is after tick t's actions (radio links as they were heard during tick t).
  void emit_frame(Tick t, const CoverageSample& sample) {
    Frame f;
    f.time = t / k_;
    f.width = map_.width();
    f.height = map_.height();
    f.cells.resize(static_cast<std::size_t>(map_.cell_count()));
    for (CellId c = 0; c < map_.cell_count(); ++c)
      f.cells[c] = map_.blocked(c)               ? CellState::Blocked
                   : explorer_on_[c] != kNoRobot ? CellState::Exploring
                   : times_explored_[c] > 0      ? CellState::Explored
                                                 : CellState::Unknown;
    for (RobotId r = 0; r < static_cast<RobotId>(bodies_.size()); ++r) {
      f.robots.push_back({bodies_[r].cell, bodies_[r].activity, alive_[r] == 0});
      f.robots.back().group = sc_.robot_group(r);
      if (!tasks_.empty()) f.robots.back().period = tasks_.period(r);
      locomotion_.place(r, f.robots.back());
    }
    locomotion_.decorate(t, f);
    std::vector<CellId> cells;
    for (const Body& b : bodies_) cells.push_back(b.cell);
    f.tasks = tasks_.marks(t, cells);
    for (const RobotGroup& g : sc_.groups) f.groups.push_back(g.type);
    for (RobotId r = 0; r < topology_.robot_count(); ++r)
      for (const RobotId* o = topology_.neighbours_begin(r); o != topology_.neighbours_end(r); ++o)
        if (*o > r) f.links.emplace_back(r, *o);
    f.explored_fraction = sample.explored_fraction;
    f.networks = sample.networks;
    frames_->frame(f);
  }

  bool in_transit(RobotId r) const { return bodies_[r].activity == Activity::Moving; }

  void track_strays(Tick t, RunResult& res) {
    const int largest = topology_.largest_component();
    if (t == 0) {
      for (RobotId r = 0; r < static_cast<RobotId>(bodies_.size()); ++r)
        if (topology_.component(r) != largest) stray_.push_back(r);
      res.strays = static_cast<int>(stray_.size());
    }
    for (auto it = stray_.begin(); it != stray_.end();) {
      if (topology_.component(*it) != largest || largest < 0) {
        ++it;
        continue;
      }
      res.stray_join_times.push_back(t / k_);  // in grid steps
      ++res.strays_joined;
      it = stray_.erase(it);
    }
  }

  void track_reconnections(Tick t, RunResult& res) {
    for (auto it = cut_off_.begin(); it != cut_off_.end();) {
      auto& [since, neighbours] = *it;
      std::erase_if(neighbours, [&](RobotId n) { return !alive_[n]; });
      const bool together = std::all_of(neighbours.begin(), neighbours.end(), [&](RobotId n) {
        return topology_.component(n) == topology_.component(neighbours.front());
      });
      if (!together) {
        ++it;
        continue;
      }
      res.reconnect_times.push_back((t - since) / k_);  // in grid steps
      it = cut_off_.erase(it);
    }
  }

  // Failures at the start of tick t: scheduled ones, then the random rate from each robot's own stream
  // (drawn for every live robot every tick, so one robot's failure never shifts another's draws).
  void fail_robots(Tick t) {
    for (const ScheduledFailure& f : sc_.failures.scheduled)
      if (f.at * k_ == t && alive_[f.robot]) fail(f.robot, t);
    if (sc_.failures.rate <= 0) return;
    for (RobotId r = 0; r < static_cast<RobotId>(bodies_.size()); ++r)
      if (alive_[r] && failure_streams_[r].chance(failure_chance_)) fail(r, t);
  }

  void fail(RobotId r, Tick t) {
    // Its neighbours as they were heard last (the topology of the previous tick).
    if (r < topology_.robot_count())
      cut_off_.push_back({t, std::vector<RobotId>(topology_.neighbours_begin(r), topology_.neighbours_end(r))});
    alive_[r] = 0;
    ++failed_;
    locomotion_.freeze(r);
    Body& b = bodies_[r];
    if (b.activity == Activity::Exploring) {
      explorer_on_[b.cell] = kNoRobot;  // the work done in the cell is lost with the robot
      ++interrupted_;
    }
    knowledge_->on_failed(r);
  }

  // A directed robot is told its command unless it is exploring (it finishes the cell first) or
  // already on its way to its slot.
  bool needs_task_command(RobotId r) const {
    const Body& b = bodies_[r];
    if (!alive_[r] || b.activity == Activity::Exploring) return false;
    if (b.activity == Activity::Moving && b.target == tasks_.slot(r)) return false;
    return !(b.activity == Activity::Waiting && b.target == tasks_.slot(r) && b.cell == b.target);
  }

  // The allocator's turn; a robot whose period changed says so in its next hello, and one let go by its
  // task decides at once, wherever it was heading.
  void plan_tasks(Tick t, const std::vector<CellId>& cells) {
    const int n = static_cast<int>(bodies_.size());
    std::vector<char> was_directed(static_cast<std::size_t>(n));
    for (RobotId r = 0; r < n; ++r) was_directed[r] = tasks_.directed(r);
    tasks_.plan(t, cells, alive_, topology_, *knowledge_);
    released_.assign(static_cast<std::size_t>(n), 0);
    for (RobotId r = 0; r < n; ++r) {
      if (!alive_[r]) continue;
      released_[r] = was_directed[r] && !tasks_.directed(r) && bodies_[r].activity != Activity::Exploring;
      if (selves_[r].period != tasks_.period(r)) update_self(r, t);
    }
  }

  void work_on_tasks(Tick t) {
    const int n = static_cast<int>(bodies_.size());
    std::vector<CellId> cells(static_cast<std::size_t>(n));
    std::vector<char> waiting(static_cast<std::size_t>(n));
    for (RobotId r = 0; r < n; ++r) {
      cells[r] = alive_[r] ? bodies_[r].cell : kNoCell;
      waiting[r] = bodies_[r].activity == Activity::Waiting;
    }
    tasks_.sense(t, cells, times_explored_);
    tasks_.count_periods(alive_, topology_);
    tasks_.work(t, cells, waiting);
    for (const auto& [r, seen] : tasks_.sensed(cells)) knowledge_->record_task(r, seen);
  }

  bool needs_decision(RobotId r) const {
    const Body& b = bodies_[r];
    if (!alive_[r]) return false;
    if (b.activity == Activity::Exploring) return false;
    if (b.activity != Activity::Moving) return true;
    // In transit: decide again only when what it heard makes its target stale.
    const Belief& belief = knowledge_->view(r);
    return belief.explored(b.target) || belief.claimed_by_other(b.target, r);
  }

  void update_self(RobotId r, Tick t) {
    const Body& b = bodies_[r];
    TableEntry e = selves_[r];
    e.cell = b.cell;
    e.target = b.target;
    e.activity = b.activity;
    e.period = tasks_.period(r);
    if (e == selves_[r]) return;
    e.heard = t;
    ++e.seq;
    selves_[r] = e;
    knowledge_->record_self(r, e);
  }

  [[noreturn]] void reject(RobotId r, const std::string& what) const {
    throw std::logic_error("strategy " + strategy_.name() + ": robot " + std::to_string(r) + " " + what);
  }

  void apply(RobotId r, Tick t, Command cmd) {
    Body& b = bodies_[r];
    switch (cmd.kind) {
      case Command::Kind::Explore:
        if (cmd.target != b.cell) reject(r, "was told to explore a cell it is not on");
        if (cell_taken_by_other(r)) reject(r, "would explore a cell another robot is exploring");
        explorer_on_[b.cell] = r;
        b.activity = Activity::Exploring;
        b.progress = 0;
        b.target = b.cell;
        locomotion_.hold(r, b.cell);
        break;
      case Command::Kind::Move: {
        if (cmd.path.empty() || cmd.path.back() != cmd.target)
          reject(r, "got a move whose path does not end at its target");
        CellId from = b.cell;
        for (CellId c : cmd.path) {
          if (!map_.passable(c) || map_.distance(from, c) != 1)
            reject(r, "got a path through a non-adjacent or blocked cell");
          from = c;
        }
        b.activity = Activity::Moving;
        b.target = cmd.target;
        locomotion_.start(r, std::move(cmd.path));
        break;
      }
      case Command::Kind::Wait:
        b.activity = Activity::Waiting;
        b.target = cmd.target;
        locomotion_.hold(r, kNoCell);
        break;
    }
    update_self(r, t);
  }

  void act(RobotId r, Tick t) {
    Body& b = bodies_[r];
    if (!alive_[r]) return;
    if (b.activity == Activity::Exploring) {
      if (!locomotion_.settled(r) || ++b.progress < times_[b.cell] * k_) return;
      if (++times_explored_[b.cell] == 1)
        ++explored_total_;
      else if (times_explored_[b.cell] == 2)
        ++overlap_cells_;
      explorer_on_[b.cell] = kNoRobot;
      b.activity = Activity::Idle;
      b.target = kNoCell;
      locomotion_.hold(r, kNoCell);
      knowledge_->record_explored(r, b.cell);
      tasks_.explored(r, b.cell, t);
    } else if (b.activity == Activity::Moving) {
      b.cell = locomotion_.cell(r);
      if (locomotion_.arrived(r)) b.activity = Activity::Idle;  // it decides next tick
    } else {
      if (locomotion_.cell(r) == b.cell) return;
      b.cell = locomotion_.cell(r);  // a body braking to a stop may roll on (motion level)
    }
    update_self(r, t);
  }

  const Scenario& sc_;
  Strategy& strategy_;
  Locomotion& locomotion_;
  FrameSink* frames_;
  std::function<void(Tick, double)> progress_;
  const HexMap& map_;
  std::vector<int> times_;
  std::vector<CellId> starts_;
  CommConfig comm_;
  Topology topology_;
  const int k_;  // ticks per grid step
  TaskBoard tasks_;
  std::unique_ptr<Knowledge> knowledge_;
  std::vector<Body> bodies_;
  std::vector<TableEntry> selves_;
  std::vector<int> times_explored_;
  std::vector<RobotId> explorer_on_;
  int explored_total_ = 0;
  int overlap_cells_ = 0;
  std::vector<char> alive_;
  std::vector<char> released_;  // let go by their task this tick
  std::vector<RandomStream> failure_streams_;
  int failed_ = 0;
  // failures.rate is a chance per grid step; per tick, it is the chance that compounds to it over k ticks.
  const double failure_chance_ = k_ == 1 ? sc_.failures.rate : 1 - std::pow(1 - sc_.failures.rate, 1.0 / k_);
  int interrupted_ = 0;
  std::vector<RobotId> stray_;                                  // strays that have not joined yet
  std::vector<std::pair<Tick, std::vector<RobotId>>> cut_off_;  // failures whose neighbours are apart
};

}  // namespace hexswarm
