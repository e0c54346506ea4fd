#!/usr/bin/env bash
# Builds the scenario fuzzer (clang, ASan, UBSan, libFuzzer) and runs it for a bounded time on a corpus
# seeded with the shipped scenarios and every regression input. Fails on any crash, timeout, leak or
# sanitizer report; the failing input is left in the working directory as crash-*/timeout-*/leak-*:
# add it to tests/fuzz/regressions/ with its fix. Usage: tests/fuzz/run.sh [SECONDS]   (default 90)
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
seconds=${1:-90}
# The build's output only when it fails (clang warns where GCC does not, and -Werror makes that fatal).
build_log=$(mktemp)
if ! { cmake -S "$here" -B "$here/build-fuzz" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DHEXSWARM_FUZZ=ON \
         -DCMAKE_BUILD_TYPE=RelWithDebInfo && cmake --build "$here/build-fuzz"; } >"$build_log" 2>&1; then
  grep -E "error|Error" "$build_log" | head -20 >&2
  rm -f "$build_log"
  echo "fuzz: the fuzzer's build (clang) failed" >&2
  exit 1
fi
rm -f "$build_log"
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
cp "$here"/scenarios/*.yaml "$corpus"/
cp "$here"/scenarios/rcrs/test.yaml "$corpus"/rcrs_test.yaml  # a map drawn as terrain
find "$here/tests/fuzz/regressions" -type f ! -name README.md -exec cp {} "$corpus"/ \;
log="$corpus.log"
status=0
"$here/build-fuzz/tests/fuzz/scenario_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$PWD/" "$corpus" >"$log" 2>&1 || status=$?
grep -E '^stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)' "$log" || true
if [ "$status" -ne 0 ]; then
  tail -n 40 "$log" >&2
  rm -f "$log"
  echo "fuzz: a finding (exit $status); the input is in $PWD" >&2
  exit 1
fi
rm -f "$log"
echo "fuzz: no finding in ${seconds} s"
