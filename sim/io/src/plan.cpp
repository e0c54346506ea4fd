#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "hexswarm/core/files.hpp"
#include "hexswarm/engine/grid_run.hpp"
#include "hexswarm/io/report.hpp"
#include "hexswarm/io/sweep.hpp"
#include "hexswarm/io/trace.hpp"
#include "provenance_json.hpp"

namespace hexswarm::sweep {
namespace fs = std::filesystem;
namespace {

constexpr int kFormat = 1;

std::string padded(std::size_t value, std::size_t width) {
  std::string s = std::to_string(value);
  return std::string(width > s.size() ? width - s.size() : 0, '0') + s;
}

std::string sweep_json(const Plan& plan) {
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["scenario"] = plan.scenario_source;
  j["axes"] = plan.axes;
  j["strategies"] = plan.strategies;
  j["levels"] = plan.levels;
  j["runs"] = plan.runs;
  j["trace"] = plan.trace;
  j["points"] = plan.points;
  j["jobs"] = plan.jobs.size();
  auto provenance = provenance_json(plan.provenance);
  provenance["sweep_path"] = plan.sweep_file;
  provenance["sweep_sha256"] = plan.sweep_sha256;
  j["provenance"] = provenance;
  return j.dump(2) + "\n";
}

// Whether a plan file on disk is the one this plan would write: sweep.json's provenance aside, which
// names the program's version (a rebuilt program resumes a sweep) and the files' paths as given.
bool same_plan_file(const std::string& name, const std::string& on_disk, const std::string& text) {
  if (name != "sweep.json") return on_disk == text;
  auto a = nlohmann::ordered_json::parse(on_disk, nullptr, false), b = nlohmann::ordered_json::parse(text);
  if (a.is_discarded() || !a.is_object()) return false;
  a.erase("provenance");
  b.erase("provenance");
  return a == b;
}

std::string plan_jsonl(const Plan& plan) {
  std::string out;
  for (const Job& job : plan.jobs) {
    nlohmann::ordered_json j;
    j["job"] = job.id;
    j["point"] = job.point;
    nlohmann::ordered_json overrides = nlohmann::ordered_json::object();
    for (const Override& o : job.overrides) overrides[o.path] = o.value;
    j["overrides"] = overrides;
    j["strategy"] = job.strategy;
    j["level"] = job.level;
    j["seed"] = job.seed;
    out += j.dump() + "\n";
  }
  return out;
}

// Temporary job directories are named after the host and process that write them, so that a later run
// can tell which ones a killed process left.
std::string host_name() {
  char buf[256] = {};
  gethostname(buf, sizeof buf - 1);
  return buf;
}
const std::string kTempPrefix = ".tmp-";

std::string temp_name(const Job& job) {
  std::ostringstream os;
  os << kTempPrefix << host_name() << "-" << getpid() << "-" << job.id;
  return os.str();
}

// A job's outputs are written into a fresh temporary directory beside its final one (a trace as the run
// goes), then moved into place.
fs::path fresh_temp_dir(const Plan& plan, const Job& job) {
  const fs::path tmp = fs::path(plan.dir) / "runs" / temp_name(job);
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  return tmp;
}

// Writes `files` into `tmp`, then moves it into place (replacing a failed job's directory). When another
// engine finished the same job first, its result stays.
void write_job_dir(const Plan& plan, const Job& job, const fs::path& tmp,
                   const std::vector<std::pair<std::string, std::string>>& files) {
  const fs::path final_dir = fs::path(plan.dir) / "runs" / job.id;
  try {
    write_files_atomically(tmp, std::map<std::string, std::string>(files.begin(), files.end()));
    std::error_code ec;
    if (fs::exists(final_dir / "error.json", ec)) fs::remove_all(final_dir);
    fs::rename(tmp, final_dir, ec);
    if (ec) fs::remove_all(tmp);  // the job is already there, from another engine
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
}

}  // namespace

Plan make_plan(const SweepSpec& spec, const std::string& dir) {
  Plan plan;
  plan.dir = dir;
  plan.scenario_source = spec.scenario_source;
  plan.scenario_text = spec.scenario_text;
  plan.sweep_file = spec.file;
  plan.sweep_sha256 = spec.sweep_sha256;
  plan.provenance = spec.provenance;
  plan.axes = spec.axes;
  plan.strategies = spec.strategies;
  plan.levels = spec.levels;
  plan.runs = spec.runs;
  plan.trace = spec.trace;
  plan.points = spec.points.size();
  const std::size_t width = std::max<std::size_t>(4, std::to_string(spec.points.size() - 1).size());
  for (std::size_t p = 0; p < spec.points.size(); ++p) {
    const SweepPoint& point = spec.points[p];
    for (const std::string& strategy : spec.strategies)
      for (const std::string& level : spec.levels)
        for (int i = 0; i < spec.runs; ++i) {
          Job job;
          job.point = p;
          job.strategy = strategy;
          job.level = level;
          job.seed = point.scenario.seed + static_cast<std::uint64_t>(i);
          for (const Override& o : point.overrides) job.overrides.push_back({o.path, o.value});
          job.id = "p" + padded(p, width) + "-" + strategy + "-" + level + "-s" + std::to_string(job.seed);
          plan.jobs.push_back(std::move(job));
        }
  }
  return plan;
}

void write_plan(const Plan& plan) {
  const fs::path dir(plan.dir);
  const std::vector<std::pair<std::string, std::string>> files = {
      {"sweep.json", sweep_json(plan)}, {"scenario.yaml", plan.scenario_text}, {"plan.jsonl", plan_jsonl(plan)}};
  std::error_code ec;
  if (fs::exists(dir / "plan.jsonl", ec)) {
    for (const auto& [name, text] : files)
      if (!fs::is_regular_file(dir / name, ec) || !same_plan_file(name, read_file(dir / name), text))
        throw ScenarioError(plan.dir +
                            ": error: holds the plan of another sweep, or of this one before it was "
                            "edited (" +
                            name + " differs); give another --out, or remove " + plan.dir);
    return;
  }
  std::map<std::string, std::string> out(files.begin(), files.end());
  write_files_atomically(plan.dir, out);
}

Plan read_plan(const std::string& dir) {
  const fs::path d(dir);
  std::error_code ec;
  if (!fs::is_regular_file(d / "plan.jsonl", ec) || !fs::is_regular_file(d / "sweep.json", ec))
    throw ScenarioError(dir + ": error: no sweep plan here (plan.jsonl); make one with hexswarm sweep FILE --plan");
  Plan plan;
  plan.dir = dir;
  try {
    const auto meta = nlohmann::ordered_json::parse(read_file(d / "sweep.json"));
    if (meta.at("format").get<int>() != kFormat)
      throw ScenarioError((d / "sweep.json").string() + ": error: written by another version of hexswarm");
    plan.scenario_source = meta.at("scenario").get<std::string>();
    plan.axes = meta.at("axes").get<std::vector<std::string>>();
    plan.strategies = meta.at("strategies").get<std::vector<std::string>>();
    plan.levels = meta.at("levels").get<std::vector<std::string>>();
    plan.runs = meta.at("runs").get<int>();
    plan.trace = meta.at("trace").get<bool>();
    plan.points = meta.at("points").get<std::size_t>();
  } catch (const nlohmann::json::exception& e) {
    throw ScenarioError((d / "sweep.json").string() + ": error: " + e.what());
  }
  plan.scenario_text = read_file(d / "scenario.yaml");
  std::ifstream in(d / "plan.jsonl");
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    try {
      const auto j = nlohmann::ordered_json::parse(line);
      Job job;
      job.id = j.at("job").get<std::string>();
      job.point = j.at("point").get<std::size_t>();
      for (const auto& [path, value] : j.at("overrides").items())
        job.overrides.push_back({path, value.get<std::string>()});
      job.strategy = j.at("strategy").get<std::string>();
      job.level = j.at("level").get<std::string>();
      job.seed = j.at("seed").get<std::uint64_t>();
      plan.jobs.push_back(std::move(job));
    } catch (const nlohmann::json::exception& e) {
      throw ScenarioError((d / "plan.jsonl").string() + ":" + std::to_string(line_no) + ": error: " + e.what());
    }
  }
  return plan;
}

std::string job_dir(const Plan& plan, const Job& job) { return (fs::path(plan.dir) / "runs" / job.id).string(); }

JobState job_state(const Plan& plan, const Job& job) {
  const fs::path d = job_dir(plan, job);
  std::error_code ec;
  if (fs::is_regular_file(d / "summary.json", ec)) return JobState::Done;
  if (fs::is_regular_file(d / "error.json", ec)) return JobState::Failed;
  return JobState::Pending;
}

std::vector<Job> jobs_to_run(const Plan& plan, bool retry_failed) {
  std::vector<Job> out;
  for (const Job& job : plan.jobs) {
    const JobState state = job_state(plan, job);
    if (state == JobState::Pending || (retry_failed && state == JobState::Failed)) out.push_back(job);
  }
  return out;
}

const Job& find_job(const Plan& plan, const std::string& id) {
  for (const Job& job : plan.jobs)
    if (job.id == id) return job;
  std::vector<std::string> known;
  for (const Job& job : plan.jobs) known.push_back(job.id);
  throw ScenarioError((fs::path(plan.dir) / "plan.jsonl").string() + ": error: no job '" + id + "'" +
                      suggestion(id, known));
}

bool run_job(const Plan& plan, const Job& job, const Registry& registry, const JobRunner& run) {
  int exit_code = 1;
  std::string error;
  const fs::path tmp = fresh_temp_dir(plan, job);
  try {
    LoadedScenario loaded = parse_scenario(plan.scenario_text, plan.scenario_source, job.overrides, registry);
    Scenario& sc = loaded.scenario;
    sc.seed = job.seed;
    sc.strategy = job.strategy;
    std::optional<TraceWriter> trace;
    if (plan.trace)
      trace.emplace((tmp / "trace.jsonl.gz").string(),
                    TraceInfo{sc.name, job.strategy, job.level, sc.seed, default_traced_beliefs(sc.robot_count()), 1,
                             sc.provenance});
    const RunResult r = run(sc, *loaded.site, {job.strategy, job.level}, trace ? &*trace : nullptr);
    if (trace) trace->close();
    write_job_dir(plan, job, tmp,
                  {{"summary.json", summary_json(r, false)},
                   {"coverage.csv", coverage_csv(r)},
                   {"profile.json", profile_json(r)}});
    return true;
  } catch (const RunStopped&) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  } catch (const ScenarioError& e) {
    exit_code = 2;
    error = e.what();
  } catch (const std::exception& e) {
    error = e.what();
  }
  nlohmann::ordered_json j;
  j["job"] = job.id;
  j["exit_code"] = exit_code;
  j["error"] = error;
  write_job_dir(plan, job, fresh_temp_dir(plan, job), {{"error.json", j.dump(2) + "\n"}});
  return false;
}

void remove_stale_temporaries(const Plan& plan) {
  const fs::path runs = fs::path(plan.dir) / "runs";
  std::error_code ec;
  if (!fs::is_directory(runs, ec)) return;
  const std::string mine = kTempPrefix + host_name() + "-";
  for (const auto& entry : fs::directory_iterator(runs, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(mine, 0) != 0) continue;
    const std::string rest = name.substr(mine.size());
    const pid_t pid = static_cast<pid_t>(std::atol(rest.c_str()));
    if (pid > 0 && kill(pid, 0) != 0 && errno == ESRCH) fs::remove_all(entry.path(), ec);
  }
}

}  // namespace hexswarm::sweep
