#pragma once
// What an importer makes of another tool's map (a RoboCup Rescue city, an occupancy grid, a grid
// benchmark): plain data that scenario_text() writes as a scenario file the ordinary reader loads.
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hexswarm/core/hex.hpp"

namespace hexswarm {

// A window of a map, in its own coordinates (m, y north).
struct MapWindow {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// One character class of the terrain: the cells drawn with `symbol`.
struct TerrainClass {
  char symbol;
  bool blocked = false;
  int min = 1;  // explore-time range, unless blocked
  int max = 1;
  std::string meaning;  // for the legend's comment: "road or open area", "building, floor area ..."
};

struct ImportedGroup {
  std::string type;           // fire_brigade, police_force, ambulance_team; robot for a map
  int count = 0;
  std::vector<Offset> start;  // one distinct cell per robot; empty with a team start mode
};

struct ImportedTask {
  Offset cell;
  std::vector<std::pair<std::string, int>> needs;
  int duration = 1;
  std::string origin;  // "3 civilians and a fire in building 1234"
};

// A buried civilian of the civilians: section (docs/rcrs.md), one a cell.
struct ImportedCivilian {
  Offset cell;
  std::string origin;  // "building 1234"
};

// A building of the fire: section, burning as one over its cells.
struct ImportedBuilding {
  std::vector<Offset> cells;
  double floor = 0;  // m^2: what its cells hold
  double walls = 0;  // m of outline
  std::string origin;  // "building 1234"
};

// The fire: section (docs/rcrs.md): the buildings, where fires start, and who puts them out.
struct ImportedFire {
  std::vector<ImportedBuilding> buildings;
  std::vector<std::pair<Offset, std::string>> starts;  // and where each came from
  int random_starts = 0;
  std::vector<std::pair<std::string, int>> needs;
};

// A solid box of the motion level's world, [x0, y0, x1, y1] in its metres (motion.obstacles).
using MotionBox = std::array<double, 4>;

struct ImportedMap {
  std::string name;
  double cell = 10.0;  // m between neighbouring cell centres, for the motion level's cell_radius
  int width = 0;
  int height = 0;
  std::vector<TerrainClass> legend;
  std::vector<std::string> rows;  // row 0 (north) first, one character per cell
  std::vector<ImportedGroup> groups;
  std::string team_start;  // line, corner or center: the whole team's start; empty: the groups' cells
  std::vector<ImportedTask> tasks;
  // Civilians whose health runs out, rescued by `civilian_needs`; none: no civilians: section.
  std::vector<ImportedCivilian> civilians;
  std::vector<std::pair<std::string, int>> civilian_needs;
  std::optional<ImportedFire> fire;  // buildings that burn; none: no fire: section
  // The sections' keys beyond those, as (key, value as YAML): what a map's config folder sets.
  std::vector<std::pair<std::string, std::string>> civilian_keys, fire_keys;
  // What the import changed, dropped or did not understand, one line each (also written to the file).
  std::vector<std::string> notes;
  // What the map held and what its cells became, for the file's comment block.
  std::vector<std::string> summary;
  // The motion level beyond its cell radius: keys the import sets (motion.robot_radius, ...) in order,
  // solid boxes where the source is occupied inside passable cells, and cells that get a rubble piece.
  std::vector<std::pair<std::string, double>> motion_keys;
  std::vector<MotionBox> obstacles;
  std::vector<Offset> rubble;
};

// A malformed or unusable input; the message is the whole line, `FILE:LINE: error: ...`.
class ImportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The scenario file: a comment block of `provenance` lines as they are, what the import noted and its
// summary, then the keys.
std::string scenario_text(const ImportedMap& map, const std::vector<std::string>& provenance);

}  // namespace hexswarm
