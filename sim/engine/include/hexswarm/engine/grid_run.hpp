#pragma once
// The grid-level executor: the paper's own model in integer ticks; and what both levels share to set
// a run up (explore times, the lower bound).
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hexswarm/api/scenario.hpp"
#include "hexswarm/api/strategy.hpp"
#include "hexswarm/engine/run_result.hpp"
#include "hexswarm/engine/site.hpp"

namespace hexswarm {

// Per-cell explore times, from the stream that depends only on the seed and the cell id: every strategy
// sees the same map for the same seed. Blocked cells get 0.
std::vector<int> explore_times(const Scenario& s, const HexMap& map);
// max(ceil((sum of explore times + cells not occupied at start) / n),
//     max over cells of (distance from the nearest start cell + explore time)).
Tick lower_bound(const HexMap& map, const std::vector<int>& times, const std::vector<CellId>& starts);

// The mission at the grid level on `site`, the site of `scenario` (make_site).
RunResult run_grid(const Scenario& scenario, const Site& site, Strategy& strategy, const RunOptions& options = {});

}  // namespace hexswarm
