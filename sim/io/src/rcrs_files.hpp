#pragma once
// Reading rcrs-server's two files into plain geometry and entities (pugixml); no hex grid here.
#include <map>
#include <string>
#include <vector>

namespace hexswarm::rcrs {

struct Point {
  double x = 0, y = 0;
};

enum class AreaKind { Building, Road, Space };

// A building, road or open space: its outline (closed ring of points, first not repeated) and floors.
struct Area {
  long long id = 0;
  AreaKind kind = AreaKind::Road;
  std::vector<Point> ring;
  int floors = 1;
  int code = 0;  // rcr:buildingcode: 0 wood, 1 steel frame, 2 reinforced concrete (resq-fire's materials)
};

struct City {
  std::string path;
  std::vector<Area> areas;
  std::map<long long, std::size_t> by_id;  // area id -> index in areas
};

// One entry of scenario.xml: its kind as the file names it (civilian, firebrigade, ...), where, and the
// line for messages.
struct Entity {
  std::string kind;
  long long location = 0;
  int line = 0;
};

struct Placement {
  std::string path;
  std::vector<Entity> entities;
};

// Both throw ImportError naming the file and line.
City read_city(const std::string& gml_path);
// Every entity's location is checked against the city's areas.
Placement read_placement(const std::string& scenario_path, const City& city);

}  // namespace hexswarm::rcrs
