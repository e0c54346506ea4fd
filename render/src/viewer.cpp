#include "hexswarm/render/viewer.hpp"

#include "hexswarm/render/scene.hpp"

namespace hexswarm::render {
namespace {

std::string rgb(Rgb c) {
  return "[" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + "]";
}

template <class F>
std::string list(int n, F&& colour) {
  std::string out = "[";
  for (int i = 0; i < n; ++i) out += (i ? ", " : "") + rgb(colour(i));
  return out + "]";
}

}  // namespace

const ViewerAsset* viewer_asset(const std::string& name) {
  for (const ViewerAsset& a : viewer_assets())
    if (a.name == name) return &a;
  return nullptr;
}

std::string palette_script() {
  // Indexed as the trace numbers them (docs/trace.md): cell states, activities, periods, task states.
  const Rgb cells[] = {palette::unknown, palette::exploring, palette::explored, palette::blocked, palette::reexploring};
  return "const PALETTE = {\n  background: " + rgb(palette::background) +
         ",\n  cells: " + list(5, [&](int i) { return cells[i]; }) +
         ",\n  activity: " + list(4, [](int i) { return palette::robot(static_cast<Activity>(i)); }) +
         ",\n  period: " + list(5, [](int i) { return palette::period(static_cast<Period>(i)); }) +
         ",\n  task: " + list(4, [](int i) { return palette::task(static_cast<TaskState>(i)); }) +
         ",\n  group: " + list(5, [](int i) { return palette::group(i); }) + ",\n  link: " + rgb(palette::link) +
         ",\n  failed: " + rgb(palette::failed) + ",\n  rubble: " + rgb(palette::rubble) +
         ",\n  text: " + rgb(palette::text) + ",\n  health: " + rgb(palette::health) +
         ",\n  health_lost: " + rgb(palette::health_lost) + ",\n  fire: [" + rgb(palette::unknown) + ", " +
         rgb(palette::burning) + ", " + rgb(palette::put_out) + ", " + rgb(palette::burnt_out) + "]\n};\n";
}

}  // namespace hexswarm::render
