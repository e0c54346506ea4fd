#include "hexswarm/behaviors/strategies.hpp"

#include <stdexcept>

#include "hexswarm/behaviors/frontier.hpp"
#include "hexswarm/behaviors/gebea.hpp"
#include "hexswarm/behaviors/oracle_allocation.hpp"
#include "hexswarm/behaviors/parallel_alignment.hpp"
#include "hexswarm/behaviors/reactive_pilot.hpp"
#include "hexswarm/behaviors/roaming_allocation.hpp"
#include "hexswarm/sim/motion_run.hpp"

namespace hexswarm {

std::vector<std::string> strategy_names() { return {"gebea", "parallel_alignment", "frontier"}; }

std::unique_ptr<Strategy> make_strategy(const std::string& name) {
  if (name == "gebea") return std::make_unique<Gebea>();
  if (name == "parallel_alignment") return std::make_unique<ParallelAlignment>();
  if (name == "frontier") return std::make_unique<Frontier>();
  throw std::invalid_argument("unknown strategy '" + name + "'");
}

std::unique_ptr<TaskAllocator> make_allocator(const Scenario& s) {
  if (s.tasks.empty() && s.random_tasks.count == 0) return nullptr;
  if (s.task_allocation == "oracle") return std::make_unique<OracleAllocation>();
  return std::make_unique<RoamingAllocation>();
}

std::unique_ptr<Pilot> make_pilot(const MotionConfig& motion) {
  if (motion.avoidance) return std::make_unique<ReactivePilot>(pilot_params(motion));
  return std::make_unique<StraightPilot>(pilot_params(motion));
}

}  // namespace hexswarm
