#!/usr/bin/env bash
# The crowd validation (docs/crowds.md): runs studies/crowd/validation.yaml (1,152 motion runs,
# about 2 minutes on 2 cores) and writes one row per point and strategy: contacts and stranded robots
# (both must be 0), runs completed, escapes and make-room steps, completion against the lower bound.
# Usage: studies/crowd/validate.sh [BUILD_DIR] [OUT_CSV]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}
csv=${2:-$here/../../bench/results/epyc-2core-vm/crowd_validation.csv}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$build/hexswarm" sweep "$here/validation.yaml" --out "$out/sweep" >/dev/null
python3 "$here/summarise.py" "$out/sweep/runs.csv" >"$out/validation.csv"  # moved into place once whole
mv "$out/validation.csv" "$csv"
python3 "$here/summarise.py" --totals "$out/sweep/runs.csv"
