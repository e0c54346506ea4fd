#!/usr/bin/env bash
# The whole motion step on each physics engine (motion.engine): hexswarm_bench_motion at 1,000 robots
# (60 s simulated) and 10,000 (20 s), every robot driving, 2 threads, actuation latency 0 and 1, the
# median of RUNS runs (default 3) by wall time. Each engine drives its own trajectories (the same
# commands' rules, another integration), so the census is of two runs, not of one workload: for the
# engines alone on one workload see engine_compare.sh.
# Usage: bench/engine_whole_step.sh BUILD_DIR LABEL [RUNS]
# Prints CSV (bench/results/<machine>/engine_whole_step.csv):
# build,robots,actuation_latency,threads,engine,wall_s,real_time_factor,box2d_s,step_s,step_over_box2d,contacts
set -euo pipefail
[ $# -ge 2 ] || { sed -n '2,9p' "$0" >&2; exit 2; }
bin=$1/bench/hexswarm_bench_motion label=$2 runs=${3:-3}
echo "build,robots,actuation_latency,threads,engine,wall_s,real_time_factor,box2d_s,step_s,step_over_box2d,contacts"
for size in "1000 60" "10000 20"; do
  for latency in 0 1; do
    for engine in box2d_v2 box2d_v3; do
      # shellcheck disable=SC2086 # ROBOTS SECONDS are two arguments
      line=$(for _ in $(seq "$runs"); do "$bin" $size 1 2 0 "$latency" - "$engine" | tail -n 1; done |
        sort -t, -k10,10n | sed -n "$(((runs + 1) / 2))p")
      IFS=, read -r -a f <<<"$line"
      echo "$label,${f[0]},$latency,2,$engine,${f[9]},${f[10]},${f[17]},${f[20]},${f[21]},${f[12]}"
    done
  done
done
