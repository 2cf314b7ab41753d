#!/usr/bin/env bash
# A rogue participant on the run's domain writes bad samples on every topic during a
# lockstep S3 run over DDS (rogue_participant.cpp), whose services are started here and
# supervised with --external-services once the rogue reaches all of them. No process crashes or hangs, the run
# gives the same bytes as the in-process run of the same seed, every service that reads
# a topic says in its log that it rejected samples on it (naming topic and reason, at
# most a line a second per topic), and the run's summary counts them.
#   rogue_participant.sh VIEWPLAN ROGUE SCENARIO DOMAIN
set -uo pipefail
viewplan=$1 rogue=$2 scenario=$3 domain=$4
work=$(mktemp -d)
rogue_pid="" pids=()
trap 'kill "$rogue_pid" "${pids[@]}" 2>/dev/null; pkill -KILL -f -- "--domain $domain( |$)" 2>/dev/null; rm -rf "$work"' EXIT
run=S3-seed1

"$viewplan" run --scenario "$scenario" --strategy S3 --transport inproc \
  --out "$work/inproc" --no-figures --quiet >/dev/null || { echo "the in-process run failed"; exit 1; }

# The services first (started here, as the compose stack's containers are), then the
# rogue; the run only once the rogue reaches every service's readers, so that each of them
# gets its samples whatever the host's load (a lockstep run takes about a second).
logs="$work/services"
mkdir -p "$logs"
common=(--scenario "$scenario" --strategy S3 --domain "$domain")
start() {  # NAME EXECUTABLE ARGS...
  local name=$1; shift
  "$@" "${common[@]}" >"$logs/$name.log" 2>&1 &
  pids+=($!)
}
# shellcheck source=../support/run_services.sh
. "$(dirname "$0")/../support/run_services.sh"
run_services "$viewplan" "$scenario" S3 "$work/dds" start ||
  { echo "FAIL: viewplan services listed none"; exit 1; }
"$rogue" --domain "$domain" --scenario "$scenario" --rate 50 --duration 300 >"$work/rogue.log" 2>&1 &
rogue_pid=$!
for _ in $(seq 600); do grep -q "reaches every reader" "$work/rogue.log" && break; sleep 0.1; done
grep -q "reaches every reader" "$work/rogue.log" ||
  { echo "FAIL: the rogue did not reach every reader within 60 s"; cat "$work/rogue.log"; exit 1; }
started=$(date +%s)
"$viewplan" run --external-services "${common[@]}" --out "$work/dds" --no-figures \
  >"$work/stdout" 2>"$work/stderr"
code=$?
seconds=$(( $(date +%s) - started ))
services_ok=1
for pid in "${pids[@]}"; do wait "$pid" || services_ok=0; done
pids=()
kill "$rogue_pid"; wait "$rogue_pid"; cat "$work/rogue.log"
kill -0 "$rogue_pid" 2>/dev/null && { echo "FAIL: the rogue did not stop"; exit 1; }
fail=0
[ "$services_ok" -eq 1 ] || { echo "FAIL: a service exited non-zero"; fail=1; }
if [ "$code" -ne 0 ]; then
  echo "FAIL: the run with the rogue exited $code:"; cat "$work/stderr"
  tail -n 5 "$logs"/*.log
  exit 1
fi
cmp "$work/inproc/runs/$run.csv" "$work/dds/runs/$run.csv" || fail=1
cmp "$work/inproc/runs/$run-features.csv" "$work/dds/runs/$run-features.csv" || fail=1
[ "$fail" -eq 0 ] && echo "the run with the rogue ($seconds s) gives the same bytes as without"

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
# checked, with its reason, by runtime_library's SampleChecks tests.)
grep -q "ignored .* status sample(s) on rt/viewplan/run/status" "$work/stderr" ||
  { echo "FAIL: the supervisor did not say it ignored the made-up statuses"; fail=1; }
grep -q "estimator rejected [0-9]\+ sample(s)" "$work/stdout" "$work/stderr" ||
  { echo "FAIL: the run's summary does not count the rejected samples"; fail=1; }
[ "$fail" -eq 0 ] && { echo "every service rejected and logged the rogue's samples:";
  grep -h "rejected a sample" "$logs"/*.log | sed 's/; [0-9]* rejected on this topic$//' | sort -u | head -40; }
exit "$fail"
