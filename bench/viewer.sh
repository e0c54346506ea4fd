#!/usr/bin/env bash
# Makes the traced runs the viewer benchmark opens (the paper's run, 1,000 robots on 300 x 300 cells,
# 10,000 robots on 1000 x 1000, both under global sharing so that they finish in minutes) and runs
# bench/viewer.mjs on them; writes bench/results/epyc-2core-vm/viewer.csv.
# Usage: bench/viewer.sh [BUILD_DIR]   (default build)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=$(realpath "${1:-$here/build}")/hexswarm
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
paper="$here/scenarios/paper_fig4.yaml"
"$bin" run "$paper" --trace --out "$out/paper" >/dev/null
"$bin" run "$paper" --trace --set map.width=300 --set map.height=300 --set robots.count=1000 \
  --set comm.share=global --out "$out/r1000" >/dev/null || true
"$bin" run "$paper" --trace --set map.width=1000 --set map.height=1000 --set robots.count=10000 \
  --set comm.share=global --out "$out/r10000" >/dev/null || true
node "$here/bench/viewer.mjs" "$bin" paper="$out/paper" robots_1000_300x300="$out/r1000" \
  robots_10000_1000x1000="$out/r10000" | tee "$here/bench/results/epyc-2core-vm/viewer.csv"
