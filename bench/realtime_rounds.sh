#!/usr/bin/env bash
# Real-time runs of several builds, interleaved round by round so that the machine's load
# falls on all alike (docs/benchmarks.md, "Real time on floor_1000 at 100 Hz"): each round
# runs `viewplan bench latency` once per build and prints a line of what it measured
# (deadline misses, end-to-end p50/p99, instants not recorded, the localization
# estimate's size on the wire).
#   bench/realtime_rounds.sh ROUNDS OUT_DIR SCENARIO RATE DURATION LABEL=BIN_DIR...
# e.g. bench/realtime_rounds.sh 3 /tmp/rounds scenarios/floor_1000.yaml 100 20 \
#        old=/tmp/old/build/bin new=build/cyclonedds/bin
set -uo pipefail
[ $# -ge 6 ] || { sed -n '2,9p' "$0" >&2; exit 2; }
rounds=$1 out_dir=$2 scenario=$3 rate=$4 duration=$5
shift 5
mkdir -p "$out_dir"
percentiles() {  # the sizes of the estimates planner/sl received: p50, p99, max
  awk -F, '$1=="estimate" {print $5}' "$1" 2>/dev/null | sort -n |
    awk '{a[NR]=$1} END {if (NR) printf "p50 %d p99 %d max %d B", a[int(NR*0.5)], a[int(NR*0.99)], a[NR]}'
}
for round in $(seq "$rounds"); do
  for build in "$@"; do
    label=${build%%=*} bin=${build#*=}
    out="$out_dir/$label-$round"
    rm -rf "$out"
    "$bin/viewplan" bench latency --scenario "$scenario" --rate "$rate" --duration "$duration" \
      --baseline-duration 1 --out "$out" >"$out.log" 2>&1
    report="$out/report.md"
    misses=$(grep -oE '\(([0-9.]+) %\)' "$report" 2>/dev/null | head -1)
    e2e=$(grep '\*\*end to end' "$report" 2>/dev/null | awk -F'|' '{print $5 "/" $7}' | tr -d ' ')
    json=$(ls "$out"/run/runs/*.json 2>/dev/null | head -1)
    skipped="no run"
    [ -n "$json" ] && skipped=$(python3 -c "import json; d = json.load(open('$json')); print(d['instants'], 'recorded,', d.get('instants_not_recorded'))")
    echo "$label round $round | misses ${misses:-?} | end to end p50/p99 us ${e2e:-?} | $skipped | estimate $(percentiles "$out/timing/planner-sl.csv")"
  done
done
