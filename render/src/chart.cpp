#include "hexswarm/render/chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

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

// Vertices with their colours, gathered for one draw call.
struct Strokes {
  std::vector<Vec2> v;
  std::vector<Rgb> cs;
  void segment(Vec2 a, Vec2 b, Rgb c) {
    v.push_back(a);
    v.push_back(b);
    cs.insert(cs.end(), 2, c);
  }
  // Two triangles filling the quad a-b-c-d: a band's slice between two x positions, or a heat map's cell.
  void quad(Vec2 a, Vec2 b, Vec2 c, Vec2 d, Rgb colour) {
    for (const Vec2& p : {a, b, c, a, c, d}) {
      v.push_back(p);
      cs.push_back(colour);
    }
  }
  void clear() {
    v.clear();
    cs.clear();
  }
};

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

  Strokes strokes;
  // Grid and tick labels.
  const double step = nice_step(t_max, 8);
  for (double t = 0; t <= t_max + 1e-9; t += step) {
    strokes.segment(px(t, 0), px(t, 1), grid);
    char label[32];
    std::snprintf(label, sizeof label, "%.0f", t);
    canvas.text(px(t, 0).x - 8, bottom + 8, label, 1.5f, ink);
  }
  for (int k = 0; k <= 10; ++k) {
    strokes.segment(px(0, k / 10.0), px(t_max, k / 10.0), grid);
    char label[32];
    std::snprintf(label, sizeof label, "%d%%", k * 10);
    canvas.text(left - 50, px(0, k / 10.0).y - 5, label, 1.5f, ink);
  }
  canvas.lines(strokes.v, strokes.cs, 1);
  // Spread bands (fastest to slowest run) under the mean lines.
  strokes.clear();
  for (std::size_t i = 0; i < series.size(); ++i) {
    const auto& s = series[i].band;
    const Rgb band = lighten(series_colour(i));
    for (std::size_t t = 0; t + 1 < s.mean.size(); ++t) {
      strokes.quad(px(double(t), s.low[t]), px(double(t + 1), s.low[t + 1]), px(double(t + 1), s.high[t + 1]),
                   px(double(t), s.high[t]), band);
    }
  }
  canvas.triangles(strokes.v, strokes.cs);
  strokes.clear();
  strokes.segment(px(0, 0), px(t_max, 0), ink);
  strokes.segment(px(0, 0), px(0, 1), ink);
  for (std::size_t i = 0; i < series.size(); ++i)
    for (std::size_t t = 0; t + 1 < series[i].band.mean.size(); ++t)
      strokes.segment(px(double(t), series[i].band.mean[t]), px(double(t + 1), series[i].band.mean[t + 1]),
                      series_colour(i));
  canvas.lines(strokes.v, strokes.cs, 2.5f);

  canvas.text(left, 12, title, 2.2f, ink);
  canvas.text(left, 38, "lines: mean over the runs; bands: from the fastest to the slowest run", 1.5f, ink);
  canvas.text((left + right) / 2 - 80, bottom + 34, "time (steps)", 1.8f, ink);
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

namespace {

template <class Draw>
std::string chart_png(Draw draw) {
  auto canvas = make_offscreen_canvas(1280, 720);
  draw(*canvas);
  std::vector<std::uint8_t> rgba;
  canvas->read(rgba);
  return encode_png(rgba, canvas->width(), canvas->height());
}

std::string short_number(double v) {
  char label[32];
  std::snprintf(label, sizeof label, "%.3g", v);
  return label;
}

// Legend entries from the top right of the plot, each a colour swatch and a name.
void legend(Canvas& canvas, const std::vector<std::string>& names, float right, float top) {
  std::size_t longest = 0;
  for (const auto& n : names) longest = std::max(longest, n.size());
  const float x = right - 12.0f * static_cast<float>(longest) - 70;
  float y = top + 14;
  for (std::size_t i = 0; i < names.size(); ++i, y += 30) {
    std::vector<Vec2> sw{{x, y + 6}, {x + 30, y + 6}};
    canvas.lines(sw, {series_colour(i), series_colour(i)}, 5);
    canvas.text(x + 40, y - 2, names[i], 1.8f, {30, 30, 30});
  }
}

}  // namespace

std::string coverage_chart_png(const std::vector<CoverageSeries>& series, const std::string& title) {
  return chart_png([&](Canvas& c) { draw_coverage_chart(c, series, title); });
}

bool numeric_axis(const std::vector<std::string>& values) {
  if (values.empty()) return false;
  for (const std::string& v : values) {
    char* end = nullptr;
    std::strtod(v.c_str(), &end);
    if (v.empty() || end != v.c_str() + v.size()) return false;
  }
  return true;
}

std::vector<float> axis_positions(const std::vector<std::string>& values, float left, float right) {
  std::vector<float> at;
  const std::size_t n = values.size();
  if (numeric_axis(values) && n > 1) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& v : values) lo = std::min(lo, std::stod(v)), hi = std::max(hi, std::stod(v));
    for (const auto& v : values)
      at.push_back(hi > lo ? left + static_cast<float>((std::stod(v) - lo) / (hi - lo)) * (right - left)
                           : (left + right) / 2);
    return at;
  }
  // Categories: each in the middle of its own share of the width.
  for (std::size_t i = 0; i < n; ++i)
    at.push_back(left + (static_cast<float>(i) + 0.5f) / static_cast<float>(n) * (right - left));
  return at;
}

void draw_axis_chart(Canvas& canvas, const AxisChart& chart) {
  const Rgb ink{30, 30, 30}, grid{225, 225, 225};
  canvas.clear({255, 255, 255});
  const float left = 100, right = static_cast<float>(canvas.width()) - 40, top = 80,
              bottom = static_cast<float>(canvas.height()) - 80;
  // The y range: every mean and band, from 0 unless the values lie far above it.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& s : chart.series)
    for (std::size_t i = 0; i < s.mean.size(); ++i)
      if (!std::isnan(s.mean[i])) {
        lo = std::min(lo, s.mean[i] - s.ci95[i]);
        hi = std::max(hi, s.mean[i] + s.ci95[i]);
      }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  lo = lo > 0 && lo < 0.5 * hi ? 0 : lo;
  if (hi - lo < 1e-9) hi = lo + 1;
  const double step = nice_step(hi - lo, 8);
  lo = std::floor(lo / step) * step;
  hi = std::ceil(hi / step) * step;
  const std::size_t n = chart.values.size();
  // A numeric axis places its values by their size; a categorical one (network, global) side by side, as
  // categories, with no line between them that would read as a slope.
  const std::vector<float> at = axis_positions(chart.values, left, right);
  const bool numeric = numeric_axis(chart.values);
  auto px = [&](double i, double v) {
    return Vec2{at[static_cast<std::size_t>(i)], bottom - static_cast<float>((v - lo) / (hi - lo)) * (bottom - top)};
  };
  Strokes strokes;
  for (double y = lo; y <= hi + 1e-9 * step; y += step) {
    strokes.segment({left, px(0, y).y}, {right, px(0, y).y}, grid);
    canvas.text(left - 70, px(0, y).y - 5, short_number(y), 1.5f, ink);
  }
  for (std::size_t i = 0; i < n; ++i) {
    strokes.segment(px(double(i), lo), px(double(i), hi), grid);
    canvas.text(px(double(i), lo).x - 6.0f * static_cast<float>(chart.values[i].size()), bottom + 10, chart.values[i],
                1.5f, ink);
  }
  canvas.lines(strokes.v, strokes.cs, 1);
  // CI bands, then the mean lines and their points; a value no run gave breaks the line.
  strokes.clear();
  for (std::size_t s = 0; s < chart.series.size(); ++s) {
    const auto& m = chart.series[s].mean;
    const auto& ci = chart.series[s].ci95;
    const Rgb band = lighten(series_colour(s));
    for (std::size_t i = 0; numeric && i + 1 < m.size(); ++i) {
      if (std::isnan(m[i]) || std::isnan(m[i + 1])) continue;
      strokes.quad(px(double(i), m[i] - ci[i]), px(double(i + 1), m[i + 1] - ci[i + 1]),
                   px(double(i + 1), m[i + 1] + ci[i + 1]), px(double(i), m[i] + ci[i]), band);
    }
  }
  canvas.triangles(strokes.v, strokes.cs);
  strokes.clear();
  strokes.segment({left, bottom}, {right, bottom}, ink);
  strokes.segment({left, bottom}, {left, top}, ink);
  for (std::size_t s = 0; s < chart.series.size(); ++s) {
    const auto& m = chart.series[s].mean;
    for (std::size_t i = 0; i < m.size(); ++i) {
      if (std::isnan(m[i])) continue;
      if (numeric && i + 1 < m.size() && !std::isnan(m[i + 1]))
        strokes.segment(px(double(i), m[i]), px(double(i + 1), m[i + 1]), series_colour(s));
      // A category's series stand side by side, each with its interval as a bar.
      const float shift =
          numeric ? 0.0f : 14.0f * (static_cast<float>(s) - 0.5f * static_cast<float>(chart.series.size() - 1));
      const Vec2 p{px(double(i), m[i]).x + shift, px(double(i), m[i]).y};
      strokes.segment({p.x - 5, p.y}, {p.x + 5, p.y}, series_colour(s));
      strokes.segment({p.x, p.y - 5}, {p.x, p.y + 5}, series_colour(s));
      if (!numeric) {
        const auto& ci = chart.series[s].ci95;
        strokes.segment({p.x, px(double(i), m[i] - ci[i]).y}, {p.x, px(double(i), m[i] + ci[i]).y}, series_colour(s));
      }
    }
  }
  canvas.lines(strokes.v, strokes.cs, 2.5f);
  canvas.text(left, 12, chart.title, 2.0f, ink);
  canvas.text(left, 40,
              numeric ? "lines: the mean over the runs that completed; bands: its 95% confidence interval"
                      : "marks: the mean over the runs that completed; bars: its 95% confidence interval",
              1.5f, ink);
  canvas.text((left + right) / 2 - 6.0f * static_cast<float>(chart.axis.size()), bottom + 40, chart.axis, 1.8f, ink);
  canvas.text(10, top - 24, chart.metric, 1.5f, ink);
  std::vector<std::string> names;
  for (const auto& s : chart.series) names.push_back(s.name);
  legend(canvas, names, right, top);
}

Rgb heat_map_colour(double value, double lo, double hi, bool ratio) {
  if (std::isnan(value)) return Rgb{200, 200, 200};
  auto mix = [](Rgb to, double f) {
    auto m = [&](std::uint8_t x) {
      return static_cast<std::uint8_t>(std::lround(255 - std::clamp(f, 0.0, 1.0) * (255 - x)));
    };
    return Rgb{m(to.r), m(to.g), m(to.b)};
  };
  if (ratio) {
    // Diverging, centred at 1 on a log scale, so that 1.25 and 0.8 are equally far from white.
    const double reach =
        std::max({std::abs(std::log(std::max(lo, 1e-12))), std::abs(std::log(std::max(hi, 1e-12))), 1e-9});
    const double f = std::log(std::max(value, 1e-12)) / reach;
    return f >= 0 ? mix(Rgb{200, 40, 40}, f) : mix(Rgb{40, 80, 200}, -f);
  }
  // Sequential: white at the lowest value to the first series colour at the highest.
  return mix(series_colour(0), hi > lo ? (value - lo) / (hi - lo) : 1.0);
}

void draw_heat_map(Canvas& canvas, const HeatMap& map) {
  const Rgb ink{30, 30, 30};
  canvas.clear({255, 255, 255});
  const float left = 160, right = static_cast<float>(canvas.width()) - 80, top = 80,
              bottom = static_cast<float>(canvas.height()) - 80;
  const std::size_t nx = std::max<std::size_t>(1, map.x_values.size()),
                    ny = std::max<std::size_t>(1, map.y_values.size());
  const float w = (right - left) / static_cast<float>(nx), h = (bottom - top) / static_cast<float>(ny);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& row : map.cells)
    for (double c : row)
      if (!std::isnan(c)) lo = std::min(lo, c), hi = std::max(hi, c);
  auto colour = [&](double c) { return heat_map_colour(c, lo, hi, map.ratio); };
  Strokes strokes;
  for (std::size_t y = 0; y < map.cells.size(); ++y)
    for (std::size_t x = 0; x < map.cells[y].size(); ++x) {
      // The first y value at the bottom, as on a chart's axis.
      const float x0 = left + w * static_cast<float>(x), y0 = bottom - h * static_cast<float>(y + 1);
      strokes.quad({x0, y0}, {x0 + w, y0}, {x0 + w, y0 + h}, {x0, y0 + h}, colour(map.cells[y][x]));
    }
  canvas.triangles(strokes.v, strokes.cs);
  for (std::size_t y = 0; y < map.cells.size(); ++y)
    for (std::size_t x = 0; x < map.cells[y].size(); ++x) {
      const std::string label = std::isnan(map.cells[y][x]) ? "no runs" : short_number(map.cells[y][x]);
      canvas.text(left + w * (static_cast<float>(x) + 0.5f) - 7.0f * static_cast<float>(label.size()),
                  bottom - h * (static_cast<float>(y) + 0.5f) - 8, label, 2.0f, ink);
    }
  for (std::size_t x = 0; x < map.x_values.size(); ++x)
    canvas.text(left + w * (static_cast<float>(x) + 0.5f) - 6.0f * static_cast<float>(map.x_values[x].size()),
                bottom + 10, map.x_values[x], 1.5f, ink);
  for (std::size_t y = 0; y < map.y_values.size(); ++y)
    canvas.text(left - 12.0f * static_cast<float>(map.y_values[y].size()) - 10,
                bottom - h * (static_cast<float>(y) + 0.5f) - 5, map.y_values[y], 1.5f, ink);
  // The colour bar: the palette from the lowest value to the highest (and 1 marked on a ratio's).
  const float bar_x = right + 12, bar_w = 18;
  if (std::isfinite(lo)) {
    Strokes bar;
    constexpr int kSteps = 64;
    const double bar_lo = map.ratio ? std::min(lo, 1.0) : lo, bar_hi = map.ratio ? std::max(hi, 1.0) : hi;
    for (int i = 0; i < kSteps; ++i) {
      const double v = bar_lo + (bar_hi - bar_lo) * (i + 0.5) / kSteps;
      const float y1 = bottom - (bottom - top) * static_cast<float>(i) / kSteps,
                  y0 = bottom - (bottom - top) * static_cast<float>(i + 1) / kSteps;
      bar.quad({bar_x, y0}, {bar_x + bar_w, y0}, {bar_x + bar_w, y1}, {bar_x, y1}, colour(v));
    }
    canvas.triangles(bar.v, bar.cs);
    auto bar_y = [&](double v) {
      return bar_hi > bar_lo ? bottom - static_cast<float>((v - bar_lo) / (bar_hi - bar_lo)) * (bottom - top) : bottom;
    };
    canvas.text(bar_x - 4, bottom + 6, short_number(bar_lo), 1.3f, ink);
    canvas.text(bar_x - 4, top - 16, short_number(bar_hi), 1.3f, ink);
    if (map.ratio && bar_lo < 1 && bar_hi > 1) canvas.text(bar_x + bar_w + 6, bar_y(1.0) - 5, "1", 1.5f, ink);
  }
  canvas.text(left, 12, map.title, 2.0f, ink);
  canvas.text(left, 40,
              map.ratio
                  ? "each cell: the paired ratio's mean over the point's runs; white at 1 (no difference), blue "
                    "below, red above; no runs grey"
                  : "each cell: the mean over the point's runs; the lowest white, the highest darkest; no runs grey",
              1.5f, ink);
  canvas.text((left + right) / 2 - 6.0f * static_cast<float>(map.x_axis.size()), bottom + 40, map.x_axis, 1.8f, ink);
  canvas.text(10, top - 24, map.y_axis, 1.8f, ink);
}

std::string axis_chart_png(const AxisChart& chart) {
  return chart_png([&](Canvas& c) { draw_axis_chart(c, chart); });
}

std::string heat_map_png(const HeatMap& map) {
  return chart_png([&](Canvas& c) { draw_heat_map(c, map); });
}

}  // namespace hexswarm::render
