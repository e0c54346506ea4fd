#!/usr/bin/env bash
# Counts the instructions two hexswarm binaries execute on the same run (valgrind's cachegrind, without
# its cache simulation). Unlike wall time on a shared VM the count does not drift from run to run, so the
# two run at once, one per core. It does not see cache misses, which matter at scale, and it counts a
# large memcpy (glibc's `rep movsb`) per byte: confirm a gain in wall time with bench/alternate.sh.
# Then checks that both gave the same summary.
# Needs valgrind (apt-get install valgrind). Runs about 10 times slower than without it.
# Usage: bench/instructions.sh BIN_A BIN_B ROBOTS WIDTH [--set KEY=VALUE ...]
#   e.g. bench/instructions.sh /tmp/old/hexswarm build/hexswarm 10000 1000 --set max_ticks=150
# Prints the instructions of each and B's as a share of A's.
set -euo pipefail
[ $# -ge 4 ] || { sed -n '2,10p' "$0" >&2; exit 2; }
command -v valgrind >/dev/null || { echo "instructions.sh: valgrind not found (apt-get install valgrind)" >&2; exit 2; }
a=$1 b=$2 robots=$3 width=$4
shift 4
here=$(cd "$(dirname "$0")/.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for x in A B; do
  bin=$a
  [ $x = B ] && bin=$b
  # A run that stops at max_ticks exits 1 by design: the count still stands.
  valgrind --tool=cachegrind --cache-sim=no --cachegrind-out-file=/dev/null "$bin" run \
    "$here/scenarios/large.yaml" --set robots.count="$robots" --set robots.start=corner \
    --set map.width="$width" --set map.height="$width" "$@" --out "$out/$x" >/dev/null 2>"$out/$x.log" || true &
done
wait
count() { grep -o 'I *refs: *[0-9,]*' "$out/$1.log" | tr -dc '0-9'; }
ia=$(count A)
ib=$(count B)
[ -n "$ia" ] && [ -n "$ib" ] || { echo "instructions.sh: a run failed:" >&2; tail -n 5 "$out"/*.log >&2; exit 1; }
echo "A $ia instructions"
echo "B $ib instructions"
awk -v a="$ia" -v b="$ib" 'BEGIN { printf "B/A %.4f\n", b / a }'
if cmp -s <(grep -v wall "$out/A/summary.json") <(grep -v wall "$out/B/summary.json"); then
  echo "same summary"
else
  echo "summaries differ"
  exit 1
fi
