#include "hexswarm/behaviors/cell_choice.hpp"

#include <cmath>

namespace hexswarm::detail {

CellId last_heard_cell(const Belief& b, RobotId self, CellId from) {
  if (b.listed_count() - (b.entry(self).listed ? 1 : 0) > 0) return kNoCell;  // it hears someone
  RobotId last = kNoRobot;
  for (RobotId r = 0; r < b.robot_count(); ++r) {
    const TableEntry& e = b.entry(r);
    if (r == self || e.heard < 0) continue;
    if (last == kNoRobot || e.heard > b.entry(last).heard) last = r;
  }
  if (last == kNoRobot || b.entry(last).cell == from) return kNoCell;
  return b.entry(last).cell;
}

CellId FreeCellSearch::nearest(PathFinder& paths, const Belief& b, RobotId self, CellId from) {
  auto ok = [&](CellId c) { return c != from && free_to_take(b, self, c); };
  if (!map_.open()) return paths.nearest(from, [&](CellId c, int) { return ok(c); });
  // On an open map path length is hex distance, so the cells free to anyone can be ranked directly. The
  // list is drawn up once per layout; while there is none, or it is long, search outwards first while
  // the disc searched (about 3 r^2 cells) is smaller than the list would be.
  std::vector<CellId>* list = free_.find(b);
  const double listed = list != nullptr ? static_cast<double>(list->size()) : map_.cell_count() - b.explored_count();
  const int reach = static_cast<int>(std::sqrt(listed / 3.0));
  if (reach >= 8) {
    if (const CellId near = paths.nearest(
            from, [&](CellId c, int) { return ok(c); }, reach);
        near != kNoCell)
      return near;
  }
  if (list == nullptr) {
    list = &free_.get(b, [&](std::vector<CellId>& cells) {
      b.for_each_unexplored([&](CellId c) {
        if (free_to_take(b, kNoRobot, c)) cells.push_back(c);
      });
    });
  }
  NearestByDistance nearest(map_, from);
  for (std::size_t i = 0; i < list->size();) {
    const CellId c = (*list)[i];
    if (nearest.contends(c) && !free_to_take(b, kNoRobot, c)) {
      // Claimed since the list was drawn up, and so until the layout changes: drop it, so that robots
      // deciding after a wave of claims (late in a run, when every cell left is taken) do not test it
      // again one by one. The order of the list does not matter: ties go by id.
      (*list)[i] = list->back();
      list->pop_back();
      continue;
    }
    nearest.offer(c, ok);
    ++i;
  }
  offer_own(nearest, b, self, ok);
  return nearest.best();
}

}  // namespace hexswarm::detail
