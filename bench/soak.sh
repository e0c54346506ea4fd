#!/usr/bin/env bash
# Soak: long runs with their resident memory sampled every second, to see that memory stays flat after
# warm-up. Two runs: the motion level with 1,000 robots for an hour of simulated time (1,040 grid steps
# of 3.46 s on 200 x 200 cells, which the team does not finish), and the grid level for a million ticks
# (100 robots on 1000 x 1000 cells with explore times of 100-200 steps, stopped by max_ticks).
# Writes bench/results/<machine>/soak_motion.csv and soak_grid.csv (seconds,rss_mib) and prints, per run,
# the RSS after a tenth of the run and at its end. Usage: bench/soak.sh [BUILD_DIR] [MACHINE]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build}
machine=${2:-epyc-2core-vm}
results="$here/bench/results/$machine"
mkdir -p "$results"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

soak() {
  local name=$1
  shift
  "$build/hexswarm" run "$here/scenarios/large.yaml" --out "$out/$name" "$@" >/dev/null 2>&1 &
  local pid=$! t=0
  echo "seconds,rss_mib" >"$results/soak_$name.csv"
  while kill -0 "$pid" 2>/dev/null; do
    local kib
    kib=$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
    [ -n "$kib" ] && echo "$t,$((kib / 1024))" >>"$results/soak_$name.csv"
    sleep 1
    t=$((t + 1))
  done
  wait "$pid" || true  # both stop at max_ticks by design (exit 1)
  python3 - "$results/soak_$name.csv" "$name" <<'PY'
import csv, sys
rows = [(int(r["seconds"]), int(r["rss_mib"])) for r in csv.DictReader(open(sys.argv[1]))]
tenth = rows[len(rows) // 10]
print(f"{sys.argv[2]}: {rows[-1][0]} s; RSS {tenth[1]} MiB at {tenth[0]} s, {rows[-1][1]} MiB at the end, "
      f"peak {max(r[1] for r in rows)} MiB")
PY
}

soak motion --level motion --set robots.count=1000 --set map.width=200 --set map.height=200 \
  --set robots.start=corner --set max_ticks=1040
soak grid --set robots.count=100 --set map.width=1000 --set map.height=1000 --set map.explore_time=[100,200] \
  --set robots.start=corner --set max_ticks=1000000
