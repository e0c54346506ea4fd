#include "hexswarm/behaviors/frontier.hpp"

#include "cell_choice.hpp"

namespace hexswarm {

void Frontier::reset(const StrategyContext& context) {
  map_ = &context.map;
  paths_ = std::make_unique<PathFinder>(context.map);
}

Command Frontier::decide(const RobotView& v) {
  if (detail::should_explore_here(v)) return Command::explore(v.cell);
  const CellId target = detail::nearest_free_cell(*paths_, *map_, v.belief, v.self, v.cell);
  if (target == kNoCell) return Command::wait();
  return detail::go_to(*paths_, v.cell, target);
}

}  // namespace hexswarm
