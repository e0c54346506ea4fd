// `hexswarm validate`: the motion level, exit 1 on any contact or broken invariant (which robots,
// where, when).
#include <iostream>
#include <memory>

#include "hexswarm/usecases/run.hpp"
#include "verbs.hpp"

namespace hexswarm::app {
namespace {

int run(const ScenarioArgs& a) {
  const usecases::Validation v = usecases::validate(registry(), a.resolved(), long_run_options());
  print_run(v.result);
  const std::string& file = a.request.file;
  for (const auto& f : v.faults) std::cout << file << ": fault: " << f << "\n";
  if (v.fault_count > v.faults.size()) std::cout << "... and " << v.fault_count - v.faults.size() << " more faults\n";
  if (v.timed_out)
    std::cout << file << ": fault: the run ended " << v.result.status << " before every cell was explored\n";
  std::cout << (v.ok() ? "valid: " : "INVALID: ") << v.fault_count << " faults (contacts and broken invariants)\n";
  return v.ok() ? 0 : 1;
}

}  // namespace

Verb add_validate(CLI::App& app) {
  auto a = std::make_shared<ScenarioArgs>();
  CLI::App* cmd = app.add_subcommand(
      "validate", "run the motion level; exit 1 on any contact or broken invariant (which robots, where, when)");
  add_scenario_args(cmd, *a, nullptr, true);
  return {cmd, [a] { return run(*a); }};
}

}  // namespace hexswarm::app
