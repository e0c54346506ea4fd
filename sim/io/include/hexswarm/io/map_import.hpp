#pragma once
// Importing a map as robotics keeps it (a ROS occupancy grid, a MovingAI grid benchmark, a plain image)
// as a hex scenario: a grid laid over the map, a cell passable where a robot can drive and search it,
// the occupied pixels inside passable cells as the motion level's obstacles, and the team's start
// (docs/maps.md has the rules). The result is plain data that scenario_text() writes.
#include <optional>
#include <string>

#include "hexswarm/io/imported_map.hpp"

namespace hexswarm {

enum class MapFormat { Ros, MovingAi, Image };
// Where the team starts: a start mode of the reader's (a corner, parallel alignment's line, the centre),
// or around a point: the map's origin, a pixel, a MovingAI scenario's first start.
enum class MapStart { Corner, Line, Center, Origin, Pixel, Scen };
// ROS's unknown pixels (neither free nor occupied): blocked, or free ground strewn with rubble.
enum class UnknownAs { Blocked, Rubble };
// MovingAI's trees, swamp and water: as its benchmarks take them (trees and water blocked, swamp passable),
// all slow to explore, or all blocked.
enum class SlowTerrain { MovingAi, Slow, Blocked };

struct MapOptions {
  std::optional<MapFormat> format;  // none: from the file's name (.yaml ROS, .map MovingAI, else an image)
  double cell = 1.0;                // m between neighbouring cell centres
  double resolution = 0.0;          // m a pixel of a MovingAI map (0: 1 m) or an image (required)
  std::optional<MapWindow> clip;    // only this window, in the map's metres
  double free_fraction = 0.5;       // of a cell's hexagon that must be free for it to be passable
  UnknownAs unknown = UnknownAs::Blocked;
  SlowTerrain slow = SlowTerrain::MovingAi;
  int explore_min = 1, explore_max = 30;  // grid steps to explore a free cell (the paper's cells)
  int slow_factor = 2;                    // a slow cell takes this many times as long
  MapStart start = MapStart::Corner;
  int pixel_col = 0, pixel_row = 0;  // with MapStart::Pixel; row 0 is the image's top
  std::string scen;                  // with MapStart::Scen
  int robots = 10;
};

struct MapImport : ImportedMap {
  std::string format;  // "ROS occupancy grid", "MovingAI map", "image"
  std::vector<std::string> files;  // the files read
  int pixel_width = 0, pixel_height = 0;
  double resolution = 1.0;
  int free_cells = 0, blocked_cells = 0, dropped_cells = 0, lane_cells = 0;
};

// Reads the map and lays the grid over it. Throws ImportError.
MapImport import_map(const std::string& path, const MapOptions& options);

}  // namespace hexswarm
