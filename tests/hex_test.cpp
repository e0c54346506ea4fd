#include "hexswarm/core/hex.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace hexswarm {
namespace {

TEST(Hex, OffsetToAxialHandChecked) {
  EXPECT_EQ(to_axial({0, 0}), (Axial{0, 0}));
  EXPECT_EQ(to_axial({1, 1}), (Axial{1, 1}));
  EXPECT_EQ(to_axial({0, 2}), (Axial{-1, 2}));
  EXPECT_EQ(to_axial({3, 3}), (Axial{2, 3}));
  for (int r = 0; r < 7; ++r)
    for (int c = 0; c < 7; ++c) EXPECT_EQ(to_offset(to_axial({c, r})), (Offset{c, r}));
}

TEST(Hex, DistanceHandChecked) {
  EXPECT_EQ(hex_distance(Offset{0, 0}, Offset{3, 0}), 3);
  EXPECT_EQ(hex_distance(Offset{0, 0}, Offset{0, 1}), 1);  // odd row shifted right: (0,1) touches (0,0)
  EXPECT_EQ(hex_distance(Offset{1, 0}, Offset{0, 1}), 1);
  EXPECT_EQ(hex_distance(Offset{0, 0}, Offset{0, 2}), 2);
  EXPECT_EQ(hex_distance(Offset{0, 0}, Offset{5, 5}), 8);
  EXPECT_EQ(hex_distance(Offset{2, 2}, Offset{2, 2}), 0);
}

std::vector<Offset> neighbour_offsets(const HexMap& m, Offset o) {
  std::array<CellId, 6> nb{};
  const int k = m.neighbours(m.id(o), nb);
  std::vector<Offset> out;
  for (int i = 0; i < k; ++i) out.push_back(m.offset(nb[i]));
  return out;
}

TEST(Hex, NeighboursOfEvenAndOddRows) {
  HexMap m(6, 6);
  // Even row: the row above and below reach one column to the west.
  const std::vector<Offset> even{{3, 2}, {2, 1}, {1, 1}, {1, 2}, {1, 3}, {2, 3}};
  // Odd row: they reach one column to the east.
  const std::vector<Offset> odd{{3, 1}, {3, 0}, {2, 0}, {1, 1}, {2, 2}, {3, 2}};
  EXPECT_EQ(neighbour_offsets(m, {2, 2}), even);
  EXPECT_EQ(neighbour_offsets(m, {2, 1}), odd);
  EXPECT_EQ(neighbour_offsets(m, {0, 0}).size(), 2U);  // corner: (1,0) and (0,1)
  for (const Offset& o : even) EXPECT_EQ(hex_distance(o, Offset{2, 2}), 1);
}

TEST(Hex, NeighboursAreTheDirectionsInAxialCoordinates) {
  for (const auto& [w, h] : {std::pair{1, 1}, {1, 5}, {5, 1}, {2, 3}, {7, 6}}) {
    HexMap m(w, h);
    for (CellId c = 0; c < m.cell_count(); ++c) {
      std::vector<CellId> expected;
      for (const Axial& d : kDirections) {
        const Offset o = to_offset({m.axial(c).q + d.q, m.axial(c).r + d.r});
        if (m.contains(o)) expected.push_back(m.id(o));
      }
      std::array<CellId, 6> nb{};
      const int k = m.neighbours(c, nb);
      EXPECT_EQ(std::vector<CellId>(nb.begin(), nb.begin() + k), expected) << w << "x" << h << " cell " << c;
    }
  }
}

TEST(Hex, RingsAndDisks) {
  for (int r = 0; r <= 4; ++r) {
    const auto cells = ring({0, 0}, r);
    EXPECT_EQ(cells.size(), r == 0 ? 1U : 6U * r);
    for (const Axial& a : cells) EXPECT_EQ(hex_distance(a, Axial{0, 0}), r);
  }
  HexMap m(30, 30);
  const CellId center = m.id({15, 15});
  for (int radius = 0; radius <= 5; ++radius) {
    int count = 0;
    m.for_each_within(center, radius, [&](CellId c) {
      ++count;
      EXPECT_LE(m.distance(center, c), radius);
    });
    EXPECT_EQ(count, 1 + 3 * radius * (radius + 1));
  }
  int corner = 0;
  m.for_each_within(0, 1, [&](CellId) { ++corner; });
  EXPECT_EQ(corner, 3);  // clipped by the map edge
}

TEST(Hex, WithinRadiusIsEveryCellThatNearInIdOrder) {
  for (const auto& [w, h] : {std::pair{1, 4}, {4, 1}, {9, 8}}) {
    HexMap m(w, h);
    for (int radius : {0, 1, 2, 5}) {
      for (CellId c = 0; c < m.cell_count(); ++c) {
        std::vector<CellId> expected, got;
        for (CellId x = 0; x < m.cell_count(); ++x)
          if (m.distance(c, x) <= radius) expected.push_back(x);
        m.for_each_within(c, radius, [&](CellId x) { got.push_back(x); });
        ASSERT_EQ(got, expected) << w << "x" << h << " cell " << c << " radius " << radius;
      }
    }
  }
}

// Without blocked cells the nearest search walks rings instead of searching; with one blocked cell far
// away it searches. Both must find the same cell, and on the ring the same lowest id.
TEST(Hex, NearestOnAnOpenMapIsTheSearchsAnswer) {
  for (const auto& [w, h] : {std::pair{1, 7}, {7, 1}, {2, 5}, {13, 11}}) {
    HexMap open(w, h);
    HexMap searched(w + 1, h);  // the extra column, blocked, is out of everyone's way
    for (int row = 0; row < h; ++row) searched.set_blocked(searched.id({w, row}), true);
    PathFinder po(open), ps(searched);
    for (CellId s = 0; s < open.cell_count(); ++s) {
      for (int mod : {1, 3, 7, 1000}) {
        // Accept cells whose id (in the open map's numbering) is a multiple of mod, bar the start.
        auto in_open = [&](CellId c, int) { return c != s && c % mod == 0; };
        const Offset so = open.offset(s);
        auto in_searched = [&](CellId c, int) {
          const CellId o = open.id(searched.offset(c));
          return o != s && o % mod == 0;
        };
        const CellId a = po.nearest(s, in_open);
        const CellId b = ps.nearest(searched.id(so), in_searched);
        ASSERT_EQ(a, b == kNoCell ? kNoCell : open.id(searched.offset(b))) << w << "x" << h << " from " << s;
      }
    }
  }
}

TEST(Hex, ShortestPathGoesRoundBlockedCells) {
  HexMap m(7, 7);
  for (int row = 0; row < 6; ++row) m.set_blocked(m.id({3, row}), true);  // a wall with a gap at row 6
  EXPECT_EQ(m.passable_count(), 49 - 6);
  PathFinder pf(m);
  const auto path = pf.path(m.id({0, 0}), m.id({6, 0}));
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.back(), m.id({6, 0}));
  CellId prev = m.id({0, 0});
  for (CellId c : path) {
    EXPECT_TRUE(m.passable(c));
    EXPECT_EQ(m.distance(prev, c), 1);
    prev = c;
  }
  EXPECT_GT(path.size(), 6U);  // longer than the straight 6 steps
  const auto dist = pf.distances_from({m.id({0, 0})});
  EXPECT_EQ(dist[m.id({6, 0})], static_cast<int>(path.size()));
  m.set_blocked(m.id({3, 6}), true);  // close the gap
  EXPECT_FALSE(pf.reachable(m.id({0, 0}), m.id({6, 0})));
  EXPECT_TRUE(pf.path(m.id({0, 0}), m.id({6, 0})).empty());
}

// On a map without blocked cells the path is drawn without a search; it must be the search's own path,
// cell for cell, since the cells a robot passes decide what it hears and every figure with it.
TEST(Hex, OpenMapPathIsTheSearchPath) {
  for (const auto& [w, h] : {std::pair{1, 6}, {6, 1}, {2, 9}, {9, 2}, {3, 3}, {12, 10}, {31, 17}}) {
    HexMap m(w, h);
    PathFinder pf(m);
    for (CellId s = 0; s < m.cell_count(); s += 3) {
      for (CellId g = 0; g < m.cell_count(); g += 2) {
        if (s == g) continue;
        ASSERT_EQ(pf.nearest(s, [g](CellId c, int) { return c == g; }), g);
        const std::vector<CellId> searched = pf.path_after_search(s, g);
        ASSERT_EQ(pf.path(s, g), searched) << w << "x" << h << " from " << s << " to " << g;
        ASSERT_EQ(static_cast<int>(searched.size()), m.distance(s, g));
      }
    }
  }
}

TEST(Hex, NearestBreaksTiesByLowestCellId) {
  HexMap m(9, 9);
  PathFinder pf(m);
  const CellId start = m.id({4, 4});
  // Accept every cell at distance 2: the lowest id among them wins.
  const CellId found = pf.nearest(start, [&](CellId c, int d) { return d == 2 && c != start; });
  CellId lowest = kNoCell;
  m.for_each_within(start, 2, [&](CellId c) {
    if (m.distance(start, c) == 2 && (lowest == kNoCell || c < lowest)) lowest = c;
  });
  EXPECT_EQ(found, lowest);
  EXPECT_EQ(pf.nearest(start, [](CellId, int) { return false; }), kNoCell);
  EXPECT_EQ(pf.nearest(
                start,
                [&](CellId c, int) {
                  return c == m.id({0, 0});
                },
                2),
            kNoCell);  // too far
}

TEST(Hex, PathLengthEqualsHexDistanceOnAnOpenMap) {
  // What lets GEBEA rank far candidates by hex distance when no cell is blocked.
  for (int w : {1, 2, 5, 9}) {
    for (int h : {1, 3, 8}) {
      HexMap m(w, h);
      PathFinder pf(m);
      for (CellId a = 0; a < m.cell_count(); ++a) {
        const auto dist = pf.distances_from({a});
        for (CellId b = 0; b < m.cell_count(); ++b) ASSERT_EQ(dist[b], m.distance(a, b)) << w << "x" << h;
      }
    }
  }
}

}  // namespace
}  // namespace hexswarm
