// `hexswarm run`: one scenario, one seed; writes DIR/summary.json and DIR/coverage.csv, and frames, a
// video and a trace when asked.
#include <cstdlib>
#include <iostream>
#include <memory>

#include "hexswarm/usecases/engines.hpp"
#include "hexswarm/usecases/run.hpp"
#include "verbs.hpp"

namespace hexswarm::app {
namespace {

struct RunArgs {
  ScenarioArgs scenario;
  usecases::RunRequest request;
  std::string video;
  bool print_scenario = false;
};

void make_video(const std::string& out, const std::string& video) {
  const std::string cmd = "ffmpeg -y -loglevel error -framerate 30 -i '" + out + "/frames/frame_%06d.png' " +
                          "-vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -pix_fmt yuv420p '" + video + "'";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("ffmpeg could not make " + video);
}

int run(RunArgs a) {
  if (a.print_scenario) {
    std::cout << usecases::resolved_text(registry(), a.scenario.resolved());
    return 0;
  }
  if (!a.video.empty() && !usecases::on_path("ffmpeg"))
    throw ScenarioError(
        "--video: error: ffmpeg is not installed (apt-get install ffmpeg); the frames alone "
        "need only --frames");
  a.request.scenario = a.scenario.resolved();
  a.request.out = out_dir(a.scenario, "");
  a.request.frames = a.request.frames || !a.video.empty();
  const std::string& out = a.request.out;
  const usecases::RunOutcome o = usecases::run_into(registry(), a.request, long_run_options());
  print_run(o.result);
  std::cout << "wrote " << out << "/summary.json and " << out << "/coverage.csv\n";
  if (o.frames > 0) std::cout << "wrote " << o.frames << " frames to " << out << "/frames/\n";
  if (a.request.trace) std::cout << "wrote " << out << "/trace.jsonl.gz\n";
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
  add_scenario_args(cmd, a->scenario, "", true);
  cmd->add_option("--level", a->request.level, "grid (the paper's model) or motion (Box2D bodies)")
      ->capture_default_str();
  cmd->add_flag("--frames", a->request.frames, "write DIR/frames/frame_NNNNNN.png every render.every grid steps");
  cmd->add_flag(
      "--print-scenario", a->print_scenario,
      "print the scenario with its --set overrides, as summary.json's resolved_sha256 is of, and run nothing");
  cmd->add_option("--video", a->video, "also make an MP4 of the frames (needs ffmpeg)")->type_name("FILE.mp4");
  CLI::Option* trace =
      cmd->add_flag("--trace", a->request.trace,
                    "write DIR/trace.jsonl.gz, every step and the robots' beliefs, for hexswarm view (docs/trace.md)");
  cmd->add_option("--trace-beliefs", a->request.trace_beliefs,
                  "the robots whose beliefs the trace holds (default: all, up to 64 robots; none beyond)")
      ->delimiter(',')
      ->check(CLI::Range(0, 999999))
      ->needs(trace);
  cmd->add_option("--trace-every", a->request.trace_every,
                  "a trace frame every K steps (K frames at the motion level), for large runs (default 1)")
      ->type_name("K")
      ->check(CLI::Range(1, 1000000))
      ->needs(trace);
  return {cmd, [a] { return run(*a); }};
}

}  // namespace hexswarm::app
