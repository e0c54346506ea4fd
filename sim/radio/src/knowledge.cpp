#include "hexswarm/radio/knowledge.hpp"

#include <boost/container/small_vector.hpp>

#include <algorithm>
#include <deque>
#include <set>
#include <stdexcept>
#include <string>

#include "hexswarm/core/rng.hpp"

namespace hexswarm {
namespace {

// A robot not heard for `timeout` ticks (t - heard >= timeout) is de-listed at tick t.
Tick delist_cutoff(Tick t, int timeout) { return t - timeout + 1; }

class SharedKnowledge final : public Knowledge {
 public:
  SharedKnowledge(const CommConfig& comm, int cells, int robots)
      : comm_(comm),
        cells_(cells),
        robots_(robots),
        whereabouts_(comm.share == Share::Global ? nullptr : std::make_shared<Whereabouts>(cells, robots)),
        blank_(cells, robots, whereabouts_),
        store_of_(static_cast<std::size_t>(robots), kNone) {
    // Before its first radio round a robot knows nothing (kNone: no store yet, so that a large team does
    // not start with a map per robot); under global sharing there is one store for all from the start.
    if (comm.share == Share::Global) {
      allocate(nullptr);
      users_[0] = robots;
      std::fill(store_of_.begin(), store_of_.end(), 0);
    }
  }

  const Belief& view(RobotId r) const override { return store_of_[r] == kNone ? blank_ : *stores_[store_of_[r]]; }

  void record_explored(RobotId r, CellId c) override {
    own_store(r).mark_explored(c);
    messages_ += static_cast<std::uint64_t>(broadcast_reach(r));
  }

  void record_self(RobotId r, const TableEntry& e) override {
    own_store(r).learn(r, e);
    messages_ += static_cast<std::uint64_t>(broadcast_reach(r));
  }

  void record_task(RobotId r, const TaskSeen& t) override {
    if (own_store(r).note_task(t)) messages_ += static_cast<std::uint64_t>(broadcast_reach(r));
  }

  void exchange(Tick t, const Topology& topology, const std::vector<TableEntry>& selves) override {
    topology_ = &topology;
    if (comm_.share == Share::Global) {
      Belief& all = *stores_[0];
      for (RobotId r = 0; r < robots_; ++r)
        if (topology.component(r) >= 0) all.learn(r, selves[r]);
      messages_ += static_cast<std::uint64_t>(topology.live_count());
    } else {
      for (int k = 0; k < topology.component_count(); ++k) unite(k, topology.members(k), selves);
    }
    const Tick cutoff = delist_cutoff(t, comm_.hello_timeout);
    for (std::size_t s = 0; s < stores_.size(); ++s) {
      // Its users were all heard just now; only a store listing more robots than use it can hold stale ones.
      if (users_[s] == 0 || stores_[s]->listed_count() <= users_[s]) continue;
      delisted_.clear();
      const auto n = static_cast<std::uint64_t>(stores_[s]->delist_unheard_since(cutoff, kNoRobot, &delisted_));
      const auto holders = static_cast<std::uint64_t>(users_[s]);  // each robot holding the belief de-lists
      delistings_ += n * holders;
      for (RobotId x : delisted_) {
        const bool reachable =
            comm_.share == Share::Global ? topology.component(x) >= 0 : topology.component(x) == network_of_[s];
        if (reachable && topology.component(x) >= 0) false_delistings_ += holders;
      }
    }
    if (whereabouts_) whereabouts_->forget_before(cutoff);  // every store in use lists only robots heard since
  }

  void on_failed(RobotId r) override {
    if (comm_.share == Share::Global) {
      --users_[0];  // the one store stays, but its count of live holders is what the sweep compares
      return;
    }
    if (store_of_[r] == kNone) return;
    const int s = store_of_[r];
    store_of_[r] = kNone;
    if (--users_[s] == 0) release(s);
  }

  int belief_objects() const override {
    int n = 0;
    for (int u : users_) n += u > 0;
    return n;
  }

 private:
  // Robots a broadcast of r's reaches: its network under network sharing, everyone under global.
  int broadcast_reach(RobotId r) const {
    if (comm_.share == Share::Global || topology_ == nullptr) return 1;
    const int k = topology_->component(r);
    return k < 0 ? 1 : static_cast<int>(topology_->members(k).size());
  }

  static constexpr int kNone = -1;

  Belief& own_store(RobotId r) {
    if (store_of_[r] == kNone) {
      store_of_[r] = allocate(nullptr);
      users_[store_of_[r]] = 1;
    }
    return *stores_[store_of_[r]];
  }

  // A store slot holding a copy of `from`, or an empty belief.
  int allocate(const Belief* from) {
    census_.beliefs_copied += from != nullptr;
    auto belief = from ? std::make_unique<Belief>(*from) : std::make_unique<Belief>(cells_, robots_, whereabouts_);
    if (!free_.empty()) {
      const int s = free_.back();
      free_.pop_back();
      stores_[s] = std::move(belief);
      return s;
    }
    stores_.push_back(std::move(belief));
    users_.push_back(0);
    network_of_.push_back(-1);
    return static_cast<int>(stores_.size()) - 1;
  }

  void release(int s) {
    stores_[s].reset();
    free_.push_back(s);
  }

  // One network: afterwards all its members share one store holding the union of what they knew, and
  // every member's hello of this tick is in it.
  void unite(int network, const std::vector<RobotId>& members, const std::vector<TableEntry>& selves) {
    held_.clear();  // (store, members of this network using it), in order of first use
    for (RobotId r : members) {
      const int s = store_of_[r];
      auto it = std::find_if(held_.begin(), held_.end(), [s](const auto& h) { return h.first == s; });
      if (it == held_.end())
        held_.emplace_back(s, 1);
      else
        ++it->second;
    }
    // Robots that never heard anything yet (kNone) bring nothing to the union.
    held_.erase(std::remove_if(held_.begin(), held_.end(), [](const auto& h) { return h.first == kNone; }),
                held_.end());
    int base = kNone;
    if (held_.empty()) {
      base = allocate(nullptr);
    } else {
      // Robots outside this network still use the store most of its members hold: the network split.
      const auto most = std::max_element(held_.begin(), held_.end(),
                                         [](const auto& a, const auto& b) { return a.second < b.second; });
      if (users_[most->first] != most->second) ++splits_;
      // The union is built in the store with the newest entries (see Belief::heard_total), so that it takes
      // few from the others: a robot rejoining a large network brings little news, and of two parts that
      // split off at different times the later one holds the newer entries of all it left behind. When
      // robots outside this network use that store too, they must not see what this network learns next:
      // the union is built in a copy.
      const auto newest = std::max_element(held_.begin(), held_.end(), [&](const auto& a, const auto& b) {
        return stores_[a.first]->heard_total() < stores_[b.first]->heard_total();
      });
      const auto [s, n] = *newest;
      held_.erase(newest);
      if (users_[s] == n) {
        base = s;
      } else {
        base = allocate(stores_[s].get());
        users_[s] -= n;
      }
    }
    for (const auto& [s, n] : held_) {
      stores_[base]->merge(*stores_[s]);
      ++census_.merges;
      users_[s] -= n;
      if (users_[s] == 0) release(s);
    }
    users_[base] = static_cast<int>(members.size());
    network_of_[base] = network;
    Belief& b = *stores_[base];
    for (RobotId r : members) {
      store_of_[r] = base;
      b.learn(r, selves[r]);
    }
    // Every member's hello is relayed once by every member: n broadcasts of n hellos.
    messages_ += static_cast<std::uint64_t>(members.size()) * members.size();
  }

  CommConfig comm_;
  int cells_;
  int robots_;
  std::shared_ptr<Whereabouts> whereabouts_;  // shared by every store; none for the one store of global sharing
  Belief blank_;
  std::vector<std::unique_ptr<Belief>> stores_;
  std::vector<int> users_;
  std::vector<int> network_of_;  // per store: the network (component index) whose members hold it this tick
  std::vector<int> free_;
  std::vector<int> store_of_;
  std::vector<std::pair<int, int>> held_;
  const Topology* topology_ = nullptr;
};

class GossipKnowledge final : public Knowledge {
 public:
  GossipKnowledge(const CommConfig& comm, int cells, int robots, std::uint64_t seed, bool relay_per_tick)
      : comm_(comm),
        loss_rng_(seed, "radio_loss"),
        relay_per_tick_(relay_per_tick && comm.hop_latency > 0),
        outbox_(relay_per_tick_ ? static_cast<std::size_t>(robots) : 0),
        in_flight_(static_cast<std::size_t>(comm.hop_latency) + 1),
        whereabouts_(std::make_shared<Whereabouts>(cells, robots)) {
    beliefs_.reserve(static_cast<std::size_t>(robots));
    for (int i = 0; i < robots; ++i) beliefs_.emplace_back(cells, robots, whereabouts_);
  }

  const Belief& view(RobotId r) const override { return beliefs_[r]; }

  void record_explored(RobotId r, CellId c) override {
    if (beliefs_[r].mark_explored(c)) broadcast(r, Packet{{}, {c}, nullptr, {}});
  }

  void record_task(RobotId r, const TaskSeen& t) override {
    if (beliefs_[r].note_task(t)) broadcast(r, Packet{{}, {}, nullptr, {t}});
  }

  void record_self(RobotId r, const TableEntry& e) override {
    if (beliefs_[r].learn(r, e)) broadcast(r, Packet{{{r, e}}, {}, nullptr, {}});
  }

  void exchange(Tick t, const Topology& topology, const std::vector<TableEntry>& selves) override {
    now_ = t;
    topology_ = &topology;
    // Packets whose hops end now arrive before anything new is sent, the earliest hop first.
    for (;;) {
      Arrivals* due = nullptr;
      for (Arrivals& a : in_flight_)
        if (a.tick >= 0 && a.tick <= t && (due == nullptr || a.tick < due->tick)) due = &a;
      if (due == nullptr) break;
      // Taken out of its slot first: what they make robots relay is due in a later hop's slot.
      arriving_.swap(due->packets);
      due->tick = -1;
      for (auto& [to, packet] : arriving_) receive(to, *packet);
      arriving_.clear();
    }
    if (relay_per_tick_) send_outboxes();
    // Robots that just came into range exchange their whole beliefs, and so does every robot with its
    // neighbours once per hello_timeout ticks (staggered by id): that repairs what lost hops dropped,
    // which would otherwise stay unknown for good (a cell explored, unheard of, explored again).
    const int n = topology.robot_count();
    for (RobotId r = 0; r < n; ++r) {
      const bool resync = (t + r) % comm_.hello_timeout == 0;
      for (const RobotId* o = topology.neighbours_begin(r); o != topology.neighbours_end(r); ++o) {
        if (linked_before(r, *o) && !resync) continue;
        send(*o, Packet{{}, {}, copy_of(beliefs_[r]), {}});
      }
    }
    previous_links_.clear();
    for (RobotId r = 0; r < n; ++r)
      for (const RobotId* o = topology.neighbours_begin(r); o != topology.neighbours_end(r); ++o)
        previous_links_.insert(key(r, *o));
    for (RobotId r = 0; r < n; ++r)
      if (topology.component(r) >= 0) record_self(r, selves[r]);
    const Tick cutoff = delist_cutoff(t, comm_.hello_timeout);
    for (RobotId r = 0; r < n; ++r) {
      if (topology.component(r) < 0) continue;  // a failed robot holds no belief any longer
      delisted_.clear();
      delistings_ += static_cast<std::uint64_t>(beliefs_[r].delist_unheard_since(cutoff, r, &delisted_));
      for (RobotId x : delisted_) false_delistings_ += topology.component(x) == topology.component(r);
    }
    // Every live robot's belief lists only robots heard since (a failed robot's is read no more), and an
    // older entry that arrives later is noted again when taken.
    whereabouts_->forget_before(cutoff);
    count_in_flight();
  }

  void on_failed(RobotId) override {}

  int belief_objects() const override { return static_cast<int>(beliefs_.size()); }

 private:
  // Held in place up to a few items: most packets carry one entry, one cell or one task (a hello, an
  // exploration, a sighting, each relayed on), and a heap block a field would double the allocations
  // of the flood of them under latency.
  struct Packet {
    boost::container::small_vector<std::pair<RobotId, TableEntry>, 1> entries;
    boost::container::small_vector<CellId, 2> explored;
    std::shared_ptr<const Belief> whole;  // a full belief, exchanged when two robots come into range
    boost::container::small_vector<TaskSeen, 1> tasks;
  };

  static std::uint64_t key(RobotId a, RobotId b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
  }
  bool linked_before(RobotId a, RobotId b) const { return previous_links_.count(key(a, b)) > 0; }

  // A packet is written once and read by every robot that hears it: a broadcast reaches several.
  using Sent = std::shared_ptr<const Packet>;

  // One broadcast of `from`'s: every robot in range hears it unless the hop is lost.
  void broadcast(RobotId from, Packet packet) {
    if (topology_ == nullptr) return;
    ++messages_;
    const Sent sent = std::make_shared<const Packet>(std::move(packet));
    for (const RobotId* o = topology_->neighbours_begin(from); o != topology_->neighbours_end(from); ++o)
      deliver(*o, sent);
  }

  // A point-to-point message (the whole-belief exchange), one broadcast.
  void send(RobotId to, Packet packet) {
    ++messages_;
    deliver(to, std::make_shared<const Packet>(std::move(packet)));
  }

  // Packets waiting for a later tick, counted once a round has sent all of its own.
  void count_in_flight() {
    std::uint64_t waiting = 0;
    for (const Arrivals& a : in_flight_) waiting += a.packets.size();
    census_.peak_in_flight = std::max(census_.peak_in_flight, waiting);
  }

  std::shared_ptr<const Belief> copy_of(const Belief& b) {
    ++census_.beliefs_copied;
    return std::make_shared<const Belief>(b);
  }

  void deliver(RobotId to, const Sent& packet) {
    if (loss_rng_.chance(comm_.loss)) return;
    if (comm_.hop_latency > 0) {
      const Tick due = now_ + comm_.hop_latency;
      Arrivals& a = in_flight_[static_cast<std::size_t>(due % (comm_.hop_latency + 1))];
      a.tick = due;  // the slot's last packets arrived L + 1 ticks ago, or are being received
      a.packets.emplace_back(to, packet);
      return;
    }
    // Zero latency: the relay happens within the tick, breadth first, so that information crosses the
    // whole network before anyone acts on it.
    pending_.emplace_back(to, packet);
    if (draining_) return;
    draining_ = true;
    while (!pending_.empty()) {
      auto [r, p] = std::move(pending_.front());
      pending_.pop_front();
      receive(r, *p);
    }
    draining_ = false;
  }

  // What was new to the robot it relays onwards; what it knew already goes no further.
  void receive(RobotId to, const Packet& packet) {
    Belief& b = beliefs_[to];
    ++census_.deliveries;
    census_.entries_received += packet.entries.size();
    census_.cells_received += packet.explored.size();
    Packet relay;
    for (const auto& [r, e] : packet.entries)
      if (r != to && b.learn(r, e)) relay.entries.emplace_back(r, e);
    for (CellId c : packet.explored)
      if (b.mark_explored(c)) relay.explored.push_back(c);
    for (const TaskSeen& t : packet.tasks)
      if (b.note_task(t)) relay.tasks.push_back(t);
    bool merged_news = false;
    if (packet.whole) {
      ++census_.merges;
      merged_news = b.merge(*packet.whole, to);
    }
    if (relay_per_tick_) {
      Outbox& out = outbox_[to];
      out.packet.entries.insert(out.packet.entries.end(), relay.entries.begin(), relay.entries.end());
      out.packet.explored.insert(out.packet.explored.end(), relay.explored.begin(), relay.explored.end());
      out.packet.tasks.insert(out.packet.tasks.end(), relay.tasks.begin(), relay.tasks.end());
      out.whole = out.whole || merged_news;
      return;
    }
    if (merged_news) relay.whole = copy_of(b);
    if (!relay.entries.empty() || !relay.explored.empty() || !relay.tasks.empty() || relay.whole)
      broadcast(to, std::move(relay));
  }

  // What each robot heard new this tick, in one broadcast a robot, in id order; a whole belief, as it
  // stands after every packet of the tick, when a whole one brought news.
  void send_outboxes() {
    for (std::size_t r = 0; r < outbox_.size(); ++r) {
      Outbox& out = outbox_[r];
      if (out.whole) out.packet.whole = copy_of(beliefs_[r]);
      const Packet& p = out.packet;
      if (!p.entries.empty() || !p.explored.empty() || !p.tasks.empty() || p.whole)
        broadcast(static_cast<RobotId>(r), std::move(out.packet));
      out = Outbox{};
    }
  }

  CommConfig comm_;
  RandomStream loss_rng_;
  std::vector<Belief> beliefs_;
  const Topology* topology_ = nullptr;
  Tick now_ = 0;
  // With relay_per_tick_, per robot what it heard new in this tick's receipts, relayed at their end.
  struct Outbox {
    Packet packet;
    bool whole = false;
  };
  bool relay_per_tick_;
  std::vector<Outbox> outbox_;
  // Packets on their way: a slot per tick a hop may end in (hop_latency + 1 of them), each reused with
  // its capacity every hop_latency + 1 ticks, where a map from tick to a fresh vector grew a vector of up
  // to millions of packets anew every tick.
  struct Arrivals {
    Tick tick = -1;  // when they arrive; -1: empty
    std::vector<std::pair<RobotId, Sent>> packets;
  };
  std::vector<Arrivals> in_flight_;
  std::vector<std::pair<RobotId, Sent>> arriving_;
  std::deque<std::pair<RobotId, Sent>> pending_;
  bool draining_ = false;
  std::set<std::uint64_t> previous_links_;
  // Where the team's beliefs place its robots (robots/presence_log.hpp), shared by every robot's and
  // every copy a packet carries: each belief counting robots and claims per cell itself would update its
  // counts at every entry it learns and copy them with every whole belief it sends.
  std::shared_ptr<Whereabouts> whereabouts_;
};

}  // namespace

std::unique_ptr<Knowledge> make_knowledge(const CommConfig& comm, int cells, int robots, std::uint64_t seed,
                                          KnowledgeModel model) {
  if (comm.share == Share::Global || (model == KnowledgeModel::Automatic && comm.hop_latency == 0 && comm.loss == 0.0))
    return std::make_unique<SharedKnowledge>(comm, cells, robots);
  return std::make_unique<GossipKnowledge>(comm, cells, robots, seed, model == KnowledgeModel::RelayedPerTick);
}

namespace {

class CheckedKnowledge final : public Knowledge {
 public:
  CheckedKnowledge(std::unique_ptr<Knowledge> model, std::unique_ptr<Knowledge> oracle)
      : model_(std::move(model)), oracle_(std::move(oracle)) {}

  const Belief& view(RobotId r) const override {
    const Belief& b = model_->view(r);
    const std::string why = first_difference(b, oracle_->view(r));
    if (!why.empty())
      throw std::logic_error("tick " + std::to_string(now_) + ": robot " + std::to_string(r) +
                             "'s belief differs from the oracle's: " + why);
    return b;
  }
  void record_explored(RobotId r, CellId c) override {
    model_->record_explored(r, c);
    oracle_->record_explored(r, c);
    sync();
  }
  void record_self(RobotId r, const TableEntry& e) override {
    model_->record_self(r, e);
    oracle_->record_self(r, e);
    sync();
  }
  void record_task(RobotId r, const TaskSeen& t) override {
    model_->record_task(r, t);
    oracle_->record_task(r, t);
    sync();
  }
  void exchange(Tick t, const Topology& topology, const std::vector<TableEntry>& selves) override {
    now_ = t;
    model_->exchange(t, topology, selves);
    oracle_->exchange(t, topology, selves);
    sync();
  }
  void on_failed(RobotId r) override {
    model_->on_failed(r);
    oracle_->on_failed(r);
    sync();
  }
  int belief_objects() const override { return model_->belief_objects(); }

 private:
  void sync() {
    messages_ = model_->messages();
    delistings_ = model_->delistings();
    splits_ = model_->splits();
    false_delistings_ = model_->false_delistings();
    census_ = model_->census();
  }

  std::unique_ptr<Knowledge> model_;
  std::unique_ptr<Knowledge> oracle_;
  Tick now_ = -1;
};

}  // namespace

std::unique_ptr<Knowledge> make_checked_knowledge(std::unique_ptr<Knowledge> model, std::unique_ptr<Knowledge> oracle) {
  return std::make_unique<CheckedKnowledge>(std::move(model), std::move(oracle));
}

}  // namespace hexswarm
