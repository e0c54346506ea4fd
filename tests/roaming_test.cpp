// The sub-task period roaming allocation (paper 4.4): its rule table transition by transition, hiring
// through messages, hand-over, pre-emption, replacement, leader failure, the courier's latency and loss,
// and whole runs.
#include <gtest/gtest.h>

#include <set>

#include "helpers.hpp"
#include "hexswarm/behaviors/roaming_allocation.hpp"
#include "hexswarm/io/report.hpp"
#include "hexswarm/radio/courier.hpp"

namespace hexswarm {
namespace {

// Robots the test places by hand on a map, heard by each other through range-1 links with no latency:
// each tick() is a radio round (carrying every robot's cell and period) and then the allocator's turn.
class Rig {
 public:
  Rig(int width, int height, std::vector<CellId> at, std::vector<std::string> kinds, CommConfig comm = {})
      : map(width, height),
        cells(std::move(at)),
        types(std::move(kinds)),
        alive(this->cells.size(), 1),
        as(this->cells.size()),
        comm_(comm),
        topology_(map),
        knowledge_(make_knowledge(comm, map.cell_count(), static_cast<int>(this->cells.size()), 1)),
        courier_(comm, 1) {}

  void add_task(CellId cell, std::vector<std::pair<std::string, int>> needs) {
    tasks.push_back(make_task(map, cell, std::move(needs), 1));
  }
  void found(int task, RobotId finder) {
    tasks[task].found_at = now;
    tasks[task].finder = finder;
  }

  void tick() {
    std::vector<CellId> live(cells.size());
    std::vector<TableEntry> selves;
    for (std::size_t r = 0; r < cells.size(); ++r) {
      live[r] = alive[r] ? cells[r] : kNoCell;
      selves.push_back({cells[r], as[r].slot, now, 0, Activity::Idle, as[r].period, true});
      if (alive[r] && !(selves_.size() > r && selves_[r] == selves.back())) {
        selves.back().seq = ++seq_;
        knowledge_->record_self(static_cast<RobotId>(r), selves.back());
      }
    }
    selves_ = selves;
    topology_.rebuild(live, 1);
    knowledge_->exchange(now, topology_, selves);
    roaming.plan({now, 1, map, tasks, live, alive, types, topology_, *knowledge_, courier_, comm_.hop_latency, 1}, as);
    for (std::size_t r = 0; r < cells.size(); ++r) history[r].push_back(as[r].period);
    ++now;
  }
  // r hears of task i (tasks seen), as it stands now.
  void see(RobotId r, int i) {
    knowledge_->record_task(r, {tasks[i].cell, tasks[i].found_at, tasks[i].solved_at >= 0});
  }
  void explore_everything(RobotId r) {
    for (CellId c = 0; c < map.cell_count(); ++c) knowledge_->record_explored(r, c);
  }
  void fail(RobotId r) {
    alive[r] = 0;
    knowledge_->on_failed(r);
  }
  // Task 0 found by robot 0 after a first radio round, then three ticks: it arrives, plans and hires.
  void found_and_hired() {
    tick();
    found(0, 0);
    for (int i = 0; i < 3; ++i) tick();
  }
  void walk_to_slots() {
    for (std::size_t r = 0; r < cells.size(); ++r)
      if (as[r].hired()) cells[r] = as[r].slot;
  }
  std::uint64_t count(const std::string& name) const {
    const auto c = roaming.counters();
    return c.count(name) ? c.at(name) : 0;
  }
  const MessageCounts& messages() const { return courier_.counts(); }

  HexMap map;
  std::vector<CellId> cells;
  std::vector<std::string> types;
  std::vector<char> alive;
  std::vector<Task> tasks;
  std::vector<Assignment> as;
  RoamingAllocation roaming;
  std::map<std::size_t, std::vector<Period>> history;
  Tick now = 0;

 private:
  CommConfig comm_;
  Topology topology_;
  std::unique_ptr<Knowledge> knowledge_;
  Courier courier_;
  std::vector<TableEntry> selves_;
  std::uint32_t seq_ = 0;
};

// A 6 x 3 map: robots at (0,1), (1,1), (2,1), (3,1) in a chain; the task at (0,1).
std::vector<CellId> chain(const HexMap& m) { return {m.id({0, 1}), m.id({1, 1}), m.id({2, 1}), m.id({3, 1})}; }

TEST(Roaming, AFinderThatCanHelpArrivesPlansHiresAndSolvesWithItsGroup) {
  const HexMap m(6, 3);
  Rig rig(6, 3, chain(m), {"digger", "digger", "scout", "digger"});
  rig.add_task(m.id({0, 1}), {{"digger", 2}});
  rig.tick();
  rig.found(0, 0);
  rig.tick();  // exploring -> arriving: it stands on the task's cell already
  EXPECT_EQ(rig.as[0].period, Period::Arriving);
  EXPECT_EQ(rig.as[0].leader, 0);
  rig.tick();  // arriving -> planning
  EXPECT_EQ(rig.as[0].period, Period::Planning);
  EXPECT_FALSE(rig.as[1].hired());
  rig.tick();  // the Hire reaches robot 1 within the tick (no latency), and its Accept comes back
  EXPECT_EQ(rig.as[0].period, Period::Planning);
  // The nearest free digger, not robot 3; approaching its slot, or solving at once if it stands on it.
  EXPECT_EQ(rig.as[1].period, rig.cells[1] == rig.as[1].slot ? Period::Solving : Period::Approaching);
  EXPECT_EQ(rig.as[1].task, 0);
  EXPECT_EQ(rig.as[1].leader, 0);
  EXPECT_TRUE(rig.tasks[0].on_site(rig.as[1].slot));
  EXPECT_NE(rig.as[1].slot, rig.as[0].slot);
  EXPECT_FALSE(rig.as[2].hired());  // a scout is no use to this task
  EXPECT_FALSE(rig.as[3].hired());
  rig.tick();  // every post filled: the leader leads its group
  EXPECT_EQ(rig.as[0].period, Period::Solving);
  rig.walk_to_slots();
  rig.tick();
  EXPECT_EQ(rig.as[1].period, Period::Solving);
  rig.tasks[0].solved_at = rig.now;  // the group on site senses the task done
  rig.tick();
  EXPECT_FALSE(rig.as[0].hired());
  EXPECT_FALSE(rig.as[1].hired());
  EXPECT_EQ(rig.as[0].period, Period::Exploring);
  EXPECT_EQ(rig.count("hires"), 1U);
  EXPECT_EQ(rig.messages().sent, 2U);  // one Hire, one Accept
  EXPECT_EQ(rig.messages().hops, 2U);
}

TEST(Roaming, AFinderThatCannotHelpHandsTheTaskToTheNearestCapableRobot) {
  const HexMap m(6, 3);
  Rig rig(6, 3, chain(m), {"scout", "medic", "digger", "digger"});
  rig.add_task(m.id({0, 1}), {{"digger", 1}});
  rig.tick();
  rig.found(0, 0);
  rig.tick();
  EXPECT_EQ(rig.as[0].period, Period::Exploring);  // utility not positive: it stays
  EXPECT_EQ(rig.count("handovers"), 1U);
  EXPECT_EQ(rig.as[2].period, Period::Arriving);  // the Lead went to robot 2, nearer than robot 3
  EXPECT_EQ(rig.as[2].leader, 2);
  EXPECT_EQ(rig.as[2].slot, m.id({0, 1}));
  EXPECT_FALSE(rig.as[1].hired());
}

TEST(Roaming, AnOlderTaskPreemptsAnAssigneeAndTheYoungerTasksLeaderHiresAgain) {
  // Diggers 0 and 1, a medic 2, a digger 3 farther off: task 1 (found first) needs a digger and a medic.
  const HexMap m(8, 3);
  Rig rig(8, 3, {m.id({0, 1}), m.id({1, 1}), m.id({1, 2}), m.id({2, 1})}, {"digger", "digger", "medic", "scout"});
  rig.add_task(m.id({0, 1}), {{"digger", 2}});
  rig.add_task(m.id({1, 2}), {{"medic", 1}, {"digger", 1}});
  rig.tick();
  rig.found(0, 0);
  rig.tasks[1].found_at = 0;  // found a tick earlier than task 0, by the medic
  rig.tasks[1].finder = 2;
  rig.tick();
  rig.tick();
  rig.tick();
  rig.walk_to_slots();
  rig.tick();
  // The medic leads task 1 and found no free digger: it asked digger 1, which works for the younger task 0.
  EXPECT_EQ(rig.as[2].task, 1);
  EXPECT_EQ(rig.as[1].task, 1);
  EXPECT_GE(rig.count("preempted"), 1U);
  EXPECT_EQ(rig.as[0].task, 0);  // robot 0 still leads task 0, one short again
  EXPECT_EQ(rig.as[0].period, Period::Planning);
  // Task 1 done: digger 1 is free, and robot 0 hires it back once its withdrawal has been held against
  // it long enough (one map crossing).
  rig.walk_to_slots();
  rig.tick();
  rig.tasks[1].solved_at = rig.now;
  for (int i = 0; i < 20 && rig.as[1].task != 0; ++i) rig.tick();
  EXPECT_EQ(rig.as[1].task, 0);
  EXPECT_EQ(rig.as[1].leader, 0);
}

TEST(Roaming, ALeaderReplacesAnAssigneeThatFailed) {
  const HexMap m(6, 3);
  CommConfig comm;
  comm.hello_timeout = 3;
  // Robots 1 and 3 both next to the leader: robot 1 (the lower id) is hired first.
  Rig rig(6, 3, {m.id({0, 1}), m.id({1, 1}), m.id({2, 1}), m.id({1, 2})}, {"digger", "digger", "scout", "digger"},
          comm);
  rig.add_task(m.id({0, 1}), {{"digger", 2}});
  rig.found_and_hired();
  ASSERT_EQ(rig.as[1].task, 0);
  ASSERT_FALSE(rig.as[3].hired());
  rig.walk_to_slots();
  rig.tick();
  rig.fail(1);  // nobody is told: the leader finds out by not hearing it
  for (int i = 0; i < 5; ++i) rig.tick();
  EXPECT_EQ(rig.as[3].task, 0);
  EXPECT_EQ(rig.as[3].leader, 0);
  EXPECT_GE(rig.count("vacated"), 1U);
}

TEST(Roaming, WhenTheLeaderFailsTheLowestIdOnSiteTakesTheLead) {
  const HexMap m(6, 3);
  CommConfig comm;
  comm.hello_timeout = 3;
  // Robot 3, a digger, stands next to the site, ready to replace the leader.
  Rig rig(6, 3, {m.id({1, 1}), m.id({2, 1}), m.id({3, 1}), m.id({2, 0})}, {"digger", "digger", "medic", "digger"},
          comm);
  rig.add_task(m.id({1, 1}), {{"digger", 2}, {"medic", 1}});
  rig.found_and_hired();
  ASSERT_EQ(rig.as[1].task, 0);
  ASSERT_EQ(rig.as[2].task, 0);
  rig.walk_to_slots();
  rig.tick();
  rig.tick();
  ASSERT_EQ(rig.as[1].period, Period::Solving);
  rig.fail(0);
  for (int i = 0; i < 6; ++i) rig.tick();
  EXPECT_EQ(rig.count("takeovers"), 1U);
  EXPECT_EQ(rig.as[1].leader, 1);  // the lowest id on site
  EXPECT_EQ(rig.as[2].leader, 1);  // kept its place under the new leader
  EXPECT_EQ(rig.as[3].task, 0);    // hired for the failed leader's post
  EXPECT_EQ(rig.as[3].leader, 1);
}

// Once it believes every cell explored, a free robot goes to the oldest task it has seen that needs its
// type and that it has not heard solved; the others it leaves alone.
TEST(Roaming, AFreeRobotWithNothingToExploreGoesToTheOldestSeenTaskOfItsType) {
  // A digger at (0, 1) and a medic at (0, 0); two digger tasks, the older one at (5, 0), and nobody there.
  Rig rig(6, 3, {6, 0}, {"digger", "medic"});
  rig.add_task(rig.map.id({3, 2}), {{"digger", 1}});
  rig.add_task(rig.map.id({5, 0}), {{"digger", 1}});
  rig.tick();
  rig.tasks[1].found_at = 0;  // by robots long gone (no finder here to act on them): heard of only
  rig.tasks[0].found_at = 1;
  for (RobotId r : {0, 1}) {
    rig.explore_everything(r);
    rig.see(r, 0);
    rig.see(r, 1);
  }
  rig.tick();
  EXPECT_EQ(rig.as[0].slot, rig.tasks[1].cell);
  EXPECT_FALSE(rig.as[0].hired());
  EXPECT_NE(rig.as[1].slot, rig.tasks[0].cell);  // no task needs a medic
  EXPECT_NE(rig.as[1].slot, rig.tasks[1].cell);
  // Heard solved, the older task is no longer worth a visit: the digger heads for the other one.
  rig.tasks[1].solved_at = rig.now;
  rig.see(0, 1);
  rig.tick();
  EXPECT_EQ(rig.as[0].slot, rig.tasks[0].cell);
}

TEST(Roaming, EveryPeriodChangeIsOneTheRuleTableAllows) {
  const Scenario s = testing::shipped("earthquake.yaml");
  ASSERT_EQ(s.task_allocation, "roaming");
  // A wrapper that watches the periods the allocator gives, tick by tick.
  struct Watch final : TaskAllocator {
    RoamingAllocation inner;
    std::vector<Period> last;
    std::set<std::pair<Period, Period>> seen;
    std::string name() const override { return inner.name(); }
    void plan(const TaskView& v, std::vector<Assignment>& as) override {
      inner.plan(v, as);
      last.resize(as.size(), Period::Exploring);
      for (std::size_t r = 0; r < as.size(); ++r) {
        if (v.alive[r] && as[r].period != last[r]) seen.insert({last[r], as[r].period});
        last[r] = as[r].period;
      }
    }
  } watch;
  RunOptions options;
  options.allocator = &watch;
  const RunResult r = testing::run(s, "gebea", options);
  ASSERT_TRUE(r.completed) << r.status;
  using P = Period;
  // The header's rules, one change each; the watch sees one period per tick, and a tick may apply two
  // rules, so the composites it can see are listed too, each with the rules that make it.
  const std::set<std::pair<P, P>> allowed = {
      // found a task it can lead, or accepted a Lead / a Hire
      {P::Exploring, P::Arriving},
      {P::Exploring, P::Approaching},
      {P::Exploring, P::Solving},  // a Hire accepted while already standing on the slot (join)
      {P::Arriving, P::Planning},
      {P::Planning, P::Solving},
      {P::Solving, P::Planning},
      {P::Approaching, P::Solving},
      // committed -> exploring: Cancel, solved, called off, withdrawn, dissolved
      {P::Arriving, P::Exploring},
      {P::Planning, P::Exploring},
      {P::Approaching, P::Exploring},
      {P::Solving, P::Exploring},
      // committed -> approaching: wound-wait, a Hire for an older task
      {P::Arriving, P::Approaching},
      {P::Planning, P::Approaching},
      {P::Solving, P::Approaching},
      // committed -> exploring -> arriving in one tick: released (or its group dissolved), then free again
      // it leads a task it was holding for hand-over (tend_handovers)
      {P::Approaching, P::Arriving},
      {P::Solving, P::Arriving},
      {P::Planning, P::Arriving}};
  for (const auto& t : watch.seen)
    EXPECT_TRUE(allowed.count(t)) << period_name(t.first) << " -> " << period_name(t.second);
  // The paper's own path through the periods is taken: found, arrived, planned, solved; hired, approached.
  for (const auto& t : std::vector<std::pair<P, P>>{{P::Exploring, P::Arriving},
                                                    {P::Arriving, P::Planning},
                                                    {P::Planning, P::Solving},
                                                    {P::Exploring, P::Approaching},
                                                    {P::Approaching, P::Solving},
                                                    {P::Solving, P::Exploring}})
    EXPECT_TRUE(watch.seen.count(t)) << period_name(t.first) << " -> " << period_name(t.second);
}

TEST(Courier, AMessageTakesHopLatencyTicksPerHop) {
  const HexMap m(6, 1);
  Topology topo(m);
  topo.rebuild({0, 1, 2, 3, 4}, 1);
  CommConfig comm;
  comm.hop_latency = 2;
  Courier courier(comm, 1);
  courier.send(0, {Message::Kind::Hire, 0, 4, 0});
  for (Tick t = 0; t < 8; ++t) EXPECT_TRUE(courier.deliver(t, topo).empty()) << t;
  const auto got = courier.deliver(8, topo);  // four hops of two ticks
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0].to, 4);
  EXPECT_EQ(courier.counts().hops, 4U);
}

TEST(Courier, MessagesAreLostPerHopAndDroppedWithoutARoute) {
  const HexMap m(6, 1);
  Topology topo(m);
  topo.rebuild({0, 1, 2, 3, 4}, 1);
  CommConfig lossy;
  lossy.loss = 0.5;
  Courier courier(lossy, 7);
  for (int i = 0; i < 400; ++i) courier.send(0, {Message::Kind::Hire, 0, 4, 0});
  const auto got = courier.deliver(0, topo);
  // Each of four hops survives half the time: about 1/16 arrive.
  EXPECT_NEAR(static_cast<double>(got.size()) / 400, 1.0 / 16, 0.04);
  EXPECT_EQ(courier.counts().lost + got.size(), 400U);
  // Robot 4 out of range: nothing stores the message for later.
  topo.rebuild({0, 1, 2, kNoCell, 5}, 1);
  Courier lossless(CommConfig{}, 7);
  lossless.send(0, {Message::Kind::Hire, 0, 4, 0});
  EXPECT_TRUE(lossless.deliver(0, topo).empty());
  EXPECT_EQ(lossless.counts().unreachable, 1U);
  EXPECT_TRUE(lossless.idle());
}

TEST(Roaming, EarthquakeSolvesEveryTaskWithLateAndLostMessages) {
  const Scenario s = testing::shipped("earthquake.yaml", {{"comm.hop_latency", "1"}, {"comm.loss", "0.2"}});
  const RunResult r = testing::run(s, "gebea");
  ASSERT_TRUE(r.completed) << r.status;
  EXPECT_EQ(testing::summary(r)["tasks_solved"], 12);
  EXPECT_GT(r.tasks->messages.lost, 0U);
  EXPECT_GT(r.tasks->counters.at("sent_again"), 0U);
  EXPECT_EQ(testing::results_json(r), testing::results_json(testing::run(s, "gebea")));
}

TEST(Courier, ARelayIsTheLowestIdNeighbourOneHopCloser) {
  // A diamond: robots 1 and 2 both neighbour 0 and 3, which are two apart. The message from 0 to 3 goes
  // through 1, the lower id: with 1 gone once the first hop is made, it is lost; with 2 gone, it arrives.
  const HexMap m(3, 3);
  CellId a = kNoCell, d = kNoCell, b = kNoCell, c = kNoCell;
  for (CellId x = 0; x < m.cell_count() && b == kNoCell; ++x)
    for (CellId y = 0; y < m.cell_count() && b == kNoCell; ++y) {
      if (m.distance(x, y) != 2) continue;
      std::vector<CellId> both;
      for (CellId z = 0; z < m.cell_count(); ++z)
        if (m.distance(x, z) == 1 && m.distance(y, z) == 1) both.push_back(z);
      if (both.size() >= 2) std::tie(a, d, b, c) = std::tuple{x, y, both[0], both[1]};
    }
  ASSERT_NE(b, kNoCell);
  for (const RobotId gone : {1, 2}) {
    Topology topo(m);
    topo.rebuild({a, b, c, d}, 1);
    CommConfig comm;
    comm.hop_latency = 1;
    Courier courier(comm, 1);
    courier.send(0, {Message::Kind::Hire, 0, 3, 0});
    EXPECT_TRUE(courier.deliver(0, topo).empty());
    EXPECT_TRUE(courier.deliver(1, topo).empty());  // the first hop, to the relay
    std::vector<CellId> cells = {a, b, c, d};
    cells[static_cast<std::size_t>(gone)] = kNoCell;
    topo.rebuild(cells, 1);
    std::vector<Message> got;
    for (Tick t = 2; t < 6; ++t)
      for (const Message& msg : courier.deliver(t, topo)) got.push_back(msg);
    EXPECT_EQ(got.size(), gone == 1 ? 0U : 1U) << "robot " << gone << " gone";
  }
}

}  // namespace
}  // namespace hexswarm
