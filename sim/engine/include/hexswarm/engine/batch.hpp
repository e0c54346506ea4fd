#pragma once
// Many independent runs on a few threads. Results land at fixed indices, so the output does not depend on
// how the threads were scheduled.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hexswarm/api/scenario.hpp"
#include "hexswarm/engine/run_result.hpp"

namespace hexswarm {

// One column of a comparison: a strategy at a level ("grid" or "motion").
struct Variant {
  std::string strategy;
  std::string level = "grid";
  // How it is named in compare.json: the strategy alone at the grid level, "strategy@motion" otherwise.
  std::string label() const { return level == "grid" ? strategy : strategy + "@" + level; }
};

// Runs one variant on one scenario (whose seed and strategy are already set).
using VariantRunner = std::function<RunResult(const Scenario&, const Variant&)>;

// runs[v][i]: variants[v] on base.seed + i. `progress(done, total)` is called from one thread at a time.
std::vector<std::vector<RunResult>> run_paired(const Scenario& base, const std::vector<Variant>& variants, int runs,
                                               const VariantRunner& run, unsigned threads,
                                               const std::function<void(int, int)>& progress = {});

}  // namespace hexswarm
