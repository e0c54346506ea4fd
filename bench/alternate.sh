#!/usr/bin/env bash
# Compares two hexswarm binaries fairly on this kind of machine: one run at a time (two runs at once on
# a 2-core VM differ by up to 25% on the same binary), each pinned to the same core, alternated A B A B
# so that the VM's drifting speed hits both alike. Then checks that both gave the same summary.
# Usage: bench/alternate.sh BIN_A BIN_B ROBOTS WIDTH [ROUNDS] [--set KEY=VALUE ...]
#   e.g. bench/alternate.sh /tmp/old/hexswarm build/hexswarm 10000 1000 2 --set max_ticks=400
# Prints one line per run: binary, wall seconds, peak RSS in KiB.
set -euo pipefail
[ $# -ge 4 ] || { sed -n '2,7p' "$0" >&2; exit 2; }
a=$1 b=$2 robots=$3 width=$4
shift 4
rounds=2
if [ $# -gt 0 ] && [[ $1 =~ ^[0-9]+$ ]]; then rounds=$1; shift; fi
here=$(cd "$(dirname "$0")/.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for ((i = 1; i <= rounds; i++)); do
  for x in A B; do
    bin=$a
    [ $x = B ] && bin=$b
    # A run that stops at max_ticks exits 1 by design: the timing still counts.
    taskset -c 1 /usr/bin/time -f "%e %M" -o "$out/time" "$bin" run "$here/scenarios/large.yaml" \
      --set robots.count="$robots" --set robots.start=corner --set map.width="$width" \
      --set map.height="$width" "$@" --out "$out/$x" >/dev/null 2>&1 || true
    read -r wall rss < <(tail -n 1 "$out/time")  # after time's "exited with non-zero status" line
    echo "$x $wall s $rss KiB"
  done
done
if cmp -s <(grep -v wall "$out/A/summary.json") <(grep -v wall "$out/B/summary.json"); then
  echo "same summary"
else
  echo "summaries differ"
  exit 1
fi
