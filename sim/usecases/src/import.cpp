#include "hexswarm/usecases/import.hpp"

#include <filesystem>

#include "hexswarm/core/files.hpp"
#include "hexswarm/core/sha256.hpp"
#include "hexswarm/io/scenario_reader.hpp"

namespace hexswarm::usecases {
namespace {

// The scenario file of an import: loaded as any scenario would be, so that a file the reader would
// refuse is never written, then written whole to `out` when given.
std::string scenario_of(const Registry& registry, const ImportedMap& map, const std::vector<std::string>& made_by,
                        const std::string& out) {
  std::string text = scenario_text(map, made_by);
  if (!map.groups.empty()) parse_scenario(text, out.empty() ? "<import>" : out, {}, registry);
  if (!out.empty()) write_file_atomically(out, text);
  return text;
}

}  // namespace

ImportedCity import_rcrs_city(const Registry& registry, const RcrsRequest& request) {
  ImportedCity out;
  out.city = import_rcrs(request.map, request.scenario, request.options);
  if (!request.name.empty()) out.city.name = request.name;
  out.text = scenario_of(registry, out.city, request.made_by, request.out);
  return out;
}

ImportedOccupancy import_occupancy_map(const Registry& registry, const MapRequest& request) {
  ImportedOccupancy out;
  out.map = import_map(request.map, request.options);
  if (!request.name.empty()) out.map.name = request.name;
  // The sources by name, size and hash: a scenario says which bytes it was made from.
  std::vector<std::string> made_by = request.made_by;
  made_by.push_back("from the " + out.map.format + ":");
  for (const std::string& f : out.map.files) {
    const std::string bytes = read_file(f);
    made_by.push_back("  " + std::filesystem::path(f).filename().string() + ": " + std::to_string(bytes.size()) +
                      " bytes, sha256 " + sha256_hex(bytes));
  }
  made_by.push_back("Rules of the import (the cells' tests, obstacles, starts): docs/maps.md of hexswarm.");
  out.text = scenario_of(registry, out.map, made_by, request.out);
  return out;
}

}  // namespace hexswarm::usecases
