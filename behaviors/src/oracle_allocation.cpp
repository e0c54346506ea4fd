#include "hexswarm/behaviors/oracle_allocation.hpp"

#include <algorithm>

namespace hexswarm {

const std::vector<int>& OracleAllocation::distances(const HexMap& map, CellId cell) {
  auto it = distances_.find(cell);
  if (it == distances_.end()) it = distances_.emplace(cell, PathFinder(map).distances_from({cell})).first;
  return it->second;
}

std::vector<Hire> OracleAllocation::plan(const TaskView& v) {
  std::vector<Hire> out;
  std::vector<char> busy(v.robot_task.size());
  for (std::size_t r = 0; r < busy.size(); ++r) busy[r] = v.robot_task[r] >= 0 || !v.alive[r];
  // Earliest found first.
  std::vector<int> order;
  for (int i = 0; i < static_cast<int>(v.tasks.size()); ++i)
    if (v.tasks[i].open()) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return v.tasks[a].found_at < v.tasks[b].found_at; });
  for (const int i : order) {
    const Task& task = v.tasks[i];
    const std::vector<int>& dist = distances(v.map, task.cell);
    // A crew is hired whole or not at all: robots held by crews that wait for each other's members would
    // deadlock (each task holding some of the diggers another one needs).
    std::vector<RobotId> crew;
    bool whole = true;
    for (const auto& [type, count] : task.needs) {
      int have = 0;
      for (RobotId m : task.crew) have += v.robot_types[m] == type;
      std::vector<RobotId> free;
      for (RobotId r = 0; r < static_cast<RobotId>(busy.size()); ++r)
        if (!busy[r] && v.robot_types[r] == type && dist[v.robot_cells[r]] >= 0) free.push_back(r);
      std::stable_sort(free.begin(), free.end(),
                       [&](RobotId a, RobotId b) { return dist[v.robot_cells[a]] < dist[v.robot_cells[b]]; });
      const int missing = count - have;
      if (static_cast<int>(free.size()) < missing) whole = false;
      for (int k = 0; k < missing && k < static_cast<int>(free.size()); ++k) crew.push_back(free[k]);
    }
    if (!whole) continue;
    std::vector<CellId> used = task.slots;
    for (const RobotId r : crew) {
      const auto slot = std::find_if(task.site.begin(), task.site.end(),
                                     [&](CellId c) { return std::find(used.begin(), used.end(), c) == used.end(); });
      out.push_back({r, i, *slot});  // the site holds the crew: checked when the scenario is loaded
      used.push_back(*slot);
      busy[r] = 1;
    }
  }
  return out;
}

}  // namespace hexswarm
