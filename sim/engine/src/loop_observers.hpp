#pragma once
// The run's own measurements, as observers of the mission loop (hexswarm/api/observer.hpp): coverage
// and connectivity per tick, strays and reconnection after failures, frames, and progress lines.
// Private to sim/.
#include <algorithm>
#include <functional>
#include <vector>

#include "hexswarm/engine/grid_run.hpp"
#include "hexswarm/engine/locomotion.hpp"
#include "hexswarm/api/observer.hpp"
#include "task_board.hpp"

namespace hexswarm {

// Coverage, the networks and the memory the beliefs take, every tick.
class NetworkObserver final : public MissionObserver {
 public:
  void start(const WorldState&) override { coverage_.push_back({0, 0.0, 0, 0.0}); }
  void after_tick(Tick t, const WorldState& w) override {
    const Topology& topo = w.topology;
    connected_ticks_ += topo.component_count() == 1;
    const double share = static_cast<double>(topo.largest_component_size()) / topo.live_count();  // of the live robots
    share_sum_ += share;
    max_belief_objects_ = std::max(max_belief_objects_, w.knowledge.belief_objects());
    coverage_.push_back(
        {t + 1, static_cast<double>(w.explored_cells) / w.map.passable_count(), topo.component_count(), share});
  }
  void finish(Tick t, const WorldState&, RunResult& res) override {
    res.connected_fraction = t > 0 ? static_cast<double>(connected_ticks_) / t : 1.0;
    res.largest_network_share = t > 0 ? share_sum_ / t : 1.0;
    res.max_belief_objects = max_belief_objects_;
    res.coverage = std::move(coverage_);
  }

 private:
  std::vector<CoverageSample> coverage_;
  long long connected_ticks_ = 0;
  double share_sum_ = 0;
  int max_belief_objects_ = 0;
};

// Strays (robots outside the largest network at tick 0) until they join it, and for each failure the
// time until the failed robot's former neighbours that still live are in one network again.
class StrayObserver final : public MissionObserver {
 public:
  void failed(RobotId r, Tick t, const WorldState& w) override {
    // Its neighbours as they were heard last (the topology of the previous tick).
    if (r < w.topology.robot_count())
      cut_off_.push_back({t, std::vector<RobotId>(w.topology.neighbours_begin(r), w.topology.neighbours_end(r))});
  }
  void after_tick(Tick t, const WorldState& w) override {
    track_strays(t, w);
    track_reconnections(t, w);
  }
  void finish(Tick, const WorldState&, RunResult& res) override {
    res.strays = strays_;
    res.strays_joined = static_cast<int>(join_times_.size());
    res.stray_join_times = join_times_;
    res.reconnect_times = reconnect_times_;
    res.never_reconnected = static_cast<int>(cut_off_.size());
  }

 private:
  void track_strays(Tick t, const WorldState& w) {
    const Topology& topo = w.topology;
    const int largest = topo.largest_component();
    if (t == 0) {
      for (RobotId r = 0; r < static_cast<RobotId>(w.robots.size()); ++r)
        if (topo.component(r) != largest) stray_.push_back(r);
      strays_ = static_cast<int>(stray_.size());
    }
    for (auto it = stray_.begin(); it != stray_.end();) {
      if (topo.component(*it) != largest || largest < 0) {
        ++it;
        continue;
      }
      join_times_.push_back(t / w.ticks_per_step);  // in grid steps
      it = stray_.erase(it);
    }
  }

  void track_reconnections(Tick t, const WorldState& w) {
    for (auto it = cut_off_.begin(); it != cut_off_.end();) {
      const Tick since = it->first;
      std::vector<RobotId>& neighbours = it->second;  // not a structured binding: clang 14 cannot capture one
      std::erase_if(neighbours, [&](RobotId n) { return !w.alive[n]; });
      const bool together = std::all_of(neighbours.begin(), neighbours.end(), [&](RobotId n) {
        return w.topology.component(n) == w.topology.component(neighbours.front());
      });
      if (!together) {
        ++it;
        continue;
      }
      reconnect_times_.push_back((t - since) / w.ticks_per_step);  // in grid steps
      it = cut_off_.erase(it);
    }
  }

  std::vector<RobotId> stray_;  // strays that have not joined yet
  int strays_ = 0;
  std::vector<Tick> join_times_;
  std::vector<Tick> reconnect_times_;
  std::vector<std::pair<Tick, std::vector<RobotId>>> cut_off_;  // failures whose neighbours are apart
};

// A Frame of the start (nothing explored, as coverage.csv's row 0), then every `every` ticks, and of the
// final state; each frame's time is the ticks done, in grid steps. A trace's frames also carry the
// knowledge (the robots' beliefs).
class FrameObserver final : public MissionObserver {
 public:
  FrameObserver(FrameSink& sink, const Scenario& sc, const Locomotion& locomotion, const TaskBoard& tasks, Tick every,
                bool with_knowledge)
      : sink_(sink),
        sc_(sc),
        locomotion_(locomotion),
        tasks_(tasks),
        every_(every),
        with_knowledge_(with_knowledge) {}
  void start(const WorldState& w) override { emit(0, w); }
  void after_tick(Tick t, const WorldState& w) override {
    if ((t + 1) % every_ == 0) emit(t + 1, w);
  }
  void finish(Tick t, const WorldState& w, RunResult&) override {
    if (t != last_) emit(t, w);  // the final state, unless the last frame showed it
  }

 private:
  // The world after t ticks (radio links as they were heard during the last of them).
  void emit(Tick t, const WorldState& w) {
    last_ = t;
    const HexMap& map = w.map;
    Frame f;
    f.time = t / w.ticks_per_step;
    f.width = map.width();
    f.height = map.height();
    f.cells.resize(static_cast<std::size_t>(map.cell_count()));
    for (CellId c = 0; c < map.cell_count(); ++c) {
      if (map.blocked(c))
        f.cells[c] = CellState::Blocked;
      else if (w.explorer_on[c] != kNoRobot)  // explored before: a robot that did not hear of it
        f.cells[c] = w.times_explored[c] > 0 ? CellState::Reexploring : CellState::Exploring;
      else
        f.cells[c] = w.times_explored[c] > 0 ? CellState::Explored : CellState::Unknown;
    }
    std::vector<CellId> cells;
    for (RobotId r = 0; r < static_cast<RobotId>(w.robots.size()); ++r) {
      f.robots.push_back({w.robots[r].cell, w.robots[r].activity, w.alive[r] == 0, w.robots[r].target});
      f.robots.back().group = sc_.robot_group(r);
      if (!tasks_.empty()) f.robots.back().period = tasks_.period(r);
      locomotion_.place(r, f.robots.back());
      cells.push_back(w.robots[r].cell);
    }
    locomotion_.decorate(t, f);
    f.tasks = tasks_.marks(t, cells);
    f.fire = tasks_.fire_marks();
    for (const RobotGroup& g : sc_.groups) f.groups.push_back(g.type);
    const Topology& topo = w.topology;
    for (RobotId r = 0; r < topo.robot_count(); ++r)
      for (const RobotId* o = topo.neighbours_begin(r); o != topo.neighbours_end(r); ++o)
        if (*o > r) f.links.emplace_back(r, *o);
    f.explored_fraction = static_cast<double>(w.explored_cells) / map.passable_count();
    f.networks = topo.component_count();
    if (with_knowledge_) f.knowledge = &w.knowledge;
    sink_.frame(f);
  }

  FrameSink& sink_;
  const Scenario& sc_;
  const Locomotion& locomotion_;
  const TaskBoard& tasks_;
  const Tick every_;
  const bool with_knowledge_;
  Tick last_ = -1;
};

// Calls RunOptions::progress after every tick.
class ProgressObserver final : public MissionObserver {
 public:
  explicit ProgressObserver(std::function<void(Tick, double)> progress) : progress_(std::move(progress)) {}
  void after_tick(Tick t, const WorldState& w) override {
    progress_(t + 1, static_cast<double>(w.explored_cells) / w.map.passable_count());
  }

 private:
  std::function<void(Tick, double)> progress_;
};

}  // namespace hexswarm
