#include "hexswarm/radio/topology.hpp"

#include <gtest/gtest.h>

namespace hexswarm {
namespace {

TEST(Topology, LinksComponentsAndRouters) {
  HexMap m(10, 10);
  Topology t(m);
  // A line 0-1-2 and a lone robot 3.
  t.rebuild({m.id({0, 0}), m.id({1, 0}), m.id({2, 0}), m.id({8, 8})}, 1);
  EXPECT_EQ(t.link_count(), 2);
  EXPECT_EQ(t.component_count(), 2);
  EXPECT_EQ(t.component(0), t.component(2));
  EXPECT_NE(t.component(0), t.component(3));
  EXPECT_EQ(t.largest_component_size(), 3);
  EXPECT_TRUE(t.only_router(1));
  EXPECT_FALSE(t.only_router(0));
  EXPECT_FALSE(t.only_router(2));
  EXPECT_FALSE(t.only_router(3));
  // With range 2 the ends hear each other and nobody is the only router.
  t.rebuild({m.id({0, 0}), m.id({1, 0}), m.id({2, 0})}, 2);
  EXPECT_EQ(t.link_count(), 3);
  EXPECT_FALSE(t.only_router(1));
}

TEST(Topology, APairHasNoRouter) {
  HexMap m(5, 5);
  Topology t(m);
  t.rebuild({m.id({2, 2}), m.id({3, 2})}, 1);
  EXPECT_EQ(t.component_count(), 1);
  EXPECT_FALSE(t.only_router(0));
  EXPECT_FALSE(t.only_router(1));
}

TEST(Topology, RobotsOffAirAreLeftOut) {
  HexMap m(5, 5);
  Topology t(m);
  t.rebuild({m.id({0, 0}), kNoCell, m.id({1, 0})}, 1);
  EXPECT_EQ(t.live_count(), 2);
  EXPECT_EQ(t.component(1), -1);
  EXPECT_EQ(t.component_count(), 1);
}

TEST(Topology, ConnectedIfMovedJudgesTheDestination) {
  HexMap m(6, 6);
  Topology t(m);
  // A=(0,0), B=(1,0), C=(1,1): B is the only router between A and C.
  t.rebuild({m.id({0, 0}), m.id({1, 0}), m.id({1, 1})}, 1);
  ASSERT_TRUE(t.only_router(1));
  EXPECT_TRUE(t.connected_if_moved(1, m.id({0, 1}), 1));   // (0,1) touches both (0,0) and (1,1)
  EXPECT_FALSE(t.connected_if_moved(1, m.id({2, 0}), 1));  // touches C only: A is cut off
  EXPECT_TRUE(t.connected_if_moved(0, m.id({5, 5}), 1));   // A is nobody's router: B and C stay linked
}

}  // namespace
}  // namespace hexswarm
