#pragma once
// The one seam between decisions and the executors (docs/architecture.md): when a robot is idle the strategy gets
// the robot's own view (its belief and its sensors) and returns a command. A strategy never sees time
// units, Box2D or pixels; the grid executor carries a command out in ticks, a motion executor would
// turn the same path into waypoints.
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "hexswarm/core/hex.hpp"
#include "hexswarm/robots/belief.hpp"

namespace hexswarm {

// A strategy's failure: a decision that threw, or a command the executor cannot carry out. The mission
// loop names the strategy, the robot and the tick.
class StrategyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Command {
  enum class Kind { Explore, Move, Wait };
  Kind kind = Kind::Wait;
  CellId target = kNoCell;   // Explore: the current cell; Move: the destination; Wait: a claim kept, or none
  std::vector<CellId> path;  // Move: cells to walk, the current one excluded, the destination last

  static Command explore(CellId here) { return {Kind::Explore, here, {}}; }
  static Command move(CellId to, std::vector<CellId> path) { return {Kind::Move, to, std::move(path)}; }
  static Command wait(CellId keep_claim = kNoCell) { return {Kind::Wait, keep_claim, {}}; }
  // "explore 12", "move to 30 via 13 14 30", "wait keeping 5": for error messages.
  std::string text() const;
};

// What a robot can sense here and now, besides its belief.
class Sensors {
 public:
  virtual ~Sensors() = default;
  // Another robot is exploring the cell this robot stands on (seen, not heard).
  virtual bool cell_taken_by_other(RobotId self) const = 0;
  // The router consult: true when a neighbour raises the connection-broken alarm. With no destination:
  // this robot is the only router between parts of its network. With a destination: its move there
  // would leave some robot of its network with no route to the others.
  virtual bool departure_alarm(RobotId self, CellId destination = kNoCell) const = 0;
};

struct RobotView {
  RobotId self;
  CellId cell;
  bool in_transit;  // on its way along a path (re-deciding because its target went stale)
  const Belief& belief;
  const Sensors& sensors;
};

// What a strategy is told of the world once, before a run. Its own options it got when it was made
// (the registry's factory, from its scenario section).
struct StrategyContext {
  const HexMap& map;
  std::vector<CellId> start_cells;
  // Decisions per grid step: 1 at the grid level, motion.decisions_per_step at the motion level. A
  // strategy that counts decisions to measure time (a patience) scales by it.
  int ticks_per_step = 1;
  int radio_range = 1;  // comm.range: the hex distance within which robots hear each other
};

class Strategy {
 public:
  virtual ~Strategy() = default;
  virtual std::string name() const = 0;
  // Strategies defined with global communication (frontier) run with comm.share: global whatever the
  // scenario says.
  virtual bool needs_global_knowledge() const { return false; }
  virtual void reset(const StrategyContext& context) = 0;
  virtual Command decide(const RobotView& view) = 0;
  // Counts of the strategy's own events (fallbacks taken, consult waits, ...), reported in the summary.
  virtual std::map<std::string, std::int64_t> counters() const { return {}; }
};

}  // namespace hexswarm
