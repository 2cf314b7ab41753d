#!/usr/bin/env bash
# Real-time mode: the world does not wait. At a rate no planner can keep up with, commands
# come late; the cameras keep their last direction, the misses are counted and reported in
# summary.json, and the run still completes.
#   realtime_counts_misses.sh VIEWPLAN SCENARIO DOMAIN
set -euo pipefail
viewplan=$1 scenario=$2 domain=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$viewplan" run --scenario "$scenario" --strategy S3 --mode realtime --rate 5000 \
  --domain "$domain" --out "$work" --no-figures --quiet >/dev/null
misses=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['strategies']['S3']['deadline_misses'])" "$work/summary.json")
instants=$(($(wc -l <"$work/runs/S3-seed1.csv") - 1))
echo "$instants instants at 5000 Hz: $misses deadline misses (of $((2 * instants)) camera commands)"
[ "$instants" -eq 71 ] || { echo "FAIL: the run did not complete"; exit 1; }
[ "$misses" -gt 0 ] || { echo "FAIL: no deadline miss counted"; exit 1; }
