#include "verbs.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "hexswarm/behaviors/components.hpp"
#include "hexswarm/core/cores.hpp"
#include "hexswarm/core/words.hpp"
#include "hexswarm/io/report.hpp"

namespace hexswarm::app {

const Registry& registry() { return shipped_components(); }

void add_scenario_args(CLI::App* cmd, ScenarioArgs& args, const char* out_suffix, bool strategy) {
  cmd->add_option("FILE", args.request.file, "scenario file (YAML)")->required();
  cmd->add_option("--set", args.request.sets, "override a scenario key, e.g. --set robots.count=50 (repeatable)")
      ->type_name("KEY.PATH=VALUE");
  if (out_suffix)
    cmd->add_option("--out", args.out,
                    std::string("output directory (default: out/<scenario file stem>") + out_suffix + ")");
  cmd->add_flag("--force", args.request.force, "run even when the memory estimate exceeds the memory available");
  if (strategy)
    cmd->add_option("--strategy", args.request.strategy,
                    "strategy, overriding the scenario's: " + join(registry().strategy_names()));
  // A whole number in the scenario's seed key's range, said so when it is not one.
  const CLI::Validator seed_range(
      [](std::string& text) -> std::string {
        const bool digits = !text.empty() && text.size() <= 19 &&
                            std::all_of(text.begin(), text.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
        if (digits && std::stoull(text) <= (1ULL << 62)) return "";
        return "'" + text + "' is not a seed: a whole number from 0 to 2^62";
      },
      "SEED");
  cmd->add_option("--seed", args.seed,
                  strategy ? "seed, overriding the scenario's" : "the first of the paired seeds, overriding the scenario's")
      ->expected(1)
      ->check(seed_range);
}

usecases::ScenarioRequest ScenarioArgs::resolved() const {
  usecases::ScenarioRequest r = request;
  if (!seed.empty()) r.seed = static_cast<std::uint64_t>(seed.front());
  r.warn = [](const std::string& line) { std::cerr << line << "\n"; };
  return r;
}

std::string out_dir(const ScenarioArgs& args, const std::string& suffix) {
  if (!args.out.empty()) return args.out;
  return (std::filesystem::path("out") / (std::filesystem::path(args.request.file).stem().string() + suffix)).string();
}

namespace {

// A line on stderr every few seconds while a long run lasts.
std::function<void(Tick, double)> progress_line() {
  auto start = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
  auto last = std::make_shared<double>(0.0);
  return [start, last](Tick t, double explored) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - *start).count();
    if (s - *last < 5.0) return;
    *last = s;
    std::cerr << "run: tick " << t << ", " << explored * 100 << "% explored, " << s << " s\n";
  };
}

}  // namespace

RunOptions long_run_options() {
  RunOptions options;
  options.progress = progress_line();
  options.threads = idle_cores();
  options.stop = &stop_requested();
  return options;
}

void print_run(const RunResult& r) {
  std::cout << r.strategy << " on " << r.scenario << " (seed " << r.seed << ", comm.share " << r.share
            << "): " << r.status << " at step " << r.completion_time << ", lower bound " << r.lower_bound << ", "
            << r.cells_explored << "/" << r.cells_total << " cells, connected " << r.connected_fraction * 100
            << "% of ticks, overlap " << r.overlap_cells << " cells\n";
  if (!r.motion) return;
  const MotionResult& m = *r.motion;
  std::cout << "motion level: " << m.completion_seconds << " s = " << completion_steps(r) << " steps of "
            << m.seconds_per_step << " s; contacts robot-robot " << m.robot_robot << ", robot-obstacle "
            << m.robot_obstacle << ", robot-wall " << m.robot_wall << "; min clearance " << m.min_clearance << " m\n";
}

}  // namespace hexswarm::app
