#pragma once
// Many independent runs on a few threads. Results land at fixed indices, so the output does not depend on
// how the threads were scheduled.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hexswarm/sim/grid_run.hpp"

namespace hexswarm {

using StrategyFactory = std::function<std::unique_ptr<Strategy>(const std::string&)>;

// runs[s][i]: strategies[s] on base.seed + i. `progress(done, total)` is called from one thread at a time.
std::vector<std::vector<RunResult>> run_paired(const Scenario& base, const std::vector<std::string>& strategies,
                                               int runs, const StrategyFactory& make, unsigned threads,
                                               const std::function<void(int, int)>& progress = {});

}  // namespace hexswarm
