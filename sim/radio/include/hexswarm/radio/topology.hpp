#pragma once
// Who hears whom this tick: radio links between live robots within comm.range hexes, the ad hoc
// networks (connected components) they form, and which robots are the only router between parts of
// their network (articulation points), which is what the router consult asks about.
#include <vector>

#include "hexswarm/core/hex.hpp"
#include "hexswarm/core/ids.hpp"

namespace hexswarm {

class Topology {
 public:
  explicit Topology(const HexMap& map);

  // `cells[r]` is robot r's cell, kNoCell for a robot that is not transmitting.
  void rebuild(const std::vector<CellId>& cells, int range);

  int robot_count() const { return static_cast<int>(component_.size()); }
  // Neighbours of r in radio range, in increasing id order.
  const RobotId* neighbours_begin(RobotId r) const { return adjacency_.data() + offsets_[r]; }
  const RobotId* neighbours_end(RobotId r) const { return adjacency_.data() + offsets_[r + 1]; }
  int degree(RobotId r) const { return offsets_[r + 1] - offsets_[r]; }
  int link_count() const { return static_cast<int>(adjacency_.size() / 2); }

  // Component index of r (-1 when not transmitting); components are numbered by their lowest robot id.
  int component(RobotId r) const { return component_[r]; }
  int component_count() const { return static_cast<int>(members_.size()); }
  const std::vector<RobotId>& members(int component) const { return members_[component]; }
  // The largest network (the first of equal size), -1 when nobody transmits; and its size.
  int largest_component() const;
  int largest_component_size() const;
  int live_count() const { return live_; }

  // True when removing r splits the rest of its network: some robot would lose every route to another.
  bool only_router(RobotId r) const { return articulation_[r] != 0; }
  // True when, with r moved to `cell` and everyone else staying, no robot other than r loses every route
  // to the rest of r's network (r itself may end up alone: that cuts off nobody else).
  bool connected_if_moved(RobotId r, CellId cell, int range) const;

  // Robots standing on c (transmitting ones), in increasing id order.
  template <class F>
  void for_each_robot_on(CellId c, F&& f) const {
    for (RobotId r = head_[c]; r != kNoRobot; r = next_[r]) f(r);
  }

 private:
  void find_articulation_points();

  const HexMap& map_;
  std::vector<RobotId> head_;  // per cell: first robot on it, robots chained through next_
  std::vector<RobotId> next_;
  std::vector<CellId> cells_;
  std::vector<int> offsets_;
  std::vector<RobotId> adjacency_;
  std::vector<int> component_;
  std::vector<std::vector<RobotId>> members_;
  std::vector<char> articulation_;
  int live_ = 0;
};

}  // namespace hexswarm
