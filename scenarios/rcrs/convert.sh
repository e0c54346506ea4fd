#!/usr/bin/env bash
# Makes scenarios/rcrs/*.yaml from the RoboCup Rescue files under sources/ (rcrs-server's maps/<city>/map/,
# the map gzipped), or with --check says whether the shipped files are what the importer makes now.
# Usage: scenarios/rcrs/convert.sh HEXSWARM_BINARY [--check]
set -euo pipefail
bin=$(realpath "$1")
check=${2:-}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The scenario, its city, then the import's options: Sakae at the importer's defaults (10 m cells), with
# the team in parallel alignment's line at the west edge, and its centre (300 m square) for the motion
# level; the small test city at 5 m, where 10 m cells would leave little of its narrow streets.
scenarios=(
  "sakae sakae"
  "sakae_line sakae --start line"
  "sakae_centre sakae --clip 300,300,600,600"
  "test test --cell 5"
)
status=0
for entry in "${scenarios[@]}"; do
  read -r name city options <<<"$entry"
  mkdir -p "$work/$city/map"
  gunzip -c "$here/sources/$city/map.gml.gz" >"$work/$city/map/map.gml"
  cp "$here/sources/$city/scenario.xml" "$work/$city/map/scenario.xml"
  # Relative paths, so that the file's comment names the files as rcrs-server lays them out.
  # shellcheck disable=SC2086
  (cd "$work" && "$bin" import rcrs "$city/map/map.gml" --scenario "$city/map/scenario.xml" $options \
     --name "$name" --out "$name.yaml" 2>"$work/$name.log") || { cat "$work/$name.log" >&2; exit 1; }
  if [[ "$check" == --check ]]; then
    if ! cmp -s "$work/$name.yaml" "$here/$name.yaml"; then
      echo "convert: $here/$name.yaml is not what the importer makes now (run $0 $1 to remake it):" >&2
      diff "$here/$name.yaml" "$work/$name.yaml" | head -20 >&2 || true
      status=1
    fi
  else
    mv "$work/$name.yaml" "$here/$name.yaml"
    echo "wrote $here/$name.yaml: $(grep "^import: $name:" "$work/$name.log" | sed "s/^import: $name: //")"
  fi
done
[[ "$check" == --check && $status == 0 ]] && echo "convert: every shipped city scenario is what the importer makes"
exit $status
