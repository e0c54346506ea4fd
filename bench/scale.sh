#!/usr/bin/env bash
# Time and peak memory of one gebea run per size, one process each (peak RSS is per process), on the
# default radio (comm.share network, consult alarm) with the robots deployed as a cluster in a corner.
# Usage: [SHARE=global] [STRATEGY=cohesive] bench/scale.sh [BUILD_DIR] [SIZES...]   where a size is
# ROBOTSxWIDTH (square maps), e.g. 1000x300; SHARE sets comm.share (default network), STRATEGY the
# strategy (default gebea).
# Prints CSV: robots,width,cells,wall_s,peak_rss_mib,completion_time,lower_bound,max_belief_objects,
# largest_network_share,connected_fraction (the columns of bench/results/<machine>/scale_*.csv; files
# from before the last two columns were added end at max_belief_objects).
set -euo pipefail
build=${1:-build}
shift || true
sizes=("$@")
# The default sizes are those of the README's growth table; 10000x1000 under network sharing takes
# about 6 minutes, so it is asked for by name.
[ ${#sizes[@]} -gt 0 ] || sizes=(100x100 300x100 1000x100 1000x200 1000x300 1000x600 3000x300)
bin="$build/hexswarm"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "robots,width,cells,wall_s,peak_rss_mib,completion_time,lower_bound,max_belief_objects,largest_network_share,connected_fraction"
for size in "${sizes[@]}"; do
  robots=${size%x*}
  width=${size#*x}
  /usr/bin/time -f "%e %M" -o "$out/time" "$bin" run "$(dirname "$0")/../scenarios/large.yaml" \
    --set robots.count="$robots" --set robots.start=corner --set map.width="$width" --set map.height="$width" \
    --set comm.share="${SHARE:-network}" --strategy "${STRATEGY:-gebea}" --out "$out/run" >/dev/null
  read -r wall rss <"$out/time"
  fields=$(python3 -c 'import json, sys; j = json.load(open(sys.argv[1]))
keys = ("completion_time", "lower_bound", "max_belief_objects", "largest_network_share", "connected_fraction")
print(",".join(str(j.get(k, "")) for k in keys))' "$out/run/summary.json")
  echo "$robots,$width,$((width * width)),$wall,$((rss / 1024)),$fields"
done
