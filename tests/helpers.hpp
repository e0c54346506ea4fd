#pragma once
#include <string>

#include "hexswarm/behaviors/strategies.hpp"
#include "hexswarm/sim/grid_run.hpp"
#include "hexswarm/sim/scenario.hpp"

namespace hexswarm::testing {

inline Scenario scenario_from(const std::string& yaml, const std::vector<Override>& overrides = {}) {
  return parse_scenario(yaml, "test.yaml", overrides, strategy_names());
}

inline Scenario shipped(const std::string& name, const std::vector<Override>& overrides = {}) {
  return load_scenario(std::string(HEXSWARM_SOURCE_DIR) + "/scenarios/" + name, overrides, strategy_names());
}

inline RunResult run(const Scenario& s, const std::string& strategy, const RunOptions& options = {}) {
  auto st = make_strategy(strategy);
  return run_grid(s, *st, options);
}

}  // namespace hexswarm::testing
