#include "cell_choice.hpp"

#include <algorithm>
#include <cmath>

namespace hexswarm::detail {

CellId nearest_free_cell(PathFinder& paths, const HexMap& map, const Belief& b, RobotId self, CellId from) {
  auto accept = [&](CellId c, int) { return c != from && free_to_take(b, self, c); };
  if (map.passable_count() != map.cell_count()) return paths.nearest(from, accept);
  // Search outwards while the disc searched (about 3 r^2 cells) is smaller than the list of unexplored
  // cells; past that, going through the list is the cheaper way to the same answer.
  const double unexplored = map.cell_count() - b.explored_count();
  const int reach = std::max(8, static_cast<int>(std::sqrt(unexplored / 3.0)));
  if (const CellId near = paths.nearest(from, accept, reach); near != kNoCell) return near;
  // An open map: path length is hex distance, so rank the cells the belief holds unexplored directly.
  NearestByDistance nearest(map, from);
  b.for_each_unexplored([&](CellId c) { nearest.offer(c, [&](CellId x) { return free_to_take(b, self, x); }); });
  return nearest.best();
}

}  // namespace hexswarm::detail
