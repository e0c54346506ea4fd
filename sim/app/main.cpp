// hexswarm: the command line, the one place that knows every library. Verbs: run (one scenario, one
// seed), compare (paired seeds, several strategies and levels), validate (the motion level, looking for
// collisions and broken invariants), list (the registered components), keys (every scenario key),
// sweep, job and gather (a parameter sweep's plan, jobs and tables; the engines are in engines.cpp), and
// import rcrs (a RoboCup Rescue city as a scenario, import_verb.cpp), and view (the replay viewer,
// view_verb.cpp).
// Exit codes: 0 success; 1 a run that did not complete, a validation that found a fault, or an output that
// could not be written; 2 bad usage, a bad scenario or work that cannot fit in memory; 130 and 143
// stopped by SIGINT and SIGTERM (docs/usage.md).
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "engines.hpp"
#include "import_verb.hpp"
#include "view_verb.hpp"
#include "hexswarm/behaviors/components.hpp"
#include "hexswarm/render/chart.hpp"
#include "hexswarm/render/scene.hpp"
#include "hexswarm/engine/batch.hpp"
#include "hexswarm/engine/grid_run.hpp"
#include "hexswarm/engine/memory_estimate.hpp"
#include "hexswarm/engine/motion_run.hpp"
#include "hexswarm/io/report.hpp"
#include "hexswarm/engine/runner.hpp"
#include "hexswarm/io/scenario_reader.hpp"
#include "hexswarm/io/sweep.hpp"
#include "hexswarm/io/trace.hpp"

namespace hs = hexswarm;

namespace {

const hs::Registry& registry() { return hs::shipped_components(); }

// SIGINT and SIGTERM ask the run to stop at its next tick (RunOptions::stop); the verb then removes its
// temporary files, writes nothing, and exits 128 + the signal's number. Lock-free atomics are safe to
// set from a signal handler.
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
extern "C" void on_signal(int signal) {
  g_signal.store(signal);
  g_stop.store(true);
}

void catch_stop_signals() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  for (const int signal : {SIGINT, SIGTERM}) sigaction(signal, &action, nullptr);
}

// A temporary directory that is removed when it goes out of scope, unless it was moved into place.
class TempDir {
 public:
  explicit TempDir(std::filesystem::path path) : path_(std::move(path)) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  // Replaces `final_dir` with this directory.
  void move_to(const std::filesystem::path& final_dir) {
    std::filesystem::remove_all(final_dir);
    std::filesystem::rename(path_, final_dir);
    path_.clear();
  }

 private:
  std::filesystem::path path_;
};

const std::vector<std::string>& kLevels = hs::run_levels();
// Default output directories: out/<scenario file stem> for run, out/<stem>-compare for compare.
const std::string kRunSuffix, kCompareSuffix = "-compare";

struct Common {
  std::string file;
  std::vector<std::string> sets;
  std::string out;
  std::string level = "grid";
  bool force = false;
};

// `suffix`: what default_out adds to the scenario file's stem for this verb's output directory.
void add_common(CLI::App* cmd, Common& c, const std::string& suffix) {
  cmd->add_option("FILE", c.file, "scenario file (YAML)")->required();
  cmd->add_option("--set", c.sets, "override a scenario key, e.g. --set robots.count=50 (repeatable)")
      ->type_name("KEY.PATH=VALUE");
  cmd->add_option("--out", c.out, "output directory (default: out/<scenario file stem>" + suffix + ")");
  cmd->add_flag("--force", c.force, "run even when the memory estimate exceeds the memory available");
}

// Refuses, before anything runs, work whose estimated peak memory exceeds what the machine has free.
void check_memory(const Common& c, const hs::Scenario& sc, const std::string& level, bool frames, int runs_at_once) {
  if (c.force) return;
  const hs::MemoryEstimate need = hs::estimate_peak_memory(sc, level, frames, runs_at_once);
  const std::uint64_t free = hs::available_memory();
  if (free == 0 || need.bytes <= free) return;
  constexpr std::uint64_t kMiB = 1024 * 1024;
  throw hs::ScenarioError(c.file + ": error: this needs about " + std::to_string(need.bytes / kMiB) + " MiB (" +
                          need.breakdown + ") and the machine has " + std::to_string(free / kMiB) +
                          " MiB available; --force runs it anyway");
}

hs::Scenario load(const Common& c) {
  std::vector<hs::Override> overrides;
  for (const auto& s : c.sets) overrides.push_back(hs::parse_override(s));
  hs::Scenario sc = hs::load_scenario(c.file, overrides, registry());
  hs::check_runnable(sc);
  return sc;
}

// One run uses every core for the motion level's sensing and steering; compare runs one run per core.
int all_cores() { return static_cast<int>(std::max(1U, std::thread::hardware_concurrency())); }

// Throws a usage error naming `flag` when a list names something twice (a comparison of a strategy with
// itself would run it twice and report a ratio of 1).
void check_distinct(const std::string& flag, const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (names[i] == names[j]) throw hs::ScenarioError(flag + ": error: '" + names[i] + "' is named twice");
}

// Throws a usage error naming `flag` (and the nearest valid name) when `name` is not one of `names`.
void check_name(const std::string& flag, const char* what, const std::string& name,
                const std::vector<std::string>& names) {
  if (std::find(names.begin(), names.end(), name) != names.end()) return;
  throw hs::ScenarioError(flag + ": error: unknown " + what + " '" + name + "'" +
                          hs::suggestion(name, names, "; expected one of: " + hs::join(names)));
}

hs::RunResult run_at(const std::string& level, const hs::Scenario& sc, const std::string& name,
                     hs::RunOptions options = {}) {
  return hs::run_registered(registry(), level, sc, name, std::move(options));
}

std::string default_out(const Common& c, const std::string& suffix) {
  return (std::filesystem::path("out") / (std::filesystem::path(c.file).stem().string() + suffix)).string();
}

void print_run(const hs::RunResult& r) {
  std::cout << r.strategy << " on " << r.scenario << " (seed " << r.seed << ", comm.share " << r.share
            << "): " << r.status << " at step " << r.completion_time << ", lower bound " << r.lower_bound << ", "
            << r.cells_explored << "/" << r.cells_total << " cells, connected " << r.connected_fraction * 100
            << "% of ticks, overlap " << r.overlap_cells << " cells\n";
  if (!r.motion) return;
  const hs::MotionResult& m = *r.motion;
  std::cout << "motion level: " << m.completion_seconds << " s = " << hs::completion_steps(r) << " steps of "
            << m.seconds_per_step << " s; contacts robot-robot " << m.robot_robot << ", robot-obstacle "
            << m.robot_obstacle << ", robot-wall " << m.robot_wall << "; min clearance " << m.min_clearance << " m\n";
}

// A line on stderr every few seconds while a long run lasts.
std::function<void(hs::Tick, double)> progress_line() {
  auto start = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
  auto last = std::make_shared<double>(0.0);
  return [start, last](hs::Tick t, double explored) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - *start).count();
    if (s - *last < 5.0) return;
    *last = s;
    std::cerr << "run: tick " << t << ", " << explored * 100 << "% explored, " << s << " s\n";
  };
}

// A run the user waits for: a progress line, every core for the motion level's sensing and steering,
// and a stop on SIGINT or SIGTERM.
hs::RunOptions long_run_options() {
  hs::RunOptions options;
  options.progress = progress_line();
  options.threads = all_cores();
  options.stop = &g_stop;
  return options;
}

// The robots a trace holds the beliefs of: those listed, or the default.
std::vector<hs::RobotId> traced_beliefs(const std::vector<int>& listed, const hs::Scenario& sc) {
  if (listed.empty()) return hs::default_traced_beliefs(sc.robot_count());
  std::vector<hs::RobotId> out;
  for (const int r : listed) {
    if (r >= sc.robot_count())
      throw hs::ScenarioError("--trace-beliefs: error: robot " + std::to_string(r) + " is not in the team (ids 0.." +
                              std::to_string(sc.robot_count() - 1) + ")");
    out.push_back(r);
  }
  return out;
}

struct RunOutputs {
  bool frames = false;
  std::string video;
  bool trace = false;
  std::vector<int> trace_beliefs;
  int trace_every = 1;
};

int cmd_run(const Common& c, const std::string& strategy_name, const std::vector<long long>& seed,
            const RunOutputs& want) {
  check_name("--level", "level", c.level, kLevels);
  if (!want.video.empty() && !hs::app::on_path("ffmpeg"))
    throw hs::ScenarioError(
        "--video: error: ffmpeg is not installed (apt-get install ffmpeg); the frames alone "
        "need only --frames");
  hs::Scenario sc = load(c);
  if (!strategy_name.empty()) {
    check_name("--strategy", "strategy", strategy_name, registry().strategy_names());
    sc.strategy = strategy_name;
  }
  if (!seed.empty()) sc.seed = static_cast<std::uint64_t>(seed.front());
  const bool frames = want.frames || !want.video.empty();
  check_memory(c, sc, c.level, frames, 1);
  const std::string out = c.out.empty() ? default_out(c, kRunSuffix) : c.out;
  const std::vector<hs::RobotId> beliefs = want.trace ? traced_beliefs(want.trace_beliefs, sc) : std::vector<hs::RobotId>{};
  hs::RunOptions options = long_run_options();
  // Frames and the trace go to temporary directories while the run lasts; they are moved into place
  // once every other output is written.
  std::optional<TempDir> frames_dir, trace_dir;
  std::optional<hs::render::PngFrameRecorder> recorder;
  std::optional<hs::TraceWriter> trace;
  if (frames) {
    frames_dir.emplace(std::filesystem::path(out) / ".frames.tmp");
    recorder.emplace(frames_dir->path().string(), sc.render.width, sc.render.height, sc.name + " / " + sc.strategy,
                     sc.render.cell_ids);
    options.frames = &*recorder;
  }
  if (want.trace) {
    trace_dir.emplace(std::filesystem::path(out) / ".trace.tmp");
    trace.emplace((trace_dir->path() / "trace.jsonl.gz").string(),
                  hs::TraceInfo{sc.name, sc.strategy, c.level, sc.seed, beliefs, want.trace_every});
    options.trace = &*trace;
    options.trace_every = want.trace_every;
  }
  const hs::RunResult r = run_at(c.level, sc, sc.strategy, options);
  const int written = recorder ? recorder->finish() : 0;
  if (trace) trace->close();
  hs::write_outputs(out, {{"summary.json", hs::summary_json(r)}, {"coverage.csv", hs::coverage_csv(r)}});
  if (frames_dir) frames_dir->move_to(std::filesystem::path(out) / "frames");
  if (trace_dir) std::filesystem::rename(trace_dir->path() / "trace.jsonl.gz", std::filesystem::path(out) / "trace.jsonl.gz");
  print_run(r);
  std::cout << "wrote " << out << "/summary.json and " << out << "/coverage.csv\n";
  if (written > 0) std::cout << "wrote " << written << " frames to " << out << "/frames/\n";
  if (trace) std::cout << "wrote " << out << "/trace.jsonl.gz\n";
  if (!want.video.empty()) {
    const std::string cmd = "ffmpeg -y -loglevel error -framerate 30 -i '" + out + "/frames/frame_%06d.png' " +
                            "-vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -pix_fmt yuv420p '" + want.video + "'";
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("ffmpeg could not make " + want.video);
    std::cout << "wrote " << want.video << "\n";
  }
  return r.completed ? 0 : 1;
}

// The chart's series: one per variant, a reconstructed strategy labelled so.
std::vector<hs::render::CoverageSeries> chart_series(const std::vector<hs::Variant>& variants,
                                                     std::vector<hs::CoverageBand> bands) {
  std::vector<hs::render::CoverageSeries> out;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const bool reconstructed = registry().strategy(variants[v].strategy)->description.rfind("reconstruction", 0) == 0;
    out.push_back({variants[v].label() + (reconstructed ? " (reconstruction)" : ""), std::move(bands[v])});
  }
  return out;
}

int cmd_compare(const Common& c, const std::vector<std::string>& strategy_names,
                const std::vector<std::string>& level_names, int runs, unsigned threads, bool traces) {
  if (level_names.empty()) throw hs::ScenarioError("--levels: error: name at least one level");
  for (const auto& level : level_names) check_name("--levels", "level", level, kLevels);
  check_distinct("--levels", level_names);
  const hs::Scenario sc = load(c);
  if (strategy_names.empty()) throw hs::ScenarioError("--strategies: error: name at least one strategy");
  for (const auto& s : strategy_names) check_name("--strategies", "strategy", s, registry().strategy_names());
  check_distinct("--strategies", strategy_names);
  const bool motion = std::find(level_names.begin(), level_names.end(), "motion") != level_names.end();
  const int at_once =
      static_cast<int>(std::min<std::size_t>(threads, strategy_names.size() * level_names.size() * runs));
  check_memory(c, sc, motion ? "motion" : "grid", false, at_once);
  std::vector<hs::Variant> variants;
  std::vector<std::string> strategies;  // the variants' labels
  for (const auto& s : strategy_names)
    for (const auto& level : level_names) {
      variants.push_back({s, level});
      strategies.push_back(variants.back().label());
    }
  const auto start = std::chrono::steady_clock::now();
  int last_shown = -1;
  auto progress = [&](int done, int total) {
    const int tenth = done * 10 / total;
    if (tenth == last_shown && done != total) return;
    last_shown = tenth;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "compare: " << done << "/" << total << " runs, " << s << " s\n";
  };
  const std::string out = c.out.empty() ? default_out(c, kCompareSuffix) : c.out;
  // With --trace, each run's trace goes to DIR/traces/<variant>-s<seed>/ (a temporary directory until
  // every other output is written), for `hexswarm view DIR`.
  std::optional<TempDir> trace_dir;
  if (traces) trace_dir.emplace(std::filesystem::path(out) / ".traces.tmp");
  auto run_variant = [&](const hs::Scenario& s, const hs::Variant& v) {
    hs::RunOptions options;
    options.stop = &g_stop;
    if (!trace_dir) return run_at(v.level, s, v.strategy, options);
    const auto dir = trace_dir->path() / (v.label() + "-s" + std::to_string(s.seed));
    std::filesystem::create_directories(dir);
    hs::TraceWriter trace((dir / "trace.jsonl.gz").string(),
                          hs::TraceInfo{s.name, v.strategy, v.level, s.seed, hs::default_traced_beliefs(s.robot_count())});
    options.trace = &trace;
    hs::RunResult r = run_at(v.level, s, v.strategy, options);
    trace.close();
    return r;
  };
  const auto results = hs::run_paired(sc, variants, runs, run_variant, threads, progress);
  const std::string text = hs::compare_json(sc.name, strategies, results);
  const auto j = nlohmann::ordered_json::parse(text);  // for the lines printed below
  const auto bands = hs::coverage_bands(results);
  // The chart first, beside the others' place, so that a failure to write any of them leaves DIR as it was.
  {
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
  }
  const std::string chart = out + "/.coverage.png.new";
  hs::render::write_coverage_chart(chart, chart_series(variants, bands),
                                   sc.name + ": coverage over " + std::to_string(runs) + " paired runs");
  try {
    hs::write_outputs(out,
                      {{"compare.json", text}, {"coverage_mean.csv", hs::compare_coverage_csv(strategies, bands)}});
  } catch (...) {
    std::filesystem::remove(chart);
    throw;
  }
  std::filesystem::rename(chart, out + "/coverage.png");
  if (trace_dir) trace_dir->move_to(std::filesystem::path(out) / "traces");
  bool all_completed = true;
  for (std::size_t s = 0; s < strategies.size(); ++s) {
    const auto& e = j["strategies"][strategies[s]];
    std::cout << strategies[s] << ": completion " << e["completion_time"]["mean"].get<double>() << " +- "
              << e["completion_time"]["ci95"].get<double>() << " (95% CI) grid steps over " << runs
              << " runs, /lower bound " << e["completion_over_lower_bound"]["mean"].get<double>() << ", connected "
              << e["connected_fraction"]["mean"].get<double>() * 100 << "%\n";
    all_completed = all_completed && e["completed"].get<int>() == runs;
  }
  for (const auto& [name, r] : j["ratios"].items())
    std::cout << name << ": " << r["mean"].get<double>() << " +- " << r["ci95"].get<double>() << " (95% CI, paired)\n";
  std::cout << "wrote " << out << "/compare.json, " << out << "/coverage_mean.csv and " << out << "/coverage.png\n";
  if (traces) std::cout << "wrote a trace of each run to " << out << "/traces/ (hexswarm view " << out << ")\n";
  return all_completed ? 0 : 1;
}

int cmd_validate(const Common& c, const std::string& strategy_name, const std::vector<long long>& seed) {
  hs::Scenario sc = load(c);
  if (!strategy_name.empty()) {
    check_name("--strategy", "strategy", strategy_name, registry().strategy_names());
    sc.strategy = strategy_name;
  }
  if (!seed.empty()) sc.seed = static_cast<std::uint64_t>(seed.front());
  check_memory(c, sc, "motion", false, 1);
  const hs::RunResult r = run_at("motion", sc, sc.strategy, long_run_options());
  print_run(r);
  const hs::MotionResult& m = *r.motion;
  for (const auto& f : m.faults) std::cout << c.file << ": fault: " << f << "\n";
  if (m.fault_count > m.faults.size()) std::cout << "... and " << m.fault_count - m.faults.size() << " more faults\n";
  // A run that ran out of time is a fault of the motion (robots stranded) or of the strategy; one whose
  // robots all failed is what the scenario's failure rate did, and says nothing about the motion.
  const bool timed_out = !r.completed && r.status != "all_failed";
  if (timed_out) std::cout << c.file << ": fault: the run ended " << r.status << " before every cell was explored\n";
  const bool ok = m.fault_count == 0 && !timed_out;
  std::cout << (ok ? "valid: " : "INVALID: ") << m.fault_count << " faults (contacts and broken invariants)\n";
  return ok ? 0 : 1;
}

// What a sweep's engines run for each job: the job's strategy at its level, stopped by SIGINT/SIGTERM.
hs::RunResult run_sweep_job(const hs::Scenario& sc, const hs::Variant& v, hs::FrameSink* trace) {
  hs::RunOptions options;
  options.stop = &g_stop;
  options.trace = trace;
  return run_at(v.level, sc, v.strategy, options);
}

// A name fit for a file: letters, digits, '.', '-' and '_' kept, anything else '_'.
std::string file_name(const std::string& text) {
  std::string out;
  for (char ch : text) out += std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' ? ch : '_';
  return out;
}

// gather: the tables, then the charts into DIR/charts (replaced whole, once they are all drawn).
int cmd_gather(const std::string& dir) {
  const hs::sweep::Plan plan = hs::sweep::read_plan(dir);
  const hs::sweep::Gathered g = hs::sweep::gather(plan);
  TempDir charts(std::filesystem::path(dir) / ".charts.tmp");
  for (const auto& c : g.charts)
    hs::render::write_axis_chart((charts.path() / (file_name(c.axis) + ".png")).string(), c);
  for (std::size_t i = 0; i < g.heat_maps.size(); ++i) {
    const auto& h = g.heat_maps[i];
    std::string name = "heat_" + file_name(h.x_axis) + "_" + file_name(h.y_axis);
    if (g.heat_maps.size() > 1) name += "_" + std::to_string(i);
    hs::render::write_heat_map((charts.path() / (name + ".png")).string(), h);
  }
  const std::size_t drawn = g.charts.size() + g.heat_maps.size();
  if (drawn > 0) charts.move_to(std::filesystem::path(dir) / "charts");
  std::cout << "gathered " << g.done << " of " << plan.jobs.size() << " runs (" << g.failed << " failed, " << g.pending
            << " not run) into " << dir << "/runs.csv and " << dir << "/table.csv";
  if (drawn > 0) std::cout << "; " << drawn << " charts in " << dir << "/charts/";
  std::cout << "\n";
  if (g.failed > 0)
    std::cout << "failed jobs leave runs/<job>/error.json; hexswarm sweep FILE --retry-failed reruns them\n";
  return g.failed == 0 && g.pending == 0 ? 0 : 1;
}

int cmd_job(const std::string& dir, const std::vector<std::string>& ids) {
  const hs::sweep::Plan plan = hs::sweep::read_plan(dir);
  std::vector<const hs::sweep::Job*> jobs;  // every id checked before any job runs
  for (const auto& id : ids) jobs.push_back(&hs::sweep::find_job(plan, id));
  bool all_ok = true;
  for (const auto* job : jobs) {
    if (hs::sweep::job_state(plan, *job) == hs::sweep::JobState::Done) {
      std::cout << job->id << ": done already\n";
      continue;
    }
    const bool ok = hs::sweep::run_job(plan, *job, registry(), run_sweep_job);
    std::cout << job->id << (ok ? ": done\n" : ": failed, see " + hs::sweep::job_dir(plan, *job) + "/error.json\n");
    all_ok = all_ok && ok;
  }
  return all_ok ? 0 : 1;
}

struct SweepArgs {
  std::string file, out, engine = "local";
  bool plan_only = false, retry_failed = false, dry_run = false, force = false, no_wait = false;
  unsigned threads = 0;
  hs::app::ParallelOptions parallel;
  hs::app::SlurmOptions slurm;
};

// The largest estimated peak memory of one run over the plan's points and levels.
std::uint64_t largest_run_memory(const hs::SweepSpec& spec) {
  std::uint64_t peak = 0;
  for (const auto& point : spec.points)
    for (const auto& level : spec.levels)
      peak = std::max(peak, hs::estimate_peak_memory(point.scenario, level, false, 1).bytes);
  return peak;
}

int cmd_sweep(SweepArgs a) {
  const hs::SweepSpec spec = hs::read_sweep(a.file, registry(), kLevels);
  const std::string dir = !a.out.empty() ? a.out
                          : !spec.out.empty()
                              ? spec.out
                              : (std::filesystem::path("out") / std::filesystem::path(a.file).stem()).string();
  const hs::sweep::Plan plan = hs::sweep::make_plan(spec, dir);
  hs::sweep::write_plan(plan);
  const auto todo = hs::sweep::jobs_to_run(plan, a.retry_failed);
  auto count = [](std::size_t n, const std::string& one, const std::string& many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  std::cout << count(plan.jobs.size(), "job", "jobs") << ": " << count(plan.points, "point", "points") << " x "
            << count(plan.strategies.size(), "strategy", "strategies") << " x "
            << count(plan.levels.size(), "level", "levels") << " x "
            << count(static_cast<std::size_t>(plan.runs), "run", "runs") << "; " << todo.size() << " to run; plan in "
            << dir << "/plan.jsonl\n";
  if (a.plan_only) return 0;
  const unsigned threads = a.threads > 0 ? a.threads : static_cast<unsigned>(all_cores());
  const std::uint64_t peak = largest_run_memory(spec);
  if (a.engine == "local") {
    const std::uint64_t free = hs::available_memory();
    const std::uint64_t need = peak * std::min<std::uint64_t>(threads, std::max<std::size_t>(1, todo.size()));
    constexpr std::uint64_t kMiB = 1024 * 1024;
    if (!a.force && free > 0 && need > free)
      throw hs::ScenarioError(a.file + ": error: " + std::to_string(threads) + " runs at once need about " +
                              std::to_string(need / kMiB) + " MiB and the machine has " + std::to_string(free / kMiB) +
                              " MiB available; --threads 1, or --force");
    if (a.dry_run) return 0;
    hs::app::run_local(plan, todo, threads, registry(), run_sweep_job, g_stop);
  } else if (a.engine == "parallel") {
    a.parallel.dry_run = a.dry_run;
    if (!todo.empty()) hs::app::run_parallel(plan, todo, a.parallel, g_stop);
    if (a.dry_run) return 0;
  } else {
    a.slurm.dry_run = a.dry_run;
    a.slurm.wait = !a.no_wait;
    if (!hs::app::run_slurm(plan, todo, a.slurm, peak, g_stop)) {
      if (!a.dry_run) std::cout << "submitted; once the array has run: hexswarm gather " << dir << "\n";
      return 0;
    }
  }
  return cmd_gather(dir);
}

int cmd_keys(const std::string& section, bool markdown) {
  std::cout << (markdown ? hs::keys_markdown(registry()) : hs::keys_listing(registry(), section));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  catch_stop_signals();  // first: a signal that comes early must still leave nothing behind
  CLI::App app{"hexswarm: a swarm of robots with local radio searching a hexagonal map (Cui et al. 2004)"};
  app.require_subcommand(1);

  Common run_opts;
  std::string run_strategy;
  std::vector<long long> run_seed;
  RunOutputs run_outputs;
  CLI::App* run = app.add_subcommand("run", "run one scenario; writes DIR/summary.json and DIR/coverage.csv");
  add_common(run, run_opts, kRunSuffix);
  run->add_option("--level", run_opts.level, "grid (the paper's model) or motion (Box2D bodies)")
      ->capture_default_str();
  const std::string strategy_help = "strategy, overriding the scenario's: " + hs::join(registry().strategy_names());
  run->add_option("--strategy", run_strategy, strategy_help);
  // Signed, so that a negative seed is an error rather than a wrapped-around 18446744073709551615; the
  // same range as the scenario's seed key.
  run->add_option("--seed", run_seed, "seed, overriding the scenario's")
      ->expected(1)
      ->check(CLI::Range(0LL, 1LL << 62));
  run->add_flag("--frames", run_outputs.frames, "write DIR/frames/frame_NNNNNN.png every render.every grid steps");
  run->add_option("--video", run_outputs.video, "also make an MP4 of the frames (needs ffmpeg)")->type_name("FILE.mp4");
  CLI::Option* trace_flag = run->add_flag(
      "--trace", run_outputs.trace,
      "write DIR/trace.jsonl.gz, every step and the robots' beliefs, for hexswarm view (docs/trace.md)");
  run->add_option("--trace-beliefs", run_outputs.trace_beliefs,
                  "the robots whose beliefs the trace holds (default: all, up to 64 robots; none beyond)")
      ->delimiter(',')
      ->check(CLI::Range(0, 999999))
      ->needs(trace_flag);
  run->add_option("--trace-every", run_outputs.trace_every,
                  "a trace frame every K steps (K frames at the motion level), for large runs (default 1)")
      ->type_name("K")
      ->check(CLI::Range(1, 1000000))
      ->needs(trace_flag);

  Common cmp_opts;
  std::vector<std::string> strategies = {"gebea", "parallel_alignment", "frontier"};
  std::vector<std::string> levels = {"grid"};
  int runs = 30;
  unsigned threads = std::max(1U, std::thread::hardware_concurrency());
  CLI::App* cmp = app.add_subcommand("compare", "paired seeds across strategies; writes DIR/compare.json");
  add_common(cmp, cmp_opts, kCompareSuffix);
  cmp->add_option("--strategies", strategies, "comma-separated strategies: " + hs::join(registry().strategy_names()))
      ->delimiter(',')
      ->capture_default_str();
  cmp->add_option("--levels", levels, "comma-separated levels: grid, motion")->delimiter(',')->capture_default_str();
  cmp->add_option("--runs", runs, "paired runs per strategy: seeds seed .. seed+runs-1")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmp->add_option("--threads", threads, "worker threads")->check(CLI::Range(1, 256))->capture_default_str();
  bool cmp_traces = false;
  cmp->add_flag("--trace", cmp_traces, "also write DIR/traces/<strategy>-s<seed>/trace.jsonl.gz for hexswarm view");

  Common val_opts;
  std::string val_strategy;
  CLI::App* val = app.add_subcommand(
      "validate", "run the motion level; exit 1 on any contact or broken invariant (which robots, where, when)");
  val->add_option("FILE", val_opts.file, "scenario file (YAML)")->required();
  val->add_option("--set", val_opts.sets, "override a scenario key (repeatable)")->type_name("KEY.PATH=VALUE");
  val->add_option("--strategy", val_strategy, strategy_help);
  std::vector<long long> val_seed;
  val->add_option("--seed", val_seed, "seed, overriding the scenario's")
      ->expected(1)
      ->check(CLI::Range(0LL, 1LL << 62));
  val->add_flag("--force", val_opts.force, "run even when the memory estimate exceeds the memory available");

  CLI::App* list = app.add_subcommand("list", "print the registered strategies, task allocators and pilots");

  std::string keys_section;
  bool markdown = false;
  CLI::App* keys = app.add_subcommand("keys", "print every scenario key: path, type, default, range or choices, doc");
  keys->add_option("SECTION", keys_section, "only the keys of this section (map, comm, gebea, ...)");
  keys->add_flag("--markdown", markdown, "as the Markdown table of docs/scenario-keys.md");

  SweepArgs sw;
  CLI::App* sweep_cmd = app.add_subcommand(
      "sweep", "plan, run and gather a parameter sweep (docs/sweeps.md); writes DIR/runs.csv and DIR/table.csv");
  sweep_cmd->add_option("FILE", sw.file, "sweep file (YAML)")->required();
  sweep_cmd->add_option("--out", sw.out, "sweep directory (default: the file's out, or out/<sweep file stem>)");
  sweep_cmd->add_option("--engine", sw.engine, "local (this machine), parallel (GNU parallel) or slurm (sbatch array)")
      ->check(CLI::IsMember({"local", "parallel", "slurm"}))
      ->capture_default_str();
  sweep_cmd->add_flag("--plan", sw.plan_only, "only write DIR/plan.jsonl and print the number of jobs");
  sweep_cmd->add_flag("--retry-failed", sw.retry_failed, "run the failed jobs again too");
  sweep_cmd->add_flag("--dry-run", sw.dry_run, "print (parallel) or write (slurm) what would run, run nothing");
  sweep_cmd->add_flag("--force", sw.force, "run even when the memory estimate exceeds the memory available");
  sweep_cmd->add_option("--threads", sw.threads, "local: runs at once (default: every core)")
      ->check(CLI::Range(1, 256));
  sweep_cmd->add_option("--jobs", sw.parallel.jobs, "parallel: job slots per host (parallel's --jobs)")
      ->check(CLI::Range(1, 100000));
  sweep_cmd->add_option("--sshlogin", sw.parallel.sshlogins, "parallel: a host to run on, as parallel's --sshlogin");
  sweep_cmd->add_option("--slf", sw.parallel.slf, "parallel: a file of hosts, as parallel's --sshloginfile");
  sweep_cmd->add_option("--partition", sw.slurm.partition, "slurm: the partition (default: the cluster's)");
  sweep_cmd->add_option("--time", sw.slurm.time, "slurm: time limit per array task")->capture_default_str();
  sweep_cmd->add_option("--mem", sw.slurm.mem,
                        "slurm: memory per array task (default: twice the largest run's estimate)");
  sweep_cmd->add_option("--chunk", sw.slurm.chunk, "slurm: jobs per array task (default: at most 1000 tasks)")
      ->check(CLI::Range(1, 1000000));
  sweep_cmd->add_option("--max-running", sw.slurm.max_running, "slurm: array tasks at once, the array's %K")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  sweep_cmd->add_flag("--no-wait", sw.no_wait, "slurm: submit and return; gather later");

  std::string job_dir;
  std::vector<std::string> job_ids;
  CLI::App* job = app.add_subcommand("job", "run jobs of a planned sweep (what the engines call)");
  job->add_option("DIR", job_dir, "the sweep directory")->required();
  job->add_option("ID", job_ids, "job ids from DIR/plan.jsonl")->required();

  std::string gather_dir;
  CLI::App* gather = app.add_subcommand("gather", "(re)write DIR/runs.csv, DIR/table.csv and DIR/charts/ of a sweep");
  gather->add_option("DIR", gather_dir, "the sweep directory")->required();

  hs::app::ImportArgs import_args;
  CLI::App* import_rcrs = hs::app::add_import(app, import_args);
  hs::app::ViewArgs view_args;
  CLI::App* view = hs::app::add_view(app, view_args);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (*run) return cmd_run(run_opts, run_strategy, run_seed, run_outputs);
    if (*val) return cmd_validate(val_opts, val_strategy, val_seed);
    if (*list) {
      std::cout << registry().listing();
      return 0;
    }
    if (*keys) return cmd_keys(keys_section, markdown);
    if (*sweep_cmd) return cmd_sweep(sw);
    if (*job) return cmd_job(job_dir, job_ids);
    if (*gather) return cmd_gather(gather_dir);
    if (*import_rcrs) return hs::app::run_import(import_args, argc, argv);
    if (*view) return hs::app::run_view(view_args, g_stop);
    return cmd_compare(cmp_opts, strategies, levels, runs, threads, cmp_traces);
  } catch (const hs::RunStopped&) {
    const int signal = g_signal.load();
    std::cerr << "hexswarm: " << app.get_subcommands().front()->get_name() << " stopped by "
              << (signal == SIGTERM ? "SIGTERM" : "SIGINT") << "; temporary files removed, nothing written\n";
    return 128 + signal;
  } catch (const hs::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const hs::ImportError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "hexswarm: error: " << e.what() << "\n";
    return 1;
  }
}
