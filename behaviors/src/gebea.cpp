#include "hexswarm/behaviors/gebea.hpp"

#include "cell_choice.hpp"

namespace hexswarm {

void Gebea::reset(const StrategyContext& context) {
  map_ = &context.map;
  range_ = context.scenario.comm.range;
  config_ = context.scenario.gebea;
  paths_ = std::make_unique<PathFinder>(context.map);
  waited_.assign(context.start_cells.size(), 0);
  stall_fallbacks_ = consult_waits_ = consult_overrides_ = idle_waits_ = 0;
}

bool Gebea::is_expansion(const Belief& belief, RobotId self, CellId c) const {
  if (!map_->passable(c) || !detail::free_to_take(belief, self, c)) return false;
  bool near_other = false;
  map_->for_each_within(c, range_, [&](CellId n) { near_other = near_other || belief.others_at(n, self) > 0; });
  return near_other;
}

Command Gebea::decide(const RobotView& v) {
  if (detail::should_explore_here(v)) {
    waited_[v.self] = 0;
    return Command::explore(v.cell);
  }
  const Belief& b = v.belief;
  CellId target = paths_->nearest(v.cell, [&](CellId c, int) { return c != v.cell && is_expansion(b, v.self, c); });
  if (target == kNoCell) {
    target = paths_->nearest(v.cell, [&](CellId c, int) { return c != v.cell && detail::free_to_take(b, v.self, c); });
    if (target == kNoCell) {
      ++idle_waits_;  // every cell it believes unexplored is someone else's: nothing to do for now
      return Command::wait();
    }
    ++stall_fallbacks_;
  }
  // The router consult happens before leaving a cell, not on the way.
  const bool alarm = config_.consult != Consult::Off && !v.in_transit &&
                     v.sensors.departure_alarm(v.self, config_.consult == Consult::AlarmAtTarget ? target : kNoCell);
  if (alarm) {
    if (config_.consult_patience == 0 || waited_[v.self] < config_.consult_patience) {
      ++waited_[v.self];
      ++consult_waits_;
      // Waiting releases the claim: a robot held by an alarm must not also hold a cell that a robot free
      // to leave could take (the last unexplored cell, claimed by a robot that may not go, would
      // otherwise deadlock the whole team).
      return Command::wait();
    }
    ++consult_overrides_;
  }
  waited_[v.self] = 0;
  return detail::go_to(*paths_, v.cell, target);
}

std::map<std::string, std::int64_t> Gebea::counters() const {
  return {{"stall_fallbacks", stall_fallbacks_},
          {"consult_waits", consult_waits_},
          {"consult_overrides", consult_overrides_},
          {"idle_waits", idle_waits_}};
}

}  // namespace hexswarm
