#!/usr/bin/env bash
# Makes scenarios/maps/*.yaml from the maps beside them (a ROS occupancy grid, a MovingAI map), or with
# --check says whether the shipped files are what the importer makes now.
# Usage: scenarios/maps/convert.sh HEXSWARM_BINARY [--check]
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=../convert_common.sh
source "$here/../convert_common.sh"

# The scenario, its map, then the import's options: the TurtleBot3 world's arena (the map's mapped
# part, clipped from its unknown surroundings) at 0.4 m cells with the team about the map's origin, where
# the tutorials put the robot; the CSC2F floor plan (1 m a character) at 1.5 m cells from a corner.
scenarios=(
  "turtlebot3_world turtlebot3_world/map.yaml --cell 0.4 --clip -3,-2.7,2.75,2.65 --start origin --robots 10"
  "csc2f csc2f/CSC2F.map --cell 1.5 --robots 20"
)
for entry in "${scenarios[@]}"; do
  read -r name map options <<<"$entry"
  # Relative paths, so that the file's comment names the maps as they lie here.
  # shellcheck disable=SC2086
  (cd "$here" && "$bin" import map "$map" $options --name "$name" --out "$work/$name.yaml" 2>"$work/$name.log") ||
    { cat "$work/$name.log" >&2; exit 1; }
  # The command line names the scratch file written; the shipped file names itself.
  sed -i "s#--out $work/#--out #" "$work/$name.yaml"
  keep_or_check "$name" "$here"
done
finish map
