#pragma once
// Charts. The coverage chart of a comparison (the paper's Figure 4 is the model): explored fraction
// against time per strategy, the mean line over the runs and the band between the fastest and slowest
// run. A sweep's charts (hexswarm gather): a metric against one axis, a line and a 95% CI band per
// strategy; and a heat map of a metric over two axes, each cell labelled with its value.
#include <string>
#include <vector>

#include "hexswarm/api/series.hpp"
#include "hexswarm/render/canvas.hpp"

namespace hexswarm::render {

struct CoverageSeries {
  std::string name;
  CoverageBand band;
};

Rgb series_colour(std::size_t i);
void draw_coverage_chart(Canvas& canvas, const std::vector<CoverageSeries>& series, const std::string& title);
// The chart drawn at 1280 x 720, as a PNG file's bytes.
std::string coverage_chart_png(const std::vector<CoverageSeries>& series, const std::string& title);

// Whether every value of a swept axis is a number (robots.count), or they are categories (comm.share).
bool numeric_axis(const std::vector<std::string>& values);
// Where an axis chart puts each value between `left` and `right`: a number by its size, a category in
// the middle of its own share of the width.
std::vector<float> axis_positions(const std::vector<std::string>& values, float left, float right);
void draw_axis_chart(Canvas& canvas, const AxisChart& chart);
// A heat map cell's colour, NaN grey. A ratio's palette diverges from white at 1 (blue below, red
// above, on a log scale reaching the farthest of lo and hi); another's runs from white at lo to the
// first series colour at hi.
Rgb heat_map_colour(double value, double lo, double hi, bool ratio);
void draw_heat_map(Canvas& canvas, const HeatMap& map);
// Each drawn at 1280 x 720, as a PNG file's bytes.
std::string axis_chart_png(const AxisChart& chart);
std::string heat_map_png(const HeatMap& map);

}  // namespace hexswarm::render
