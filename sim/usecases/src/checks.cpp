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

std::vector<std::string> unused_sections(const Registry& registry, const Scenario& sc,
                                         const std::vector<std::string>& strategies,
                                         const std::vector<std::string>& levels) {
  const bool motion = std::find(levels.begin(), levels.end(), "motion") != levels.end();
  std::vector<std::string> out;
  for (const std::string& name : sc.sections_given) {
    std::string unused;
    if (registry.strategy(name) && std::find(strategies.begin(), strategies.end(), name) == strategies.end())
      unused = "the strategy '" + name + "', which this run does not use (it runs " + join(strategies) + ")";
    else if (registry.allocator(name) && name != sc.task_allocation)
      unused = "the allocator '" + name + "', which this run does not use (task_allocation is " + sc.task_allocation +
               ")";
    else if (registry.pilot(name) && (!motion || name != sc.motion.avoidance))
      unused = "the pilot '" + name + "', which this run does not use (" +
               (motion ? "motion.avoidance is " + sc.motion.avoidance : std::string("no run is at the motion level")) +
               ")";
    if (!unused.empty()) out.push_back(sc.source + ": warning: " + name + ": options of " + unused);
  }
  return out;
}

}  // namespace hexswarm::usecases
