#include "hexswarm/behaviors/oracle_allocation.hpp"

#include <algorithm>

#include "hexswarm/api/registry.hpp"

namespace hexswarm {

const std::vector<int>& OracleAllocation::distances(const HexMap& map, CellId cell) {
  auto it = distances_.find(cell);
  if (it == distances_.end()) it = distances_.emplace(cell, PathFinder(map).distances_from({cell})).first;
  return it->second;
}

void OracleAllocation::plan(const TaskView& v, std::vector<Assignment>& as) {
  const auto n = static_cast<RobotId>(as.size());
  // Robots of tasks that are over, or that failed, are free again.
  for (RobotId r = 0; r < n; ++r)
    if (!v.alive[r] || (as[r].hired() && !v.tasks[as[r].task].open())) as[r] = Assignment{};
  // Earliest found first, or the most urgent (see TaskRank).
  std::vector<int> order;
  for (int i = 0; i < static_cast<int>(v.tasks.size()); ++i)
    if (v.tasks[i].open()) order.push_back(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return rank_key(v.tasks[a], rank_) < rank_key(v.tasks[b], rank_); });
  for (const int i : order) {
    const Task& task = v.tasks[i];
    const std::vector<int>& dist = distances(v.map, task.cell);
    // A crew is hired whole or not at all: robots held by crews that wait for each other's members would
    // deadlock (each task holding some of the diggers another one needs).
    std::vector<RobotId> crew;
    std::vector<CellId> used;
    for (RobotId r = 0; r < n; ++r)
      if (as[r].task == i) used.push_back(as[r].slot);
    bool whole = true;
    for (const auto& [type, count] : task.needs) {
      int have = 0;
      std::vector<RobotId> free;
      for (RobotId r = 0; r < n; ++r) {
        if (v.robot_types[r] != type || !v.alive[r]) continue;
        if (as[r].task == i) ++have;
        if (!as[r].hired() && dist[v.robot_cells[r]] >= 0) free.push_back(r);
      }
      std::stable_sort(free.begin(), free.end(),
                       [&](RobotId a, RobotId b) { return dist[v.robot_cells[a]] < dist[v.robot_cells[b]]; });
      const int missing = count - have;
      if (static_cast<int>(free.size()) < missing) whole = false;
      for (int k = 0; k < missing && k < static_cast<int>(free.size()); ++k) crew.push_back(free[k]);
    }
    if (!whole) continue;
    for (const RobotId r : crew) {
      const auto slot = std::find_if(task.site.begin(), task.site.end(),
                                     [&](CellId c) { return std::find(used.begin(), used.end(), c) == used.end(); });
      as[r] = {Period::Approaching, i, *slot, kNoRobot};  // the site holds the crew: checked at loading
      used.push_back(*slot);
    }
  }
  for (RobotId r = 0; r < n; ++r) {
    if (as[r].hired())
      as[r].period = v.robot_cells[r] == as[r].slot ? Period::Solving : Period::Approaching;
    else if (v.alive[r])
      as[r].slot = Patrol::due(v, r) ? patrol_.next(v, r) : kNoCell;
  }
}

std::map<std::string, std::uint64_t> OracleAllocation::counters() const {
  if (patrol_.legs() == 0) return {};
  return {{"patrols", patrol_.legs()}};
}

AllocatorInfo oracle_info() {
  return {"oracle", "reference: hires with global knowledge of robots and tasks, without messages", task_rank_schema(),
          [](const Options& o) { return std::make_unique<OracleAllocation>(task_rank(o.word("rank"))); }};
}

}  // namespace hexswarm
