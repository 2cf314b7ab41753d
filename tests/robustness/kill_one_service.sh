#!/usr/bin/env bash
# Killing one service mid-run: `viewplan run` stops the others within seconds, names the
# service, exits non-zero, and leaves no run file that looks complete.
#   kill_one_service.sh VIEWPLAN SCENARIO DOMAIN
set -uo pipefail
viewplan=$1 scenario=$2 domain=$3
work=$(mktemp -d)
trap 'pkill -KILL -f -- "--domain $domain( |$)" 2>/dev/null; rm -rf "$work"' EXIT

# Real time at 10 instants per second: about 7 s, long enough to kill in the middle.
"$viewplan" run --scenario "$scenario" --strategy S3 --mode realtime --rate 10 \
  --domain "$domain" --out "$work/out" --no-figures --quiet >"$work/stdout" 2>"$work/stderr" &
supervisor=$!
victim=""
for _ in $(seq 100); do
  victim=$(pgrep -f -- "viewplan_camera --name tele .*--domain $domain( |$)" | head -1)
  [ -n "$victim" ] && break
  sleep 0.1
done
[ -n "$victim" ] || { echo "camera/tele never started"; cat "$work/stderr"; exit 1; }
sleep 2  # into the run
kill -KILL "$victim"
killed_at=$(date +%s%3N)

wait "$supervisor"
code=$?
took_ms=$(( $(date +%s%3N) - killed_at ))
cat "$work/stderr"
fail=0
[ "$code" -ne 0 ] || { echo "FAIL: viewplan run exited 0"; fail=1; }
grep -q "camera/tele" "$work/stderr" || { echo "FAIL: the message does not name camera/tele"; fail=1; }
grep -q "signal 9" "$work/stderr" || { echo "FAIL: the message does not say how it ended"; fail=1; }
[ "$took_ms" -lt 5000 ] || { echo "FAIL: took $took_ms ms to stop"; fail=1; }
left=$(pgrep -f -- "--domain $domain( |$)" | wc -l)
[ "$left" -eq 0 ] || { echo "FAIL: $left service processes still running"; fail=1; }
if ls "$work"/out/runs/*.json >/dev/null 2>&1; then
  echo "FAIL: a run file that looks complete was left"; fail=1
fi
[ "$fail" -eq 0 ] && echo "stopped in $took_ms ms with exit code $code"
exit "$fail"
