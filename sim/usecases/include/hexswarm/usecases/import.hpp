#pragma once
// Another simulator's map as a scenario file, as `hexswarm import` makes it (docs/rcrs.md).
#include <string>
#include <vector>

#include "hexswarm/api/registry.hpp"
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

}  // namespace hexswarm::usecases
