#pragma once
// How many cores a run may take: those no other work is running on.

namespace hexswarm {

// The cores this process may run on, less the other runnable tasks the kernel counts now (the fourth
// field of /proc/loadavg, less this process), and at least one; the busiest of a few samples a couple of
// milliseconds apart counts. A motion run that takes a core another job is using makes its threads wait
// for each other at every step (docs/benchmarks.md, "A busy machine"). All cores where /proc/loadavg
// cannot be read.
int idle_cores();

}  // namespace hexswarm
