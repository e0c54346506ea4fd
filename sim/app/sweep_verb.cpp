// `hexswarm sweep` (plan, run and gather a parameter sweep), `job` (run jobs of a planned sweep: what the
// engines call) and `gather` (its tables and charts); docs/sweeps.md.
#include <iostream>
#include <memory>

#include "hexswarm/usecases/sweep.hpp"
#include "verbs.hpp"

namespace hexswarm::app {
namespace {

struct SweepArgs {
  std::string file, out;
  bool plan_only = false, retry_failed = false, no_wait = false;
  usecases::SweepRequest request;
};

std::string count(std::size_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

int gather(const std::string& dir, const usecases::OutputDir* held = nullptr) {
  const usecases::GatherOutcome o = usecases::gather_into(dir, held);
  const sweep::Gathered& g = o.gathered;
  std::cout << "gathered " << g.done << " of " << o.jobs << " runs (" << g.failed << " failed, " << g.pending
            << " not run) into " << dir << "/runs.csv and " << dir << "/table.csv";
  if (o.charts > 0) std::cout << "; " << o.charts << " charts in " << dir << "/charts/";
  std::cout << "\n";
  if (g.failed > 0)
    std::cout << "failed jobs leave runs/<job>/error.json; hexswarm sweep FILE --retry-failed reruns them\n";
  return g.failed == 0 && g.pending == 0 ? 0 : 1;
}

int run_sweep(SweepArgs a) {
  const usecases::PlannedSweep planned = usecases::plan_sweep(registry(), a.file, a.out, a.retry_failed);
  const sweep::Plan& plan = planned.plan;
  std::cout << count(plan.jobs.size(), "job", "jobs") << ": " << count(plan.points, "point", "points") << " x "
            << count(plan.strategies.size(), "strategy", "strategies") << " x "
            << count(plan.levels.size(), "level", "levels") << " x "
            << count(static_cast<std::size_t>(plan.runs), "run", "runs") << "; " << planned.todo.size()
            << " to run; plan in " << plan.dir << "/plan.jsonl\n";
  if (a.plan_only) return 0;
  a.request.slurm.wait = !a.no_wait;
  if (!usecases::run_sweep(registry(), planned, a.request, stop_requested())) {
    if (a.request.engine == "slurm" && !a.request.dry_run)
      std::cout << "submitted; once the array has run: hexswarm gather " << plan.dir << "\n";
    return 0;
  }
  return gather(plan.dir, planned.claim.get());
}

int run_jobs(const std::string& dir, const std::vector<std::string>& ids) {
  const sweep::Plan plan = sweep::read_plan(dir);
  std::vector<const sweep::Job*> jobs;  // every id checked before any job runs
  for (const auto& id : ids) jobs.push_back(&sweep::find_job(plan, id));
  bool all_ok = true;
  for (const auto* job : jobs) {
    switch (usecases::run_planned_job(registry(), plan, *job, &stop_requested())) {
      case usecases::JobEnd::AlreadyDone:
        std::cout << job->id << ": done already\n";
        break;
      case usecases::JobEnd::Done:
        std::cout << job->id << ": done\n";
        break;
      case usecases::JobEnd::Failed:
        std::cout << job->id << ": failed, see " << sweep::job_dir(plan, *job) << "/error.json\n";
        all_ok = false;
        break;
    }
  }
  return all_ok ? 0 : 1;
}

}  // namespace

std::vector<Verb> add_sweep_verbs(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  usecases::SweepRequest& r = a->request;
  CLI::App* cmd = app.add_subcommand(
      "sweep", "plan, run and gather a parameter sweep (docs/sweeps.md); writes DIR/runs.csv and DIR/table.csv");
  cmd->add_option("FILE", a->file, "sweep file (YAML)")->required();
  cmd->add_option("--out", a->out, "sweep directory (default: the file's out, or out/<sweep file stem>)");
  cmd->add_option("--engine", r.engine, "local (this machine), parallel (GNU parallel) or slurm (sbatch array)")
      ->check(CLI::IsMember({"local", "parallel", "slurm"}))
      ->capture_default_str();
  cmd->add_flag("--plan", a->plan_only, "only write DIR/plan.jsonl and print the number of jobs");
  cmd->add_flag("--retry-failed", a->retry_failed, "run the failed jobs again too");
  cmd->add_flag("--dry-run", r.dry_run, "print (parallel) or write (slurm) what would run, run nothing");
  cmd->add_flag("--force", r.force, "run even when the memory estimate exceeds the memory available");
  cmd->add_option("--threads", r.threads, "local: runs at once (default: every core)")->check(CLI::Range(1, 256));
  cmd->add_option("--jobs", r.parallel.jobs, "parallel: job slots per host (parallel's --jobs)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--sshlogin", r.parallel.sshlogins, "parallel: a host to run on, as parallel's --sshlogin");
  cmd->add_option("--slf", r.parallel.slf, "parallel: a file of hosts, as parallel's --sshloginfile");
  cmd->add_option("--partition", r.slurm.partition, "slurm: the partition (default: the cluster's)");
  cmd->add_option("--time", r.slurm.time, "slurm: time limit per array task")->capture_default_str();
  cmd->add_option("--mem", r.slurm.mem, "slurm: memory per array task (default: twice the largest run's estimate)");
  cmd->add_option("--chunk", r.slurm.chunk, "slurm: jobs per array task (default: at most 1000 tasks)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--max-running", r.slurm.max_running, "slurm: array tasks at once, the array's %K")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_flag("--no-wait", a->no_wait, "slurm: submit and return; gather later");

  struct JobArgs {
    std::string dir;
    std::vector<std::string> ids;
  };
  auto j = std::make_shared<JobArgs>();
  CLI::App* job = app.add_subcommand("job", "run jobs of a planned sweep (what the engines call)");
  job->add_option("DIR", j->dir, "the sweep directory")->required();
  job->add_option("ID", j->ids, "job ids from DIR/plan.jsonl")->required();

  auto dir = std::make_shared<std::string>();
  CLI::App* gather_cmd =
      app.add_subcommand("gather", "(re)write DIR/runs.csv, DIR/table.csv and DIR/charts/ of a sweep");
  gather_cmd->add_option("DIR", *dir, "the sweep directory")->required();

  return {{cmd, [a] { return run_sweep(*a); }}, {job, [j] { return run_jobs(j->dir, j->ids); }}, {gather_cmd, [dir] {
                                                                                                    return gather(*dir);
                                                                                                  }}};
}

}  // namespace hexswarm::app
