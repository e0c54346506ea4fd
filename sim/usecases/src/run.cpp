#include "hexswarm/usecases/run.hpp"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>

#include "hexswarm/core/files.hpp"
#include "hexswarm/engine/runner.hpp"
#include "hexswarm/io/report.hpp"
#include "hexswarm/io/scenario_reader.hpp"
#include "hexswarm/io/trace.hpp"
#include "hexswarm/render/scene.hpp"
#include "hexswarm/usecases/checks.hpp"
#include "hexswarm/usecases/output_dir.hpp"

namespace hexswarm::usecases {
namespace fs = std::filesystem;

RunOutcome run_recorded(const Registry& registry, const LoadedScenario& loaded, const std::string& level, Strategy* own,
                        const Recording& recording, RunOptions options) {
  const Scenario& sc = loaded.scenario;
  const std::string strategy = own ? own->name() : sc.strategy;
  std::optional<render::PngFrameRecorder> recorder;
  std::optional<TraceWriter> trace;
  if (!recording.frames_dir.empty()) {
    recorder.emplace(recording.frames_dir, sc.render.width, sc.render.height, sc.name + " / " + strategy,
                     sc.render.cell_ids);
    options.frames = &*recorder;
    // The frames are encoded on a thread of their own beside the run (render/png.hpp). A motion run that
    // also took every core would have its threads wait at every step's barrier for the one the encoder
    // displaced: on 2 cores that doubled the cost of the frames (docs/benchmarks.md).
    options.threads = std::max(1, options.threads - 1);
  }
  if (!recording.trace_file.empty()) {
    trace.emplace(recording.trace_file, TraceInfo{sc.name, strategy, level, sc.seed, recording.traced_beliefs,
                                                  recording.trace_every, sc.provenance});
    options.trace = &*trace;
    options.trace_every = recording.trace_every;
  }
  RunOutcome out;
  out.result = own ? run_strategy(registry, level, sc, *loaded.site, *own, options)
                   : run_registered(registry, level, sc, *loaded.site, sc.strategy, options);
  if (recorder) out.frames = recorder->finish();
  if (trace) trace->close();
  return out;
}

namespace {

std::vector<Override> overrides_of(const ScenarioRequest& request) {
  std::vector<Override> overrides;
  for (const auto& s : request.sets) overrides.push_back(parse_override(s));
  return overrides;
}

}  // namespace

std::string resolved_text(const Registry& registry, const ScenarioRequest& request) {
  return resolved_scenario(request.file, overrides_of(request), registry);
}

LoadedScenario load(const Registry& registry, const ScenarioRequest& request) {
  LoadedScenario loaded = load_scenario(request.file, overrides_of(request), registry);
  Scenario& sc = loaded.scenario;
  if (!request.strategy.empty()) {
    check_strategy(registry, "--strategy", request.strategy);
    sc.strategy = request.strategy;
  }
  if (request.seed) sc.seed = *request.seed;
  return loaded;
}

RunOutcome run_into(const Registry& registry, const RunRequest& request, RunOptions options) {
  check_level("--level", request.level);
  const LoadedScenario loaded = load(registry, request.scenario);
  const Scenario& sc = loaded.scenario;
  request.scenario.warn_all(unused_sections(registry, sc, {sc.strategy}, {request.level}));
  Recording recording;
  if (request.trace) {
    recording.traced_beliefs = traced_beliefs(request.trace_beliefs, sc);
    recording.trace_every = request.trace_every;
  }
  if (!request.scenario.force) check_run_memory(request.scenario.file, sc, request.level, request.frames, 1);
  const OutputDir claim(request.out, {"summary.json", "coverage.csv", "trace.jsonl.gz"}, {"frames"});
  const fs::path dir(request.out);
  std::optional<StagingDir> frames_dir, trace_dir;
  if (request.frames) {
    frames_dir.emplace(dir / ".frames.tmp");
    recording.frames_dir = frames_dir->path().string();
  }
  if (request.trace) {
    trace_dir.emplace(dir / ".trace.tmp");
    recording.trace_file = (trace_dir->path() / "trace.jsonl.gz").string();
  }
  RunOutcome outcome = run_recorded(registry, loaded, request.level, nullptr, recording, std::move(options));
  write_files_atomically(
      dir, {{"summary.json", summary_json(outcome.result)}, {"coverage.csv", coverage_csv(outcome.result)}});
  std::set<std::string> written = {"summary.json", "coverage.csv"};
  if (frames_dir) {
    frames_dir->move_to(dir / "frames");
    written.insert("frames");
  }
  if (trace_dir) {
    fs::rename(trace_dir->path() / "trace.jsonl.gz", dir / "trace.jsonl.gz");
    written.insert("trace.jsonl.gz");
  }
  claim.remove_stale(written);
  return outcome;
}

std::vector<RobotId> traced_beliefs(const std::vector<int>& listed, const Scenario& sc) {
  if (listed.empty()) return default_traced_beliefs(sc.robot_count());
  std::vector<RobotId> out;
  for (const int r : listed) {
    if (r >= sc.robot_count())
      throw ScenarioError("--trace-beliefs: error: robot " + std::to_string(r) + " is not in the team (ids 0.." +
                          std::to_string(sc.robot_count() - 1) + ")");
    out.push_back(r);
  }
  return out;
}

Validation validate(const Registry& registry, const ScenarioRequest& request, RunOptions options) {
  const LoadedScenario loaded = load(registry, request);
  const Scenario& sc = loaded.scenario;
  request.warn_all(unused_sections(registry, sc, {sc.strategy}, {"motion"}));
  if (!request.force) check_run_memory(request.file, sc, "motion", false, 1);
  Validation v;
  v.result = run_registered(registry, "motion", sc, *loaded.site, sc.strategy, std::move(options));
  const MotionResult& m = *v.result.motion;
  v.faults = m.faults;
  v.fault_count = m.fault_count;
  v.timed_out = !v.result.completed && v.result.status != "all_failed";
  return v;
}

}  // namespace hexswarm::usecases
