#pragma once
// How beliefs change through the radio. Two models with one meaning:
//
// - SharedKnowledge (comm.hop_latency 0 and comm.loss 0, or comm.share global): information crosses a
//   whole connected network within the tick, so every robot of a network holds the same belief and
//   they share one Belief object. Networks that meet merge their objects (union); a network that splits
//   copies its object, so the parts then drift apart as their robots learn different things. Memory is
//   one belief per network, not per robot, which is what lets thousands of robots run on a large map.
//   Under network sharing the objects share one presence log (robots/presence_log.hpp) for "who stands
//   on or claims this cell", instead of each keeping counts that every split would copy.
// - GossipKnowledge (hop_latency > 0 or loss > 0): every robot holds its own belief; every broadcast
//   (hello, claim, explored cell) is relayed hop by hop, hop_latency ticks per hop, each hop lost with
//   probability loss; two robots that come into range exchange their whole beliefs, and neighbours
//   resynchronise whole beliefs once per hello_timeout ticks, which repairs lost hops. The beliefs share
//   the team's presence log too. Memory grows as robots x cells and time as the packets delivered
//   (docs/benchmarks.md, "The radio with latency and loss"), so this model is for teams of hundreds.
//
// With zero latency and loss both give the same beliefs; a test holds them to that.
#include <cstdint>
#include <memory>

#include "hexswarm/radio/comm_config.hpp"
#include "hexswarm/radio/topology.hpp"
#include "hexswarm/robots/belief.hpp"

namespace hexswarm {

// Where a knowledge model's work goes: what its radio rounds handled, for the run's profile. Counts of
// work, not of the model's meaning (messages() is that): two models with one meaning differ here.
struct RadioCensus {
  std::uint64_t deliveries = 0;        // packets that reached a robot (a broadcast reaches every robot in range)
  std::uint64_t entries_received = 0;  // status-table entries those packets carried
  std::uint64_t cells_received = 0;    // explored cells they carried
  std::uint64_t beliefs_copied = 0;    // whole beliefs copied: a network that split, a belief sent whole
  std::uint64_t merges = 0;            // whole beliefs merged into another
  std::uint64_t peak_in_flight = 0;    // the most packets waiting for a later tick at once
};

class Knowledge {
 public:
  virtual ~Knowledge() = default;

  virtual const Belief& view(RobotId r) const = 0;
  // r sensed that it finished exploring c.
  virtual void record_explored(RobotId r, CellId c) = 0;
  // r's own status changed (a claim, a move); `e.heard` is the current tick.
  virtual void record_self(RobotId r, const TableEntry& e) = 0;
  // r sensed a task: it found it, or stands on its site (and sees whether it is solved). Broadcast only
  // when news to r.
  virtual void record_task(RobotId r, const TaskSeen& t) = 0;
  // The radio round at the start of tick t: hellos carrying `selves` (each live robot's own entry,
  // heard == t), relays, merges of networks that met, and de-listing of robots not heard for the timeout.
  virtual void exchange(Tick t, const Topology& topology, const std::vector<TableEntry>& selves) = 0;

  // Radio broadcasts so far, relays included (one broadcast reaches every robot in range).
  std::uint64_t messages() const { return messages_; }
  // De-listings: (robot that gave up, robot given up on) events, after comm.hello_timeout ticks unheard.
  std::uint64_t delistings() const { return delistings_; }
  // Distinct Belief objects currently held: a measure of the memory the model needs.
  virtual int belief_objects() const = 0;
  // De-listings of a robot that was alive and in the same network as the robot giving up on it (under
  // global sharing: alive at all): what lost or late hellos cost, not what failures or distance do.
  std::uint64_t false_delistings() const { return false_delistings_; }
  // Robot r failed: it transmits no more and holds no belief any longer. Nobody is told; the others find
  // out by not hearing it.
  virtual void on_failed(RobotId r) = 0;
  // Times a network split, so that part of it had to start a belief of its own (SharedKnowledge only).
  std::uint64_t splits() const { return splits_; }
  const RadioCensus& census() const { return census_; }

 protected:
  std::uint64_t messages_ = 0;
  std::uint64_t delistings_ = 0;
  std::uint64_t splits_ = 0;
  std::uint64_t false_delistings_ = 0;
  RadioCensus census_;
  std::vector<RobotId> delisted_;  // scratch for the de-listing sweeps
};

// Automatic picks SharedKnowledge whenever it holds the same beliefs as gossip would (zero latency and
// loss, or global sharing); Gossip forces per-robot beliefs, which tests use to check that claim.
// RelayedPerTick is gossip in which a robot relays, once per tick, everything new it heard that tick in
// one broadcast, rather than a packet for each packet that brought news (with hop_latency 0 it is
// Gossip): without loss a belief does not depend on the order its packets arrived in, so it should hold
// the same beliefs with fewer messages (docs/design/knowledge-as-causal-history.md); a differential test
// holds it to that.
enum class KnowledgeModel { Automatic, Gossip, RelayedPerTick };

std::unique_ptr<Knowledge> make_knowledge(const CommConfig& comm, int cells, int robots, std::uint64_t seed,
                                          KnowledgeModel model = KnowledgeModel::Automatic);

// `model` checked against `oracle` in lockstep: every call goes to both, and every belief read (view) is
// compared in meaning with the oracle's (first_difference); the first difference is a std::logic_error
// naming the tick, the robot and what differs. Counts (messages, the census) are the model's. For
// differential tests of one model against another of the same meaning.
std::unique_ptr<Knowledge> make_checked_knowledge(std::unique_ptr<Knowledge> model, std::unique_ptr<Knowledge> oracle);

}  // namespace hexswarm
