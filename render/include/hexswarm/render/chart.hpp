#pragma once
// The coverage chart of a comparison (the paper's Figure 4 is the model): explored fraction against
// time per strategy, the mean line over the runs and the band between the fastest and slowest run.
#include <string>
#include <vector>

#include "hexswarm/render/canvas.hpp"
#include "hexswarm/sim/series.hpp"

namespace hexswarm::render {

struct CoverageSeries {
  std::string name;
  CoverageBand band;
};

Rgb series_colour(std::size_t i);
void draw_coverage_chart(Canvas& canvas, const std::vector<CoverageSeries>& series, const std::string& title);
// Draws the chart at 1280 x 720 and writes it as a PNG.
void write_coverage_chart(const std::string& path, const std::vector<CoverageSeries>& series, const std::string& title);

}  // namespace hexswarm::render
