#pragma once
// A sweep's directory (docs/sweeps.md): its plan, one job per run, each job's result, and what gather
// makes of them. Any engine runs any subset of the jobs (`hexswarm job DIR ID...`); every job writes its
// own directory atomically, so that a sweep killed part-way loses only the jobs that were running and
// resumes where it stopped.
//
//   DIR/sweep.json               what the sweep is: axes, strategies, levels, runs, the scenario's name
//   DIR/scenario.yaml            the base scenario, copied: jobs do not depend on the file staying put
//   DIR/plan.jsonl               one job a line
//   DIR/runs/<id>/summary.json   a job's result (no wall times), coverage.csv, profile.json (wall times)
//   DIR/runs/<id>/error.json     a failed job's error and exit code
//   DIR/runs.csv, DIR/table.csv  gather's tables
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hexswarm/engine/batch.hpp"
#include "hexswarm/api/registry.hpp"
#include "hexswarm/api/series.hpp"
#include "hexswarm/io/sweep_reader.hpp"

namespace hexswarm::sweep {

struct Job {
  std::string id;  // p<point>-<strategy>-<level>-s<seed>: stable while the sweep file is
  std::size_t point = 0;
  std::vector<Override> overrides;  // the sweep's set, then the point's axes
  std::string strategy, level;
  std::uint64_t seed = 0;
};

struct Plan {
  std::string dir;
  std::string scenario_source;  // the base scenario's path, for its name and its errors
  std::string scenario_text;
  std::vector<std::string> axes, strategies, levels;
  int runs = 1;
  std::size_t points = 0;
  bool trace = false;  // each job also writes runs/<job>/trace.jsonl.gz
  std::string sweep_file, sweep_sha256;
  Provenance provenance;  // the base scenario's, with the sweep's set (SweepSpec's)
  std::vector<Job> jobs;  // point by point; within a point, by strategy, level, then seed
};

// Every point x strategy x level x run; each point's scenario is checked as `run` checks it.
Plan make_plan(const SweepSpec& spec, const std::string& dir);
// Writes DIR/sweep.json, scenario.yaml and plan.jsonl. A DIR that already holds a different plan (another
// sweep, or this one edited) is refused with a ScenarioError rather than mixed with it.
void write_plan(const Plan& plan);
// The plan in DIR, as write_plan wrote it; a ScenarioError when DIR holds none.
Plan read_plan(const std::string& dir);

enum class JobState { Pending, Done, Failed };
JobState job_state(const Plan& plan, const Job& job);
std::string job_dir(const Plan& plan, const Job& job);
// The jobs a sweep still has to run: those with no result, and with `retry_failed` the failed ones.
std::vector<Job> jobs_to_run(const Plan& plan, bool retry_failed);
// The job `id` of the plan; a ScenarioError naming plan.jsonl (and the nearest id) when there is none.
const Job& find_job(const Plan& plan, const std::string& id);

// What runs a job: its scenario, on the site read with it, as its variant, the trace (when the sweep writes traces, else null) going
// to RunOptions::trace.
using JobRunner = std::function<RunResult(const Scenario&, const Site&, const Variant&, FrameSink* trace)>;

// Runs `job` through `run` and writes its directory; true when it succeeded. A job that throws leaves
// error.json (exit_code 2 for a scenario's error, 1 for any other) in place of a result. RunStopped
// propagates with nothing written.
bool run_job(const Plan& plan, const Job& job, const Registry& registry, const JobRunner& run);

// Removes temporary job directories this host's processes left when they were killed.
void remove_stale_temporaries(const Plan& plan);

struct Gathered {
  int done = 0, failed = 0, pending = 0;
  std::vector<AxisChart> charts;   // one per axis: completion / lower bound against it, per strategy
  std::vector<HeatMap> heat_maps;  // over the first two axes, one per value of the others
};
// (Re)writes DIR/runs.csv and DIR/table.csv from the jobs' results, reading one point's runs at a time.
Gathered gather(const Plan& plan);

}  // namespace hexswarm::sweep
