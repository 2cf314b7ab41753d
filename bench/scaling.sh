#!/usr/bin/env bash
# The scaling table of issue 15: every part of the science core on scenes of 4 to 1 000
# landmarks, one case per process on one core, each cut off after --timeout seconds.
#   bench/scaling.sh BUILD_DIR OUT.csv [--timeout S] [--cpu N] [--parts "p1 p2"]
# Writes OUT.csv (landmarks,objects,part,reps,median_ms,p90_ms,min_ms; a case that did not
# finish has reps 0 and the timeout as its times). tools/report/scaling_figure.py plots it.
set -euo pipefail
source "$(dirname "$0")/bench_options.sh"
bench_options bench/scaling.sh 120 "s3_planners s3_estimator s1_coordinator s2_coordinator" "$@"
bench=$build/bench/viewplan_scaling_bench
[ -x "$bench" ] || { echo "bench/scaling.sh: $bench not built" >&2; exit 2; }
scenes="4:1 16:2 64:4 256:16 1000:32"
echo "landmarks,objects,part,reps,median_ms,p90_ms,min_ms" >"$out"
for part in $parts; do
  for scene in $scenes; do
    landmarks=${scene%:*} objects=${scene#*:}
    if line=$(timeout "$timeout_s" taskset -c "$cpu" "$bench" --landmarks "$landmarks" \
                --objects "$objects" --part "$part" --max-seconds 20 2>/dev/null); then
      echo "$line" | tee -a "$out"
    else
      ms=$((timeout_s * 1000))
      echo "$landmarks,$objects,$part,0,$ms,$ms,$ms" | tee -a "$out"
    fi
  done
done
