#include "hexswarm/render/scene.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>

namespace hexswarm::render {
namespace {

constexpr float kSqrt3 = 1.7320508f;
constexpr float kPi = 3.14159265f;

Rgb cell_colour(CellState s) {
  switch (s) {
    case CellState::Unknown:
      return palette::unknown;
    case CellState::Exploring:
      return palette::exploring;
    case CellState::Explored:
      return palette::explored;
    case CellState::Blocked:
      return palette::blocked;
    case CellState::Reexploring:
      return palette::reexploring;
  }
  return palette::unknown;
}

// A filled polygon of `sides` corners around c as a triangle fan; corner 0 at `phase` radians.
void polygon(std::vector<Vec2>& v, std::vector<Rgb>& cs, Vec2 c, float radius, int sides, float phase, Rgb colour) {
  const float step = 2 * kPi / static_cast<float>(sides);
  for (int i = 0; i < sides; ++i) {
    const float a0 = phase + step * static_cast<float>(i), a1 = a0 + step;
    v.push_back(c);
    v.push_back({c.x + radius * std::cos(a0), c.y + radius * std::sin(a0)});
    v.push_back({c.x + radius * std::cos(a1), c.y + radius * std::sin(a1)});
    cs.insert(cs.end(), 3, colour);
  }
}

// Digits (and commas) drawn as seven-segment glyphs of `height` pixels, each 0.7 of it wide with the
// gap, top-left corner at `at`, as line segments.
void segment_digits(std::vector<Vec2>& v, std::vector<Rgb>& cs, Vec2 at, const std::string& text, float height,
                    Rgb colour) {
  // Segments a (top), b (top right), c (bottom right), d (bottom), e (bottom left), f (top left), g (middle).
  static const std::uint8_t kDigits[10] = {0x3f, 0x06, 0x5b, 0x4f, 0x66, 0x6d, 0x7d, 0x07, 0x7f, 0x6f};
  const float w = 0.5f * height, h = height, half = height / 2;
  float x = at.x;
  for (const char ch : text) {
    auto line = [&](float x0, float y0, float x1, float y1) {
      v.push_back({x + x0, at.y + y0});
      v.push_back({x + x1, at.y + y1});
      cs.insert(cs.end(), 2, colour);
    };
    if (ch >= '0' && ch <= '9') {
      const std::uint8_t m = kDigits[ch - '0'];
      if (m & 0x01) line(0, 0, w, 0);
      if (m & 0x02) line(w, 0, w, half);
      if (m & 0x04) line(w, half, w, h);
      if (m & 0x08) line(0, h, w, h);
      if (m & 0x10) line(0, half, 0, h);
      if (m & 0x20) line(0, 0, 0, half);
      if (m & 0x40) line(0, half, w, half);
    } else if (ch == ',') {
      line(0.1f * w, 0.85f * h, 0, 1.1f * h);
    }
    x += 0.7f * height;
  }
}

}  // namespace

Rgb palette::task(TaskState s) {
  switch (s) {
    case TaskState::Hidden:
      return {120, 120, 130};  // not found yet: a faint ring
    case TaskState::Found:
      return {235, 50, 50};
    case TaskState::Solved:
      return {60, 120, 255};
    case TaskState::Unsolvable:
      return {0, 0, 0};
  }
  return {235, 50, 50};
}

Rgb palette::group(int g) {
  static constexpr Rgb kColours[] = {{255, 215, 0}, {0, 200, 200}, {200, 120, 255}, {255, 140, 0}, {120, 220, 80}};
  return kColours[static_cast<std::size_t>(g) % std::size(kColours)];
}

Rgb palette::robot(Activity a) {
  switch (a) {
    case Activity::Idle:
      return {245, 245, 245};
    case Activity::Exploring:
      return {255, 110, 40};
    case Activity::Moving:
      return {80, 170, 255};
    case Activity::Waiting:
      return {230, 60, 160};
  }
  return {245, 245, 245};
}

Rgb palette::period(Period p) {
  switch (p) {
    case Period::Exploring:
      return robot(Activity::Exploring);
    case Period::Arriving:
      return {255, 250, 120};
    case Period::Planning:
      return {255, 40, 40};
    case Period::Approaching:
      return {90, 255, 140};
    case Period::Solving:
      return {40, 60, 255};
  }
  return robot(Activity::Exploring);
}

Layout::Layout(int canvas_width, int canvas_height, int map_width, int map_height) {
  // A pointy-top hexagon of circumradius 1: centres sqrt(3) apart in a row, rows 1.5 apart, odd rows
  // shifted by half a cell.
  const float extent_x = kSqrt3 * (static_cast<float>(map_width) + 0.5f);
  const float extent_y = 1.5f * static_cast<float>(map_height - 1) + 2.0f;
  const float margin = 8;
  const float avail_w = static_cast<float>(canvas_width) - 2 * margin;
  const float avail_h = static_cast<float>(canvas_height - kOverlayHeight) - 2 * margin;
  scale_ = std::max(0.01f, std::min(avail_w / extent_x, avail_h / extent_y));
  x0_ = margin + (avail_w - extent_x * scale_) / 2;
  y0_ = static_cast<float>(kOverlayHeight) + margin + (avail_h - extent_y * scale_) / 2;
}

Vec2 Layout::centre(int col, int row) const {
  const float x = kSqrt3 * (static_cast<float>(col) + 0.5f * static_cast<float>(row & 1)) + kSqrt3 / 2;
  const float y = 1.5f * static_cast<float>(row) + 1.0f;
  return {x0_ + x * scale_, y0_ + y * scale_};
}

Vec2 Layout::point(float x, float y) const { return {x0_ + (x + kSqrt3 / 2) * scale_, y0_ + (y + 1.0f) * scale_}; }

namespace {

// A frame laid out on a canvas: where each cell and robot is drawn, and at which sizes.
struct Placement {
  const Frame& f;
  Layout layout;
  float r;  // a cell's radius in pixels
  Placement(const Canvas& canvas, const Frame& frame)
      : f(frame), layout(canvas.width(), canvas.height(), frame.width, frame.height), r(layout.cell_radius()) {}
  Vec2 centre_of(CellId c) const { return layout.centre(c % f.width, c / f.width); }
  // Where a robot is drawn: its body's pose at the motion level, its cell's centre at the grid level.
  Vec2 robot_at(const RobotMark& m) const { return m.placed ? layout.point(m.x, m.y) : centre_of(m.cell); }
  // Whether a cell is large enough for text of its own (a crew, a count, its id): below about 10 pixels
  // (a city such as Sakae at 1280 x 720) labels would cover the map and say nothing legible.
  bool labels_fit() const { return r >= kSmallestLabelledCell; }
  static constexpr float kSmallestLabelledCell = 10.0f;
};

// A ring of 12 segments round `c`, as line pairs.
void ring(std::vector<Vec2>& v, std::vector<Rgb>& cs, Vec2 c, float radius, Rgb colour) {
  for (int i = 0; i < 12; ++i) {
    const float a0 = 2 * kPi * static_cast<float>(i) / 12, a1 = 2 * kPi * static_cast<float>(i + 1) / 12;
    v.push_back({c.x + radius * std::cos(a0), c.y + radius * std::sin(a0)});
    v.push_back({c.x + radius * std::cos(a1), c.y + radius * std::sin(a1)});
    cs.insert(cs.end(), 2, colour);
  }
}

Rgb fire_colour(FireMark m) {
  switch (m) {
    case FireMark::Burning:
      return palette::burning;
    case FireMark::PutOut:
      return palette::put_out;
    case FireMark::BurntOut:
      return palette::burnt_out;
    case FireMark::None:
      break;
  }
  return palette::unknown;
}

// Cells in their state's colour, a building's fire as a hexagon inside it, and rubble.
void draw_cells_and_rubble(Canvas& canvas, const Placement& p) {
  std::vector<Vec2> v;
  std::vector<Rgb> cs;
  v.reserve(p.f.cells.size() * 18);
  cs.reserve(p.f.cells.size() * 18);
  // A gap between cells outlines each; on cells of a few pixels the gaps would be a moire over the map.
  const float fill = p.labels_fit() ? 0.94f : 1.0f;
  for (CellId c = 0; c < static_cast<CellId>(p.f.cells.size()); ++c)
    polygon(v, cs, p.centre_of(c), p.r * fill, 6, -kPi / 2, cell_colour(p.f.cells[c]));
  for (CellId c = 0; c < static_cast<CellId>(p.f.fire.size()); ++c)
    if (p.f.fire[c] != FireMark::None) polygon(v, cs, p.centre_of(c), p.r * 0.7f, 6, -kPi / 2, fire_colour(p.f.fire[c]));
  for (const Outline& o : p.f.rubble)
    for (std::size_t i = 1; i + 1 < o.size(); ++i) {
      for (const std::size_t k : {std::size_t{0}, i, i + 1}) v.push_back(p.layout.point(o[k].first, o[k].second));
      cs.insert(cs.end(), 3, palette::rubble);
    }
  canvas.triangles(v, cs);
}

// A rectangle as two triangles.
void box(std::vector<Vec2>& v, std::vector<Rgb>& cs, Vec2 a, Vec2 b, Rgb colour) {
  for (const Vec2 q : {a, Vec2{b.x, a.y}, b, a, b, Vec2{a.x, b.y}}) v.push_back(q);
  cs.insert(cs.end(), 6, colour);
}

// Tasks: a ring inside the cell, coloured by state, with the crew on site out of the crew needed; below
// a buried civilian's ring, a bar of its hit points left.
void draw_tasks(Canvas& canvas, const Placement& p) {
  std::vector<Vec2> v;
  std::vector<Rgb> cs;
  for (const TaskMark& m : p.f.tasks) {
    // A fire nobody has seen yet is its building's flames alone: a grey ring on each would hide them.
    const bool unseen_fire = m.state == TaskState::Hidden && !p.f.fire.empty() && p.f.fire[m.cell] == FireMark::Burning;
    if (!unseen_fire) ring(v, cs, p.centre_of(m.cell), 0.75f * p.r, palette::task(m.state));
  }
  if (!v.empty()) canvas.lines(v, cs, std::max(1.5f, p.r * 0.15f));
  std::vector<Vec2> bars;
  std::vector<Rgb> bar_colours;
  for (const TaskMark& m : p.f.tasks) {
    if (m.health < 0) continue;
    const Vec2 c = p.centre_of(m.cell);
    const float half = 0.7f * p.r, top = c.y + 0.8f * p.r, bottom = top + std::max(2.0f, 0.2f * p.r);
    const float split = c.x - half + 2 * half * std::clamp(m.health, 0.0f, 1.0f);
    box(bars, bar_colours, {c.x - half, top}, {c.x + half, bottom}, palette::health_lost);
    box(bars, bar_colours, {c.x - half, top}, {split, bottom}, palette::health);
  }
  if (!bars.empty()) canvas.triangles(bars, bar_colours);
  for (const TaskMark& m : p.f.tasks) {
    if (m.state != TaskState::Found || !p.labels_fit()) continue;
    const Vec2 c = p.centre_of(m.cell);
    const std::string crew = std::to_string(m.crew_on_site) + "/" + std::to_string(m.needs);
    canvas.text(c.x - 0.6f * p.r, c.y + 0.45f * p.r, crew, std::max(1.0f, p.r / 12), palette::text);
  }
}

void draw_links(Canvas& canvas, const Placement& p) {
  std::vector<Vec2> v;
  std::vector<Rgb> cs;
  for (const auto& [a, b] : p.f.links) {
    v.push_back(p.robot_at(p.f.robots[a]));
    v.push_back(p.robot_at(p.f.robots[b]));
    cs.insert(cs.end(), 2, palette::link);
  }
  canvas.lines(v, cs, std::max(1.0f, p.r * 0.12f));
}

// On cells too small for labels a robot is a dot of a few pixels, which shows one colour: its period
// while it is busy with a task, its activity otherwise. Types and the period's rimmed dot would be
// rings a pixel wide, unreadable.
void draw_robot_dots(Canvas& canvas, const Placement& p) {
  std::vector<Vec2> v;
  std::vector<Rgb> cs;
  const float body = std::max(p.r * 0.5f, 2.5f);
  for (const RobotMark& m : p.f.robots) {
    if (m.failed) {
      polygon(v, cs, p.robot_at(m), body * 1.25f, 4, 0.785f, palette::failed_outline);
      polygon(v, cs, p.robot_at(m), body, 4, 0.785f, palette::failed);
      continue;
    }
    const Rgb colour = m.period == Period::Exploring ? palette::robot(m.activity) : palette::period(m.period);
    polygon(v, cs, p.robot_at(m), body, 12, 0.785f, colour);
  }
  canvas.triangles(v, cs);
}

void draw_robots(Canvas& canvas, const Placement& p) {
  if (!p.labels_fit()) {
    draw_robot_dots(canvas, p);
    return;
  }
  const Frame& f = p.f;
  std::vector<Vec2> v;
  std::vector<Rgb> cs;
  // At the motion level bodies are drawn to scale, but never below 4 pixels, so that their state reads;
  // an enlarged body gets a ring at its true size.
  const float true_body = f.robot_radius > 0 ? p.r * f.robot_radius : 0;
  const float body = f.robot_radius > 0 ? std::max(true_body, 4.0f) : p.r * 0.5f;
  // Several robot types: a ring in the type's colour under each robot's body.
  if (f.groups.size() > 1)
    for (const RobotMark& m : f.robots)
      if (!m.failed) polygon(v, cs, p.robot_at(m), body * 1.35f, 12, 0.785f, palette::group(m.group));
  for (const RobotMark& m : f.robots) {
    if (m.failed) polygon(v, cs, p.robot_at(m), body * 1.25f, 4, 0.785f, palette::failed_outline);
    polygon(v, cs, p.robot_at(m), body, m.failed ? 4 : 12, 0.785f,
            m.failed ? palette::failed : palette::robot(m.activity));
  }
  // A robot busy with a task: its period as a dot in a dark rim, so that it reads on any body colour.
  for (const RobotMark& m : f.robots) {
    if (m.failed || m.period == Period::Exploring) continue;
    polygon(v, cs, p.robot_at(m), body * 0.75f, 12, 0.785f, palette::background);
    polygon(v, cs, p.robot_at(m), body * 0.6f, 12, 0.785f, palette::period(m.period));
  }
  canvas.triangles(v, cs);
  // Headings, at the motion level: a dark line from the body's centre to its front.
  v.clear();
  cs.clear();
  for (const RobotMark& m : f.robots) {
    if (!m.placed || m.failed) continue;
    const Vec2 c = p.robot_at(m);
    v.push_back(c);
    v.push_back({c.x + body * std::cos(m.heading), c.y + body * std::sin(m.heading)});
    cs.insert(cs.end(), 2, palette::background);
  }
  if (!v.empty()) canvas.lines(v, cs, std::max(1.0f, body * 0.25f));
  if (true_body > 0 && true_body < body) {  // the true size, where the drawing enlarged it
    v.clear();
    cs.clear();
    for (const RobotMark& m : f.robots) ring(v, cs, p.robot_at(m), true_body, palette::background);
    canvas.lines(v, cs, 1.0f);
  }
  // At the grid level robots on one cell are drawn on top of each other: the cell says how many.
  if (f.robot_radius <= 0) {
    std::map<CellId, int> on_cell;
    for (const RobotMark& m : f.robots) ++on_cell[m.cell];
    for (const auto& [cell, count] : on_cell) {
      if (count < 2) continue;
      const Vec2 c = p.centre_of(cell);
      canvas.text(c.x + 0.35f * p.r, c.y - 0.9f * p.r, std::to_string(count), std::max(1.0f, p.r / 10), palette::text);
    }
  }
}

// Each cell as "col,row", the way scenarios name cells, in seven-segment digits: stb_easy_font's small 8
// and 9 look alike, these do not. The longest label fits into 1.5 cell radii (a cell is 1.73 wide); every
// label is drawn at that size.
void draw_cell_ids(Canvas& canvas, const Placement& p) {
  const Frame& f = p.f;
  const std::size_t longest = std::to_string(f.width - 1).size() + 1 + std::to_string(f.height - 1).size();
  const float height = std::max(5.0f, 1.5f * p.r / (0.7f * static_cast<float>(longest)));
  std::vector<Vec2> v;
  std::vector<Rgb> cs;
  for (CellId c = 0; c < static_cast<CellId>(f.cells.size()); ++c) {
    const std::string id = std::to_string(c % f.width) + "," + std::to_string(c / f.width);
    const Vec2 at = p.centre_of(c);
    segment_digits(v, cs, {at.x - 0.35f * height * static_cast<float>(id.size()), at.y - height / 2}, id, height,
                   palette::text);
  }
  canvas.lines(v, cs, std::max(1.0f, height / 9));
}

void draw_header(Canvas& canvas, const Frame& f, const std::string& title) {
  const auto failed = std::count_if(f.robots.begin(), f.robots.end(), [](const RobotMark& m) { return m.failed; });
  char when[64];
  if (f.seconds >= 0)
    std::snprintf(when, sizeof when, "step %d (%.1f s)", f.time, f.seconds);
  else
    std::snprintf(when, sizeof when, "step %d", f.time);
  char line[320];
  std::snprintf(line, sizeof line, "%s   %s   explored %.1f%%   networks %d   robots %zu   failed %td", title.c_str(),
                when, f.explored_fraction * 100, f.networks, f.robots.size(), failed);
  canvas.text(10, 6, line, 2.0f, palette::text);
}

struct LegendEntry {
  std::string label;
  Rgb colour;
  bool robot, outlined;
  bool heading = false;  // a group's name: its text alone, no swatch
};

// A legend line: a swatch of each colour and mark, then its name in light text, legible on the
// background. A line that would not fit the canvas is drawn smaller, down to two thirds of its size.
void legend_line(Canvas& canvas, std::vector<Vec2>& sv, std::vector<Rgb>& scs, float y,
                 const std::vector<LegendEntry>& entries) {
  // An entry is a swatch and gaps of 30 pixels at full size, and 6.3 pixels a letter per unit of scale;
  // all of it is proportional to the scale, so the full-size width says what scale fits.
  float full = 0;
  for (const LegendEntry& e : entries) full += 30 + 6.3f * 1.5f * static_cast<float>(e.label.size());
  const float room = static_cast<float>(canvas.width()) - 20;
  const float scale = full > 0 ? std::max(1.0f, std::min(1.5f, 1.5f * room / full)) : 1.5f;
  const float k = scale / 1.5f;  // swatches and gaps shrink with the text
  float at = 10;
  for (const LegendEntry& e : entries) {
    if (e.heading) {
      canvas.text(at, y, e.label, scale, palette::heading);
      at += 14 * k + 6.3f * scale * static_cast<float>(e.label.size());
      continue;
    }
    const Vec2 c{at + 6 * k, y + 6 * k};
    if (e.outlined) polygon(sv, scs, c, 7.5f * k, e.robot ? 12 : 4, 0.785f, palette::failed_outline);
    polygon(sv, scs, c, 6 * k, e.robot ? 12 : 4, 0.785f, e.colour);
    canvas.text(at + 16 * k, y, e.label, scale, palette::text);
    at += (16 + 14) * k + 6.3f * scale * static_cast<float>(e.label.size());
  }
}

// The buildings' fire states, when the frame has a fire.
std::vector<LegendEntry> fire_entries(const Frame& f) {
  if (f.fire.empty()) return {};
  return {{"burning", palette::burning, false, false},
          {"put out", palette::put_out, false, false},
          {"burnt out", palette::burnt_out, false, true}};
}

// The tasks' states, the first named with `first_prefix` (the group's name where no heading says it), and
// the civilians' health bar when the frame has rescues.
std::vector<LegendEntry> task_entries(const char* first_prefix, const Frame& f) {
  std::vector<LegendEntry> entries;
  for (const auto& [label, state] : {std::pair{"hidden", TaskState::Hidden},
                                     {"found", TaskState::Found},
                                     {"solved", TaskState::Solved},
                                     {"unsolvable", TaskState::Unsolvable}})
    entries.push_back({(state == TaskState::Hidden ? first_prefix : "") + std::string(label), palette::task(state), false,
                       state == TaskState::Unsolvable});
  if (std::any_of(f.tasks.begin(), f.tasks.end(), [](const TaskMark& m) { return m.health >= 0; }))
    entries.push_back({"civilian's health", palette::health, false, false});
  return entries;
}

// Every period but exploring, which robots show by their activity.
std::vector<LegendEntry> period_entries(const char* first_prefix) {
  std::vector<LegendEntry> entries;
  for (int i = 1; i < kPeriods; ++i) {
    const auto period = static_cast<Period>(i);
    entries.push_back({(period == Period::Arriving ? first_prefix : "") + std::string(period_name(period)),
                       palette::period(period), true, false});
  }
  return entries;
}

// The legend of a map whose cells are too small for labels, as its robots are drawn there (see
// draw_robot_dots): cells and tasks on one line, robots on the other, each group under its name.
void draw_compact_legend(Canvas& canvas, const Frame& f) {
  std::vector<Vec2> sv;
  std::vector<Rgb> scs;
  std::vector<LegendEntry> places = {{"cells", {}, false, false, true},
                                     {"unknown", palette::unknown, false, true},
                                     {"being explored", palette::exploring, false, false},
                                     {"explored", palette::explored, false, false},
                                     {"again", palette::reexploring, false, false},
                                     {"blocked", palette::blocked, false, false}};
  if (!f.rubble.empty()) places.push_back({"rubble", palette::rubble, false, false});
  for (const LegendEntry& e : fire_entries(f)) places.push_back(e);
  if (!f.tasks.empty()) {
    places.push_back({"   tasks", {}, false, false, true});
    for (const LegendEntry& e : task_entries("", f)) places.push_back(e);
  }
  legend_line(canvas, sv, scs, 26, places);
  std::vector<LegendEntry> robots = {{"robots", {}, false, false, true},
                                     {"idle", palette::robot(Activity::Idle), true, false},
                                     {"moving", palette::robot(Activity::Moving), true, false},
                                     {"exploring", palette::robot(Activity::Exploring), true, false},
                                     {"waiting", palette::robot(Activity::Waiting), true, false},
                                     {"failed", palette::failed, false, true}};
  if (!f.tasks.empty())
    for (const LegendEntry& e : period_entries("on a task: ")) robots.push_back(e);
  if (!f.links.empty()) robots.push_back({"radio link", palette::link, false, false});
  legend_line(canvas, sv, scs, 44, robots);
  canvas.triangles(sv, scs);
}

void draw_legend(Canvas& canvas, const Frame& f) {
  std::vector<Vec2> sv;
  std::vector<Rgb> scs;
  // One entry a meaning: a cell being explored and a robot exploring are told apart by their words.
  std::vector<LegendEntry> first = {{"cell unknown", palette::unknown, false, true},
                                    {"being explored", palette::exploring, false, false},
                                    {"explored", palette::explored, false, false},
                                    {"explored again", palette::reexploring, false, false},
                                    {"blocked", palette::blocked, false, false}};
  if (!f.rubble.empty()) first.push_back({"rubble", palette::rubble, false, false});
  for (const LegendEntry& e : fire_entries(f)) first.push_back(e);
  for (const LegendEntry& e : std::vector<LegendEntry>{{"robot idle", palette::robot(Activity::Idle), true, false},
                                                       {"moving", palette::robot(Activity::Moving), true, false},
                                                       {"exploring", palette::robot(Activity::Exploring), true, false},
                                                       {"waiting", palette::robot(Activity::Waiting), true, false},
                                                       {"failed", palette::failed, false, true}})
    first.push_back(e);
  if (!f.links.empty()) first.push_back({"radio link", palette::link, false, false});
  legend_line(canvas, sv, scs, 26, first);
  // The third line: the robot types, then the tasks' states and the sub-task periods.
  std::vector<LegendEntry> third;
  if (f.groups.size() > 1)
    for (std::size_t g = 0; g < f.groups.size(); ++g)
      third.push_back({"type " + f.groups[g], palette::group(static_cast<int>(g)), true, false});
  if (!f.tasks.empty()) {
    for (const LegendEntry& e : task_entries("task ", f)) third.push_back(e);
    for (const LegendEntry& e : period_entries("period ")) third.push_back(e);
  }
  legend_line(canvas, sv, scs, 44, third);
  canvas.triangles(sv, scs);
}

}  // namespace

void draw_frame(Canvas& canvas, const Frame& f, const std::string& title, bool cell_ids) {
  canvas.clear(palette::background);
  const Placement p(canvas, f);
  draw_cells_and_rubble(canvas, p);
  draw_tasks(canvas, p);
  draw_links(canvas, p);
  draw_robots(canvas, p);
  if (cell_ids && p.labels_fit()) draw_cell_ids(canvas, p);
  draw_header(canvas, f, title);
  if (p.labels_fit())
    draw_legend(canvas, f);
  else
    draw_compact_legend(canvas, f);
}

PngFrameRecorder::PngFrameRecorder(const std::string& dir, int width, int height, std::string title, bool cell_ids)
    : title_(std::move(title)),
      cell_ids_(cell_ids),
      dir_(dir),
      sequence_(dir),
      // A few frames wait at most: each holds the map's cells, and the run is not to get far ahead. The
      // canvas is made on the drawing thread: a GL context is current on the thread that made it.
      drawing_(
          4, [this](Frame& f) { draw(f); }, [this, width, height] { canvas_ = make_offscreen_canvas(width, height); }) {}

void PngFrameRecorder::frame(const Frame& f) {
  if (times_.empty()) times_ = f.seconds >= 0 ? "frame,time,seconds\n" : "frame,time\n";
  times_ += std::to_string(queued_++) + "," + std::to_string(f.time);
  if (f.seconds >= 0) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, ",%.3f", f.seconds);
    times_ += seconds;
  }
  times_ += "\n";
  Frame copy = f;
  copy.knowledge = nullptr;  // valid only during this call; frames draw no beliefs
  drawing_.push(std::move(copy));
}

void PngFrameRecorder::draw(Frame& f) {
  draw_frame(*canvas_, f, title_, cell_ids_);
  std::vector<std::uint8_t> pixels = sequence_.buffer();
  canvas_->read(pixels);
  sequence_.push(std::move(pixels), canvas_->width(), canvas_->height());
}

int PngFrameRecorder::finish() {
  drawing_.finish();
  sequence_.finish();
  const std::string path = dir_ + "/frames.csv";
  std::FILE* out = std::fopen(path.c_str(), "wb");
  if (!out) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  const bool written = std::fwrite(times_.data(), 1, times_.size(), out) == times_.size();
  if (std::fclose(out) != 0 || !written) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  return sequence_.written();
}

}  // namespace hexswarm::render
