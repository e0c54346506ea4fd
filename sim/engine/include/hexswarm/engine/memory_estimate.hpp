#pragma once
// A run's peak memory, estimated from the scenario before it starts, so that work that cannot fit is
// refused with a number instead of being killed by the kernel hours in. A model of what the large
// structures take, not a measurement: tests hold it within a factor of 2 of measured peaks.
#include <cstdint>
#include <string>

#include "hexswarm/api/scenario.hpp"

namespace hexswarm {

struct MemoryEstimate {
  std::uint64_t bytes = 0;
  std::string breakdown;  // the terms, for the error message
};

// One run at `level` ("grid" or "motion"), with frames or not; `runs_at_once` runs side by side (a
// comparison's threads) share the process and its libraries.
MemoryEstimate estimate_peak_memory(const Scenario& s, const std::string& level, bool frames, int runs_at_once = 1);

// What the machine can still give (MemAvailable of /proc/meminfo), or 0 when it cannot be read.
std::uint64_t available_memory();

}  // namespace hexswarm
