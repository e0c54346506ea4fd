#!/usr/bin/env bash
# Remakes the docs' frames (docs/*.png of a run's frame), each from the run its caption names: the frame
# at the step given, taken as the last frame of a run stopped there (max_ticks; the exit status of a run
# stopped so is 1, by design). Takes about a minute on a 2-core VM.
# Usage: tools/docs_frames.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$here/build}/hexswarm
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# frame NAME STEP SCENARIO [ARGS...]: docs/NAME.png, the frame of SCENARIO at grid step STEP.
frame() {
  local name=$1 step=$2 scenario=$3
  shift 3
  "$bin" run "$here/scenarios/$scenario" --set max_ticks="$step" --set render.every="$step" "$@" --frames \
    --out "$out/$name" >/dev/null 2>&1 || true
  local last
  last=$(ls "$out/$name/frames/"frame_*.png | tail -n 1)
  cp "$last" "$here/docs/$name.png"
  echo "docs/$name.png: $scenario at step $step ($(basename "$last"))"
}

frame frame_paper_fig4 500 paper_fig4.yaml
frame cohesive_frame 300 paper_fig4.yaml --strategy cohesive
frame tasks_frame 1370 earthquake.yaml
frame rcrs_sakae 1000 rcrs/sakae.yaml
frame rcrs_test 600 rcrs/test.yaml
frame rcrs_sakae_fire_frame 80 rcrs/sakae_disaster.yaml
# At the motion level render.every is in seconds: motion_demo's step is 3.6 s, so 180 s is step 50.
"$bin" run "$here/scenarios/motion_demo.yaml" --level motion --set max_ticks=50 --set render.every=180 --frames \
  --out "$out/motion_frame" >/dev/null 2>&1 || true
cp "$(ls "$out/motion_frame/frames/"frame_*.png | tail -n 1)" "$here/docs/motion_frame.png"
echo "docs/motion_frame.png: motion_demo.yaml at the motion level, step 50"
frame maps_csc2f 1000 maps/csc2f.yaml
# The TurtleBot3 world at the motion level: a step is 0.8 s, so 80 s is step 100.
"$bin" run "$here/scenarios/maps/turtlebot3_world.yaml" --level motion --set max_ticks=100 --set render.every=80 \
  --frames --out "$out/maps_turtlebot3" >/dev/null 2>&1 || true
cp "$(ls "$out/maps_turtlebot3/frames/"frame_*.png | tail -n 1)" "$here/docs/maps_turtlebot3.png"
echo "docs/maps_turtlebot3.png: maps/turtlebot3_world.yaml at the motion level, step 100"
