#include "hex_overlay.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>

namespace hexswarm {

HexOverlay::HexOverlay(const MapBounds& bounds, double cell)
    : layout_(cell / std::numbers::sqrt3), bounds_(bounds), inset_(cell / 2) {
  width_ = std::max(1, static_cast<int>(std::floor((bounds.max_x - bounds.min_x - inset_) / cell)) + 1);
  height_ = std::max(1, static_cast<int>(std::floor((bounds.max_y - bounds.min_y - inset_) /
                                                    (1.5 * layout_.cell_radius()))) + 1);
}

std::array<Eigen::Vector2d, 6> HexOverlay::corners(Offset o) const {
  std::array<Eigen::Vector2d, 6> out = layout_.corners(o);
  for (Eigen::Vector2d& c : out) c = to_map(c);
  return out;
}

Parts connected_parts(const HexMap& map, const std::vector<char>& passable) {
  Parts p;
  p.part.assign(static_cast<std::size_t>(map.cell_count()), -1);
  std::array<CellId, 6> nb{};
  std::deque<CellId> todo;
  for (CellId s = 0; s < map.cell_count(); ++s) {
    if (!passable[s] || p.part[s] >= 0) continue;
    const int id = static_cast<int>(p.sizes.size());
    p.sizes.push_back(0);
    todo.push_back(s);
    p.part[s] = id;
    while (!todo.empty()) {
      const CellId c = todo.front();
      todo.pop_front();
      ++p.sizes[id];
      const int k = map.neighbours(c, nb);
      for (int i = 0; i < k; ++i)
        if (passable[nb[i]] && p.part[nb[i]] < 0) p.part[nb[i]] = id, todo.push_back(nb[i]);
    }
  }
  if (!p.sizes.empty())
    p.largest = static_cast<int>(std::max_element(p.sizes.begin(), p.sizes.end()) - p.sizes.begin());
  return p;
}

}  // namespace hexswarm
