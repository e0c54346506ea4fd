#pragma once
// The motion-level executor: the same mission as run_grid (one strategy, the same decisions), with Box2D
// bodies carrying out the moves. A tick is 1 / motion.decisions_per_step of a grid step; exploring a
// cell takes its explore time in grid steps, spent inside the cell; the radio's timings stay in steps.
#include <functional>
#include <memory>

#include "hexswarm/api/pilot.hpp"
#include "hexswarm/engine/grid_run.hpp"

namespace hexswarm {

PilotParams pilot_params(const MotionConfig& m);

RunResult run_motion(const Scenario& scenario, const Site& site, Strategy& strategy, const Pilot& pilot,
                     const RunOptions& options = {});

}  // namespace hexswarm
