#pragma once
// One run, as `hexswarm run` and `validate` and Python's hexswarm.run make it: a strategy at a level,
// with frames and a trace recorded beside the result when asked.
#include <cstdint>
#include <string>
#include <vector>

#include "hexswarm/api/registry.hpp"
#include "hexswarm/api/scenario.hpp"
#include "hexswarm/engine/run_result.hpp"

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
RunOutcome run_recorded(const Registry& registry, const Scenario& sc, const std::string& level, Strategy* own,
                        const Recording& recording, RunOptions options);

// The outputs of `hexswarm run` besides summary.json and coverage.csv.
struct RunOutputs {
  bool frames = false;
  bool trace = false;
  std::vector<RobotId> traced_beliefs;  // empty: default_traced_beliefs
  int trace_every = 1;
};

// The registered strategy sc.strategy at `level`, into `out`: summary.json and coverage.csv, and
// frames/ and trace.jsonl.gz as asked. Frames and the trace are staged in `out` while the run lasts and
// moved into place once every other output is written, so a stopped or failed run writes nothing.
RunOutcome run_into(const Registry& registry, const Scenario& sc, const std::string& level, const std::string& out,
                    const RunOutputs& want, RunOptions options);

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
Validation validate(const Registry& registry, const Scenario& sc, RunOptions options);

}  // namespace hexswarm::usecases
