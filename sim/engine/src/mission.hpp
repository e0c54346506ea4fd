#pragma once
// The decision loop both levels share, tick by tick, as a short list of phases (the way Box2D's world
// step reads): failures, the radio round, decisions, actions, then the observers that measure. How a
// robot gets from cell to cell is the Locomotion's business (locomotion.hpp). Each phase is timed into
// the run's profile. Private to sim/.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "hexswarm/api/observer.hpp"
#include "hexswarm/core/rng.hpp"
#include "hexswarm/engine/grid_run.hpp"
#include "hexswarm/engine/locomotion.hpp"
#include "hexswarm/radio/knowledge.hpp"
#include "hexswarm/radio/topology.hpp"
#include "loop_observers.hpp"
#include "task_board.hpp"

namespace hexswarm {

class Mission final : public Sensors {
 public:
  Mission(const Scenario& sc, const HexMap& map, const std::vector<CellId>& starts, Strategy& strategy,
          Locomotion& locomotion, const RunOptions& options)
      : sc_(sc),
        strategy_(strategy),
        locomotion_(locomotion),
        map_(map),
        times_(explore_times(sc, map_)),
        starts_(starts),
        comm_(comm_used(sc, strategy)),
        topology_(map_),
        k_(locomotion.ticks_per_step()),
        tasks_(sc, map, options.allocator, k_, in_ticks(comm_, k_)) {
    const int n = static_cast<int>(starts_.size());
    knowledge_ = make_knowledge(in_ticks(comm_, k_), map_.cell_count(), n, sc.seed, options.knowledge);
    if (options.oracle)
      knowledge_ = make_checked_knowledge(std::move(knowledge_),
                                          make_knowledge(in_ticks(comm_, k_), map_.cell_count(), n, sc.seed, *options.oracle));
    bodies_.resize(static_cast<std::size_t>(n));
    cells_.resize(static_cast<std::size_t>(n));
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
    observers_ = {&network_, &strays_};
    if (options.frames) {
      frame_observer_ = std::make_unique<FrameObserver>(*options.frames, sc_, locomotion_, tasks_,
                                                        locomotion_.frame_interval(sc.render.every), false);
      observers_.push_back(frame_observer_.get());
    }
    if (options.trace) {
      // Every tick at the grid level; at the motion level, whose ticks are decision rounds, every frame.
      const Tick every = (k_ == 1 ? 1 : locomotion_.frame_interval(sc.render.every)) * options.trace_every;
      trace_observer_ = std::make_unique<FrameObserver>(*options.trace, sc_, locomotion_, tasks_, every, true);
      observers_.push_back(trace_observer_.get());
    }
    if (options.progress) {
      progress_observer_ = std::make_unique<ProgressObserver>(options.progress);
      observers_.push_back(progress_observer_.get());
    }
    for (MissionObserver* o : options.observers) observers_.push_back(o);
    stop_ = options.stop;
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
    res.provenance = sc_.provenance;
    res.cells_total = map_.passable_count();
    res.lower_bound = lower_bound(map_, times_, starts_);
    const long long max_steps = sc_.max_ticks > 0 ? sc_.max_ticks : default_max_ticks(sc_);
    res.step_limit = static_cast<Tick>(std::min<long long>(max_steps, 2000000000LL));
    const Tick max_ticks = static_cast<Tick>(std::min<long long>(max_steps * k_, 2000000000LL));
    const auto began = Clock::now();
    for (MissionObserver* o : observers_) o->start(world());
    Tick t = 0;
    for (;; ++t) {
      if (stop_ && stop_->load(std::memory_order_relaxed)) throw RunStopped();
      if (ended(t, max_ticks, res)) break;
      timed(profile_.failures_s, [&] { fail_robots(t); });
      if (failed_ == static_cast<int>(bodies_.size())) {
        res.status = "all_failed";
        break;
      }
      timed(profile_.radio_s, [&] { radio_round(t); });
      timed(profile_.decide_s, [&] { decide(t); });
      timed(profile_.act_s, [&] { act(t); });
      timed(profile_.observe_s, [&] {
        for (MissionObserver* o : observers_) o->after_tick(t, world());
      });
    }
    for (MissionObserver* o : observers_) o->finish(t, world(), res);
    res.ticks_per_step = k_;
    res.completion_time = (t + k_ - 1) / k_;
    res.cells_explored = explored_total_;
    res.robots_failed = failed_;
    res.overlap_cells = overlap_cells_;
    res.messages = knowledge_->messages();
    profile_.radio = knowledge_->census();
    res.delistings = knowledge_->delistings();
    res.network_splits = knowledge_->splits();
    res.false_delistings = knowledge_->false_delistings();
    res.explorations_interrupted = interrupted_;
    res.strategy_counters = strategy_.counters();
    tasks_.report(res);
    locomotion_.finish(t, res);
    profile_.total_s = std::chrono::duration<double>(Clock::now() - began).count();
    res.profile = profile_;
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

  bool in_transit(RobotId r) const { return bodies_[r].activity == Activity::Moving; }

  using Clock = std::chrono::steady_clock;
  template <class Phase>
  static void timed(double& seconds, Phase&& phase) {
    const auto start = Clock::now();
    phase();
    seconds += std::chrono::duration<double>(Clock::now() - start).count();
  }

  WorldState world() const {
    return {map_, k_, bodies_, alive_, topology_, *knowledge_, times_explored_, explorer_on_, explored_total_};
  }

  // Whether the run is over before tick t: every cell explored and every task done, or the tick limit.
  bool ended(Tick t, Tick max_ticks, RunResult& res) const {
    if (explored_total_ == map_.passable_count() && tasks_.finished()) {
      // A task that can never be solved (a needed type absent or lost) leaves the mission incomplete.
      res.completed = !tasks_.any_unsolvable();
      res.status = res.completed ? "completed" : "unsolvable_tasks";
      return true;
    }
    if (t >= max_ticks) {
      res.status = "tick_limit";
      return true;
    }
    return false;
  }

  // Sense and hear: who is in range (failed robots transmit nothing), then the radio round.
  void radio_round(Tick t) {
    const int n = static_cast<int>(bodies_.size());
    for (RobotId r = 0; r < n; ++r) cells_[r] = alive_[r] ? bodies_[r].cell : kNoCell;
    topology_.rebuild(cells_, comm_.range);
    for (RobotId r = 0; r < n; ++r) selves_[r].heard = t;
    knowledge_->exchange(t, topology_, selves_);
  }

  // Hire for tasks, then decide in robot id order: a hired robot follows its task, the others the strategy.
  void decide(Tick t) {
    if (!tasks_.empty()) plan_tasks(t, cells_);
    for (RobotId r = 0; r < static_cast<RobotId>(bodies_.size()); ++r) {
      if (tasks_.directed(r)) {
        if (needs_task_command(r)) apply(r, t, tasks_.command(r, bodies_[r].cell));
      } else if (needs_decision(r) || released_[r]) {
        apply(r, t, decision(r, t));
      }
    }
  }

  // The strategy's command for r; a strategy that fails (one written in Python, say) is named with the
  // robot and the tick.
  Command decision(RobotId r, Tick t) {
    try {
      return strategy_.decide({r, bodies_[r].cell, in_transit(r), knowledge_->view(r), *this});
    } catch (const StrategyError& e) {
      reject(r, t, std::string("decided nothing: ") + e.what());
    }
  }

  // One thing per robot per tick, carried by the locomotion; then crews on site work.
  void act(Tick t) {
    locomotion_.advance(t);
    for (RobotId r = 0; r < static_cast<RobotId>(bodies_.size()); ++r) act(r, t);
    if (!tasks_.empty()) work_on_tasks(t);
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
    for (MissionObserver* o : observers_) o->failed(r, t, world());
    alive_[r] = 0;
    ++failed_;
    locomotion_.freeze(r);
    RobotState& b = bodies_[r];
    if (b.activity == Activity::Exploring) {
      explorer_on_[b.cell] = kNoRobot;  // the work done in the cell is lost with the robot
      ++interrupted_;
    }
    knowledge_->on_failed(r);
  }

  // A directed robot is told its command unless it is exploring (it finishes the cell first) or
  // already on its way to its slot.
  bool needs_task_command(RobotId r) const {
    const RobotState& b = bodies_[r];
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
    const RobotState& b = bodies_[r];
    if (!alive_[r]) return false;
    if (b.activity == Activity::Exploring) return false;
    if (b.activity != Activity::Moving) return true;
    // In transit: decide again only when what it heard makes its target stale.
    const Belief& belief = knowledge_->view(r);
    return belief.explored(b.target) || belief.claimed_by_other(b.target, r);
  }

  void update_self(RobotId r, Tick t) {
    const RobotState& b = bodies_[r];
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

  [[noreturn]] void reject(RobotId r, Tick t, const std::string& what) const {
    throw StrategyError("strategy " + strategy_.name() + ": robot " + std::to_string(r) + " at tick " +
                        std::to_string(t) + " " + what);
  }

  void apply(RobotId r, Tick t, Command cmd) {
    RobotState& b = bodies_[r];
    switch (cmd.kind) {
      case Command::Kind::Explore:
        if (cmd.target != b.cell) reject(r, t, std::string("was told to explore a cell it is not on: ") + cmd.text());
        if (cell_taken_by_other(r))
          reject(r, t, std::string("would explore a cell another robot is exploring: ") + cmd.text());
        explorer_on_[b.cell] = r;
        b.activity = Activity::Exploring;
        b.progress = 0;
        b.target = b.cell;
        locomotion_.hold(r, b.cell);
        break;
      case Command::Kind::Move: {
        if (cmd.path.empty() || cmd.path.back() != cmd.target)
          reject(r, t, std::string("got a move whose path does not end at its target: ") + cmd.text());
        CellId from = b.cell;
        for (CellId c : cmd.path) {
          if (!map_.passable(c) || map_.distance(from, c) != 1)
            reject(r, t, std::string("got a path through a non-adjacent or blocked cell: ") + cmd.text());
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
    RobotState& b = bodies_[r];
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
  const HexMap& map_;
  std::vector<int> times_;
  std::vector<CellId> starts_;
  CommConfig comm_;
  Topology topology_;
  const int k_;  // ticks per grid step
  TaskBoard tasks_;
  std::unique_ptr<Knowledge> knowledge_;
  std::vector<RobotState> bodies_;
  std::vector<CellId> cells_;  // per robot: its cell, kNoCell once failed; as of the radio round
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
  RunProfile profile_;
  NetworkObserver network_;
  StrayObserver strays_;
  std::unique_ptr<FrameObserver> frame_observer_;
  std::unique_ptr<FrameObserver> trace_observer_;
  std::unique_ptr<ProgressObserver> progress_observer_;
  std::vector<MissionObserver*> observers_;  // the run's own, then RunOptions::observers
  const std::atomic<bool>* stop_ = nullptr;
};

}  // namespace hexswarm
