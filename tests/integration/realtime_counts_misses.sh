#!/usr/bin/env bash
# Real-time mode: the world does not wait. At a rate no planner can keep up with, commands
# come late; the cameras keep their last direction, the lateness is counted and reported
# (summary.json, the run's JSON), and the run still completes.
#   realtime_counts_misses.sh VIEWPLAN SCENARIO DOMAIN
set -euo pipefail
viewplan=$1 scenario=$2 domain=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$viewplan" run --scenario "$scenario" --strategy S3 --mode realtime --rate 5000 \
  --domain "$domain" --out "$work" --no-figures --quiet >/dev/null
# Lateness shows in two counters of the run's JSON: a measurement made without its
# instant's command is a deadline miss; one that did not reach the estimator and recorder
# within StaleAfter (3 periods + 20 ms: at this rate about 20 ms, which a loaded host can
# exceed) is an instant without a measurement, and is then not a miss. Under CI load a
# whole camera's measurements were seen to go that way (0 misses counted, issue 21's
# session), so the test counts both; and the planners, which cannot plan an instant in
# 0.2 ms, leave instants without a command.
read -r misses without_measurement without_command < <(python3 -c "
import json, sys
run = json.load(open(sys.argv[1]))
print(run['deadline_misses'], sum(run['instants_without_measurement'].values()),
      sum(run['instants_without_command'].values()))" "$work/runs/S3-seed1.json")
summary_misses=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['strategies']['S3']['deadline_misses'])" "$work/summary.json")
instants=$(($(wc -l <"$work/runs/S3-seed1.csv") - 1))
echo "$instants instants at 5000 Hz: $misses deadline misses, $without_measurement camera-instants" \
  "without a measurement, $without_command without a command (of $((2 * instants)))"
[ "$instants" -eq 71 ] || { echo "FAIL: the run did not complete"; exit 1; }
[ "$summary_misses" -eq "$misses" ] || { echo "FAIL: summary.json has $summary_misses misses"; exit 1; }
[ "$without_command" -gt 0 ] || { echo "FAIL: no instant without a command counted"; exit 1; }
[ $((misses + without_measurement)) -gt 0 ] || {
  echo "FAIL: late commands counted neither as misses nor as instants without a measurement"
  exit 1
}
