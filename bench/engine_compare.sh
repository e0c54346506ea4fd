#!/usr/bin/env bash
# Box2D v3.1.1 (vendored) against Debian's 2.4.1 on the motion level's own workload: hexswarm_bench_motion
# records a run of ROBOTS robots under the reactive pilot (every robot driving, 20 Hz sensing), then each
# engine replays the same bodies and velocities (engine_workload.hpp), the best of 3 replays; v3 at its
# default 4 sub-steps, on 1 and 2 workers. 1,000 robots for 60 s and 10,000 for 15 s simulated.
# Usage: bench/engine_compare.sh BUILD_DIR LABEL
# Prints CSV (bench/results/<machine>/engine_compare.csv):
# build,engine,threads,robots,steps,wall_s,ms_per_step,contacts,awake_bodies,over_2.4.1
set -euo pipefail
[ $# -ge 2 ] || { sed -n '2,8p' "$0" >&2; exit 2; }
bench=$1/bench label=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "build,engine,threads,robots,steps,wall_s,ms_per_step,contacts,awake_bodies,over_2.4.1"
for entry in 1000:60 10000:15; do
  IFS=: read -r robots seconds <<<"$entry"
  "$bench/hexswarm_bench_motion" "$robots" "$seconds" 1 2 0 0 "$work/w.bin" >/dev/null
  base=$("$bench/engine_replay_v2" "$work/w.bin" 3 | tail -n 1)
  base_ms=$(cut -d, -f6 <<<"$base")
  echo "$label,$base,1.00"
  for threads in 1 2; do
    line=$("$bench/engine_replay_v3" "$work/w.bin" "$threads" 3 | tail -n 1)
    echo "$label,$line,$(awk -v a="$(cut -d, -f6 <<<"$line")" -v b="$base_ms" 'BEGIN { printf "%.2f", a / b }')"
  done
done
