#include "hexswarm/core/hex.hpp"

#include <algorithm>
#include <deque>
#include <stdexcept>

namespace hexswarm {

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
  // kDirections in offset terms: rows above and below are shifted by half a cell, to the right on odd
  // rows. Written out rather than converted through axial coordinates: every search calls this per cell.
  const int row = c / width_;
  const int col = c - row * width_;
  const int shift = row & 1;
  const std::array<Offset, 6> around{{{col + 1, row},
                                      {col + shift, row - 1},
                                      {col + shift - 1, row - 1},
                                      {col - 1, row},
                                      {col + shift - 1, row + 1},
                                      {col + shift, row + 1}}};
  int k = 0;
  for (const Offset& o : around)
    if (contains(o)) out[k++] = id(o);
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
  if (map_.open()) return straight_path(start, goal);
  if (nearest(start, [goal](CellId c, int) { return c == goal; }) == kNoCell) return {};
  return path_after_search(start, goal);
}

// The search's path is, of all shortest paths, the one whose sequence of directions (in kDirections
// order) is lowest: a layer is walked in the order its cells were reached, and each cell's neighbours in
// direction order, so a cell's parent is its neighbour one step nearer whose own path is lowest. On a map
// without blocked cells every cell one step nearer the goal by hex distance still has a shortest path
// to it inside the map, so that path can be drawn step by step, taking the first direction that gets
// nearer, in O(distance) rather than a search of O(distance^2) cells.
std::vector<CellId> PathFinder::straight_path(CellId start, CellId goal) const {
  const Axial to = map_.axial(goal);
  Axial at = map_.axial(start);
  std::vector<CellId> out;
  for (int left = hex_distance(at, to); left > 0; --left) {
    const auto step = std::find_if(kDirections.begin(), kDirections.end(), [&](const Axial& d) {
      const Axial n{at.q + d.q, at.r + d.r};
      return hex_distance(n, to) == left - 1 && map_.contains(to_offset(n));
    });
    if (step == kDirections.end()) throw std::logic_error("no straight path inside the map");
    at = {at.q + step->q, at.r + step->r};
    out.push_back(map_.id(to_offset(at)));
  }
  return out;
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
