#include <gtest/gtest.h>
#include <stb_image.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "helpers.hpp"
#include "hexswarm/render/chart.hpp"
#include "hexswarm/render/scene.hpp"

namespace hexswarm::render {
namespace {

namespace fs = std::filesystem;

Rgb pixel_at(const std::vector<std::uint8_t>& rgba, int width, Vec2 p) {
  const std::size_t i =
      (static_cast<std::size_t>(p.y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(p.x)) * 4;
  return {rgba[i], rgba[i + 1], rgba[i + 2]};
}

// f drawn on a canvas of w x h pixels, as RGBA bytes.
std::vector<std::uint8_t> drawn(const Frame& f, int w, int h) {
  auto canvas = make_offscreen_canvas(w, h);
  draw_frame(*canvas, f, "test");
  std::vector<std::uint8_t> rgba;
  canvas->read(rgba);
  return rgba;
}

Frame small_frame() {
  Frame f;
  f.width = 5;
  f.height = 4;
  f.cells.assign(20, CellState::Unknown);
  f.cells[2 * 5 + 3] = CellState::Explored;
  f.cells[3 * 5 + 4] = CellState::Blocked;
  f.cells[0 * 5 + 4] = CellState::Exploring;
  f.robots = {{1 * 5 + 1, Activity::Moving}, {0 * 5 + 4, Activity::Exploring}};
  f.links = {};
  return f;
}

TEST(Render, MotionFramesDrawBodiesAtTheirPosesAndRubble) {
  Frame f = small_frame();
  f.seconds = 12.5;
  f.robot_radius = 0.3f;
  // Robot 0 halfway between the centres of cells (1, 1) and (2, 1), in cell radii from cell (0, 0).
  const float sqrt3 = 1.7320508f;
  f.robots[0].placed = true;
  f.robots[0].x = sqrt3 * 2.0f;  // row 1 is odd: (1, 1) at 1.5 sqrt(3), (2, 1) at 2.5 sqrt(3)
  f.robots[0].y = 1.5f;
  f.rubble = {{{0.3f, 4.2f}, {0.7f, 4.2f}, {0.5f, 4.6f}}};  // a triangle in cell (0, 3)
  const std::vector<std::uint8_t> rgba = drawn(f, 640, 480);
  const Layout layout(640, 480, 5, 4);
  const Vec2 body = layout.point(sqrt3 * 2.0f, 1.5f);
  // Beside the heading mark (which points along +x), on the body.
  EXPECT_EQ(pixel_at(rgba, 640, {body.x, body.y + layout.cell_radius() * 0.2f}), palette::robot(Activity::Moving));
  EXPECT_EQ(pixel_at(rgba, 640, layout.centre(1, 1)), palette::unknown);  // no longer drawn at its cell
  EXPECT_EQ(pixel_at(rgba, 640, layout.point(0.5f, 4.33f)), palette::rubble);
}

TEST(Render, TasksAreRingedInTheColourOfTheirState) {
  Frame f = small_frame();
  f.tasks = {{2 * 5 + 1, TaskState::Found, 0, 2}, {3 * 5 + 2, TaskState::Solved, 0, 1}};
  const std::vector<std::uint8_t> rgba = drawn(f, 640, 480);
  const Layout layout(640, 480, 5, 4);
  const float ring = 0.75f * layout.cell_radius();
  const Vec2 found = layout.centre(1, 2), solved = layout.centre(2, 3);
  EXPECT_EQ(pixel_at(rgba, 640, {found.x + ring, found.y}), palette::task(TaskState::Found));
  EXPECT_EQ(pixel_at(rgba, 640, {solved.x + ring, solved.y}), palette::task(TaskState::Solved));
  EXPECT_EQ(pixel_at(rgba, 640, {solved.x, solved.y}), palette::unknown);  // inside the ring, the cell
}

TEST(Render, SeveralRobotTypesGetRingsInTheirTypesColours) {
  Frame f = small_frame();
  f.groups = {"scout", "digger"};
  f.robots[0].group = 1;
  const std::vector<std::uint8_t> rgba = drawn(f, 640, 480);
  const Layout layout(640, 480, 5, 4);
  const Vec2 c = layout.centre(1, 1);
  const float ring = 0.5f * layout.cell_radius() * 1.2f;  // between the body (0.5) and its ring (0.675)
  EXPECT_EQ(pixel_at(rgba, 640, {c.x, c.y + ring}), palette::group(1));
  EXPECT_EQ(pixel_at(rgba, 640, c), palette::robot(Activity::Moving));
}

TEST(Render, ARobotBusyWithATaskShowsItsPeriodAsADotInADarkRim) {
  Frame f = small_frame();
  f.robots[0].period = Period::Planning;
  const std::vector<std::uint8_t> rgba = drawn(f, 640, 480);
  const Layout layout(640, 480, 5, 4);
  const Vec2 c = layout.centre(1, 1);
  const float body = 0.5f * layout.cell_radius();
  EXPECT_EQ(pixel_at(rgba, 640, c), palette::period(Period::Planning));
  EXPECT_EQ(pixel_at(rgba, 640, {c.x, c.y + body * 0.68f}), palette::background);  // the rim
  EXPECT_EQ(pixel_at(rgba, 640, {c.x, c.y + body * 0.9f}), palette::robot(Activity::Moving));
  // An exploring robot has no dot: its centre is its body's colour.
  EXPECT_EQ(pixel_at(rgba, 640, layout.centre(4, 0)), palette::robot(Activity::Exploring));
}

// Every frame's robots: how often each period was shown, and whether a solving robot ever stood off
// the site of a task that was found.
class PeriodTally final : public FrameSink {
 public:
  explicit PeriodTally(const HexMap& map) : map_(map) {}
  void frame(const Frame& f) override {
    for (const RobotMark& m : f.robots) {
      ++shown[static_cast<int>(m.period)];
      if (m.period != Period::Solving) continue;
      const bool on_a_site = std::any_of(f.tasks.begin(), f.tasks.end(), [&](const TaskMark& t) {
        return t.state != TaskState::Hidden && map_.distance(t.cell, m.cell) <= 1;
      });
      solving_off_site += !on_a_site;
    }
  }
  std::array<int, kPeriods> shown{};
  int solving_off_site = 0;

 private:
  const HexMap& map_;
};

TEST(Render, FramesOfARunWithTasksCarryEachRobotsPeriod) {
  Scenario s = testing::shipped("earthquake.yaml");
  s.render.every = 1;
  const HexMap map = build_map(s);
  PeriodTally tally(map);
  RunOptions o;
  o.frames = &tally;
  const RunResult r = testing::run(s, "gebea", o);
  ASSERT_TRUE(r.completed) << r.status;
  for (int p = 0; p < kPeriods; ++p) EXPECT_GT(tally.shown[p], 0) << period_name(static_cast<Period>(p));
  EXPECT_EQ(tally.solving_off_site, 0);
}

TEST(Render, ColoursAtRobotsAndCells) {
  const std::vector<std::uint8_t> rgba = drawn(small_frame(), 320, 240);
  ASSERT_EQ(rgba.size(), 320U * 240U * 4U);
  const Layout layout(320, 240, 5, 4);
  EXPECT_EQ(pixel_at(rgba, 320, layout.centre(1, 1)), palette::robot(Activity::Moving));
  EXPECT_EQ(pixel_at(rgba, 320, layout.centre(4, 0)), palette::robot(Activity::Exploring));
  EXPECT_EQ(pixel_at(rgba, 320, layout.centre(3, 2)), palette::explored);
  EXPECT_EQ(pixel_at(rgba, 320, layout.centre(4, 3)), palette::blocked);
  EXPECT_EQ(pixel_at(rgba, 320, layout.centre(0, 3)), palette::unknown);
  // Beside a robot on the exploring cell, the cell's own colour shows.
  const Vec2 c = layout.centre(4, 0);
  EXPECT_EQ(pixel_at(rgba, 320, {c.x, c.y + layout.cell_radius() * 0.75f}), palette::exploring);
  // The camera frames the map: every cell centre is on the canvas, below the overlay.
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 5; ++col) {
      const Vec2 p = layout.centre(col, row);
      EXPECT_GT(p.x, 0);
      EXPECT_LT(p.x, 320);
      EXPECT_GT(p.y, kOverlayHeight);
      EXPECT_LT(p.y, 240);
    }
}

TEST(Render, ReexplorationFailuresAndCrowdsAreShownAsSuch) {
  Frame f = small_frame();
  f.cells[2 * 5 + 0] = CellState::Reexploring;
  f.robots.push_back({3 * 5 + 1, Activity::Idle, true});       // failed
  const std::vector<std::uint8_t> rgba = drawn(f, 1280, 720);  // the default size: the legend fits
  const Layout layout(1280, 720, 5, 4);
  EXPECT_EQ(pixel_at(rgba, 1280, layout.centre(0, 2)), palette::reexploring);
  // A failed robot: a black square with a light outline, so that it shows on any cell.
  const Vec2 failed = layout.centre(1, 3);
  const float body = layout.cell_radius() * 0.5f;
  EXPECT_EQ(pixel_at(rgba, 1280, failed), palette::failed);
  // Squares stand on a corner at 45 degrees: half-widths 0.71 and 0.88 of their radii.
  EXPECT_EQ(pixel_at(rgba, 1280, {failed.x + body * 0.8f, failed.y}), palette::failed_outline);
  // The legend has a swatch of every cell colour, failed robots included.
  std::set<std::uint32_t> legend;
  for (int y = 26; y < 40; ++y)
    for (int x = 0; x < 1280; ++x) {
      const Rgb c = pixel_at(rgba, 1280, {static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f});
      legend.insert(static_cast<std::uint32_t>(c.r) << 16 | static_cast<std::uint32_t>(c.g) << 8 | c.b);
    }
  for (const Rgb c : {palette::unknown, palette::exploring, palette::explored, palette::reexploring})
    EXPECT_TRUE(legend.count(static_cast<std::uint32_t>(c.r) << 16 | static_cast<std::uint32_t>(c.g) << 8 | c.b))
        << int(c.r) << "," << int(c.g) << "," << int(c.b);
}

TEST(Render, CellsTooSmallForTextCarryNone) {
  // A city-sized map at 1280 x 720 (cells of about 3 pixels): a found task's crew label on every one
  // would cover the map. The same task on a small map is labelled.
  auto text_pixels_below_legend = [](const Frame& frame) {
    const std::vector<std::uint8_t> rgba = drawn(frame, 1280, 720);
    int n = 0;
    for (int y = 60; y < 720; ++y)
      for (int x = 0; x < 1280; ++x)
        n += pixel_at(rgba, 1280, {static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f}) == palette::text;
    return n;
  };
  Frame small = small_frame();
  small.tasks.push_back({7, TaskState::Found, 0, 2});
  EXPECT_GT(text_pixels_below_legend(small), 0);
  Frame city;
  city.width = 122;
  city.height = 150;
  city.cells.assign(122 * 150, CellState::Unknown);
  for (CellId c = 0; c < 122 * 150; c += 97) city.tasks.push_back({c, TaskState::Found, 0, 2});
  EXPECT_EQ(text_pixels_below_legend(city), 0);
}

TEST(Render, OnCellsTooSmallForTextARobotIsADotOfItsPeriodOrActivity) {
  // A city-sized map (cells of about 3 pixels) with three robot types: a robot is one colour, its
  // period while busy with a task, its activity otherwise; no type ring or period dot round it.
  Frame city;
  city.width = 122;
  city.height = 150;
  city.cells.assign(122 * 150, CellState::Explored);
  city.groups = {"fire_brigade", "police_force", "ambulance_team"};
  city.tasks.push_back({0, TaskState::Found, 0, 2});
  RobotMark planning{40 * 122 + 30, Activity::Moving};
  planning.period = Period::Planning;
  planning.group = 1;
  RobotMark exploring{90 * 122 + 80, Activity::Moving};
  exploring.group = 2;
  city.robots = {planning, exploring};
  const std::vector<std::uint8_t> rgba = drawn(city, 1280, 720);
  const Layout layout(1280, 720, 122, 150);
  EXPECT_EQ(pixel_at(rgba, 1280, layout.centre(30, 40)), palette::period(Period::Planning));
  EXPECT_EQ(pixel_at(rgba, 1280, layout.centre(80, 90)), palette::robot(Activity::Moving));
  for (int y = kOverlayHeight; y < 720; ++y)
    for (int x = 0; x < 1280; ++x)
      for (const int g : {1, 2})
        ASSERT_NE(pixel_at(rgba, 1280, {static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f}), palette::group(g))
            << "a type ring at " << x << "," << y;
  // The same robots on a small map: the planning robot's body is its activity, its period a dot.
  Frame small = small_frame();
  small.groups = city.groups;
  small.tasks.push_back({0, TaskState::Found, 0, 2});
  RobotMark on_small{7, Activity::Moving};
  on_small.period = Period::Planning;
  small.robots = {on_small};
  const std::vector<std::uint8_t> big = drawn(small, 1280, 720);
  const Layout small_layout(1280, 720, 5, 4);
  const Vec2 c = small_layout.centre(2, 1);
  EXPECT_EQ(pixel_at(big, 1280, c), palette::period(Period::Planning));
  EXPECT_EQ(pixel_at(big, 1280, {c.x + small_layout.cell_radius() * 0.45f, c.y}), palette::robot(Activity::Moving));
}

TEST(Render, RubbleAndLinksHaveLegendEntriesWhenTheFrameHasThem) {
  Frame f = small_frame();
  auto legend_has = [](const Frame& frame, Rgb colour) {
    const std::vector<std::uint8_t> rgba = drawn(frame, 1280, 720);
    for (int y = 26; y < 40; ++y)
      for (int x = 0; x < 1280; ++x)
        if (pixel_at(rgba, 1280, {static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f}) == colour) return true;
    return false;
  };
  EXPECT_FALSE(legend_has(f, palette::rubble));
  f.rubble.push_back({{0.0f, 0.0f}, {0.3f, 0.0f}, {0.0f, 0.3f}});
  f.robots.push_back({0, Activity::Idle, false});
  f.robots.push_back({1, Activity::Idle, false});
  f.links.push_back({0, 1});
  EXPECT_TRUE(legend_has(f, palette::rubble));
  EXPECT_TRUE(legend_has(f, palette::link));
}

// Keeps the last frame a run emits.
class LastFrame final : public FrameSink {
 public:
  void frame(const Frame& f) override {
    last = f;
    ++count;
  }
  Frame last;
  int count = 0;
};

TEST(Render, TheLastFrameOfACompleteRunShowsCellsExploredAgainAsSuch) {
  // blocked.yaml ends with robots exploring cells they had not heard were explored: every cell is
  // explored, so none of them may show as merely "exploring".
  LastFrame sink;
  RunOptions options;
  options.frames = &sink;
  const RunResult r = testing::run(testing::shipped("blocked.yaml"), "gebea", options);
  ASSERT_TRUE(r.completed);
  EXPECT_EQ(sink.last.explored_fraction, 1.0);
  EXPECT_EQ(sink.last.time, r.completion_time);
  const auto cells = sink.last.cells;
  EXPECT_EQ(std::count(cells.begin(), cells.end(), CellState::Exploring), 0);
  EXPECT_GT(std::count(cells.begin(), cells.end(), CellState::Reexploring), 0);
}

TEST(Render, CellIdsAreColRowInDigitsThatTellEightFromNine) {
  // A row of 10 cells: labels "8,0" and "9,0". In seven segments 8 has its bottom-left stroke, 9 not.
  Frame f;
  f.width = 10;
  f.height = 1;
  f.cells.assign(10, CellState::Unknown);
  auto canvas = make_offscreen_canvas(1280, 720);
  draw_frame(*canvas, f, "ids", true);
  std::vector<std::uint8_t> rgba;
  canvas->read(rgba);
  const Layout layout(1280, 720, 10, 1);
  const float height = std::max(5.0f, 1.5f * layout.cell_radius() / (0.7f * 3));  // as draw_frame sizes labels
  auto bottom_left = [&](int col) {
    const Vec2 c = layout.centre(col, 0);
    return pixel_at(rgba, 1280, {c.x - 0.35f * height * 3, c.y + 0.25f * height});
  };
  EXPECT_EQ(bottom_left(8), palette::text);
  EXPECT_EQ(bottom_left(9), palette::unknown);
}

TEST(Render, FramesAreValidPngsOfTheRequestedSize) {
  const fs::path dir = testing::scratch("frames");
  fs::create_directories(dir);
  {
    PngFrameRecorder rec(dir.string(), 200, 150, "t");
    rec.frame(small_frame());
    rec.frame(small_frame());
    EXPECT_EQ(rec.finish(), 2);
  }
  for (const char* name : {"frame_000000.png", "frame_000001.png"}) {
    int w = 0, h = 0, comp = 0;
    ASSERT_EQ(stbi_info((dir / name).c_str(), &w, &h, &comp), 1) << name;
    EXPECT_EQ(w, 200);
    EXPECT_EQ(h, 150);
  }
  EXPECT_FALSE(fs::exists(dir / "frame_000002.png"));
}

TEST(Render, AFrameThatCannotBeWrittenFailsTheRecordingByName) {
  // Drawn on one thread and encoded on another: the encoder's failure reaches the run all the same.
  const fs::path file = testing::scratch("frames_nowhere") / "a_file";
  fs::create_directories(file.parent_path());
  std::ofstream(file) << "not a directory";
  PngFrameRecorder rec((file / "frames").string(), 200, 150, "t");
  try {
    for (int i = 0; i < 8; ++i) rec.frame(small_frame());
    rec.finish();
    FAIL() << "the recording went through";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("a_file/frames"), std::string::npos) << e.what();
  }
}

TEST(Render, RunWritesFramesOnlyWhenAsked) {
  const std::string bin = HEXSWARM_BINARY, scenario = std::string(HEXSWARM_SOURCE_DIR) + "/scenarios/paper_fig4.yaml";
  const fs::path with = testing::scratch("with_frames");
  const fs::path without = testing::scratch("without_frames");
  ASSERT_EQ(
      std::system((bin + " run " + scenario + " --frames --set render.every=100 --set render.size=[320,200] --out " +
                   with.string() + " > /dev/null")
                      .c_str()),
      0);
  ASSERT_EQ(std::system((bin + " run " + scenario + " --out " + without.string() + " > /dev/null").c_str()), 0);
  EXPECT_FALSE(fs::exists(without / "frames"));
  EXPECT_FALSE(fs::exists(with / ".frames.tmp"));
  int count = 0;
  for (const auto& e : fs::directory_iterator(with / "frames")) {
    if (e.path().filename() == "frames.csv") continue;
    int w = 0, h = 0, comp = 0;
    ASSERT_EQ(stbi_info(e.path().c_str(), &w, &h, &comp), 1);
    EXPECT_EQ(w, 320);
    EXPECT_EQ(h, 200);
    ++count;
  }
  // Steps 0 (the start, as coverage.csv's row 0), 100, 200, ... and the final state: the paper run
  // takes over 600 steps. frames.csv says each frame's step.
  EXPECT_GE(count, 7);
  std::ifstream times(with / "frames" / "frames.csv");
  std::string line;
  std::getline(times, line);
  EXPECT_EQ(line, "frame,time");
  std::vector<std::string> rows;
  while (std::getline(times, line)) rows.push_back(line);
  ASSERT_EQ(static_cast<int>(rows.size()), count);
  EXPECT_EQ(rows[0], "0,0");
  EXPECT_EQ(rows[1], "1,100");
  EXPECT_EQ(rows[2], "2,200");
  const auto summary = nlohmann::json::parse(std::ifstream(with / "summary.json"));
  EXPECT_EQ(rows.back(), std::to_string(count - 1) + "," + std::to_string(summary["completion_time"].get<int>()));
}

TEST(Render, CoverageChartShowsEachStrategy) {
  // Plain series, as the command line builds them from a comparison's bands: one fast, one slow.
  std::vector<CoverageSeries> series(2);
  for (int t = 0; t <= 400; ++t) {
    const double fast = std::min(1.0, t / 200.0), slow = t / 400.0;
    series[0].band.mean.push_back(fast);
    series[0].band.low.push_back(fast * 0.9);
    series[0].band.high.push_back(std::min(1.0, fast * 1.1));
    series[1].band.mean.push_back(slow);
    series[1].band.low.push_back(slow * 0.9);
    series[1].band.high.push_back(std::min(1.0, slow * 1.1));
  }
  series[0].name = "fast";
  series[1].name = "slow";
  auto canvas = make_offscreen_canvas(640, 360);
  draw_coverage_chart(*canvas, series, "chart");
  std::vector<std::uint8_t> rgba;
  canvas->read(rgba);
  int seen[2] = {0, 0};
  for (std::size_t i = 0; i + 3 < rgba.size(); i += 4)
    for (int k = 0; k < 2; ++k)
      seen[k] += Rgb{rgba[i], rgba[i + 1], rgba[i + 2]} == series_colour(static_cast<std::size_t>(k));
  EXPECT_GT(seen[0], 200);  // each strategy's line is drawn in its colour
  EXPECT_GT(seen[1], 200);
}

}  // namespace
TEST(Charts, ARatiosHeatMapIsWhiteAtOneBlueBelowAndRedAbove) {
  const Rgb white{255, 255, 255};
  const Rgb one = heat_map_colour(1.0, 0.9, 1.12, true);
  EXPECT_EQ(one.r, white.r);
  EXPECT_EQ(one.g, white.g);
  EXPECT_EQ(one.b, white.b);
  const Rgb above = heat_map_colour(1.12, 0.9, 1.12, true), below = heat_map_colour(0.9, 0.9, 1.12, true);
  EXPECT_GT(above.r, above.b);  // slower than the other strategy: red
  EXPECT_GT(below.b, below.r);  // faster: blue
  // On a log scale: 1.25 and 0.8 are as far from white.
  const Rgb far_up = heat_map_colour(1.25, 0.8, 1.25, true), far_down = heat_map_colour(0.8, 0.8, 1.25, true);
  EXPECT_EQ(255 - far_up.b, 255 - far_down.r);  // the channels both palettes take to 40
  // Not a ratio: white at the lowest value.
  const Rgb low = heat_map_colour(1.2, 1.2, 3.0, false);
  EXPECT_EQ(low.r + low.g + low.b, 3 * 255);
}

// Whether a column of the chart, between its title and its axis, holds the first series' colour.
bool column_has_series(const AxisChart& chart, int x) {
  auto canvas = make_offscreen_canvas(1280, 720);
  draw_axis_chart(*canvas, chart);
  std::vector<std::uint8_t> rgba;
  canvas->read(rgba);
  const Rgb s = series_colour(0);
  for (int y = 90; y < 630; ++y) {
    const Rgb p = pixel_at(rgba, 1280, {static_cast<float>(x), static_cast<float>(y)});
    if (std::abs(p.r - s.r) + std::abs(p.g - s.g) + std::abs(p.b - s.b) < 30) return true;
  }
  return false;
}

TEST(Charts, ACategoricalAxisIsDrawnAsCategoriesANumericOneByValue) {
  AxisChart chart;
  chart.axis = "comm.share";
  chart.metric = "completion / lower bound";
  chart.values = {"network", "global"};
  chart.series = {AxisSeries{"gebea", {1.0, 3.0}, {0.1, 0.1}}};
  EXPECT_FALSE(numeric_axis(chart.values));
  // Between two categories, no line that would read as a slope.
  EXPECT_FALSE(column_has_series(chart, 670));
  chart.values = {"5", "10"};
  EXPECT_TRUE(numeric_axis(chart.values));
  EXPECT_TRUE(column_has_series(chart, 670));
  // Numbers by their size: 5, 10, 20, 40 are not evenly spaced.
  const std::vector<float> at = axis_positions({"5", "10", "20", "40"}, 0, 350);
  EXPECT_FLOAT_EQ(at[1], 50);
  EXPECT_FLOAT_EQ(at[2], 150);
  EXPECT_FLOAT_EQ(at[3], 350);
}

}  // namespace hexswarm::render
