#pragma once
// Plain series that reports compute and charts draw, with no run results attached: render/ takes these
// and Frames, never a RunResult.
#include <string>
#include <vector>

namespace hexswarm {

// Coverage per grid step over one strategy's runs: the mean, and the lowest and highest run.
struct CoverageBand {
  std::vector<double> mean, low, high;
};

// A metric against a swept axis for one strategy: one mean and 95% half-width per axis value (NaN
// where no run gave one).
struct AxisSeries {
  std::string name;
  std::vector<double> mean, ci95;
};

struct AxisChart {
  std::string title, axis, metric;
  std::vector<std::string> values;  // the axis's values, as written in the sweep file
  std::vector<AxisSeries> series;
};

// A metric over two swept axes: cells[y][x] (NaN where no run gave one).
struct HeatMap {
  std::string title, x_axis, y_axis, metric;
  std::vector<std::string> x_values, y_values;
  std::vector<std::vector<double>> cells;
  bool ratio = false;               // a ratio, whose neutral value is 1 (drawn on a palette centred there)
  std::vector<std::string> fixed;   // the other axes' values it is drawn at, as AXIS=VALUE
};

}  // namespace hexswarm
