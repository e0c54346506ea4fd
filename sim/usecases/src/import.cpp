#include "hexswarm/usecases/import.hpp"

#include "hexswarm/core/files.hpp"
#include "hexswarm/io/scenario_reader.hpp"

namespace hexswarm::usecases {

ImportedCity import_rcrs_city(const Registry& registry, const RcrsRequest& request) {
  ImportedCity out;
  out.city = import_rcrs(request.map, request.scenario, request.options);
  if (!request.name.empty()) out.city.name = request.name;
  out.text = scenario_text(out.city, request.made_by);
  if (!out.city.groups.empty()) parse_scenario(out.text, request.out.empty() ? "<import>" : request.out, {}, registry);
  if (!request.out.empty()) write_file_atomically(request.out, out.text);
  return out;
}

}  // namespace hexswarm::usecases
