#pragma once
// The reference allocation: global communication and perfect knowledge. Every tick, for each
// open task (earliest found first, or the most urgent first with rank: urgency) whose whole crew can be hired from the free robots now, it hires the
// nearest free robots of the needed types (path length to the task's cell, ties to the lowest id) and
// gives each a free cell of the site. Robots that fail are replaced the same way. No messages, no hiring
// delay, and its robots know at once when their task is over: what the paper's sub-task period roaming
// over the ad hoc network is measured against. Its robots are approaching or solving, never arriving or
// planning: nobody plans. Free robots that have explored everything patrol (patrol.hpp), as the roaming
// robots do, so that tasks appearing in searched cells are found.
#include <map>
#include <vector>

#include "hexswarm/api/tasks.hpp"
#include "hexswarm/behaviors/patrol.hpp"

namespace hexswarm {

class OracleAllocation final : public TaskAllocator {
 public:
  explicit OracleAllocation(TaskRank rank = TaskRank::Found) : rank_(rank) {}
  std::string name() const override { return "oracle"; }
  void plan(const TaskView& view, std::vector<Assignment>& assignments) override;
  std::map<std::string, std::uint64_t> counters() const override;

 private:
  const std::vector<int>& distances(const HexMap& map, CellId cell);
  std::map<CellId, std::vector<int>> distances_;  // path lengths to each task's cell, computed once
  TaskRank rank_;
  Patrol patrol_;
};

}  // namespace hexswarm
