#!/usr/bin/env bash
# A sweep's throughput by engine, side by side: the same sweep (scenarios/sweeps/radio.yaml, 540 grid
# runs; a heavier sweep than paper_n_T's 1,440 short runs, so that start-up does not dominate) run
# afresh by the local engine on 1 and on 2 threads, and by GNU parallel with 1 and 2 job slots (one
# `hexswarm job` process per 4 jobs). Every engine's runs.csv is checked to be the first one's.
# Usage: bench/sweep_throughput.sh [BUILD_DIR] [REPEATS]
# Prints CSV: engine,slots,runs,wall_s,runs_per_s (bench/results/<machine>/sweep_throughput.csv).
set -euo pipefail
build=${1:-build}
repeats=${2:-3}
bin="$build/hexswarm"
sweep=scenarios/sweeps/radio.yaml
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
runs=$("$bin" sweep "$sweep" --plan --out "$out/plan" | sed -n 's/^\([0-9]*\) jobs.*/\1/p')
echo "engine,slots,runs,wall_s,runs_per_s"
for spec in "local 1" "local 2" "parallel 1" "parallel 2"; do
  read -r engine slots <<<"$spec"
  best=""
  for _ in $(seq "$repeats"); do
    rm -rf "$out/run"
    flag=(--threads "$slots")
    [ "$engine" = parallel ] && flag=(--engine parallel --jobs "$slots")
    start=$(date +%s.%N)
    "$bin" sweep "$sweep" "${flag[@]}" --out "$out/run" >/dev/null 2>&1
    end=$(date +%s.%N)
    wall=$(echo "$end - $start" | bc -l)
    if [ -z "$best" ] || [ "$(echo "$wall < $best" | bc -l)" = 1 ]; then best=$wall; fi
    if [ -f "$out/first.csv" ]; then cmp -s "$out/first.csv" "$out/run/runs.csv" || { echo "runs.csv differs: $spec" >&2; exit 1; }
    else cp "$out/run/runs.csv" "$out/first.csv"; fi
  done
  printf '%s,%s,%s,%.2f,%.1f\n' "$engine" "$slots" "$runs" "$best" "$(echo "$runs / $best" | bc -l)"
done
