#pragma once
// The strategies a scenario can name, built by name.
#include <memory>
#include <string>
#include <vector>

#include "hexswarm/sim/pilot.hpp"
#include "hexswarm/sim/scenario.hpp"
#include "hexswarm/sim/strategy.hpp"
#include "hexswarm/sim/tasks.hpp"

namespace hexswarm {

std::vector<std::string> strategy_names();
// Throws std::invalid_argument for a name not in strategy_names().
std::unique_ptr<Strategy> make_strategy(const std::string& name);
// The motion behaviour motion.avoidance names: ReactivePilot, or StraightPilot for "none".
std::unique_ptr<Pilot> make_pilot(const MotionConfig& motion);
// Who hires robots for the scenario's tasks: none without tasks, otherwise what task_allocation names.
std::unique_ptr<TaskAllocator> make_allocator(const Scenario& s);

}  // namespace hexswarm
