// `hexswarm run`: one scenario, one seed; writes DIR/summary.json and DIR/coverage.csv, and frames, a
// video and a trace when asked.
#include <cstdlib>
#include <iostream>
#include <memory>

#include "hexswarm/engine/memory_estimate.hpp"
#include "hexswarm/usecases/checks.hpp"
#include "hexswarm/usecases/engines.hpp"
#include "hexswarm/usecases/run.hpp"
#include "verbs.hpp"

namespace hexswarm::app {
namespace {

struct RunArgs {
  ScenarioArgs scenario;
  std::string level = "grid";
  std::string strategy;
  std::vector<long long> seed;
  bool frames = false;
  std::string video;
  bool trace = false;
  std::vector<int> trace_beliefs;
  int trace_every = 1;
};

void make_video(const std::string& out, const std::string& video) {
  const std::string cmd = "ffmpeg -y -loglevel error -framerate 30 -i '" + out + "/frames/frame_%06d.png' " +
                          "-vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -pix_fmt yuv420p '" + video + "'";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("ffmpeg could not make " + video);
}

int run(const RunArgs& a) {
  usecases::check_level("--level", a.level);
  if (!a.video.empty() && !usecases::on_path("ffmpeg"))
    throw ScenarioError(
        "--video: error: ffmpeg is not installed (apt-get install ffmpeg); the frames alone "
        "need only --frames");
  Scenario sc = load(a.scenario);
  override_strategy_and_seed(sc, a.strategy, a.seed);
  usecases::RunOutputs want;
  want.frames = a.frames || !a.video.empty();
  want.trace = a.trace;
  if (a.trace) want.traced_beliefs = usecases::traced_beliefs(a.trace_beliefs, sc);
  want.trace_every = a.trace_every;
  if (!a.scenario.force) usecases::check_run_memory(a.scenario.file, sc, a.level, want.frames, 1);
  const std::string out = out_dir(a.scenario, "");
  const usecases::RunOutcome o = usecases::run_into(registry(), sc, a.level, out, want, long_run_options());
  print_run(o.result);
  std::cout << "wrote " << out << "/summary.json and " << out << "/coverage.csv\n";
  if (o.frames > 0) std::cout << "wrote " << o.frames << " frames to " << out << "/frames/\n";
  if (a.trace) std::cout << "wrote " << out << "/trace.jsonl.gz\n";
  if (!a.video.empty()) {
    make_video(out, a.video);
    std::cout << "wrote " << a.video << "\n";
  }
  return o.result.completed ? 0 : 1;
}

}  // namespace

Verb add_run(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "run one scenario; writes DIR/summary.json and DIR/coverage.csv");
  add_scenario_args(cmd, a->scenario, "");
  cmd->add_option("--level", a->level, "grid (the paper's model) or motion (Box2D bodies)")->capture_default_str();
  add_strategy_and_seed(cmd, a->strategy, a->seed);
  cmd->add_flag("--frames", a->frames, "write DIR/frames/frame_NNNNNN.png every render.every grid steps");
  cmd->add_option("--video", a->video, "also make an MP4 of the frames (needs ffmpeg)")->type_name("FILE.mp4");
  CLI::Option* trace =
      cmd->add_flag("--trace", a->trace,
                    "write DIR/trace.jsonl.gz, every step and the robots' beliefs, for hexswarm view (docs/trace.md)");
  cmd->add_option("--trace-beliefs", a->trace_beliefs,
                  "the robots whose beliefs the trace holds (default: all, up to 64 robots; none beyond)")
      ->delimiter(',')
      ->check(CLI::Range(0, 999999))
      ->needs(trace);
  cmd->add_option("--trace-every", a->trace_every,
                  "a trace frame every K steps (K frames at the motion level), for large runs (default 1)")
      ->type_name("K")
      ->check(CLI::Range(1, 1000000))
      ->needs(trace);
  return {cmd, [a] { return run(*a); }};
}

}  // namespace hexswarm::app
