#include "hexswarm/robots/belief.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <vector>

namespace hexswarm {
namespace {

TableEntry at(CellId cell, CellId target, Tick heard, std::uint32_t seq = 0) {
  return TableEntry{cell, target, heard, seq, Activity::Idle, Period::Exploring, true};
}

// Numbers for the randomised tests: a fixed seed each, so that a failure repeats.
struct Dice {
  std::mt19937 rng;
  explicit Dice(unsigned seed) : rng(seed) {}
  int operator()(int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); }
};

TEST(Belief, LearnKeepsTheNewestEntry) {
  Belief b(100, 3);
  EXPECT_TRUE(b.learn(1, at(5, kNoCell, 3)));
  EXPECT_FALSE(b.learn(1, at(6, kNoCell, 2)));  // older: ignored
  EXPECT_EQ(b.entry(1).cell, 5);
  EXPECT_TRUE(b.learn(1, at(7, kNoCell, 3, 1)));  // same tick, later change
  EXPECT_EQ(b.entry(1).cell, 7);
  EXPECT_EQ(b.robots_at(7), 1);
  EXPECT_EQ(b.robots_at(5), 0);
  TableEntry gone = b.entry(1);
  gone.listed = false;
  EXPECT_TRUE(b.learn(1, gone));  // a de-listing wins a tie
  EXPECT_EQ(b.robots_at(7), 0);
  EXPECT_EQ(b.listed_count(), 0);
}

TEST(Belief, EntriesKeepEveryFieldAndOrderAtTheExtremes) {
  // The table packs heard, seq and listed into one word: nothing may be lost, and a later tick must win
  // over any seq of an earlier one.
  Belief b(100, 2);
  const TableEntry last_seq{3, 4, 1999999999, 0xFFFFFFFFU, Activity::Moving, Period::Solving, true};
  EXPECT_TRUE(b.learn(0, last_seq));
  EXPECT_EQ(b.entry(0), last_seq);
  const TableEntry next_tick{5, kNoCell, 2000000000, 0, Activity::Waiting, Period::Planning, true};
  EXPECT_TRUE(b.learn(0, next_tick));
  EXPECT_EQ(b.entry(0), next_tick);
  EXPECT_FALSE(b.learn(0, last_seq));
  TableEntry dropped = next_tick;
  dropped.listed = false;
  EXPECT_TRUE(b.learn(0, dropped));
  EXPECT_EQ(b.entry(0), dropped);
  EXPECT_EQ(b.entry(1), TableEntry{});  // never heard
  EXPECT_FALSE(b.learn(1, TableEntry{}));
}

TEST(Belief, ClaimPrecedence) {
  Belief b(100, 4);
  b.learn(2, at(10, 20, 0));                // heading to 20
  b.learn(3, at(11, 20, 0));                // heading to 20 as well
  EXPECT_EQ(b.rival_claimant(20, 3), 2);    // lower id first
  EXPECT_FALSE(b.claimed_by_other(20, 2));  // 2's claim stands against 3's
  EXPECT_TRUE(b.claimed_by_other(20, 0));   // a robot without a claim sees it taken
  b.learn(3, at(20, 20, 1));                // 3 now stands on 20
  EXPECT_TRUE(b.claimed_by_other(20, 2));   // standing on the cell beats a lower id
  EXPECT_FALSE(b.claimed_by_other(20, 3));
  EXPECT_EQ(b.others_at(20, 3), 0);
  EXPECT_EQ(b.others_at(20, 2), 1);
}

TEST(Belief, MergeIsAUnion) {
  Belief a(130, 3), b(130, 3);
  a.mark_explored(1);
  a.mark_explored(128);
  b.mark_explored(1);
  b.mark_explored(64);
  a.learn(0, at(1, kNoCell, 5));
  b.learn(0, at(2, kNoCell, 7));
  b.learn(2, at(9, 9, 1));
  EXPECT_TRUE(a.merge(b));
  EXPECT_EQ(a.explored_count(), 3);
  EXPECT_TRUE(a.explored(64) && a.explored(128) && a.explored(1));
  EXPECT_EQ(a.entry(0).cell, 2);
  EXPECT_TRUE(a.claimed_by_other(9, 0));
  EXPECT_FALSE(a.merge(b));  // nothing new the second time
  Belief c(130, 3);
  c.learn(0, at(4, kNoCell, 9));
  a.merge(c, 0);  // robot 0's own entry is not taken from others
  EXPECT_EQ(a.entry(0).cell, 2);
}

TEST(Belief, ATaskSeenIsNewsOnceAndItsSolutionOnce) {
  Belief a(10, 2), b(10, 2);
  EXPECT_TRUE(a.note_task({3, 40, false}));
  EXPECT_FALSE(a.note_task({3, 40, false}));
  EXPECT_TRUE(a.note_task({3, 40, true}));
  EXPECT_FALSE(a.note_task({3, 40, false}));  // solved stays solved
  EXPECT_TRUE(b.note_task({7, 12, false}));
  EXPECT_TRUE(b.merge(a));
  ASSERT_EQ(b.tasks_seen().size(), 2U);
  EXPECT_EQ(b.tasks_seen()[1], (TaskSeen{3, 40, true}));
  EXPECT_FALSE(b.merge(a));
}

TEST(Belief, DelistingReleasesClaims) {
  Belief b(50, 3);
  b.learn(0, at(1, kNoCell, 10));
  b.learn(1, at(2, 30, 4));
  b.learn(2, at(3, 31, 9));
  EXPECT_EQ(b.delist_unheard_since(6), 1);  // robot 1, last heard at 4
  EXPECT_FALSE(b.claimed_by_other(30, 0));
  EXPECT_TRUE(b.claimed_by_other(31, 0));
  EXPECT_EQ(b.robots_at(2), 0);
  EXPECT_EQ(b.delist_unheard_since(11, 2), 1);  // robot 0 goes; 2 is kept as asked
  EXPECT_TRUE(b.entry(2).listed);
}

// A belief skips the sweep while nobody listed can have timed out; entries that arrive older than any
// it holds, by a merge, must still go on time, and so must a robot kept once and not heard since.
TEST(Belief, DelistingCatchesOlderEntriesMergedIn) {
  Belief b(50, 3), old(50, 3);
  b.learn(0, at(1, kNoCell, 20));
  EXPECT_EQ(b.delist_unheard_since(18), 0);
  old.learn(1, at(2, kNoCell, 12));
  b.merge(old);
  EXPECT_EQ(b.delist_unheard_since(18), 1);  // robot 1, heard at 12
  EXPECT_FALSE(b.entry(1).listed);
  b.learn(2, at(3, kNoCell, 15));
  EXPECT_EQ(b.delist_unheard_since(19, 2), 0);  // robot 2 kept as asked
  EXPECT_EQ(b.delist_unheard_since(19), 1);
  EXPECT_EQ(b.delist_unheard_since(21), 1);  // robot 0, heard at 20
  EXPECT_EQ(b.listed_count(), 0);
}

// A copy shares the original's blocks until either writes; what one learns afterwards stays its own until
// a merge.
TEST(Belief, ACopyDriftsApartAndMergesBack) {
  const int cells = 3 * 4096 + 7;  // several blocks of the explored map, the last one partial
  Belief a(cells, 2);
  a.mark_explored(5);
  a.mark_explored(cells - 1);
  Belief b = a;
  EXPECT_NE(a.uid(), b.uid());
  EXPECT_TRUE(b.mark_explored(4096 + 3));
  EXPECT_TRUE(a.mark_explored(2 * 4096));
  EXPECT_FALSE(a.explored(4096 + 3));
  EXPECT_FALSE(b.explored(2 * 4096));
  EXPECT_EQ(a.explored_count(), 3);
  EXPECT_EQ(b.explored_count(), 3);
  EXPECT_TRUE(a.merge(b));
  EXPECT_EQ(a.explored_count(), 4);
  EXPECT_TRUE(a.explored(4096 + 3) && a.explored(2 * 4096) && a.explored(5) && a.explored(cells - 1));
  EXPECT_TRUE(b.merge(a));  // b's blocks were a subset of a's: b takes them
  EXPECT_EQ(b.explored_count(), 4);
  EXPECT_TRUE(a.mark_explored(6));  // a write after sharing again reaches one of them only
  EXPECT_FALSE(b.explored(6));
  int unexplored = 0;
  b.for_each_unexplored([&](CellId) { ++unexplored; });
  EXPECT_EQ(unexplored, cells - 4);
}

// Listings, claims and robots per cell are what b's entries say.
void expect_indexes_agree(const Belief& b, int cells) {
  int listed = 0;
  std::int64_t heard = 0;
  std::vector<int> on(static_cast<std::size_t>(cells), 0);
  for (RobotId r = 0; r < b.robot_count(); ++r) {
    const TableEntry& e = b.entry(r);
    heard += e.heard;
    if (!e.listed) continue;
    ++listed;
    ++on[e.cell];
  }
  ASSERT_EQ(b.listed_count(), listed);
  ASSERT_EQ(b.heard_total(), heard);
  for (CellId c = 0; c < cells; ++c) {
    ASSERT_EQ(b.robots_at(c), on[c]);
    RobotId first = kNoRobot;  // the rival of a robot without a claim: on the cell first, then lowest id
    for (RobotId r = 0; r < b.robot_count(); ++r) {
      const TableEntry& e = b.entry(r);
      if (!e.listed || e.target != c) continue;
      if (first == kNoRobot || (e.cell == c && b.entry(first).cell != c)) first = r;
    }
    ASSERT_EQ(b.rival_claimant(c, kNoRobot), first);
    ASSERT_EQ(b.claimed_by_other(c, kNoRobot), first != kNoRobot);
  }
}

// Over hundreds of robots (several blocks of the listing) learnt, merged and de-listed at random, by
// two beliefs that each keep their own whereabouts.
TEST(Belief, IndexesAgreeWithTheEntries) {
  const int cells = 40, robots = 300;
  Belief b(cells, robots), other(cells, robots);
  Dice next(12345);
  for (Tick t = 0; t < 60; ++t) {
    for (int k = 0; k < 40; ++k) {
      Belief& into = next(3) == 0 ? other : b;
      into.learn(next(robots), at(next(cells), next(4) == 0 ? kNoCell : next(cells), t, static_cast<std::uint32_t>(k)));
    }
    if (t % 7 == 0) b.merge(other, next(robots));
    const Tick cutoff = t - 4;
    const RobotId keep = next(robots);
    b.delist_unheard_since(cutoff, keep);
    for (RobotId r = 0; r < robots; ++r) EXPECT_TRUE(!b.entry(r).listed || b.entry(r).heard >= cutoff || r == keep);
    expect_indexes_agree(b, cells);
  }
}

// The same for a team of beliefs that share one record of whereabouts, used as the radio uses it: each
// robot's hellos and moves go into one belief, beliefs are copied (a network splits) and merged (networks
// meet), every belief de-lists the robots not heard within the timeout, and then the record forgets
// what is older. Robots move a cell at a time, so that they often come back to a cell they left.
TEST(Belief, IndexesAgreeWithTheEntriesAcrossATeam) {
  const int cells = 30, robots = 200, timeout = 3;
  auto whereabouts = std::make_shared<Whereabouts>(cells, robots);
  std::vector<Belief> team(4, Belief(cells, robots, whereabouts));
  std::vector<CellId> cell(robots), target(robots, kNoCell);
  Dice next(2024);
  for (RobotId r = 0; r < robots; ++r) cell[r] = next(cells);
  for (Tick t = 0; t < 200; ++t) {
    for (int k = 0; k < 60; ++k) {
      const RobotId r = next(robots);
      if (next(2) == 0) cell[r] = std::clamp(cell[r] + next(3) - 1, 0, cells - 1);
      if (next(3) == 0) target[r] = next(4) == 0 ? kNoCell : std::clamp(cell[r] + next(5) - 2, 0, cells - 1);
      // A robot talks to one network at a time; which one changes now and then.
      team[static_cast<std::size_t>((r + t / 10) % 4)].learn(r,
                                                             at(cell[r], target[r], t, static_cast<std::uint32_t>(k)));
    }
    const std::size_t a = static_cast<std::size_t>(next(4)), b = static_cast<std::size_t>(next(4));
    if (next(4) == 0) team[a] = team[b];  // a split: one part carries on with a copy of the other's
    if (next(3) == 0) team[a].merge(team[b]);
    const Tick cutoff = t - timeout + 1;
    for (Belief& belief : team) belief.delist_unheard_since(cutoff);
    whereabouts->forget_before(cutoff);
    for (const Belief& belief : team) expect_indexes_agree(belief, cells);
  }
}

// A list of cells derived from the layout (here: cells free to anyone next to a robot, on a line of
// cells), drawn up once and then only caught up with the openings, still holds every cell that
// qualifies, whatever the belief learnt, merged, explored or de-listed in between.
TEST(Belief, OpeningsKeepADerivedListComplete) {
  const int cells = 60, robots = 150;
  Belief b(cells, robots), other(cells, robots);
  Dice next(777);
  auto free_near = [&](CellId around, std::set<CellId>& list) {
    for (CellId c = std::max(0, around - 1); c <= std::min(cells - 1, around + 1); ++c)
      if (!b.explored(c) && !b.claimed_by_other(c, kNoRobot) && b.robots_at(c) == 0) list.insert(c);
  };
  auto draw_up = [&](std::set<CellId>& list) {
    list.clear();
    b.for_each_robot_cell([&](CellId c) { free_near(c, list); });
  };
  std::set<CellId> list;
  b.want_openings();  // as a cache does before it draws a list up or catches one up
  draw_up(list);
  std::uint64_t since = b.openings_end();
  int caught_up = 0;
  auto catch_up = [&](Tick t) {
    b.want_openings();
    if (b.for_each_opening_since(since, [&](CellId c) { free_near(c, list); }))
      ++caught_up;
    else
      draw_up(list);
    since = b.openings_end();
    std::set<CellId> now;
    draw_up(now);
    for (CellId c : now) ASSERT_TRUE(list.count(c)) << "cell " << c << " at tick " << t;
  };
  for (Tick t = 0; t < 300; ++t) {
    for (int k = 0; k < 4; ++k) {
      Belief& into = next(4) == 0 ? other : b;
      into.learn(next(robots), at(next(cells), next(3) == 0 ? kNoCell : next(cells), t, static_cast<std::uint32_t>(k)));
    }
    if (next(5) == 0) b.mark_explored(next(cells));
    if (next(9) == 0) b.merge(other);
    catch_up(t);
    // Now and then nearly everyone goes at once, right after the list caught up.
    b.delist_unheard_since(t - (next(6) == 0 ? 1 : 20));
    catch_up(t);
  }
  EXPECT_GT(caught_up, 300);  // most steps caught up rather than drew up
}

// Openings are recorded only once a cache asked for them, and again only after it asks anew once they
// were forgotten: no list can catch up across that point, so none can miss them.
TEST(Belief, RecordsOpeningsOnlyOnceWanted) {
  Belief b(20, 4);
  b.learn(0, at(3, kNoCell, 0, 0));
  b.learn(0, at(4, kNoCell, 1, 0));
  EXPECT_EQ(b.openings_end(), 0U);
  b.want_openings();
  b.learn(0, at(5, kNoCell, 2, 0));  // left 4, arrived at 5
  EXPECT_EQ(b.openings_end(), 2U);
  std::vector<CellId> opened;
  EXPECT_TRUE(b.for_each_opening_since(0, [&](CellId c) { opened.push_back(c); }));
  EXPECT_EQ(opened, (std::vector<CellId>{4, 5}));
  // The only listed robot goes: most of the table at once, so the openings are forgotten.
  EXPECT_EQ(b.delist_unheard_since(10), 1);
  const std::uint64_t after_forgetting = b.openings_end();
  EXPECT_FALSE(b.for_each_opening_since(2, [](CellId) {}));
  b.learn(1, at(7, kNoCell, 11, 0));
  EXPECT_EQ(b.openings_end(), after_forgetting);
  b.want_openings();
  b.learn(1, at(8, kNoCell, 12, 0));
  EXPECT_EQ(b.openings_end(), after_forgetting + 2);
}

}  // namespace
}  // namespace hexswarm
