#pragma once
// Plain series that reports compute and charts draw, with no run results attached: render/ takes these
// and Frames, never a RunResult.
#include <vector>

namespace hexswarm {

// Coverage per grid step over one strategy's runs: the mean, and the lowest and highest run.
struct CoverageBand {
  std::vector<double> mean, low, high;
};

}  // namespace hexswarm
