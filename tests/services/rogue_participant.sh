#!/usr/bin/env bash
# A rogue participant on the run's domain writes bad samples on every topic during a
# lockstep S3 run over DDS (rogue_participant.cpp). No process crashes or hangs, the run
# gives the same bytes as the in-process run of the same seed, every service that reads
# a topic says in its log that it rejected samples on it (naming topic and reason, at
# most a line a second per topic), and the run's summary counts them.
#   rogue_participant.sh VIEWPLAN ROGUE SCENARIO DOMAIN
set -uo pipefail
viewplan=$1 rogue=$2 scenario=$3 domain=$4
work=$(mktemp -d)
trap 'kill "$rogue_pid" 2>/dev/null; pkill -KILL -f -- "--domain $domain( |$)" 2>/dev/null; rm -rf "$work"' EXIT
run=S3-seed1

"$viewplan" run --scenario "$scenario" --strategy S3 --transport inproc \
  --out "$work/inproc" --no-figures --quiet >/dev/null || { echo "the in-process run failed"; exit 1; }

# The rogue first, so that its latched samples are there before the services start.
"$rogue" --domain "$domain" --scenario "$scenario" --rate 50 --duration 300 >"$work/rogue.log" 2>&1 &
rogue_pid=$!
sleep 1
started=$(date +%s)
"$viewplan" run --scenario "$scenario" --strategy S3 --transport dds --domain "$domain" \
  --out "$work/dds" --no-figures >"$work/stdout" 2>"$work/stderr"
code=$?
seconds=$(( $(date +%s) - started ))
kill "$rogue_pid"; wait "$rogue_pid"; cat "$work/rogue.log"
kill -0 "$rogue_pid" 2>/dev/null && { echo "FAIL: the rogue did not stop"; exit 1; }
fail=0
if [ "$code" -ne 0 ]; then
  echo "FAIL: the run with the rogue exited $code:"; cat "$work/stderr"
  tail -n 5 "$work"/dds/logs/*/*.log
  exit 1
fi
cmp "$work/inproc/runs/$run.csv" "$work/dds/runs/$run.csv" || fail=1
cmp "$work/inproc/runs/$run-features.csv" "$work/dds/runs/$run-features.csv" || fail=1
[ "$fail" -eq 0 ] && echo "the run with the rogue ($seconds s) gives the same bytes as without"

logs="$work/dds/logs/$run"
expect() {  # SERVICE TOPIC: the service logged rejections on the topic, with a reason
  local log="$logs/${1//\//-}.log"
  if ! grep -q "^$1: rejected a sample on rt/viewplan/$2: .\+; [0-9]\+ rejected on this topic$" "$log"; then
    echo "FAIL: $1 did not log a rejection on rt/viewplan/$2"; fail=1; return
  fi
  # At most one line a second per topic (plus the first).
  local lines
  lines=$(grep -c "rejected a sample on rt/viewplan/$2:" "$log")
  if [ "$lines" -gt $(( seconds + 2 )) ]; then
    echo "FAIL: $1 logged $lines lines on rt/viewplan/$2 in $seconds s"; fail=1
  fi
}
expect world camera/wide/command
expect world camera/tele/command
expect camera/wide camera/wide/command
expect camera/wide world/truth
expect camera/tele camera/tele/command
expect estimator world/tick
expect estimator camera/wide/measurement
expect estimator camera/tele/measurement
expect planner/sl estimate/localization
expect planner/ot estimate/tracker
expect recorder world/truth
expect recorder estimate/tracker
for service in world camera/wide camera/tele estimator planner/sl planner/ot recorder; do
  expect "$service" run/control
done
# (Which defect is named depends on which sample came first each second: every kind is
# checked, with its reason, by services_test's SampleChecks tests.)
grep -q "ignored .* status sample(s) on rt/viewplan/run/status" "$work/stderr" ||
  { echo "FAIL: the supervisor did not say it ignored the made-up statuses"; fail=1; }
grep -q "estimator rejected [0-9]\+ sample(s)" "$work/stdout" "$work/stderr" ||
  { echo "FAIL: the run's summary does not count the rejected samples"; fail=1; }
[ "$fail" -eq 0 ] && { echo "every service rejected and logged the rogue's samples:";
  grep -h "rejected a sample" "$logs"/*.log | sed 's/; [0-9]* rejected on this topic$//' | sort -u | head -40; }
exit "$fail"
