#pragma once
// The verbs of the command line, a file each (run_verb.cpp, ...): each adds its subcommand with its
// options and returns what runs it, and main.cpp runs the one chosen. Here too what they share: the
// scenario arguments most verbs take, and the run a user waits for (a progress line, every core, a stop
// on SIGINT or SIGTERM).
#include <CLI/CLI.hpp>
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "hexswarm/api/registry.hpp"
#include "hexswarm/api/scenario.hpp"
#include "hexswarm/engine/run_result.hpp"
#include "hexswarm/usecases/run.hpp"

namespace hexswarm::app {

struct Verb {
  CLI::App* command;         // the subcommand, parsed
  std::function<int()> run;  // runs it; returns the exit code
};

Verb add_run(CLI::App& app);
Verb add_compare(CLI::App& app);
Verb add_validate(CLI::App& app);
std::vector<Verb> add_sweep_verbs(CLI::App& app);  // sweep, job, gather
Verb add_list(CLI::App& app);
Verb add_keys(CLI::App& app);
// `argv`: the command line as given, which the imported scenario's comment records.
std::vector<Verb> add_import(CLI::App& app, const std::vector<std::string>& argv);
Verb add_view(CLI::App& app);

// The shipped components.
const Registry& registry();
// Set by SIGINT and SIGTERM (main.cpp): a run stops at its next tick.
const std::atomic<bool>& stop_requested();

// FILE, --set, --force, --seed, --strategy when `strategy`, and --out unless `out_suffix` is null. The
// default out is out/<scenario file stem><out_suffix>.
struct ScenarioArgs {
  usecases::ScenarioRequest request;
  std::vector<long long> seed;  // signed, so that CLI11 refuses a negative one
  std::string out;
  // The request with --seed in it.
  usecases::ScenarioRequest resolved() const;
};
void add_scenario_args(CLI::App* cmd, ScenarioArgs& args, const char* out_suffix, bool strategy);
std::string out_dir(const ScenarioArgs& args, const std::string& suffix);

// A run the user waits for: a progress line, the cores idle now for the motion level's sensing and
// steering (hexswarm/core/cores.hpp), and a stop on SIGINT or SIGTERM.
RunOptions long_run_options();
void print_run(const RunResult& r);

}  // namespace hexswarm::app
