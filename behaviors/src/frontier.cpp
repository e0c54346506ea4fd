#include "hexswarm/behaviors/frontier.hpp"

#include "cell_choice.hpp"

namespace hexswarm {

void Frontier::reset(const StrategyContext& context) { paths_ = std::make_unique<PathFinder>(context.map); }

Command Frontier::decide(const RobotView& v) {
  if (detail::should_explore_here(v)) return Command::explore(v.cell);
  const CellId target =
      paths_->nearest(v.cell, [&](CellId c, int) { return c != v.cell && detail::free_to_take(v.belief, v.self, c); });
  if (target == kNoCell) return Command::wait();
  return detail::go_to(*paths_, v.cell, target);
}

}  // namespace hexswarm
