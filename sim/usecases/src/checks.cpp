#include "hexswarm/usecases/checks.hpp"

#include <algorithm>

#include "hexswarm/core/words.hpp"
#include "hexswarm/engine/memory_estimate.hpp"
#include "hexswarm/engine/runner.hpp"

namespace hexswarm::usecases {

void check_name(const std::string& flag, const std::string& what, const std::string& name,
                const std::vector<std::string>& names) {
  if (std::find(names.begin(), names.end(), name) != names.end()) return;
  throw ScenarioError(flag + ": error: unknown " + what + " '" + name + "'" +
                      suggestion(name, names, "; expected one of: " + join(names)));
}

void check_distinct(const std::string& flag, const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (names[i] == names[j]) throw ScenarioError(flag + ": error: '" + names[i] + "' is named twice");
}

void check_level(const std::string& flag, const std::string& level) { check_name(flag, "level", level, run_levels()); }

void check_strategy(const Registry& registry, const std::string& flag, const std::string& name) {
  check_name(flag, "strategy", name, registry.strategy_names());
}

void check_memory(const std::string& what, std::uint64_t need, const std::string& breakdown,
                  const std::string& way_out) {
  const std::uint64_t free = available_memory();
  if (free == 0 || need <= free) return;
  constexpr std::uint64_t kMiB = 1024 * 1024;
  throw ScenarioError(what + ": error: this needs about " + std::to_string(need / kMiB) + " MiB (" + breakdown +
                      ") and the machine has " + std::to_string(free / kMiB) + " MiB available; " + way_out);
}

void check_run_memory(const std::string& what, const Scenario& sc, const std::string& level, bool frames,
                      int runs_at_once) {
  const MemoryEstimate need = estimate_peak_memory(sc, level, frames, runs_at_once);
  check_memory(what, need.bytes, need.breakdown);
}

}  // namespace hexswarm::usecases
