#pragma once
// One run, as `hexswarm run` and `validate` and Python's hexswarm.run make it: a strategy at a level,
// with frames and a trace recorded beside the result when asked.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hexswarm/api/registry.hpp"
#include "hexswarm/api/scenario.hpp"
#include "hexswarm/engine/run_result.hpp"
#include "hexswarm/io/scenario_reader.hpp"

namespace hexswarm::usecases {

// What a run records beside its result.
struct Recording {
  std::string frames_dir;  // PNG frames (and frames.csv) into this directory; empty: none
  std::string trace_file;  // the trace to this file (trace.jsonl.gz); empty: none
  std::vector<RobotId> traced_beliefs;
  int trace_every = 1;
};

struct RunOutcome {
  RunResult result;
  int frames = 0;  // frames written
};

// `own` at `level` when given (a strategy the caller made, such as Python's), else the registered
// strategy sc.strategy; recording as asked.
RunOutcome run_recorded(const Registry& registry, const LoadedScenario& sc, const std::string& level, Strategy* own,
                        const Recording& recording, RunOptions options);

// A scenario file as a user names it: the file, its --set overrides, and the strategy and seed that
// replace its own (empty: the file's).
struct ScenarioRequest {
  std::string file;
  std::vector<std::string> sets;  // KEY.PATH=VALUE
  std::string strategy;
  std::optional<std::uint64_t> seed;
  bool force = false;  // run even when the memory estimate exceeds the memory available
  // Where warnings go, a line each (unused_sections); none: dropped.
  std::function<void(const std::string&)> warn;
  void warn_all(const std::vector<std::string>& lines) const {
    if (warn)
      for (const std::string& l : lines) warn(l);
  }
};
// The scenario read (a scenario read is runnable) with its site, its overrides applied and checked.
LoadedScenario load(const Registry& registry, const ScenarioRequest& request);
// The scenario file with its --set overrides, as the YAML its provenance's resolved_sha256 is of.
std::string resolved_text(const Registry& registry, const ScenarioRequest& request);

// `hexswarm run`: one scenario, its outputs into a directory.
struct RunRequest {
  ScenarioRequest scenario;
  std::string level = "grid";
  std::string out;  // the directory
  bool frames = false;
  bool trace = false;
  std::vector<int> trace_beliefs;  // empty: default_traced_beliefs
  int trace_every = 1;
};
// Loads, checks the names and the memory, and runs the strategy at the level into `out`: summary.json
// and coverage.csv, and frames/ and trace.jsonl.gz as asked. Frames and the trace are staged in `out`
// while the run lasts and moved into place once every other output is written, so a stopped or failed
// run writes nothing.
RunOutcome run_into(const Registry& registry, const RunRequest& request, RunOptions options);

// The robots a trace holds the beliefs of: `listed`, each checked against the team, or the default.
std::vector<RobotId> traced_beliefs(const std::vector<int>& listed, const Scenario& sc);

// `hexswarm validate`: the motion level, looking for contacts and broken invariants.
struct Validation {
  RunResult result;
  std::vector<std::string> faults;  // at most the first few, as the motion level keeps them
  std::uint64_t fault_count = 0;    // every fault
  // A run that ran out of time is a fault of the motion (robots stranded) or of the strategy; one whose
  // robots all failed is what the scenario's failure rate did, and says nothing about the motion.
  bool timed_out = false;
  bool ok() const { return fault_count == 0 && !timed_out; }
};
// Loads, checks the memory, and runs the motion level.
Validation validate(const Registry& registry, const ScenarioRequest& request, RunOptions options);

}  // namespace hexswarm::usecases
