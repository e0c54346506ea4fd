#include "hexswarm/core/cores.hpp"

#include <sched.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <string>
#include <thread>

namespace hexswarm {
namespace {

int usable_cores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
}

// Runnable tasks now, this process's included; -1 when unknown.
int runnable() {
  std::ifstream in("/proc/loadavg");
  double one = 0, five = 0, fifteen = 0;
  int running = -1;
  char slash = 0;
  if (in >> one >> five >> fifteen >> running >> slash && slash == '/') return running;
  return -1;
}

}  // namespace

int idle_cores() {
  const int cores = usable_cores();
  int busiest = 0;
  for (int sample = 0; sample < 5; ++sample) {
    const int r = runnable();
    if (r < 0) return cores;
    busiest = std::max(busiest, r - 1);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return std::max(1, cores - busiest);
}

}  // namespace hexswarm
