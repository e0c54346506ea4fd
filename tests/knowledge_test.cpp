#include "hexswarm/radio/knowledge.hpp"

#include <gtest/gtest.h>

#include <array>
#include <random>

#include "helpers.hpp"

namespace hexswarm {
namespace {

std::vector<TableEntry> selves_at(const std::vector<CellId>& cells, Tick t) {
  std::vector<TableEntry> out;
  for (CellId c : cells) out.push_back(TableEntry{c, kNoCell, t, 0, Activity::Idle, Period::Exploring, true});
  return out;
}

TEST(Knowledge, HopLatencyDelaysEachHop) {
  HexMap m(10, 3);
  const std::vector<CellId> line{m.id({0, 0}), m.id({1, 0}), m.id({2, 0}), m.id({3, 0})};
  CommConfig comm;
  comm.hop_latency = 2;
  auto k = make_knowledge(comm, m.cell_count(), 4, 7);
  Topology topo(m);
  topo.rebuild(line, 1);
  const CellId news = m.id({9, 2});
  std::vector<Tick> learned(4, -1);
  for (Tick t = 0; t <= 10; ++t) {
    k->exchange(t, topo, selves_at(line, t));
    if (t == 0) k->record_explored(0, news);
    for (RobotId r = 0; r < 4; ++r)
      if (learned[r] < 0 && k->view(r).explored(news)) learned[r] = t;
  }
  EXPECT_EQ(learned, (std::vector<Tick>{0, 2, 4, 6}));
}

// A task seen travels like an explored cell: hop by hop, and within the tick without latency.
TEST(Knowledge, TasksSeenTravelHopByHop) {
  HexMap m(10, 3);
  const std::vector<CellId> line{m.id({0, 0}), m.id({1, 0}), m.id({2, 0}), m.id({3, 0})};
  for (const Tick latency : {0, 2}) {
    CommConfig comm;
    comm.hop_latency = latency;
    auto k = make_knowledge(comm, m.cell_count(), 4, 7);
    Topology topo(m);
    topo.rebuild(line, 1);
    std::vector<Tick> learned(4, -1);
    for (Tick t = 0; t <= 10; ++t) {
      k->exchange(t, topo, selves_at(line, t));
      if (t == 0) k->record_task(0, {m.id({9, 2}), 0, false});
      for (RobotId r = 0; r < 4; ++r)
        if (learned[r] < 0 && !k->view(r).tasks_seen().empty()) learned[r] = t;
    }
    EXPECT_EQ(learned, (std::vector<Tick>{0, latency, 2 * latency, 3 * latency})) << "latency " << latency;
  }
}

TEST(Knowledge, LossDropsHopsAtTheGivenRate) {
  HexMap m(4, 1);
  const std::vector<CellId> pair{0, 1};
  CommConfig comm;
  comm.loss = 0.3;
  comm.hello_timeout = 1000000;
  auto k = make_knowledge(comm, m.cell_count(), 2, 11);
  Topology topo(m);
  topo.rebuild(pair, 1);
  const int ticks = 4000;
  int heard = 0;
  for (Tick t = 0; t < ticks; ++t) {
    k->exchange(t, topo, selves_at(pair, t));
    heard += k->view(1).entry(0).heard == t;
  }
  EXPECT_NEAR(static_cast<double>(heard) / ticks, 0.7, 0.03);
}

// A robot that walks out of range is de-listed exactly hello_timeout ticks after it was last heard, and
// its claim is released; the same under both knowledge models.
void expect_timeout_delists(KnowledgeModel model) {
  HexMap m(20, 3);
  CommConfig comm;
  comm.hello_timeout = 5;
  auto k = make_knowledge(comm, m.cell_count(), 2, 3, model);
  Topology topo(m);
  const CellId claim = m.id({5, 1});
  std::vector<CellId> cells{m.id({0, 0}), m.id({1, 0})};
  topo.rebuild(cells, 1);
  auto selves = selves_at(cells, 0);
  selves[1].target = claim;
  k->exchange(0, topo, selves);
  ASSERT_TRUE(k->view(0).claimed_by_other(claim, 0));
  cells[1] = m.id({19, 2});  // out of range from tick 1 on
  topo.rebuild(cells, 1);
  for (Tick t = 1; t <= 5; ++t) {
    selves = selves_at(cells, t);
    selves[1].target = claim;
    k->exchange(t, topo, selves);
    const bool listed = k->view(0).entry(1).listed;
    EXPECT_EQ(listed, t < 5) << "tick " << t;
    EXPECT_EQ(k->view(0).claimed_by_other(claim, 0), t < 5) << "tick " << t;
  }
  EXPECT_EQ(k->delistings(), 2U);  // each robot gave up on the other
}

TEST(Knowledge, TimeoutDelistsSharedModel) { expect_timeout_delists(KnowledgeModel::Automatic); }
TEST(Knowledge, TimeoutDelistsGossipModel) { expect_timeout_delists(KnowledgeModel::Gossip); }

TEST(Knowledge, SharedAndGossipAgreeWithoutLatencyOrLoss) {
  for (const char* consult : {"off", "alarm"}) {
    for (std::uint64_t seed : {1, 2, 3}) {
      Scenario s = testing::shipped("paper_fig4.yaml", {{"gebea.consult", consult}});
      s.seed = seed;
      const RunResult shared = testing::run(s, "gebea");
      RunOptions gossip_model;
      gossip_model.knowledge = KnowledgeModel::Gossip;
      const RunResult gossip = testing::run(s, "gebea", gossip_model);
      EXPECT_EQ(shared.completion_time, gossip.completion_time) << consult << " seed " << seed;
      EXPECT_EQ(shared.overlap_cells, gossip.overlap_cells) << consult << " seed " << seed;
      EXPECT_EQ(shared.connected_fraction, gossip.connected_fraction) << consult << " seed " << seed;
      EXPECT_EQ(shared.delistings, gossip.delistings) << consult << " seed " << seed;
      EXPECT_EQ(shared.strategy_counters, gossip.strategy_counters) << consult << " seed " << seed;
    }
  }
}

// Without latency or loss, what any belief holds of robot x is x's own state at the end of one tick:
// the last tick x was in a network that belief descends from (its contact tick), listed while that
// tick is within the timeout. Robots wander on a small map, so networks split and meet every few
// ticks; they change their claims and cells within a tick as well. (The premise of a belief kept as
// contact ticks over one history of states, which the README's benchmarks section discusses.)
TEST(Knowledge, SharedBeliefsHoldEachRobotsStateAtItsLastContact) {
  HexMap m(12, 12);
  const int robots = 24, timeout = 4, ticks = 150;
  CommConfig comm;
  comm.hello_timeout = timeout;
  auto k = make_knowledge(comm, m.cell_count(), robots, 5);
  Topology topo(m);
  std::mt19937 rng(99);
  auto dice = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  std::vector<TableEntry> self(robots);
  std::vector<CellId> cells(robots);
  for (RobotId r = 0; r < robots; ++r) self[r] = TableEntry{dice(m.cell_count()), kNoCell, 0, 0, Activity::Idle, Period::Exploring, true};
  std::vector<std::vector<TableEntry>> end_of(static_cast<std::size_t>(ticks), self);  // [tick][robot]
  int checked = 0, stale = 0;
  for (Tick t = 0; t < ticks; ++t) {
    for (RobotId r = 0; r < robots; ++r) {
      cells[r] = self[r].cell;
      self[r].heard = t;
    }
    topo.rebuild(cells, 2);
    k->exchange(t, topo, self);
    for (int changes = 0; changes < robots; ++changes) {
      const RobotId r = dice(robots);
      TableEntry& e = self[r];
      if (dice(2) == 0) {
        std::array<CellId, 6> near{};
        e.cell = near[static_cast<std::size_t>(dice(m.neighbours(e.cell, near)))];
      } else {
        e.target = dice(3) == 0 ? kNoCell : dice(m.cell_count());
      }
      ++e.seq;
      k->record_self(r, e);
    }
    end_of[static_cast<std::size_t>(t)] = self;
    for (RobotId v = 0; v < robots; ++v) {
      for (RobotId x = 0; x < robots; ++x) {
        const TableEntry held = k->view(v).entry(x);
        if (held.heard < 0) {  // never in a network with v's
          ASSERT_FALSE(held.listed);
          continue;
        }
        TableEntry expected = end_of[static_cast<std::size_t>(held.heard)][x];
        expected.listed = held.heard >= t - timeout + 1;
        ASSERT_EQ(held, expected) << "robot " << v << "'s entry of " << x << " at tick " << t;
        ++checked;
        stale += held.heard < t;
      }
    }
  }
  EXPECT_GT(stale, checked / 10);  // the networks did split: many entries are from earlier ticks
}

TEST(Knowledge, StaleBeliefsCauseOverlapOnlyUnderNetworkSharing) {
  const Scenario s = testing::shipped("paper_fig4.yaml", {{"gebea.consult", "off"}});
  Scenario global = s;
  global.comm.share = Share::Global;
  EXPECT_EQ(testing::run(global, "gebea").overlap_cells, 0);
  EXPECT_GT(testing::run(s, "gebea").overlap_cells, 0);
}

}  // namespace
}  // namespace hexswarm
