#pragma once
// A scenario file (YAML) turned into a validated, typed Scenario. Every rejection names the file, line
// and column (or, for a --set override, the key path) and the key, and suggests the nearest valid key
// when a key is unknown. yaml-cpp stays inside this library.
#include <memory>
#include <string>
#include <vector>

#include "hexswarm/api/options.hpp"
#include "hexswarm/api/scenario.hpp"
#include "hexswarm/engine/site.hpp"

namespace hexswarm {

// A --set override: "key.path=value", the value parsed as YAML.
struct Override {
  std::string path;
  std::string value;
  // FILE:LINE:COL of the value when a file gave it (a sweep's axis or set); empty for --set.
  std::string where = {};
  // The error line for `msg` about `key`, which this override wrote: "--set KEY: error: MSG", or
  // "FILE:LINE:COL: error: KEY: MSG".
  std::string error(const std::string& key, const std::string& msg) const;
};

// A scenario read, with the site the reader built to check it: a use case runs it as often as it likes
// (its seed and strategy may change; its map and team may not: see check_site_fits).
struct LoadedScenario {
  Scenario scenario;
  std::shared_ptr<const Site> site;
};

// Component names (strategy, task_allocation, motion.avoidance) and component sections are validated
// against `registry`.
LoadedScenario load_scenario(const std::string& path, const std::vector<Override>& overrides,
                             const Registry& registry);
LoadedScenario parse_scenario(const std::string& text, const std::string& source,
                              const std::vector<Override>& overrides, const Registry& registry);
Override parse_override(const std::string& arg);
// The scenario at `path` with `overrides` applied, as YAML in the canonical form whose SHA-256 is its
// provenance's resolved_sha256 (`hexswarm run --print-scenario`). Throws ScenarioError as load_scenario.
std::string resolved_scenario(const std::string& path, const std::vector<Override>& overrides,
                              const Registry& registry);

// The keys a scenario may hold: one schema per section, "" for the top level, "robots[]" for each item
// of a list; the registered components' sections last.
struct SchemaSection {
  std::string path;
  OptionSchema schema;
};
std::vector<SchemaSection> scenario_schema(const Registry& registry);
// `hexswarm keys [SECTION]`: one line per key, "key.path  type  default  range-or-choices  doc", columns
// aligned; every key, or those of one section. Throws ScenarioError for a section that does not exist.
std::string keys_listing(const Registry& registry, const std::string& section = "");
// The same keys as a Markdown page (docs/scenario-keys.md is this text).
std::string keys_markdown(const Registry& registry);

}  // namespace hexswarm
