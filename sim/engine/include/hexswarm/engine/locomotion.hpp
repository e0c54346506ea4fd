#pragma once
// How a robot gets from cell to cell: one cell per tick at the grid level, Box2D bodies at the motion
// level (motion_run.cpp). The mission loop drives either through this interface.
#include <vector>

#include "hexswarm/api/frame.hpp"
#include "hexswarm/api/scenario.hpp"
#include "hexswarm/api/strategy.hpp"
#include "hexswarm/engine/run_result.hpp"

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

// Runs the mission loop with `locomotion` moving the robots: the body of run_grid and run_motion.
RunResult run_mission(const Scenario& scenario, const HexMap& map, const std::vector<CellId>& starts,
                      Strategy& strategy, Locomotion& locomotion, const RunOptions& options);

}  // namespace hexswarm
