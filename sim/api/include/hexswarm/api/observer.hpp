#pragma once
// Observers ride on the mission loop the way ARGoS's loop functions do: they are told when a robot
// fails, after every tick, and once at the end, and they read the world's truth to measure or draw it.
// They never change it, and nothing they read reaches a strategy (a strategy sees only its RobotView).
// The run's own metrics (coverage and connectivity, strays and reconnection, frames, progress) are
// observers; RunOptions::observers adds more (a trace, say).
#include <vector>

#include "hexswarm/core/hex.hpp"
#include "hexswarm/radio/knowledge.hpp"
#include "hexswarm/radio/topology.hpp"
#include "hexswarm/robots/belief.hpp"

namespace hexswarm {

struct RunResult;

// Where a robot is and what it does, as the world knows it.
struct RobotState {
  CellId cell = kNoCell;
  Activity activity = Activity::Idle;
  CellId target = kNoCell;
  int progress = 0;  // ticks spent exploring its cell
};

// The world between two ticks. Radio links and networks are those heard during the tick just done.
struct WorldState {
  const HexMap& map;
  int ticks_per_step;  // ticks per grid step: 1 at the grid level
  const std::vector<RobotState>& robots;
  const std::vector<char>& alive;
  const Topology& topology;
  const Knowledge& knowledge;
  const std::vector<int>& times_explored;   // per cell: how often it was explored to the end
  const std::vector<RobotId>& explorer_on;  // per cell: the robot exploring it, or kNoRobot
  int explored_cells;                       // passable cells explored at least once
};

class MissionObserver {
 public:
  virtual ~MissionObserver() = default;
  // Before the first tick.
  virtual void start(const WorldState&) {}
  // Robot r fails at the start of tick t; `w` is still the world before it (its neighbours as last heard).
  virtual void failed(RobotId, Tick, const WorldState&) {}
  // After tick t's actions.
  virtual void after_tick(Tick, const WorldState&) {}
  // Once, when the run ends at tick t (the first tick not run); fills in the result what it measured.
  virtual void finish(Tick, const WorldState&, RunResult&) {}
};

}  // namespace hexswarm
