#pragma once
// What every front end checks before anything runs: names against what exists, and the work against the
// memory the machine has. Each throws ScenarioError with the whole error line, naming the flag or file.
#include <cstdint>
#include <string>
#include <vector>

#include "hexswarm/api/registry.hpp"
#include "hexswarm/api/scenario.hpp"

namespace hexswarm::usecases {

// `name` is one of `names` (a `what`, such as "level"), or an error naming `flag` and the nearest name.
void check_name(const std::string& flag, const std::string& what, const std::string& name,
                const std::vector<std::string>& names);
// No name twice (a comparison of a strategy with itself would run it twice and report a ratio of 1).
void check_distinct(const std::string& flag, const std::vector<std::string>& names);
void check_level(const std::string& flag, const std::string& level);
void check_strategy(const Registry& registry, const std::string& flag, const std::string& name);

// The warnings for the component sections `sc` gives that none of its runs uses: options of a strategy
// not among `strategies`, of an allocator other than sc.task_allocation, of a pilot other than
// motion.avoidance (or of any pilot when no level is "motion"). Likely a typo'd strategy or a section
// left from another run; a warning, as one file may well serve several comparisons.
std::vector<std::string> unused_sections(const Registry& registry, const Scenario& sc,
                                         const std::vector<std::string>& strategies,
                                         const std::vector<std::string>& levels);

// Refuses work whose estimated peak, `need` bytes, exceeds the memory available (no refusal when the
// machine does not say). `what` leads the message (a file), `breakdown` says where the bytes go, `way_out`
// what the user can do.
void check_memory(const std::string& what, std::uint64_t need, const std::string& breakdown,
                  const std::string& way_out = "--force runs it anyway");
// The same for `runs_at_once` runs of `sc` at `level` (with frames or not).
void check_run_memory(const std::string& what, const Scenario& sc, const std::string& level, bool frames,
                      int runs_at_once);

}  // namespace hexswarm::usecases
