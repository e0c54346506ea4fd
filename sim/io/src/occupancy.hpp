#pragma once
// A map as robotics keeps it, read into one raster: ROS map_server / Nav2 occupancy grids (a YAML file
// beside a PGM or PNG image), MovingAI's grid benchmarks (text, a character a cell) and plain images
// (dark is occupied). Private to the map importer (map_import.cpp); docs/maps.md has the rules.
#include <cstdint>
#include <string>
#include <vector>

namespace hexswarm::occupancy {

// What one pixel (one character of a MovingAI map) holds. Trees, swamp and water are MovingAI's
// terrain classes, which the importer makes slow to explore or blocked.
enum class Pixel : std::uint8_t { Free, Occupied, Unknown, Trees, Swamp, Water };

struct Raster {
  int width = 0, height = 0;
  double resolution = 1.0;               // m a pixel
  double origin_x = 0.0, origin_y = 0.0;  // the map's metres of the lower-left pixel's lower-left corner
  std::vector<Pixel> pixels;              // row 0 is the top (north) row
  std::vector<std::string> files;         // every file read, for the scenario's provenance
  std::vector<std::string> notes;         // what the reader ignored or assumed
  Pixel at(int col, int row) const { return pixels[static_cast<std::size_t>(row) * width + col]; }
};

// The largest raster read: 16,384 pixels a side and 2^28 pixels in all (256 MB as read).
inline constexpr int kMaxSide = 16384;
inline constexpr long long kMaxPixels = 1LL << 28;

// Each throws ImportError naming the file (and line where there is one).
Raster read_ros(const std::string& yaml_path);
Raster read_movingai(const std::string& path, double resolution);
Raster read_image(const std::string& path, double resolution);

// A MovingAI scenario file's first start, as (column, row) of its map (row 0 the top).
struct ScenStart {
  int col = 0, row = 0;
  std::string map;  // the map file the line names
};
ScenStart read_scen_first_start(const std::string& path);

}  // namespace hexswarm::occupancy
