#!/usr/bin/env bash
# What --frames costs: the wall time of a scenario run with and without frames, one after the other,
# the median of RUNS runs each (default 5), on the machine's default threads.
# Usage: bench/frames_cost.sh BIN LABEL [RUNS]
# Prints CSV (bench/results/<machine>/frames_cost.csv): build,scenario,level,frames,wall_s,ratio,
# ms_per_frame: frames is how many the run with them wrote (0 without), ratio the run with frames over
# the same run without them, ms_per_frame the difference a frame.
set -euo pipefail
[ $# -ge 2 ] || { sed -n '2,6p' "$0" >&2; exit 2; }
bin=$1 label=$2 runs=${3:-5}
here=$(dirname "$0")/..
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
wall() {  # scenario level [--frames]
  for _ in $(seq "$runs"); do
    rm -rf "$out/run"
    /usr/bin/time -f "%e" -o "$out/time" "$bin" run "$here/scenarios/$1.yaml" --level "$2" ${3:+"$3"} \
      --out "$out/run" >/dev/null 2>&1
    tail -n 1 "$out/time"
  done | median
}
echo "build,scenario,level,frames,wall_s,ratio,ms_per_frame"
for c in motion_demo:motion paper_fig4:motion paper_fig4:grid; do
  IFS=: read -r scenario level <<<"$c"
  without=$(wall "$scenario" "$level")
  with=$(wall "$scenario" "$level" --frames)
  frames=$(find "$out/run/frames" -name '*.png' | wc -l)
  echo "$label,$scenario,$level,0,$without,,"
  echo "$label,$scenario,$level,$frames,$with,$(awk -v a="$with" -v b="$without" -v n="$frames" \
    'BEGIN { printf "%.2f,%.1f", a / b, 1000 * (a - b) / n }')"
done
