#pragma once
// One run of a strategy at a level: the grid level, or the motion level with the bodies steered by the
// pilot motion.avoidance names; the scenario's tasks get the allocator task_allocation names. What the
// command line and the Python module both call.
#include <string>
#include <vector>

#include "hexswarm/api/registry.hpp"
#include "hexswarm/api/scenario.hpp"
#include "hexswarm/engine/run_result.hpp"
#include "hexswarm/engine/site.hpp"

namespace hexswarm {

// "grid" and "motion".
const std::vector<std::string>& run_levels();

// `strategy` at `level` (one of run_levels(); anything else is a logic_error).
RunResult run_strategy(const Registry& registry, const std::string& level, const Scenario& scenario, const Site& site,
                       Strategy& strategy, RunOptions options = {});
// The registered strategy `name`, made from the scenario's options; its description becomes the
// result's strategy_note.
RunResult run_registered(const Registry& registry, const std::string& level, const Scenario& scenario, const Site& site,
                         const std::string& name, RunOptions options = {});

}  // namespace hexswarm
