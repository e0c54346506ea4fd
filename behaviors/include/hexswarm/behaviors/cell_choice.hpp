#pragma once
// Pieces the exploring strategies share.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "hexswarm/api/strategy.hpp"
#include "hexswarm/core/hex.hpp"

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

// For a robot that hears nobody: the cell where it last heard a robot (the most recently heard, ties to
// the lower id), or kNoCell if it hears someone, never heard anyone, or stands there already.
CellId last_heard_cell(const Belief& b, RobotId self, CellId from);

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
    if (!wins(c, d) || !ok(c)) return;
    best_ = c;
    best_d_ = d;
  }
  // c would win if it passed the test.
  bool contends(CellId c) const { return c != from_ && wins(c, map_.distance(from_, c)); }
  CellId best() const { return best_; }

 private:
  bool wins(CellId c, int d) const { return best_ == kNoCell || d < best_d_ || (d == best_d_ && c < best_); }

  const HexMap& map_;
  CellId from_;
  CellId best_ = kNoCell;
  int best_d_ = 0;
};

// Cell lists derived from a belief's layout (see Belief::layout_version): computed once per layout of
// each Belief object and shared by every robot holding it. Claims made since the list was drawn up only
// take cells away, so a list of cells free to anyone is a superset: a user re-checks what it takes, and
// offers the cells the list leaves out for being `self`'s own (its claim, the cell it stands on). For
// the same reason a user may drop from the list a cell claimed since: nothing frees it again without a
// new layout.
class LayoutCache {
 public:
  // At most `budget` cells kept over all beliefs: under network sharing there may be hundreds.
  explicit LayoutCache(std::size_t budget) : budget_(budget) {}

  // The list for b's current layout, drawn up by build(cells) when there is none.
  template <class Build>
  std::vector<CellId>& get(const Belief& b, Build&& build) {
    return fetch(b, build, [](std::vector<CellId>&, std::uint64_t) { return false; });
  }
  // The same, but a list drawn up for an earlier layout of b is first offered to catch_up(cells, since),
  // which brings it up to date from b's openings since that position (see Belief::openings_end) and
  // returns true, or returns false if it cannot (then build runs).
  template <class Build, class CatchUp>
  std::vector<CellId>& get(const Belief& b, Build&& build, CatchUp&& catch_up) {
    b.want_openings();  // what changes from here on is what the next catch-up of this list reads
    return fetch(b, build, catch_up);
  }
  // The list for b's current layout if there is one, otherwise nullptr.
  std::vector<CellId>* find(const Belief& b) {
    Entry* e = fresh(b);
    return e != nullptr ? &e->cells : nullptr;
  }
  void clear() {
    entries_.clear();
    held_ = 0;
  }

 private:
  template <class Build, class CatchUp>
  std::vector<CellId>& fetch(const Belief& b, Build&& build, CatchUp&& catch_up) {
    Entry* e = fresh(b);
    if (e != nullptr) return e->cells;
    if (held_ > budget_) {
      entries_.clear();  // the lists of beliefs long merged away go too
      held_ = 0;
    }
    const auto [it, made] = entries_.try_emplace(b.uid());
    Entry& entry = it->second;
    held_ -= entry.cells.size();
    if (made || !catch_up(entry.cells, entry.openings)) {
      entry.cells.clear();
      build(entry.cells);
    }
    held_ += entry.cells.size();
    entry.layout_version = b.layout_version();
    entry.openings = b.openings_end();
    return entry.cells;
  }
  struct Entry {
    std::uint64_t layout_version = 0;  // entries exist only once built
    std::uint64_t openings = 0;        // b.openings_end() when last brought up to date
    std::vector<CellId> cells;
  };
  Entry* fresh(const Belief& b) {
    const auto it = entries_.find(b.uid());
    if (it == entries_.end() || it->second.layout_version != b.layout_version()) return nullptr;
    return &it->second;
  }

  std::size_t budget_;
  std::size_t held_ = 0;
  std::unordered_map<std::uint64_t, Entry> entries_;  // by Belief::uid
};

// Offers to `nearest` the cells `self` may take that a list of cells free to anyone leaves out: its own
// claim, and the cell it stands on.
template <class Ok>
void offer_own(NearestByDistance& nearest, const Belief& b, RobotId self, Ok&& ok) {
  const TableEntry& own = b.entry(self);
  if (!own.listed) return;
  if (own.target != kNoCell) nearest.offer(own.target, ok);
  if (own.cell != kNoCell) nearest.offer(own.cell, ok);
}

// The nearest cell (by path length, ties: lowest id) a robot may take, other than the one it stands on;
// kNoCell if none. The same answer as a breadth-first search over the map, but a robot with nothing near
// (late in a run, when the few cells left are far away, or all taken) does not walk the map at every
// decision.
class FreeCellSearch {
 public:
  explicit FreeCellSearch(const HexMap& map) : map_(map), free_(4 * static_cast<std::size_t>(map.cell_count())) {}
  CellId nearest(PathFinder& paths, const Belief& b, RobotId self, CellId from);

 private:
  const HexMap& map_;
  LayoutCache free_;  // per belief: the cells free to anyone
};

// Go to `target` along a shortest path (reusing the search that found it, if it was the last one). A
// target no path reaches (a robot boxed in by blocked cells from the start) is waited for.
inline Command go_to(PathFinder& paths, CellId from, CellId target) {
  std::vector<CellId> path = paths.path_after_search(from, target);
  if (path.empty()) return Command::wait();
  return Command::move(target, std::move(path));
}

}  // namespace hexswarm::detail
