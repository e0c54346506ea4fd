#!/usr/bin/env bash
# The motion level on a machine whose cores run other work: hexswarm_bench_motion (1,000 robots, every
# one driving, 20 Hz sensing, 30 s simulated) on 1 and 2 threads, at actuation latency 0 and 1, on a
# quiet machine and beside a busy loop on each core; the median of RUNS runs (default 3) each.
# Usage: bench/busy_machine.sh BENCH_MOTION_BIN LABEL [RUNS]
# Prints CSV (bench/results/<machine>/busy_machine.csv):
# build,robots,actuation_latency,threads,machine,wall_s,real_time_factor
set -euo pipefail
[ $# -ge 2 ] || { sed -n '2,7p' "$0" >&2; exit 2; }
bin=$1 label=$2 runs=${3:-3}
cores=$(nproc)
median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
busy=()
start_busy() { for ((i = 0; i < cores; i++)); do (while :; do :; done) >/dev/null 2>&1 & busy+=($!); done; sleep 0.5; }
stop_busy() { kill "${busy[@]}" 2>/dev/null || true; wait "${busy[@]}" 2>/dev/null || true; busy=(); }
trap stop_busy EXIT
# The bench's CSV line: wall_s is its 10th field.
field() { "$bin" 1000 30 1 "$1" 0 "$2" 2>/dev/null | tail -n 1 | cut -d, -f"$3"; }
echo "build,robots,actuation_latency,threads,machine,wall_s,real_time_factor"
for machine in quiet busy; do
  [ "$machine" = busy ] && start_busy
  for latency in 0 1; do
    for threads in 1 2; do
      wall=$(for _ in $(seq "$runs"); do field "$threads" "$latency" 10; done | median)
      echo "$label,1000,$latency,$threads,$machine,$wall,$(awk -v w="$wall" 'BEGIN { printf "%.1f", 30 / w }')"
    done
  done
  [ "$machine" = busy ] && stop_busy
done
