#pragma once
// Pieces the exploring strategies share.
#include "hexswarm/sim/hex.hpp"
#include "hexswarm/sim/strategy.hpp"

namespace hexswarm::detail {

// A cell `self` may go and explore: it believes it unexplored, nobody else claims it, and nobody else
// stands on it.
inline bool free_to_take(const Belief& b, RobotId self, CellId c) {
  return !b.explored(c) && !b.claimed_by_other(c, self) && b.others_at(c, self) == 0;
}

// The robot stands on a cell it believes unexplored, that nobody else is exploring (seen) and whose
// claim by someone else does not take precedence (heard).
inline bool should_explore_here(const RobotView& v) {
  return !v.belief.explored(v.cell) && !v.sensors.cell_taken_by_other(v.self) &&
         !v.belief.claimed_by_other(v.cell, v.self);
}

// Keeps, of the cells offered, the nearest to `from` by hex distance (ties: lowest id) that passes a
// test; the test runs only on cells that would win, so offering many cells stays cheap. On a map without
// blocked cells this is the same as the nearest by path length.
class NearestByDistance {
 public:
  NearestByDistance(const HexMap& map, CellId from) : map_(map), from_(from) {}
  template <class Ok>
  void offer(CellId c, Ok&& ok) {
    if (c == from_) return;
    const int d = map_.distance(from_, c);
    if (best_ != kNoCell && (d > best_d_ || (d == best_d_ && c > best_))) return;
    if (!ok(c)) return;
    best_ = c;
    best_d_ = d;
  }
  CellId best() const { return best_; }

 private:
  const HexMap& map_;
  CellId from_;
  CellId best_ = kNoCell;
  int best_d_ = 0;
};

// The nearest cell (by path length, ties: lowest id) `self` may take, other than `from`; kNoCell if
// none. The same answer as a breadth-first search over the map, but a robot with nothing near (late in
// a run, when the few cells left are far away) does not walk the whole map at every decision.
CellId nearest_free_cell(PathFinder& paths, const HexMap& map, const Belief& b, RobotId self, CellId from);

// Go to `target` along a shortest path (reusing the search that found it, if it was the last one).
inline Command go_to(PathFinder& paths, CellId from, CellId target) {
  return Command::move(target, paths.path_after_search(from, target));
}

}  // namespace hexswarm::detail
