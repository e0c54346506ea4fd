#pragma once
// One input of the scenario fuzzer: a scenario file's text, then (after the first NUL byte, if any) one
// --set argument per line. Everything the command line does with them before a run starts is done:
// parse the overrides, read the scenario through the shipped registry, check that it can run, and make
// its strategy and allocator. A bad input must end in a ScenarioError; anything else that escapes
// (another exception, a crash, a sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>

namespace hexswarm::fuzz {

void scenario_input(const std::uint8_t* data, std::size_t size);

}  // namespace hexswarm::fuzz
