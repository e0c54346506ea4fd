#pragma once
// What one robot believes: its status map (which cells it knows explored) and its status table (what it
// last heard of every robot: where it was, what it was doing, which cell it had claimed, and when).
// A belief changes only through learn()/mark_explored()/merge(): what the robot sensed or heard.
// Several robots may share one Belief object when they provably hold the same belief (see
// sim/knowledge.hpp); the meaning stays per robot.
#include <absl/container/flat_hash_map.h>

#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "hexswarm/core/ids.hpp"
#include "hexswarm/core/shared_blocks.hpp"
#include "hexswarm/robots/presence_log.hpp"

namespace hexswarm {

enum class Activity : std::uint8_t { Idle, Exploring, Moving, Waiting };

// The paper's sub-task periods (4.4): where a robot stands in the work on tasks. Every robot is in
// exactly one; without tasks, all stay exploring.
enum class Period : std::uint8_t { Exploring, Arriving, Planning, Approaching, Solving };
inline constexpr int kPeriods = 5;
const char* period_name(Period p);

struct TableEntry {
  CellId cell = kNoCell;
  CellId target = kNoCell;  // the cell the robot has claimed (being explored, or its destination)
  Tick heard = -1;          // the tick at which this information was current
  std::uint32_t seq = 0;    // the robot's own change counter: orders several changes within one tick
  Activity activity = Activity::Idle;
  Period period = Period::Exploring;
  bool listed = false;  // de-listed entries keep their last state but count for nothing
  friend bool operator==(const TableEntry&, const TableEntry&) = default;
};

// A task as a robot knows of it (the status map's "tasks seen"): where, when it was found, and whether
// the robot has learnt that it is closed: solved, a rescue whose civilian died, a fire out. A cell holds
// one open task at a time, so where and when found tell tasks apart (a building may burn again).
struct TaskSeen {
  CellId cell = kNoCell;
  Tick found_at = -1;
  bool closed = false;
  friend bool operator==(const TaskSeen&, const TaskSeen&) = default;
};

class Belief {
 public:
  // A belief alone (the one of global sharing) counts the robots and claims per cell itself. The beliefs
  // of a team of many (one per network under network sharing, thousands at scale; one per robot and per
  // packet under gossip) share `team` instead: their own counts would be updated by every one of them at
  // every change, and copied at every split or whole belief sent (see presence_log.hpp).
  Belief(int cells, int robots, std::shared_ptr<Whereabouts> team = nullptr);

  int cell_count() const { return cells_; }
  int robot_count() const { return static_cast<int>(fresh_.size()); }

  bool explored(CellId c) const { return (explored_[word(c)] >> bit(c)) & 1U; }
  // Returns true when the cell was not yet known explored.
  bool mark_explored(CellId c);
  int explored_count() const { return explored_count_; }

  // Returns true when `t` is news: a task not known yet, or known closed for the first time.
  bool note_task(const TaskSeen& t);
  // In the order they became known to this object: a set in meaning, as two models of one meaning (a
  // belief per network or per robot) may learn the same tasks in another order.
  const std::vector<TaskSeen>& tasks_seen() const { return tasks_seen_; }
  // Calls f(cell) for every cell not known explored, in increasing id order (a word at a time).
  template <class F>
  void for_each_unexplored(F&& f) const {
    for (std::size_t w = 0; w < explored_.size(); ++w) {
      std::uint64_t open = ~explored_[w];
      while (open) {
        const CellId c = static_cast<CellId>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(open)));
        if (c >= cells_) return;
        f(c);
        open &= open - 1;
      }
    }
  }

  TableEntry entry(RobotId r) const {
    const std::uint64_t k = fresh_[r];
    const Place& p = place_[r];
    return {p.cell, p.target, heard_in(k), seq_in(k), p.activity, p.period, listed_in(k)};
  }
  // Takes `e` as r's entry when it is newer (by heard, then seq) than what is held; on a tie a de-listing
  // wins, so that merging two beliefs never revives a robot one of them already gave up on. Returns true
  // when it changed.
  bool learn(RobotId r, const TableEntry& e);
  // De-lists every listed robot not heard since `cutoff` (heard < cutoff), other than `keep`, which
  // releases its claim. Returns how many were de-listed, and appends their ids to `delisted` if given.
  int delist_unheard_since(Tick cutoff, RobotId keep = kNoRobot, std::vector<RobotId>* delisted = nullptr);

  // The sum over all robots of the tick each was last heard (-1 for never). Entries only grow newer, so of
  // two beliefs of one team the one with the greater total mostly holds the newer entries: a union built
  // in it takes few from the other.
  std::int64_t heard_total() const { return heard_total_; }

  // Listed robots believed to stand on c.
  int robots_at(CellId c) const;
  int listed_count() const { return listed_count_; }
  // Calls f(cell) for the cell of every listed robot that has one: a cell once per robot on it.
  template <class F>
  void for_each_robot_cell(F&& f) const {
    for_each_listed([&](RobotId r) {
      if (place_[r].cell != kNoCell) f(place_[r].cell);
    });
  }
  // Listed robots other than `self` believed to stand on c.
  int others_at(CellId c, RobotId self) const { return robots_at(c) - (stands_on(self, c) ? 1 : 0); }
  // The listed robot other than `self` whose claim on c takes precedence over any claim of self's:
  // one standing on c first, otherwise the lowest id. kNoRobot when no other robot claims c.
  RobotId rival_claimant(CellId c, RobotId self) const;
  bool claimed_by_other(CellId c, RobotId self) const;

  // Identifies this object's contents for caches: `uid` is unique to the object (a copy gets a new one)
  // and `layout_version` changes whenever explored cells, robot positions or listings change, or a claim
  // is released. Claims being made do not change it: they only ever take cells away from what a cache
  // derived from the layout offers, and a user re-checks those cells anyway.
  std::uint64_t uid() const { return uid_.value; }
  std::uint64_t layout_version() const { return layout_version_; }

  // Openings: the cells at which a change of layout may have made room for a robot, in order: a robot
  // arrived there (cells in its range come within reach), left it, or released its claim on it. Cells
  // explored, robots de-listed far away and claims made only ever take room away. So a list of cells
  // drawn up from an earlier layout of this object, plus what qualifies near each opening since, holds
  // every cell that qualifies now. Positions count every opening since a cache first asked for them (see
  // want_openings); a copy keeps none of its original's (a copy is a new object to caches: see uid), and
  // older ones are dropped once a list would be cheaper to draw up afresh.
  std::uint64_t openings_end() const { return openings_.base + openings_.cells.size(); }
  // A cache is about to draw up or catch up a list from this object and will catch it up again later:
  // openings are recorded from now on. Until then none are: most objects under network sharing change
  // and split for ticks on end without anyone asking for a list, and recording what a de-listed robot
  // frees costs a read of its place, a cache miss, each.
  void want_openings() const { openings_.wanted = true; }
  // Calls f(cell) for each opening from position `from` on, and returns true; returns false, calling
  // nothing, when some of those are no longer kept.
  template <class F>
  bool for_each_opening_since(std::uint64_t from, F&& f) const {
    if (from < openings_.base) return false;
    for (std::size_t i = static_cast<std::size_t>(from - openings_.base); i < openings_.cells.size(); ++i)
      f(openings_.cells[i]);
    return true;
  }

  // Union with another belief of the same sizes: explored cells and tasks seen are or-ed, table entries
  // take the newer.
  // `self`'s own entry is left alone: nobody knows better than a robot where it is. Returns true when
  // anything changed.
  bool merge(const Belief& other, RobotId self = kNoRobot);

 private:
  // Where id i sits in a bit set of 64-bit words: the explored map's cells, the listed blocks' robots.
  static std::size_t word(std::int32_t i) { return static_cast<std::size_t>(i) >> 6; }
  static unsigned bit(std::int32_t i) { return static_cast<unsigned>(i) & 63U; }
  // A table entry is kept in two parts. Its freshness packs heard, seq and listed so that a greater value
  // is newer information (by heard, then seq, then a de-listing over a listing: see learn): a merge then
  // compares one word per robot. Its place is the rest: where the robot was and what it was doing.
  // heard + 1 (from 0 for "never heard") takes the top 31 bits: ticks stay below 2^31 - 1, as max_ticks
  // is at most 2e9.
  static std::uint64_t freshness(Tick heard, std::uint32_t seq, bool listed) {
    const auto since_never = static_cast<std::uint64_t>(static_cast<std::int64_t>(heard) + 1);
    return (since_never << 33) | (static_cast<std::uint64_t>(seq) << 1) | (listed ? 0U : 1U);
  }
  static Tick heard_in(std::uint64_t k) { return static_cast<Tick>(k >> 33) - 1; }
  static std::uint32_t seq_in(std::uint64_t k) { return static_cast<std::uint32_t>(k >> 1); }
  static bool listed_in(std::uint64_t k) { return (k & 1U) == 0; }
  struct Place {
    CellId cell = kNoCell;
    CellId target = kNoCell;
    Activity activity = Activity::Idle;
    Period period = Period::Exploring;
  };
  // The same as the freshness word says, read from the listed blocks: a bit set small enough to stay in
  // cache, where a check of who stands on or claims a cell reads it for robots all over the table.
  bool listed(RobotId r) const { return (listed_[word(r)].mask >> bit(r)) & 1U; }
  bool stands_on(RobotId r, CellId c) const { return r != kNoRobot && listed(r) && place_[r].cell == c; }
  bool claims_listed(RobotId r, CellId c) const { return r != kNoRobot && listed(r) && place_[r].target == c; }
  // Takes (k, p) as r's entry, which the caller made sure is newer than the one held; `noted` when the
  // place is in whereabouts_ already.
  void take(RobotId r, std::uint64_t k, const Place& p, bool noted);
  // Adds (+1) or removes (-1) r's entry, if listed, to or from the listed blocks and own counts.
  void index(RobotId r, int sign);
  void count(const Place& p, int sign);
  int claims_on(CellId c) const;  // own counts only
  void open(CellId c);
  void forget_openings();
  // Calls f(robot) for every listed robot, in increasing id order.
  template <class F>
  void for_each_listed(F&& f) const {
    for (std::size_t j = 0; j < listed_.size(); ++j)
      for (std::uint64_t m = listed_[j].mask; m; m &= m - 1)
        f(static_cast<RobotId>(j * 64 + static_cast<std::size_t>(__builtin_ctzll(m))));
  }

  struct Uid {
    static std::uint64_t next() {
      static std::atomic<std::uint64_t> counter{0};
      return ++counter;
    }
    std::uint64_t value = next();
    Uid() = default;
    Uid(const Uid&) : value(next()) {}
    Uid& operator=(const Uid&) {
      value = next();
      return *this;
    }
  };

  Uid uid_;
  struct Openings {
    std::uint64_t base = 0;  // position of cells[0]
    std::vector<CellId> cells;
    // Whether they are being recorded: from want_openings() until they are next forgotten. Not part of
    // the belief's meaning, so that a cache may set it through a const reference.
    mutable bool wanted = false;
    Openings() = default;
    Openings(const Openings& o) : base(o.base + o.cells.size()) {}
    Openings& operator=(const Openings& o) {
      base = o.base + o.cells.size();
      cells.clear();
      wanted = false;
      return *this;
    }
  };
  Openings openings_;
  std::uint64_t layout_version_ = 0;
  int cells_;
  int explored_count_ = 0;
  int listed_count_ = 0;
  std::int64_t heard_total_;
  // No listed entry was heard earlier than this (a lower bound: entries only grow fresher).
  Tick oldest_heard_ = std::numeric_limits<Tick>::max();
  // Bit c of word c / 64: cell c known explored. Shared by blocks with the belief this one was copied
  // from (see shared_blocks.hpp): robots explore a few cells a tick, where a split copies the map.
  SharedBlocks<std::uint64_t, 64> explored_;
  // The status table. Not shared by blocks: every member's hello rewrites its entry every tick, so the
  // blocks of two parts of a network stop being shared a tick after it splits.
  std::vector<std::uint64_t> fresh_;
  std::vector<Place> place_;
  // Per block of 64 robots (robot r is bit r % 64 of block r / 64): which are listed, and a lower bound
  // on when they were heard, as oldest_heard_ is for all. A de-listing sweep or a search for claimants
  // reads only the listed entries of blocks that may hold what it looks for, where a network cut off
  // from the rest lists a few robots out of thousands.
  struct ListedBlock {
    std::uint64_t mask = 0;
    Tick oldest = std::numeric_limits<Tick>::max();
  };
  std::vector<ListedBlock> listed_;
  std::vector<RobotId> expired_;      // scratch for the de-listing sweep
  std::vector<TaskSeen> tasks_seen_;
  // Where each is in tasks_seen_, by cell and when found: a city on fire has thousands.
  absl::flat_hash_map<std::uint64_t, std::uint32_t> task_index_;
  static std::uint64_t task_key(const TaskSeen& t) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(t.cell)) << 32) | static_cast<std::uint32_t>(t.found_at);
  }
  // Every place a listed entry of this belief's holds is noted there, so that "who stands on (or claims)
  // this cell" reads a few candidates, not the table. Null for a belief alone, which counts them below.
  std::shared_ptr<Whereabouts> whereabouts_;
  // Flat (open-addressing) maps: a copy copies a few contiguous blocks, not one allocation per entry.
  absl::flat_hash_map<CellId, std::int32_t> robots_at_;
  absl::flat_hash_map<CellId, std::int32_t> claim_count_;  // who claims is in the table: see rival_claimant
};

// The first way in which `a` and `b` differ in meaning (a cell known explored, a robot's entry, the set of
// tasks seen), as a sentence; empty when they hold the same belief. What an oracle test
// compares: two models of one meaning must give beliefs without a difference at every reading.
std::string first_difference(const Belief& a, const Belief& b);

}  // namespace hexswarm
