#pragma once
// The provenance every output carries (summary.json, compare.json, sweep.json, a trace's header): the
// program's version and where the scenario came from (docs/outputs.md).
#include <nlohmann/json.hpp>

#include "hexswarm/api/scenario.hpp"
#include "hexswarm/core/version.hpp"

namespace hexswarm {

inline nlohmann::ordered_json provenance_json(const Provenance& p) {
  return {{"version", version()},
          {"scenario_path", p.path},
          {"scenario_sha256", p.sha256},
          {"overrides", p.overrides},
          {"resolved_sha256", p.resolved_sha256}};
}

}  // namespace hexswarm
