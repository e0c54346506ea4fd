// libFuzzer entry point for the scenario reader and the --set parser (tests/fuzz/scenario_input.hpp).
// Built with -DHEXSWARM_FUZZ=ON under clang; .ci/run runs it for a bounded time on every submission.
#include "scenario_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hexswarm::fuzz::scenario_input(data, size);
  return 0;
}
