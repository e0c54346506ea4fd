#include "hexswarm/usecases/sweep.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <optional>
#include <thread>

#include "hexswarm/core/files.hpp"
#include "hexswarm/engine/memory_estimate.hpp"
#include "hexswarm/engine/runner.hpp"
#include "hexswarm/io/sweep_reader.hpp"
#include "hexswarm/render/chart.hpp"
#include "hexswarm/usecases/checks.hpp"

namespace hexswarm::usecases {
namespace fs = std::filesystem;

PlannedSweep plan_sweep(const Registry& registry, const std::string& file, const std::string& out, bool retry_failed) {
  const SweepSpec spec = read_sweep(file, registry, run_levels());
  const std::string dir = !out.empty()        ? out
                          : !spec.out.empty() ? spec.out
                                              : (fs::path("out") / fs::path(file).stem()).string();
  PlannedSweep p;
  p.claim = std::make_shared<const OutputDir>(dir, std::vector<std::string>{}, std::vector<std::string>{});
  p.file = file;
  p.plan = sweep::make_plan(spec, dir);
  sweep::write_plan(p.plan);
  p.todo = sweep::jobs_to_run(p.plan, retry_failed);
  for (const auto& point : spec.points)
    for (const auto& level : spec.levels)
      p.largest_run = std::max(p.largest_run, estimate_peak_memory(point.scenario, level, false, 1).bytes);
  return p;
}

bool run_sweep(const Registry& registry, const PlannedSweep& planned, const SweepRequest& request,
               const std::atomic<bool>& stop) {
  const sweep::Plan& plan = planned.plan;
  if (request.engine == "local") {
    const unsigned threads = request.threads > 0 ? request.threads : std::max(1U, std::thread::hardware_concurrency());
    const std::uint64_t at_once = std::min<std::uint64_t>(threads, std::max<std::size_t>(1, planned.todo.size()));
    constexpr std::uint64_t kMiB = 1024 * 1024;
    if (!request.force)
      check_memory(
          planned.file, planned.largest_run * at_once,
          std::to_string(at_once) + " runs at once, the largest " + std::to_string(planned.largest_run / kMiB) + " MiB",
          "--threads 1, or --force");
    if (request.dry_run) return false;
    run_local(plan, planned.todo, threads, registry, job_runner(registry, &stop), stop);
    return true;
  }
  if (request.engine == "parallel") {
    ParallelOptions options = request.parallel;
    options.dry_run = request.dry_run;
    if (!planned.todo.empty()) run_parallel(plan, planned.todo, options, stop);
    return !request.dry_run;
  }
  SlurmOptions options = request.slurm;
  options.dry_run = request.dry_run;
  return run_slurm(plan, planned.todo, options, planned.largest_run, stop);
}

sweep::JobRunner job_runner(const Registry& registry, const std::atomic<bool>* stop) {
  return [&registry, stop](const Scenario& sc, const Site& site, const Variant& v, FrameSink* trace) {
    RunOptions options;
    options.stop = stop;
    options.trace = trace;
    return run_registered(registry, v.level, sc, site, v.strategy, options);
  };
}

JobEnd run_planned_job(const Registry& registry, const sweep::Plan& plan, const sweep::Job& job,
                       const std::atomic<bool>* stop) {
  if (sweep::job_state(plan, job) == sweep::JobState::Done) return JobEnd::AlreadyDone;
  return sweep::run_job(plan, job, registry, job_runner(registry, stop)) ? JobEnd::Done : JobEnd::Failed;
}

namespace {

// A name fit for a file: letters, digits, '.', '-' and '_' kept, anything else '_'.
std::string file_name(const std::string& text) {
  std::string out;
  for (char ch : text) out += std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' ? ch : '_';
  return out;
}

}  // namespace

GatherOutcome gather_into(const std::string& dir, const OutputDir* held) {
  const sweep::Plan plan = sweep::read_plan(dir);
  std::optional<OutputDir> claim;
  if (!held) claim.emplace(dir, std::vector<std::string>{}, std::vector<std::string>{});
  GatherOutcome out;
  out.jobs = plan.jobs.size();
  out.gathered = sweep::gather(plan);
  const sweep::Gathered& g = out.gathered;
  std::map<std::string, std::string> charts;
  for (const auto& c : g.charts) charts[file_name(c.axis) + ".png"] = render::axis_chart_png(c);
  for (std::size_t i = 0; i < g.heat_maps.size(); ++i) {
    const auto& h = g.heat_maps[i];
    std::string name = "heat_" + file_name(h.x_axis) + "_" + file_name(h.y_axis);
    for (const std::string& at : h.fixed) name += "_" + file_name(at);  // the other axes' values, by name
    charts[name + ".png"] = render::heat_map_png(h);
  }
  out.charts = charts.size();
  if (charts.empty()) return out;
  StagingDir staged(fs::path(dir) / ".charts.tmp");
  write_files_atomically(staged.path(), charts);
  staged.move_to(fs::path(dir) / "charts");
  return out;
}

}  // namespace hexswarm::usecases
