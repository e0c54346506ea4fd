#!/usr/bin/env bash
# The motion/grid comparison against crowding (docs/crowds.md): runs studies/crowd/crowding.yaml
# (480 runs, both levels, about 40 s on 2 cores) and writes the table and the chart.
# Usage: studies/crowd/crowding.sh [BUILD_DIR] [OUT_CSV] [OUT_PNG]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}
csv=${2:-$here/../../bench/results/epyc-2core-vm/crowding.csv}
png=${3:-$here/../../docs/crowding.png}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$build/hexswarm" sweep "$here/crowding.yaml" --out "$out/sweep" >/dev/null 2>&1
# Written aside and moved into place: a failure (a python3 without matplotlib) leaves the old table whole.
python3 "$here/crowding.py" "$out/sweep/runs.csv" --chart "$out/crowding.png" >"$out/crowding.csv"
mv "$out/crowding.csv" "$csv"
mv "$out/crowding.png" "$png"
