#!/usr/bin/env bash
# Issue 38's figure: time per instant against the map's size at fixed density, and against
# what is in reach. Building floors of tools/scenarios/floor_scene.py (4 landmarks per
# metre of wall, one seed, so every map has the same first corridors): 250 to 4 000
# landmarks with the cameras' default ranges, then floor_1000 with the tele camera's range
# from 4 to 20 m. One case per process, pinned to one core, each cut off after --timeout.
#   bench/locality.sh BUILD_DIR OUT.csv [--timeout S] [--cpu N] [--parts "p1 p2"]
# Writes OUT.csv: sweep,landmarks,tele_range,active,part,reps,median_ms,p90_ms,min_ms
# (active: the features of the coupled filter's active block at the measured instant).
# tools/report/locality_figure.py OUT.png OUT.csv draws it.
set -euo pipefail
source "$(dirname "$0")/bench_options.sh"
bench_options bench/locality.sh 300 "s3_planners s3_estimator s1_coordinator" "$@"
top=$(cd "$(dirname "$0")/.." && pwd)
bench=$build/bench/viewplan_scaling_bench
[ -x "$bench" ] || { echo "bench/locality.sh: $bench not built" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

measure() {  # measure SWEEP LANDMARKS TELE_RANGE
  local scene="$work/floor.yaml"
  python3 "$top/tools/scenarios/floor_scene.py" --landmarks "$2" --tele-range "$3" >"$scene"
  for part in $parts; do
    local line active
    if line=$(timeout "$timeout_s" taskset -c "$cpu" "$bench" --scenario "$scene" --part "$part" \
                --reps 9 --max-seconds 20 2>"$work/err"); then
      active=$(sed -n 's/^active features: //p' "$work/err" | head -1)
      echo "$1,$2,$3,${active:-},${line#*,*,}" | tee -a "$out"
    else
      echo "$1,$2,$3,,$part,0,$((timeout_s * 1000)),$((timeout_s * 1000)),$((timeout_s * 1000))" | tee -a "$out"
    fi
  done
}

echo "sweep,landmarks,tele_range,active,part,reps,median_ms,p90_ms,min_ms" >"$out"
for landmarks in 250 500 1000 2000 4000; do measure map "$landmarks" 15.4; done
for range in 4 6 8 11 15.4 20; do measure reach 1000 "$range"; done
