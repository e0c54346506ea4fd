#pragma once
// Another tool's map as a scenario file, as `hexswarm import` makes it (docs/rcrs.md, docs/maps.md).
#include <string>
#include <vector>

#include "hexswarm/api/registry.hpp"
#include "hexswarm/io/map_import.hpp"
#include "hexswarm/io/rcrs_import.hpp"

namespace hexswarm::usecases {

struct RcrsRequest {
  std::string map;
  std::string scenario;  // empty: none
  std::string name;      // empty: the city's folder name
  RcrsOptions options;
  std::string out;                   // the file to write; empty: none (the caller prints the text)
  std::vector<std::string> made_by;  // the scenario's first comment lines: how it was made
};

struct ImportedCity {
  RcrsImport city;
  std::string text;  // the scenario file
};

// The city as a scenario, loaded as any scenario would be so that a file the reader would refuse is
// never written, and written (whole or not at all) to request.out when given. Throws ImportError or
// ScenarioError.
ImportedCity import_rcrs_city(const Registry& registry, const RcrsRequest& request);

struct MapRequest {
  std::string map;   // a ROS map YAML, a MovingAI .map or an image
  std::string name;  // empty: the file's stem
  MapOptions options;
  std::string out;                   // the file to write; empty: none (the caller prints the text)
  std::vector<std::string> made_by;  // the scenario's first comment lines: how it was made
};

struct ImportedOccupancy {
  MapImport map;
  std::string text;  // the scenario file
};

// The map as a scenario, checked and written as import_rcrs_city does.
ImportedOccupancy import_occupancy_map(const Registry& registry, const MapRequest& request);

}  // namespace hexswarm::usecases
