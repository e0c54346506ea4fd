// An imported map as a scenario file (docs/scenario-keys.md): flow-style lists so that a city of a
// hundred robots and tasks stays readable, the terrain as its rows of characters.
#include <iomanip>
#include <numbers>
#include <sstream>

#include "hexswarm/io/imported_map.hpp"

namespace hexswarm {
namespace {

std::string cell(Offset o) { return "[" + std::to_string(o.col) + ", " + std::to_string(o.row) + "]"; }

std::string needs(const std::vector<std::pair<std::string, int>>& crew) {
  std::string out = "{";
  for (std::size_t i = 0; i < crew.size(); ++i) out += (i ? ", " : "") + crew[i].first + ": " + std::to_string(crew[i].second);
  return out + "}";
}

// A YAML key for a legend character: quoted, since '.', '#' and others mean something to YAML.
std::string symbol_key(char c) { return std::string("'") + c + "'"; }

}  // namespace

std::string scenario_text(const ImportedMap& city, const std::vector<std::string>& provenance) {
  std::ostringstream os;
  for (const std::string& line : provenance) os << "# " << line << "\n";
  os << "#\n# What the import noted:\n";
  if (city.notes.empty()) os << "#   nothing\n";
  for (const std::string& note : city.notes) os << "#   " << note << "\n";
  for (const std::string& line : city.summary) os << "# " << line << "\n";
  os << "name: " << city.name << "\n";
  os << "map:\n  width: " << city.width << "\n  height: " << city.height << "\n  terrain:\n    legend:\n";
  for (const TerrainClass& t : city.legend) {
    os << "      " << symbol_key(t.symbol) << ": ";
    if (t.blocked)
      os << "blocked";
    else
      os << "[" << t.min << ", " << t.max << "]";
    os << "  # " << t.meaning << "\n";
  }
  os << "    rows:\n";
  for (const std::string& row : city.rows) os << "      - \"" << row << "\"\n";
  // The motion level in the city's own metres: a cell's centre to its corner.
  os << "motion:\n  cell_radius: " << std::setprecision(6) << city.cell / std::numbers::sqrt3 << "\n";
  for (const auto& [key, value] : city.motion_keys) os << "  " << key << ": " << value << "\n";
  if (!city.rubble.empty()) {
    os << "  rubble: [";
    for (std::size_t i = 0; i < city.rubble.size(); ++i) os << (i ? ", " : "") << cell(city.rubble[i]);
    os << "]\n";
  }
  if (!city.obstacles.empty()) {
    os << "  obstacles:\n";
    for (const MotionBox& b : city.obstacles)
      os << "    - [" << b[0] << ", " << b[1] << ", " << b[2] << ", " << b[3] << "]\n";
  }
  if (!city.groups.empty()) {
    os << "robots:\n";
    if (!city.team_start.empty()) os << "  start: " << city.team_start << "\n  groups:\n";
    for (const ImportedGroup& g : city.groups) {
      os << "  - type: " << g.type << "\n    count: " << g.count << "\n";
      if (g.start.empty()) continue;
      os << "    start: [";
      for (std::size_t i = 0; i < g.start.size(); ++i) os << (i ? ", " : "") << cell(g.start[i]);
      os << "]\n";
    }
  }
  if (!city.tasks.empty()) {
    os << "tasks:\n";
    for (const ImportedTask& t : city.tasks)
      os << "  - {cell: " << cell(t.cell) << ", needs: " << needs(t.needs) << ", duration: " << t.duration << "}  # "
         << t.origin << "\n";
  }
  if (!city.civilians.empty()) {
    os << "civilians:\n  enabled: true\n  needs: " << needs(city.civilian_needs) << "\n";
    for (const auto& [key, value] : city.civilian_keys) os << "  " << key << ": " << value << "\n";
    os << "  cells:\n";
    for (const ImportedCivilian& c : city.civilians) os << "    - " << cell(c.cell) << "  # " << c.origin << "\n";
  }
  if (city.fire) {
    const ImportedFire& f = *city.fire;
    os << "fire:\n  enabled: true\n  cell_size: " << city.cell << "\n  needs: " << needs(f.needs) << "\n";
    for (const auto& [key, value] : city.fire_keys) os << "  " << key << ": " << value << "\n";
    if (f.random_starts > 0) os << "  random_starts: " << f.random_starts << "\n";
    if (!f.starts.empty()) {
      os << "  starts:\n";
      for (const auto& [at, origin] : f.starts) os << "    - " << cell(at) << "  # " << origin << "\n";
    }
    os << "  whole_buildings:  # floor: m^2 its cells hold; walls: m of its outline\n";
    for (const ImportedBuilding& b : f.buildings) {
      os << "    - {cells: [";
      for (std::size_t i = 0; i < b.cells.size(); ++i) os << (i ? ", " : "") << cell(b.cells[i]);
      os << "], floor: " << std::fixed << std::setprecision(1) << b.floor << ", walls: " << b.walls
         << std::defaultfloat << "}  # " << b.origin << "\n";
    }
  }
  return os.str();
}

}  // namespace hexswarm
