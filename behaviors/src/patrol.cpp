#include "hexswarm/behaviors/patrol.hpp"

namespace hexswarm {

CellId Patrol::next(const TaskView& v, RobotId r) {
  CellId& to = targets_.try_emplace(r, kNoCell).first->second;
  if (to == kNoCell || to == v.robot_cells[r]) {
    RandomStream& rng = streams_.try_emplace(r, v.seed, "patrol", static_cast<std::uint64_t>(r)).first->second;
    do {
      to = static_cast<CellId>(rng.uniform_int(0, v.map.cell_count() - 1));
    } while (!v.map.passable(to));
    ++legs_;
  }
  return to;
}

}  // namespace hexswarm
