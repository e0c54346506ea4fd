#pragma once
// Hexagonal map geometry: pointy-top hexagons in "odd-r" offset layout (odd rows shifted right by half
// a cell), converted to axial/cube coordinates for distance, rings and lines.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <utility>
#include <vector>

#include "hexswarm/core/ids.hpp"

namespace hexswarm {

struct Offset {
  int col = 0;
  int row = 0;
  friend bool operator==(const Offset&, const Offset&) = default;
};

struct Axial {
  int q = 0;
  int r = 0;
  friend bool operator==(const Axial&, const Axial&) = default;
};

// Inline: searches and distance rankings call these billions of times at scale.
inline Axial to_axial(Offset o) { return {o.col - (o.row - (o.row & 1)) / 2, o.row}; }
inline Offset to_offset(Axial a) { return {a.q + (a.r - (a.r & 1)) / 2, a.r}; }
inline int hex_distance(Axial a, Axial b) {
  const int dq = a.q - b.q;
  const int dr = a.r - b.r;
  return (std::abs(dq) + std::abs(dr) + std::abs(dq + dr)) / 2;
}
inline int hex_distance(Offset a, Offset b) { return hex_distance(to_axial(a), to_axial(b)); }

// The six axial directions, in the order neighbours are always visited: E, NE, NW, W, SW, SE.
inline constexpr std::array<Axial, 6> kDirections{{{1, 0}, {1, -1}, {0, -1}, {-1, 0}, {-1, 1}, {0, 1}}};

// Cells at exactly distance `radius` from `center` (radius 0 gives the center): starting `radius` steps
// to the SW and walking the six sides in kDirections order, so the order is fixed and results stable.
std::vector<Axial> ring(Axial center, int radius);

class HexMap {
 public:
  HexMap(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  int cell_count() const { return width_ * height_; }
  int passable_count() const { return passable_count_; }
  // No cell is blocked: path length is hex distance, and searches can take geometric shortcuts.
  bool open() const { return passable_count_ == cell_count(); }

  bool contains(Offset o) const { return o.col >= 0 && o.row >= 0 && o.col < width_ && o.row < height_; }
  CellId id(Offset o) const { return o.row * width_ + o.col; }
  Offset offset(CellId c) const { return {c % width_, c / width_}; }
  Axial axial(CellId c) const { return to_axial(offset(c)); }
  int distance(CellId a, CellId b) const { return hex_distance(axial(a), axial(b)); }

  void set_blocked(CellId c, bool blocked);
  bool blocked(CellId c) const { return blocked_[c] != 0; }
  bool passable(CellId c) const { return blocked_[c] == 0; }

  // In-map neighbours of c (blocked ones included), in kDirections order. Returns how many were written.
  int neighbours(CellId c, std::array<CellId, 6>& out) const;
  // Every in-map cell within `radius` of c, c included, in increasing id order (row by row).
  template <class F>
  void for_each_within(CellId c, int radius, F&& f) const {
    const Axial a = axial(c);
    for (int dr = -radius; dr <= radius; ++dr) {
      const int row = a.r + dr;
      if (row < 0 || row >= height_) continue;
      const auto [west, east] = row_span(a, dr, radius);
      for (int col = std::max(0, west); col <= std::min(width_ - 1, east); ++col) f(row * width_ + col);
    }
  }
  // The lowest-id in-map cell at exactly distance `radius` from c that `accept` takes, or kNoCell;
  // `in_map` tells whether the ring has any cell in the map at all.
  template <class Accept>
  CellId first_on_ring(CellId c, int radius, Accept&& accept, bool& in_map) const {
    const Axial a = axial(c);
    in_map = false;
    for (int dr = -radius; dr <= radius; ++dr) {
      const int row = a.r + dr;
      if (row < 0 || row >= height_) continue;
      const auto [west, east] = row_span(a, dr, radius);
      // The top and bottom rows of a ring are runs; between them, a ring has only its two ends in a row.
      if (dr == -radius || dr == radius) {
        for (int col = std::max(0, west); col <= std::min(width_ - 1, east); ++col) {
          in_map = true;
          if (accept(row * width_ + col)) return row * width_ + col;
        }
        continue;
      }
      for (const int col : {west, east}) {
        if (col < 0 || col >= width_) continue;
        in_map = true;
        if (accept(row * width_ + col)) return row * width_ + col;
      }
    }
    return kNoCell;
  }

 private:
  // The columns, first and last (not clipped to the map), of the cells of row a.r + dr within `radius`
  // of a: the axial range [q_lo, q_hi] of a row is a run of columns.
  static std::pair<int, int> row_span(Axial a, int dr, int radius) {
    const int q_lo = dr < 0 ? -radius - dr : -radius;
    const int q_hi = dr < 0 ? radius : radius - dr;
    return {to_offset({a.q + q_lo, a.r + dr}).col, to_offset({a.q + q_hi, a.r + dr}).col};
  }

  int width_;
  int height_;
  int passable_count_;
  std::vector<std::uint8_t> blocked_;
};

// Breadth-first search over passable cells with a reusable visit stamp, so that a search costs only the
// cells it touches and never clears a map-sized array. Not thread-safe: one per thread.
class PathFinder {
 public:
  explicit PathFinder(const HexMap& map);

  // Visits passable cells in order of path length from `start` (ties: lowest cell id first within a
  // distance layer). `accept(cell, distance)` returning true ends the layer's search: the lowest-id
  // accepted cell of the first layer with any accepted cell is returned, or kNoCell.
  template <class Accept>
  CellId nearest(CellId start, Accept&& accept, int max_distance = 1 << 30);

  // Shortest path from start to goal over passable cells, start excluded and goal included; empty when
  // start == goal or goal is unreachable (check reachable()).
  std::vector<CellId> path(CellId start, CellId goal);
  // The same, reusing the last search from `start` when it reached `goal` (as nearest() just did).
  std::vector<CellId> path_after_search(CellId start, CellId goal);
  bool reachable(CellId start, CellId goal);
  // Path lengths from the nearest of `sources` to every cell (-1 where unreachable).
  std::vector<int> distances_from(const std::vector<CellId>& sources) const;

 private:
  void begin();
  bool visit(CellId c, CellId parent);
  std::vector<CellId> straight_path(CellId start, CellId goal) const;

  const HexMap& map_;
  std::vector<std::uint32_t> stamp_;
  std::vector<CellId> parent_;
  std::uint32_t current_ = 0;
  CellId origin_ = kNoCell;  // where the last search started
  std::vector<CellId> layer_;
  std::vector<CellId> next_;
};

template <class Accept>
CellId PathFinder::nearest(CellId start, Accept&& accept, int max_distance) {
  if (map_.open()) {
    // Without blocked cells a layer is a ring of the hex distance (clipped by the map), which can be
    // walked in id order without a search; the first ring with no cell in the map ends it. No search
    // tree is left for path_after_search, which then draws the path itself.
    origin_ = kNoCell;
    for (int d = 0; d <= max_distance; ++d) {
      bool in_map = false;
      const CellId found = map_.first_on_ring(
          start, d, [&](CellId c) { return accept(c, d); }, in_map);
      if (found != kNoCell || !in_map) return found;
    }
    return kNoCell;
  }
  begin();
  origin_ = start;
  visit(start, kNoCell);
  layer_.assign(1, start);
  std::array<CellId, 6> nb{};
  for (int d = 0; !layer_.empty() && d <= max_distance; ++d) {
    CellId best = kNoCell;
    for (CellId c : layer_)
      if ((best == kNoCell || c < best) && accept(c, d)) best = c;
    if (best != kNoCell) return best;
    next_.clear();
    for (CellId c : layer_) {
      const int k = map_.neighbours(c, nb);
      for (int i = 0; i < k; ++i)
        if (map_.passable(nb[i]) && visit(nb[i], c)) next_.push_back(nb[i]);
    }
    layer_.swap(next_);
  }
  return kNoCell;
}

}  // namespace hexswarm
