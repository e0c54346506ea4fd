#!/usr/bin/env bash
# Mutation campaign: applies each mutant of tools/mutants.txt alone to a copy of the committed tree,
# builds it and runs the whole test suite; a mutant is killed when some test fails. Prints one line per
# mutant and the score; writes bench/results/mutants.csv. On demand, not in CI: about 1-2 minutes a
# mutant on 2 cores. Usage: tools/mutate.sh [WORK_DIR]   (default: a temporary directory)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-$(mktemp -d)}
copy="$work/tree"
rm -rf "$copy"
git -C "$here" worktree add --detach -f "$copy" HEAD >/dev/null 2>&1
trap 'git -C "$here" worktree remove --force "$copy" >/dev/null 2>&1 || true' EXIT
# The browser test's npm packages are not in the tree: the copy uses this checkout's.
if [ -d "$here/tests/browser/node_modules" ] && [ ! -e "$copy/tests/browser/node_modules" ]; then
  ln -s "$here/tests/browser/node_modules" "$copy/tests/browser/node_modules"
fi
cmake -S "$copy" -B "$work/build" -G Ninja -DHEXSWARM_BENCH=OFF >/dev/null
cmake --build "$work/build" >/dev/null
skip='MotionLevel.ShippedScenariosRunToCompletionWithoutAContact'
# The suite must pass on the tree as committed, or every mutant would count as killed.
if ! ctest --test-dir "$work/build" -j2 -E "$skip" >"$work/ctest_baseline.log" 2>&1; then
  echo "the suite fails without any mutant (see $work/ctest_baseline.log): no score" >&2
  exit 1
fi
echo "mutant,killed,description" >"$work/mutants.csv"
killed=0 total=0
while IFS=$'\t' read -r file text replacement description; do
  [[ -z "$file" || "$file" == \#* ]] && continue
  total=$((total + 1))
  python3 - "$copy/$file" "$text" "$replacement" <<'PY'
import sys
path, text, replacement = sys.argv[1:]
source = open(path).read()
if source.count(text) != 1:
    sys.exit(f"{path}: the mutant's text occurs {source.count(text)} times, not once: {text}")
open(path, "w").write(source.replace(text, replacement))
PY
  result=survived
  if ! cmake --build "$work/build" >/dev/null 2>&1; then
    result=killed  # does not compile: not a plausible bug, but no test needed
  elif ! ctest --test-dir "$work/build" -j2 -E "$skip" >"$work/ctest_$total.log" 2>&1; then
    result=killed
  fi
  git -C "$copy" checkout -- "$file"
  [ "$result" = killed ] && killed=$((killed + 1))
  echo "$total,$result,$description" | tee -a "$work/mutants.csv"
done <"$here/tools/mutants.txt"
cmake --build "$work/build" >/dev/null
mkdir -p "$here/bench/results"
cp "$work/mutants.csv" "$here/bench/results/mutants.csv"
echo "score: $killed of $total mutants killed"
