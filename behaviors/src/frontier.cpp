#include "hexswarm/behaviors/frontier.hpp"

#include "hexswarm/api/registry.hpp"
#include "hexswarm/behaviors/cell_choice.hpp"

namespace hexswarm {

void Frontier::reset(const StrategyContext& context) {
  map_ = &context.map;
  paths_ = std::make_unique<PathFinder>(context.map);
  free_cells_ = std::make_unique<detail::FreeCellSearch>(context.map);
}

Command Frontier::decide(const RobotView& v) {
  if (detail::should_explore_here(v)) return Command::explore(v.cell);
  const CellId target = free_cells_->nearest(*paths_, v.belief, v.self, v.cell);
  if (target == kNoCell) return Command::wait();
  return detail::go_to(*paths_, v.cell, target);
}

StrategyInfo frontier_info() {
  return {"frontier", "reference: nearest frontier with global communication", {}, [](const Options&) {
            return std::make_unique<Frontier>();
          }};
}

}  // namespace hexswarm
