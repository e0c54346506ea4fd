#!/usr/bin/env bash
# Makes the traced runs the viewer benchmark opens (the paper's run; 1,000 robots on 300 x 300 cells under
# global sharing, so that it finishes in seconds) and runs bench/viewer.mjs on them; writes
# bench/results/epyc-2core-vm/viewer.csv. With --large, also 10,000 robots on 1000 x 1000 traced every
# 10th step (the whole run's trace is 645 MB of gzip; about 15 minutes more).
# Usage: bench/viewer.sh [--large] [BUILD_DIR]   (default build)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
large=false
if [[ "${1:-}" == --large ]]; then large=true; shift; fi
bin=$(realpath "${1:-$here/build}")/hexswarm
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
paper="$here/scenarios/paper_fig4.yaml"
"$bin" run "$paper" --trace --out "$out/paper" >/dev/null
"$bin" run "$paper" --trace --set map.width=300 --set map.height=300 --set robots.count=1000 \
  --set comm.share=global --out "$out/r1000" >/dev/null || true
# The same team over about 3,000 steps (slower cells), the size of the open-in-3-seconds target.
"$bin" run "$paper" --trace --set map.width=300 --set map.height=300 --set robots.count=1000 \
  --set comm.share=global --set 'map.explore_time=[1, 47]' --out "$out/r3000" >/dev/null || true
runs=(paper="$out/paper" robots_1000_300x300="$out/r1000" robots_1000_300x300_3000_steps="$out/r3000")
if $large; then
  "$bin" run "$paper" --trace --trace-every 10 --set map.width=1000 --set map.height=1000 \
    --set robots.count=10000 --set comm.share=global --out "$out/r10000" >/dev/null || true
  runs+=(robots_10000_1000x1000_every_10="$out/r10000")
fi
node "$here/bench/viewer.mjs" "$bin" "${runs[@]}" | tee "$here/bench/results/epyc-2core-vm/viewer.csv"
