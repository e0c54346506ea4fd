#include "hexswarm/behaviors/cell_choice.hpp"

#include <algorithm>
#include <cmath>

namespace hexswarm::detail {

CellId FreeCellSearch::nearest(PathFinder& paths, const Belief& b, RobotId self, CellId from) {
  auto ok = [&](CellId c) { return c != from && free_to_take(b, self, c); };
  if (map_.passable_count() != map_.cell_count()) return paths.nearest(from, [&](CellId c, int) { return ok(c); });
  // On an open map path length is hex distance, so the cells free to anyone can be ranked directly. The
  // list is drawn up once per layout; while there is none, or it is long, search outwards first while
  // the disc searched (about 3 r^2 cells) is smaller than the list would be.
  const std::vector<CellId>* list = free_.find(b);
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
  offer_with_own(nearest, *list, b, self, ok);
  return nearest.best();
}

}  // namespace hexswarm::detail
