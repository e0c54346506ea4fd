// `hexswarm validate`: the motion level, exit 1 on any contact or broken invariant (which robots,
// where, when).
#include <iostream>
#include <memory>

#include "hexswarm/usecases/checks.hpp"
#include "hexswarm/usecases/run.hpp"
#include "verbs.hpp"

namespace hexswarm::app {
namespace {

struct ValidateArgs {
  ScenarioArgs scenario;
  std::string strategy;
  std::vector<long long> seed;
};

int run(const ValidateArgs& a) {
  Scenario sc = load(a.scenario);
  override_strategy_and_seed(sc, a.strategy, a.seed);
  if (!a.scenario.force) usecases::check_run_memory(a.scenario.file, sc, "motion", false, 1);
  const usecases::Validation v = usecases::validate(registry(), sc, long_run_options());
  print_run(v.result);
  const std::string& file = a.scenario.file;
  for (const auto& f : v.faults) std::cout << file << ": fault: " << f << "\n";
  if (v.fault_count > v.faults.size()) std::cout << "... and " << v.fault_count - v.faults.size() << " more faults\n";
  if (v.timed_out)
    std::cout << file << ": fault: the run ended " << v.result.status << " before every cell was explored\n";
  std::cout << (v.ok() ? "valid: " : "INVALID: ") << v.fault_count << " faults (contacts and broken invariants)\n";
  return v.ok() ? 0 : 1;
}

}  // namespace

Verb add_validate(CLI::App& app) {
  auto a = std::make_shared<ValidateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "validate", "run the motion level; exit 1 on any contact or broken invariant (which robots, where, when)");
  add_scenario_args(cmd, a->scenario, nullptr);
  add_strategy_and_seed(cmd, a->strategy, a->seed);
  return {cmd, [a] { return run(*a); }};
}

}  // namespace hexswarm::app
