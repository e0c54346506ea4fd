#pragma once
// Messages from one robot to another over the ad hoc network (the hiring of paper 4.4). A message
// travels hop by hop along a shortest route through the robots in range at the time, chosen afresh at
// every hop because robots move: comm.hop_latency ticks per hop (0: the whole route within the tick), each
// hop lost with probability comm.loss. Nothing stores a message for later: one whose destination is not
// in its holder's network (failed, or out of reach) is dropped. Losses are drawn from the stream
// "task_radio", in the order messages were sent, so a run is reproducible. Under comm.share global (the
// idealised radio) a message reaches any live robot at once.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "hexswarm/core/rng.hpp"
#include "hexswarm/radio/comm_config.hpp"
#include "hexswarm/radio/topology.hpp"

namespace hexswarm {

struct Message {
  enum class Kind : std::uint8_t {
    Hire,      // leader -> robot: join my group on `slot`
    Lead,      // finder -> robot: lead this task in my place
    Accept,    // answer to a Hire or a Lead (`lead` says which)
    Decline,   // likewise; `leads` when the decliner leads the task itself
    Cancel,    // you are not needed for this task any more (a leader that gets one dissolves its group)
    Withdraw,  // assignee -> leader: I leave your group
  };
  Kind kind = Kind::Hire;
  RobotId from = kNoRobot;
  RobotId to = kNoRobot;
  int task = -1;
  CellId slot = kNoCell;
  bool lead = false;
  bool leads = false;
};

struct MessageCounts {
  std::uint64_t sent = 0;
  std::uint64_t delivered = 0;
  std::uint64_t lost = 0;         // a hop failed
  std::uint64_t unreachable = 0;  // no route from where the message was
  std::uint64_t hops = 0;         // transmissions, each one radio broadcast
};

class Courier {
 public:
  // `comm` with its hop latency in ticks.
  Courier(const CommConfig& comm, std::uint64_t seed);

  void send(Tick now, const Message& m);
  // Carries every message on as far as tick `now` allows through `topology` (the links of this tick) and
  // returns those that reached their destination, in the order they were sent.
  std::vector<Message> deliver(Tick now, const Topology& topology);
  bool idle() const { return in_flight_.empty(); }
  const MessageCounts& counts() const { return counts_; }

 private:
  struct InFlight {
    Message message;
    RobotId holder;
    Tick next_hop_at;
  };
  // Hop counts to `to` through this tick's links (-1: no route), computed once per destination per tick.
  const std::vector<int>& hops_to(RobotId to, Tick now, const Topology& topology);

  bool global_;
  Tick latency_;
  double loss_;
  RandomStream rng_;
  std::vector<InFlight> in_flight_;
  MessageCounts counts_;
  Tick routes_tick_ = -1;
  std::unordered_map<RobotId, std::vector<int>> routes_;
};

}  // namespace hexswarm
