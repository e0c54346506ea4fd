#!/usr/bin/env bash
# The census of a motion step against Box2D's own (docs/benchmarks.md): hexswarm_bench_motion at
# 1,000 robots (60 simulated s) and 10,000 (20 s), all driving or 90% standing, on 1 and 2 threads, acting
# in the step of each reading (actuation latency 0) or a step later with sensing and steering beside
# Box2D's step (1); REPS runs of each (about a minute a repetition on 2 cores), every row kept.
# Then the medians, with the whole step over Box2D's in the same run and over Box2D's step alone (the
# median of the one-thread, latency-0 runs, where nothing runs beside it).
# Usage: bench/motion_census.sh [BUILD_DIR [OUT_CSV [REPS]]]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}
csv=${2:-$here/results/epyc-2core-vm/motion_census.csv}
reps=${3:-3}
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
first=1
for rep in $(seq 1 "$reps"); do
  for size in "1000 60" "10000 20"; do
    for standing in 0 0.9; do
      for threads in 1 2; do
        for latency in 0 1; do
          # shellcheck disable=SC2086 # ROBOTS SECONDS are two arguments
          out=$("$build/bench/hexswarm_bench_motion" $size 1 "$threads" "$standing" "$latency")
          if [ "$first" = 1 ]; then echo "rep,$(head -1 <<<"$out")" >"$tmp"; first=0; fi
          echo "$rep,$(tail -1 <<<"$out")" >>"$tmp"
          echo "rep $rep: ${size% *} robots, standing $standing, $threads threads, latency $latency" >&2
        done
      done
    done
  done
done
mv "$tmp" "$csv"
trap - EXIT
python3 "$here/../tools/doc_tables.py" "$csv" motion_census
