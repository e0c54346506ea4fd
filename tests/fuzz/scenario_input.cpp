#include "scenario_input.hpp"

#include <sstream>
#include <string>
#include <vector>

#include "hexswarm/behaviors/components.hpp"
#include "hexswarm/engine/grid_run.hpp"
#include "hexswarm/io/scenario_reader.hpp"

namespace hexswarm::fuzz {

void scenario_input(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t split = input.find('\0');
  const std::string text = input.substr(0, split);
  try {
    std::vector<Override> overrides;
    if (split != std::string::npos) {
      std::istringstream lines(input.substr(split + 1));
      for (std::string line; std::getline(lines, line);) overrides.push_back(parse_override(line));
    }
    const Registry& registry = shipped_components();
    const Scenario s = parse_scenario(text, "fuzz.yaml", overrides, registry).scenario;
    (void)make_strategy(registry, s, s.strategy);
    (void)make_allocator(registry, s);
  } catch (const ScenarioError&) {
    // A clear error for bad input: what the command line reports with exit 2.
  }
}

}  // namespace hexswarm::fuzz
