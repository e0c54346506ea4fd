#include "hexswarm/render/chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hexswarm/render/png.hpp"

namespace hexswarm::render {

Rgb series_colour(std::size_t i) {
  static const Rgb colours[] = {{230, 90, 40}, {40, 120, 220}, {40, 160, 80}, {150, 70, 190}, {200, 160, 0}};
  return colours[i % 5];
}

namespace {

Rgb lighten(Rgb c) {
  return {static_cast<std::uint8_t>((c.r + 3 * 255) / 4), static_cast<std::uint8_t>((c.g + 3 * 255) / 4),
          static_cast<std::uint8_t>((c.b + 3 * 255) / 4)};
}

// A round step for axis ticks: 1, 2 or 5 times a power of ten, giving about `count` ticks.
double nice_step(double span, int count) {
  const double raw = span / count;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

}  // namespace

void draw_coverage_chart(Canvas& canvas, const std::vector<CoverageSeries>& series, const std::string& title) {
  const Rgb ink{30, 30, 30}, grid{225, 225, 225};
  canvas.clear({255, 255, 255});
  const float left = 90, right = static_cast<float>(canvas.width()) - 40, top = 80,
              bottom = static_cast<float>(canvas.height()) - 70;
  std::size_t ticks = 1;
  for (const auto& s : series) ticks = std::max(ticks, s.band.mean.size());
  const double t_max = static_cast<double>(ticks - 1 > 0 ? ticks - 1 : 1);
  auto px = [&](double t, double f) {
    return Vec2{left + static_cast<float>(t / t_max) * (right - left), bottom - static_cast<float>(f) * (bottom - top)};
  };

  std::vector<Vec2> v;
  std::vector<Rgb> cs;
  auto segment = [&](Vec2 a, Vec2 b, Rgb c) {
    v.push_back(a);
    v.push_back(b);
    cs.insert(cs.end(), 2, c);
  };
  // Grid and tick labels.
  const double step = nice_step(t_max, 8);
  for (double t = 0; t <= t_max + 1e-9; t += step) {
    segment(px(t, 0), px(t, 1), grid);
    char label[32];
    std::snprintf(label, sizeof label, "%.0f", t);
    canvas.text(px(t, 0).x - 8, bottom + 8, label, 1.5f, ink);
  }
  for (int k = 0; k <= 10; ++k) {
    segment(px(0, k / 10.0), px(t_max, k / 10.0), grid);
    char label[32];
    std::snprintf(label, sizeof label, "%d%%", k * 10);
    canvas.text(left - 50, px(0, k / 10.0).y - 5, label, 1.5f, ink);
  }
  canvas.lines(v, cs, 1);
  // Spread bands (fastest to slowest run) under the mean lines.
  v.clear();
  cs.clear();
  for (std::size_t i = 0; i < series.size(); ++i) {
    const auto& s = series[i].band;
    const Rgb band = lighten(series_colour(i));
    for (std::size_t t = 0; t + 1 < s.mean.size(); ++t) {
      const Vec2 a = px(double(t), s.low[t]), b = px(double(t + 1), s.low[t + 1]);
      const Vec2 c = px(double(t + 1), s.high[t + 1]), d = px(double(t), s.high[t]);
      for (const Vec2& p : {a, b, c, a, c, d}) {
        v.push_back(p);
        cs.push_back(band);
      }
    }
  }
  canvas.triangles(v, cs);
  v.clear();
  cs.clear();
  segment(px(0, 0), px(t_max, 0), ink);
  segment(px(0, 0), px(0, 1), ink);
  for (std::size_t i = 0; i < series.size(); ++i)
    for (std::size_t t = 0; t + 1 < series[i].band.mean.size(); ++t)
      segment(px(double(t), series[i].band.mean[t]), px(double(t + 1), series[i].band.mean[t + 1]), series_colour(i));
  canvas.lines(v, cs, 2.5f);

  canvas.text(left, 12, title, 2.2f, ink);
  canvas.text(left, 38, "lines: mean over the runs; bands: from the fastest to the slowest run", 1.5f, ink);
  canvas.text((left + right) / 2 - 80, bottom + 34, "time (ticks)", 1.8f, ink);
  canvas.text(10, top - 22, "explored fraction", 1.5f, ink);
  // Legend, bottom right inside the plot.
  std::size_t longest = 0;
  for (const auto& s : series) longest = std::max(longest, s.name.size());
  const float legend_x = right - 12.0f * static_cast<float>(longest) - 70;
  float y = bottom - 30.0f * static_cast<float>(series.size()) - 10;
  for (std::size_t i = 0; i < series.size(); ++i, y += 30) {
    std::vector<Vec2> sw{{legend_x, y + 6}, {legend_x + 30, y + 6}};
    canvas.lines(sw, {series_colour(i), series_colour(i)}, 5);
    canvas.text(legend_x + 40, y - 2, series[i].name, 1.8f, ink);
  }
}

void write_coverage_chart(const std::string& path, const std::vector<CoverageSeries>& series,
                          const std::string& title) {
  auto canvas = make_offscreen_canvas(1280, 720);
  draw_coverage_chart(*canvas, series, title);
  std::vector<std::uint8_t> rgba;
  canvas->read(rgba);
  write_png(path, rgba, canvas->width(), canvas->height());
}

}  // namespace hexswarm::render
