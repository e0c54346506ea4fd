#include "hexswarm/behaviors/frontier.hpp"

#include <gtest/gtest.h>

#include "helpers.hpp"
#include "hexswarm/core/rng.hpp"

namespace hexswarm {
namespace {

using testing::FakeSensors;

TEST(Frontier, FastNearestFreeCellMatchesAPlainSearch) {
  for (const char* blocked : {"[]", "[[5, 3], [5, 4], [5, 5], [5, 6], [6, 6], [7, 6], [12, 9], [13, 9]]"}) {
    const Scenario s = testing::scenario_from(std::string("map: {width: 30, height: 20, blocked: ") + blocked +
                                              "}\nrobots: {count: 6}\n");
    const HexMap map = build_map(s);
    const std::vector<CellId> passable = testing::passable_cells(map);
    PathFinder pf(map);
    FakeSensors sensors;
    int far = 0;
    for (std::uint64_t trial = 0; trial < 100; ++trial) {
      RandomStream rng(trial, "fast_free_test");
      Frontier f;
      f.reset({map, std::vector<CellId>(6, 0)});
      Belief b(map.cell_count(), 6);
      // Late in a run: all but a few cells explored.
      std::vector<char> open(static_cast<std::size_t>(map.cell_count()), 0);
      for (auto i = rng.uniform_int(1, 8); i > 0; --i)
        open[passable[rng.uniform_int(0, static_cast<std::int64_t>(passable.size()) - 1)]] = 1;
      for (CellId c : passable)
        if (!open[c]) b.mark_explored(c);
      for (RobotId r = 0; r < 6; ++r) {
        TableEntry e{passable[rng.uniform_int(0, static_cast<std::int64_t>(passable.size()) - 1)],
                     kNoCell,
                     0,
                     0,
                     Activity::Idle,
                     Period::Exploring,
                     true};
        if (rng.chance(0.3)) {
          for (CellId c : passable)
            if (open[c] && rng.chance(0.5)) e.target = c;  // a claim on one of the open cells
        }
        b.learn(r, e);
      }
      const CellId from = b.entry(0).cell;
      b.mark_explored(from);
      const CellId expected = pf.nearest(from, [&](CellId c, int) {
        return c != from && !b.explored(c) && !b.claimed_by_other(c, 0) && b.others_at(c, 0) == 0;
      });
      const Command c = f.decide({0, from, false, b, sensors});
      EXPECT_EQ(c.kind == Command::Kind::Move ? c.target : kNoCell, expected) << "trial " << trial << " " << blocked;
      if (expected != kNoCell && pf.path(from, expected).size() > 8) ++far;
    }
    EXPECT_GT(far, 10) << blocked;
  }
}

}  // namespace
}  // namespace hexswarm
