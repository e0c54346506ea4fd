#!/usr/bin/env bash
# Checks that two hexswarm binaries give byte-identical outputs on a fixed set of reference runs: every
# shipped grid scenario with each exploring strategy, the paper scenario over more seeds and settings,
# a few larger swarms (network sharing, regroup stall, range 2), the radio with hop latency 1-3 and loss
# 0.05-0.3 (every exploring strategy, failures, rubble, tasks with roaming, the motion level, 100 robots)
# and a 10-run compare. An optimisation that claims to change no result must pass this. The JSON keys
# named in IGNORE (default: profile, the per-phase wall times and the radio's census, and provenance,
# which names the build) are left out of the comparison wherever they stand, and images compared by their
# pixels, e.g.
# IGNORE=profile,provenance,ci95 for a change of the confidence interval alone.
# Takes about 25 s on a 2-core VM (both binaries at once). Usage: [IGNORE=k1,k2] tools/same_outputs.sh BIN_A BIN_B
# Prints the number of runs and "identical", or "differ:" and the first files that differ (exit 1).
set -euo pipefail
[ $# -eq 2 ] || { sed -n '2,12p' "$0" >&2; exit 2; }
here=$(cd "$(dirname "$0")/.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# Debian's, which has the packages scripts/bootstrap.sh installs (PIL with matplotlib).
python=/usr/bin/python3
[ -x "$python" ] || python=python3

reference_runs() {
  local bin=$1 dir=$2 i=0
  mkdir -p "$dir"
  run() {
    i=$((i + 1))
    # The exit status is part of the result (a run that stalls at max_ticks exits 1).
    local rc=0
    "$bin" run "$@" --out "$dir/run$i" >/dev/null 2>&1 || rc=$?
    echo "$* -> $rc" >>"$dir/runs.txt"
  }
  for s in "$here"/scenarios/*.yaml; do
    [ "$(basename "$s")" = motion_demo.yaml ] && continue  # a motion-level showcase: see the motion tests
    for strategy in gebea parallel_alignment frontier; do run "$s" --strategy "$strategy"; done
  done
  local paper="$here/scenarios/paper_fig4.yaml" large="$here/scenarios/large.yaml"
  for seed in 2 3 4; do
    run "$paper" --seed "$seed"
    run "$paper" --seed "$seed" --set gebea.consult=off
    run "$paper" --seed "$seed" --set comm.share=global
  done
  run "$large" --set robots.count=1000 --set robots.start=corner --set map.width=300 --set map.height=300
  run "$large" --set robots.count=3000 --set robots.start=corner --set map.width=300 --set map.height=300
  run "$large" --set robots.count=300 --set robots.start=corner --set map.width=200 --set map.height=200 \
    --set gebea.stall=regroup
  run "$large" --set robots.count=500 --set robots.start=center --set map.width=200 --set map.height=150 \
    --set comm.range=2
  # The radio with latency and loss: the per-robot beliefs, hop by hop.
  for strategy in gebea parallel_alignment frontier; do
    for radio in "1 0.05" "2 0.3" "3 0.1"; do
      set -- $radio
      run "$here/scenarios/lossy_radio.yaml" --strategy "$strategy" --set comm.hop_latency="$1" --set comm.loss="$2"
    done
  done
  for seed in 2 3; do
    run "$paper" --seed "$seed" --set comm.hop_latency=1 --set comm.loss=0.1
    run "$paper" --seed "$seed" --set comm.hop_latency=0 --set comm.loss=0.2
  done
  run "$here/scenarios/failures.yaml" --set comm.hop_latency=2 --set comm.loss=0.1
  run "$here/scenarios/blocked.yaml" --set comm.hop_latency=1 --set comm.loss=0.2
  run "$here/scenarios/earthquake.yaml" --set comm.hop_latency=1 --set comm.loss=0.2
  run "$here/scenarios/aftershock.yaml" --set comm.hop_latency=2 --set comm.loss=0.05
  run "$here/scenarios/lossy_radio.yaml" --level motion
  run "$large" --set robots.start=corner --set comm.hop_latency=1
  run "$large" --set robots.start=corner --set comm.loss=0.1
  local rc=0
  "$bin" compare "$paper" --runs 10 --out "$dir/compare" >/dev/null 2>&1 || rc=$?
  echo "compare --runs 10 -> $rc" >>"$dir/runs.txt"
  find "$dir" \( -name summary.json -o -name compare.json \) -exec "$here/tools/strip_keys.py" "${IGNORE:-profile,provenance}" {} +
  # An image is compared by its pixels: how they are encoded is not an output's meaning.
  find "$dir" -name '*.png' -exec "$python" -c 'import hashlib, sys
from PIL import Image
for p in sys.argv[1:]:
    with Image.open(p) as im:
        pixels = "%dx%d %s\n" % (im.width, im.height, hashlib.sha256(im.convert("RGBA").tobytes()).hexdigest())
    open(p + ".pixels", "w").write(pixels)' {} +
  find "$dir" -name '*.png' -delete
  # The runs' paths name the checkout; the outputs themselves must not.
  sed -i "s|$here/||g" "$dir/runs.txt"
}

reference_runs "$(realpath "$1")" "$out/A" &
first=$!
reference_runs "$(realpath "$2")" "$out/B" &
wait "$first" && wait $! || { echo "the reference runs failed" >&2; exit 2; }
echo "$(wc -l <"$out/A/runs.txt") runs"
# The lock a run holds on its output directory is not an output.
if diff -r -x .hexswarm.lock "$out/A" "$out/B" >/dev/null; then
  echo identical
else
  echo "differ:"
  diff -rq -x .hexswarm.lock "$out/A" "$out/B" | sed "s|$out/||g" | head -n 20 || true
  exit 1
fi
