#!/usr/bin/env bash
# Makes scenarios/rcrs/*.yaml from the RoboCup Rescue files under sources/ (rcrs-server's maps/<city>/map/,
# the map gzipped), or with --check says whether the shipped files are what the importer makes now.
# Usage: scenarios/rcrs/convert.sh HEXSWARM_BINARY [--check]
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=../convert_common.sh
source "$here/../convert_common.sh"

# The scenario, its city, then the import's options: Sakae at the importer's defaults (10 m cells), with
# its civilians buried and their health running out, with the team in parallel alignment's line at the
# west edge, and its centre (300 m square) for the motion level; Sakae as a disaster that moves, its
# civilians buried and 10 fires lit at step 0 (its scenario.xml lists none, and its ignition rate of 1e-6
# a step would light none in a run), their parameters from its config folder; the small test city at 5 m, where 10 m cells would leave little of
# its narrow streets, with its civilians buried, and with 2 fires besides.
scenarios=(
  "sakae sakae"
  "sakae_civilians sakae --civilians buried"
  "sakae_line sakae --start line"
  "sakae_centre sakae --clip 300,300,600,600"
  "sakae_disaster sakae --civilians buried --fires spread --fire-starts 10 --config sakae/config"
  "test test --cell 5"
  "test_civilians test --cell 5 --civilians buried"
  "test_disaster test --cell 5 --civilians buried --fires spread --fire-starts 2"
)
for entry in "${scenarios[@]}"; do
  read -r name city options <<<"$entry"
  mkdir -p "$work/$city/map"
  gunzip -c "$here/sources/$city/map.gml.gz" >"$work/$city/map/map.gml"
  cp "$here/sources/$city/scenario.xml" "$work/$city/map/scenario.xml"
  if [ -d "$here/sources/$city/config" ]; then cp -r "$here/sources/$city/config" "$work/$city/"; fi
  # Relative paths, so that the file's comment names the files as rcrs-server lays them out.
  # shellcheck disable=SC2086
  (cd "$work" && "$bin" import rcrs "$city/map/map.gml" --scenario "$city/map/scenario.xml" $options \
     --name "$name" --out "$name.yaml" 2>"$work/$name.log") || { cat "$work/$name.log" >&2; exit 1; }
  keep_or_check "$name" "$here"
done
finish city
