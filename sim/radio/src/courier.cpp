#include "hexswarm/radio/courier.hpp"

#include <deque>

namespace hexswarm {

Courier::Courier(const CommConfig& comm, std::uint64_t seed)
    : global_(comm.share == Share::Global),
      latency_(global_ ? 0 : comm.hop_latency),
      loss_(global_ ? 0.0 : comm.loss),
      rng_(seed, "task_radio") {}

void Courier::send(Tick now, const Message& m) {
  ++counts_.sent;
  in_flight_.push_back({m, m.from, now + latency_});
}

const std::vector<int>& Courier::hops_to(RobotId to, Tick now, const Topology& topology) {
  if (routes_tick_ != now) {
    routes_.clear();
    routes_tick_ = now;
  }
  auto [it, fresh] = routes_.try_emplace(to);
  if (!fresh) return it->second;
  std::vector<int>& hops = it->second;
  hops.assign(static_cast<std::size_t>(topology.robot_count()), -1);
  if (to < 0 || to >= topology.robot_count() || topology.component(to) < 0) return hops;
  std::deque<RobotId> open{to};
  hops[to] = 0;
  while (!open.empty()) {
    const RobotId r = open.front();
    open.pop_front();
    for (const RobotId* o = topology.neighbours_begin(r); o != topology.neighbours_end(r); ++o)
      if (hops[*o] < 0) {
        hops[*o] = hops[r] + 1;
        open.push_back(*o);
      }
  }
  return hops;
}

std::vector<Message> Courier::deliver(Tick now, const Topology& topology) {
  std::vector<Message> out;
  std::vector<InFlight> still;
  for (InFlight& f : in_flight_) {
    bool dropped = false;
    if (global_ && f.holder != f.message.to) {
      const bool live = f.message.to < topology.robot_count() && topology.component(f.message.to) >= 0;
      ++(live ? counts_.hops : counts_.unreachable);
      if (!live) continue;
      f.holder = f.message.to;
    }
    while (f.holder != f.message.to && f.next_hop_at <= now) {
      const std::vector<int>& hops = hops_to(f.message.to, now, topology);
      if (hops[f.holder] < 0) {
        ++counts_.unreachable;
        dropped = true;
        break;
      }
      // The lowest-id neighbour one hop closer: a fixed choice, so that runs repeat.
      RobotId next = kNoRobot;
      for (const RobotId* o = topology.neighbours_begin(f.holder); o != topology.neighbours_end(f.holder); ++o)
        if (hops[*o] == hops[f.holder] - 1 && (next == kNoRobot || *o < next)) next = *o;
      ++counts_.hops;
      if (rng_.chance(loss_)) {
        ++counts_.lost;
        dropped = true;
        break;
      }
      f.holder = next;
      f.next_hop_at += latency_;
    }
    if (dropped) continue;
    if (f.holder == f.message.to) {
      ++counts_.delivered;
      out.push_back(f.message);
    } else {
      still.push_back(f);
    }
  }
  in_flight_ = std::move(still);
  return out;
}

}  // namespace hexswarm
