#include "hexswarm/sim/hex.hpp"

#include <cstdlib>
#include <deque>
#include <stdexcept>

namespace hexswarm {

Axial to_axial(Offset o) { return {o.col - (o.row - (o.row & 1)) / 2, o.row}; }

Offset to_offset(Axial a) { return {a.q + (a.r - (a.r & 1)) / 2, a.r}; }

int hex_distance(Axial a, Axial b) {
  const int dq = a.q - b.q;
  const int dr = a.r - b.r;
  return (std::abs(dq) + std::abs(dr) + std::abs(dq + dr)) / 2;
}

int hex_distance(Offset a, Offset b) { return hex_distance(to_axial(a), to_axial(b)); }

std::vector<Axial> ring(Axial center, int radius) {
  if (radius == 0) return {center};
  std::vector<Axial> out;
  out.reserve(6 * static_cast<std::size_t>(radius));
  // Start `radius` steps in direction SW (index 4), then walk `radius` steps along each direction.
  Axial h{center.q + kDirections[4].q * radius, center.r + kDirections[4].r * radius};
  for (const Axial& dir : kDirections) {
    for (int i = 0; i < radius; ++i) {
      out.push_back(h);
      h = {h.q + dir.q, h.r + dir.r};
    }
  }
  return out;
}

HexMap::HexMap(int width, int height)
    : width_(width),
      height_(height),
      passable_count_(width * height),
      blocked_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("map width and height must be positive");
}

void HexMap::set_blocked(CellId c, bool blocked) {
  const std::uint8_t v = blocked ? 1 : 0;
  if (blocked_[c] == v) return;
  blocked_[c] = v;
  passable_count_ += blocked ? -1 : 1;
}

int HexMap::neighbours(CellId c, std::array<CellId, 6>& out) const {
  const Axial a = axial(c);
  int k = 0;
  for (const Axial& d : kDirections) {
    const Offset o = to_offset({a.q + d.q, a.r + d.r});
    if (contains(o)) out[k++] = id(o);
  }
  return k;
}

PathFinder::PathFinder(const HexMap& map)
    : map_(map),
      stamp_(static_cast<std::size_t>(map.cell_count()), 0),
      parent_(static_cast<std::size_t>(map.cell_count()), kNoCell) {}

void PathFinder::begin() {
  if (++current_ == 0) {  // wrapped after 2^32 searches: clear once and go on
    std::fill(stamp_.begin(), stamp_.end(), 0);
    current_ = 1;
  }
}

bool PathFinder::visit(CellId c, CellId parent) {
  if (stamp_[c] == current_) return false;
  stamp_[c] = current_;
  parent_[c] = parent;
  return true;
}

std::vector<CellId> PathFinder::path(CellId start, CellId goal) {
  if (start == goal || !map_.passable(goal)) return {};
  if (nearest(start, [goal](CellId c, int) { return c == goal; }) == kNoCell) return {};
  return path_after_search(start, goal);
}

std::vector<CellId> PathFinder::path_after_search(CellId start, CellId goal) {
  if (start == goal) return {};
  if (stamp_[goal] != current_ || origin_ != start) return path(start, goal);
  std::vector<CellId> out;
  for (CellId c = goal; c != start; c = parent_[c]) out.push_back(c);
  return {out.rbegin(), out.rend()};
}

bool PathFinder::reachable(CellId start, CellId goal) {
  return start == goal || (map_.passable(goal) && !path(start, goal).empty());
}

std::vector<int> PathFinder::distances_from(const std::vector<CellId>& sources) const {
  std::vector<int> dist(static_cast<std::size_t>(map_.cell_count()), -1);
  std::deque<CellId> queue;
  for (CellId s : sources) {
    if (dist[s] == 0) continue;
    dist[s] = 0;
    queue.push_back(s);
  }
  std::array<CellId, 6> nb{};
  while (!queue.empty()) {
    const CellId c = queue.front();
    queue.pop_front();
    const int k = map_.neighbours(c, nb);
    for (int i = 0; i < k; ++i) {
      if (!map_.passable(nb[i]) || dist[nb[i]] >= 0) continue;
      dist[nb[i]] = dist[c] + 1;
      queue.push_back(nb[i]);
    }
  }
  return dist;
}

}  // namespace hexswarm
