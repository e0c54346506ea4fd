#pragma once
// Searching again once everything is explored (ours: the paper gives no rule for it). Tasks may appear in
// cells already searched, and nobody knows whether more will ("no one can predict ... the time the tasks
// will appear", paper 4.4), so a free robot that believes every cell explored keeps walking: to a passable
// cell drawn from its own stream "patrol", and on reaching it, to the next one. A task that appears in a
// searched cell is found by the first robot on that cell (sim/engine/src/task_board.hpp).
#include <cstdint>
#include <map>

#include "hexswarm/api/tasks.hpp"
#include "hexswarm/core/rng.hpp"

namespace hexswarm {

class Patrol {
 public:
  // Whether r has nothing left to explore as far as it knows, and so patrols.
  static bool due(const TaskView& v, RobotId r) {
    return v.knowledge.view(r).explored_count() >= v.map.passable_count();
  }
  // The cell r patrols to from where it stands.
  CellId next(const TaskView& v, RobotId r);
  CellId target(RobotId r) const {
    const auto it = targets_.find(r);
    return it == targets_.end() ? kNoCell : it->second;
  }
  std::uint64_t legs() const { return legs_; }  // targets drawn, for the allocators' counters

 private:
  std::map<RobotId, RandomStream> streams_;
  std::map<RobotId, CellId> targets_;
  std::uint64_t legs_ = 0;
};

}  // namespace hexswarm
