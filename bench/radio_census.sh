#!/usr/bin/env bash
# Where a knowledge model's time goes: time, peak memory and the run's radio census (profile.radio in
# summary.json) of gebea on large.yaml with the robots in a corner, for one radio setting per row.
# Usage: bench/radio_census.sh BIN LABEL [CASE ...]   where a case is ROBOTSxWIDTH:TICKS:SETTINGS, the
# settings as comma-separated --set overrides (TICKS 0: the whole run), e.g.
#   300x100:0:comm.hop_latency=1   1000x300:60:comm.hop_latency=1   10000x1000:400:comm.share=global
# Prints CSV (bench/results/<machine>/radio_census.csv): build,robots,width,ticks,settings,wall_s,
# peak_rss_mib,completion_time,messages,deliveries,entries_received,cells_received,beliefs_copied,merges,
# peak_in_flight,radio_s,decide_s. A build from before the census leaves its columns empty.
set -euo pipefail
[ $# -ge 2 ] || { sed -n '2,9p' "$0" >&2; exit 2; }
bin=$1 label=$2
shift 2
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=(300x100:0:comm.hop_latency=0 300x100:0:comm.hop_latency=1 300x100:0:comm.loss=0.1
  1000x300:60:comm.hop_latency=1 10000x1000:400:comm.share=global 10000x1000:400:comm.share=network)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "build,robots,width,ticks,settings,wall_s,peak_rss_mib,completion_time,messages,deliveries,entries_received,cells_received,beliefs_copied,merges,peak_in_flight,radio_s,decide_s"
for c in "${cases[@]}"; do
  IFS=: read -r size ticks settings <<<"$c"
  robots=${size%x*} width=${size#*x}
  sets=(--set robots.count="$robots" --set robots.start=corner --set map.width="$width" --set map.height="$width")
  [ "$ticks" = 0 ] || sets+=(--set max_ticks="$ticks")
  IFS=, read -ra extra <<<"$settings"
  for s in "${extra[@]}"; do sets+=(--set "$s"); done
  rm -rf "$out/run"
  # A bounded run that stops at max_ticks exits 1; its summary is what is measured.
  /usr/bin/time -f "%e %M" -o "$out/time" "$bin" run "$(dirname "$0")/../scenarios/large.yaml" "${sets[@]}" \
    --out "$out/run" >/dev/null 2>&1 || true
  read -r wall rss < <(tail -n 1 "$out/time")
  fields=$(python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); p = j["profile"]; c = p.get("radio", {})
keys = ("deliveries", "entries_received", "cells_received", "beliefs_copied", "merges", "peak_in_flight")
print(",".join([str(j["completion_time"]), str(j["messages"])] + [str(c.get(k, "")) for k in keys] +
               ["%.2f" % p["radio_s"], "%.2f" % p["decide_s"]]))' "$out/run/summary.json")
  echo "$label,$robots,$width,$ticks,\"$settings\",$wall,$((rss / 1024)),$fields"
done
