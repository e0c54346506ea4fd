#include "hexswarm/radio/topology.hpp"

#include <algorithm>

namespace hexswarm {

Topology::Topology(const HexMap& map) : map_(map), head_(static_cast<std::size_t>(map.cell_count()), kNoRobot) {}

void Topology::rebuild(const std::vector<CellId>& cells, int range) {
  const int n = static_cast<int>(cells.size());
  // Clear the previous occupancy through the old cells only: the map-sized array is never swept.
  for (CellId c : cells_)
    if (c != kNoCell) head_[c] = kNoRobot;
  cells_ = cells;
  next_.assign(static_cast<std::size_t>(n), kNoRobot);
  // Insert in decreasing id order so each cell's chain runs in increasing id order.
  for (RobotId r = n - 1; r >= 0; --r) {
    if (cells[r] == kNoCell) continue;
    next_[r] = head_[cells[r]];
    head_[cells[r]] = r;
  }
  offsets_.assign(static_cast<std::size_t>(n) + 1, 0);
  adjacency_.clear();
  live_ = 0;
  for (RobotId r = 0; r < n; ++r) {
    offsets_[r] = static_cast<int>(adjacency_.size());
    if (cells[r] == kNoCell) continue;
    ++live_;
    const std::size_t first = adjacency_.size();
    map_.for_each_within(cells[r], range, [&](CellId c) {
      for (RobotId o = head_[c]; o != kNoRobot; o = next_[o])
        if (o != r) adjacency_.push_back(o);
    });
    std::sort(adjacency_.begin() + static_cast<std::ptrdiff_t>(first), adjacency_.end());
  }
  offsets_[n] = static_cast<int>(adjacency_.size());

  component_.assign(static_cast<std::size_t>(n), -1);
  members_.clear();
  std::vector<RobotId> stack;
  for (RobotId r = 0; r < n; ++r) {
    if (cells[r] == kNoCell || component_[r] >= 0) continue;
    const int k = static_cast<int>(members_.size());
    members_.emplace_back();
    component_[r] = k;
    stack.assign(1, r);
    while (!stack.empty()) {
      const RobotId u = stack.back();
      stack.pop_back();
      members_[k].push_back(u);
      for (const RobotId* v = neighbours_begin(u); v != neighbours_end(u); ++v) {
        if (component_[*v] >= 0) continue;
        component_[*v] = k;
        stack.push_back(*v);
      }
    }
    std::sort(members_[k].begin(), members_[k].end());
  }
  find_articulation_points();
}

bool Topology::connected_if_moved(RobotId r, CellId cell, int range) const {
  if (!only_router(r)) return true;  // the rest stays connected, and r lands next to someone or alone
  const auto& comp = members_[component_[r]];
  std::vector<char> seen(static_cast<std::size_t>(robot_count()), 0);
  std::vector<RobotId> stack{r};
  seen[r] = 1;
  std::size_t reached = 1;
  while (!stack.empty()) {
    const RobotId u = stack.back();
    stack.pop_back();
    auto reach = [&](RobotId v) {
      if (seen[v] || component_[v] != component_[r]) return;
      seen[v] = 1;
      ++reached;
      stack.push_back(v);
    };
    if (u == r) {
      map_.for_each_within(cell, range, [&](CellId c) { for_each_robot_on(c, reach); });
      continue;
    }
    for (const RobotId* v = neighbours_begin(u); v != neighbours_end(u); ++v)
      if (*v != r) reach(*v);
    if (map_.distance(cells_[u], cell) <= range) reach(r);
  }
  return reached == comp.size();
}

int Topology::largest_component() const {
  int best = -1;
  for (int k = 0; k < component_count(); ++k)
    if (best < 0 || members_[k].size() > members_[best].size()) best = k;
  return best;
}

int Topology::largest_component_size() const {
  const int k = largest_component();
  return k < 0 ? 0 : static_cast<int>(members_[k].size());
}

void Topology::find_articulation_points() {
  // Hopcroft-Tarjan with an explicit stack: networks of thousands of robots would overflow recursion.
  const int n = robot_count();
  articulation_.assign(static_cast<std::size_t>(n), 0);
  std::vector<int> order(static_cast<std::size_t>(n), -1), low(static_cast<std::size_t>(n), 0);
  std::vector<RobotId> parent(static_cast<std::size_t>(n), kNoRobot);
  std::vector<int> cursor(static_cast<std::size_t>(n), 0);
  std::vector<RobotId> stack;
  int clock = 0;
  for (const auto& comp : members_) {
    const RobotId root = comp.front();
    int root_children = 0;
    order[root] = low[root] = clock++;
    stack.assign(1, root);
    while (!stack.empty()) {
      const RobotId u = stack.back();
      if (cursor[u] < degree(u)) {
        const RobotId v = neighbours_begin(u)[cursor[u]++];
        if (order[v] < 0) {
          parent[v] = u;
          order[v] = low[v] = clock++;
          if (u == root) ++root_children;
          stack.push_back(v);
        } else if (v != parent[u]) {
          low[u] = std::min(low[u], order[v]);
        }
        continue;
      }
      stack.pop_back();
      const RobotId p = parent[u];
      if (p == kNoRobot) continue;
      low[p] = std::min(low[p], low[u]);
      if (p != root && low[u] >= order[p]) articulation_[p] = 1;
    }
    if (root_children > 1) articulation_[root] = 1;
  }
}

}  // namespace hexswarm
