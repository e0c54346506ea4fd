#pragma once
// A parameter sweep, as `hexswarm sweep`, `job` and `gather` and Python's hexswarm.sweep make it: the
// plan, its jobs on an engine, and the tables and charts gathered from their results (docs/sweeps.md).
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hexswarm/api/registry.hpp"
#include "hexswarm/io/sweep.hpp"
#include "hexswarm/usecases/engines.hpp"
#include "hexswarm/usecases/output_dir.hpp"

namespace hexswarm::usecases {

struct PlannedSweep {
  std::shared_ptr<const OutputDir> claim;  // the sweep's directory, held while the sweep lasts
  std::string file;                        // the sweep file
  sweep::Plan plan;
  std::vector<sweep::Job> todo;   // the jobs without a result (and the failed ones, when retried)
  std::uint64_t largest_run = 0;  // the largest estimated peak of one run over the points and levels
};
// Reads the sweep file, claims DIR and writes DIR/plan.jsonl; DIR is `out`, else the file's own out,
// else out/<file stem>. The jobs (hexswarm job) write into a claimed DIR: the claim keeps out another
// sweep or gather, not the sweep's own engines.
PlannedSweep plan_sweep(const Registry& registry, const std::string& file, const std::string& out, bool retry_failed);

struct SweepRequest {
  std::string engine = "local";  // local, parallel or slurm
  bool dry_run = false;
  bool force = false;    // run even when the memory estimate exceeds what the machine has
  unsigned threads = 0;  // local: runs at once; 0, every core
  ParallelOptions parallel;
  SlurmOptions slurm;
};
// Runs the planned jobs on the engine. Returns true when they ran to their end here (gather next), false
// after a dry run or a Slurm array only submitted.
bool run_sweep(const Registry& registry, const PlannedSweep& planned, const SweepRequest& request,
               const std::atomic<bool>& stop);

// What a sweep's engines run for each job: its strategy at its level, stopped when `stop` is set.
sweep::JobRunner job_runner(const Registry& registry, const std::atomic<bool>* stop);

enum class JobEnd { AlreadyDone, Done, Failed };
// One job of a planned sweep, unless it has its result already.
JobEnd run_planned_job(const Registry& registry, const sweep::Plan& plan, const sweep::Job& job,
                       const std::atomic<bool>* stop);

struct GatherOutcome {
  std::size_t jobs = 0;  // in the plan
  sweep::Gathered gathered;
  std::size_t charts = 0;  // charts drawn into DIR/charts/
};
// (Re)writes DIR/runs.csv and DIR/table.csv, then the charts into DIR/charts/ (replaced whole, once they
// are all drawn); claims DIR unless the caller holds it already (`held`).
GatherOutcome gather_into(const std::string& dir, const OutputDir* held = nullptr);

}  // namespace hexswarm::usecases
