#pragma once
// The engines that run a sweep's jobs (docs/sweeps.md): this process on every core, GNU parallel on this
// machine or over SSH, or a Slurm job array. The other engines run `hexswarm job DIR ID...`, so every
// engine writes the same per-job results.
#include <atomic>
#include <string>
#include <vector>

#include "hexswarm/io/sweep.hpp"

namespace hexswarm::usecases {

// Runs `jobs` in this process on `threads` threads, with a progress line (runs done, failed, ETA) on
// stderr. Throws RunStopped when `stop` was set; the jobs that finished keep their results.
void run_local(const sweep::Plan& plan, const std::vector<sweep::Job>& jobs, unsigned threads, const Registry& registry,
               const sweep::JobRunner& run, const std::atomic<bool>& stop);

struct ParallelOptions {
  int jobs = 0;                        // parallel's --jobs; 0: one per core of each host
  std::vector<std::string> sshlogins;  // parallel's --sshlogin, each as given
  std::string slf;                     // parallel's --sshloginfile
  bool dry_run = false;                // print the command instead of running it
};
// GNU parallel running `hexswarm job DIR ID...` over `jobs`. Throws RunStopped when `stop` was set while
// it ran (parallel is told to stop its jobs).
void run_parallel(const sweep::Plan& plan, const std::vector<sweep::Job>& jobs, const ParallelOptions& options,
                  const std::atomic<bool>& stop);

struct SlurmOptions {
  std::string partition;          // empty: the cluster's default
  std::string time = "01:00:00";  // per array task
  std::string mem;                // per array task; empty: twice the largest run's estimated peak
  int chunk = 0;                  // jobs per array task; 0: enough that the array has at most 1000 tasks
  int max_running = 100;          // the array's %K
  bool wait = true;               // sbatch --wait: return once every task ended
  bool dry_run = false;           // write the script, do not submit it
};
// Writes DIR/slurm/sweep.sbatch and the chunks' job lists, and submits the array with sbatch unless
// dry_run. Returns true when the array ran to its end (with `wait`), false when it was only written or
// submitted.
bool run_slurm(const sweep::Plan& plan, const std::vector<sweep::Job>& jobs, const SlurmOptions& options,
               std::uint64_t peak_bytes, const std::atomic<bool>& stop);

// Whether `program` is an executable file on PATH.
bool on_path(const std::string& program);

}  // namespace hexswarm::usecases
