#include "hexswarm/engine/runner.hpp"

#include "hexswarm/engine/grid_run.hpp"
#include "hexswarm/engine/motion_run.hpp"

namespace hexswarm {

const std::vector<std::string>& run_levels() {
  static const std::vector<std::string> levels = {"grid", "motion"};
  return levels;
}

RunResult run_strategy(const Registry& registry, const std::string& level, const Scenario& scenario, const Site& site,
                       Strategy& strategy, RunOptions options) {
  const auto allocator = make_allocator(registry, scenario);
  options.allocator = allocator.get();
  if (level == "grid") return run_grid(scenario, site, strategy, options);
  if (level != "motion") throw std::logic_error("no level '" + level + "'");
  const auto pilot = registry.pilot(scenario.motion.avoidance)->make(pilot_params(scenario.motion));
  return run_motion(scenario, site, strategy, *pilot, options);
}

RunResult run_registered(const Registry& registry, const std::string& level, const Scenario& scenario, const Site& site,
                         const std::string& name, RunOptions options) {
  const auto strategy = make_strategy(registry, scenario, name);
  RunResult r = run_strategy(registry, level, scenario, site, *strategy, std::move(options));
  r.strategy_note = registry.strategy(name)->description;
  return r;
}

}  // namespace hexswarm
