#!/usr/bin/env bash
# `viewplan replay` of a run's recording, as a ROS 2 user receives it: a lockstep S3 run
# writes its run.mcap; ros2_listener (types from the upstream .msg files) listens while
# the recording is replayed at half speed, then checks what it got against the run's CSV
# as it does for a live run, and that every instant's poses came, in their recorded order.
#   replay_test.sh LISTENER VIEWPLAN SCENARIO DOMAIN
set -euo pipefail
listener=$1 viewplan=$2 scenario=$3 domain=$4
work=$(mktemp -d)
listener_pid=
trap '[ -n "$listener_pid" ] && kill "$listener_pid" 2>/dev/null; rm -rf "$work"' EXIT
"$viewplan" run --scenario "$scenario" --strategy S3 --domain "$domain" --out "$work/run" \
  --no-figures --quiet >/dev/null
# The listener waits for a CSV that appears only once the replay is over.
"$listener" --domain "$domain" --csv "$work/replay/runs/S3-seed1.csv" --every-instant \
  --timeout 90 >"$work/listener.out" 2>&1 &
listener_pid=$!
for _ in $(seq 100); do grep -q ready "$work/listener.out" && break; sleep 0.1; done
status=0
# --delay: the listener's readers and the replay's writers must match before the first
# (volatile) sample. 2 s was not always enough under ctest -j2 beside other DDS tests: the
# first robot/pose was lost in 1 run of 5 there.
"$viewplan" replay "$work/run/runs/S3-seed1.mcap" --domain "$domain" --rate 0.5 --delay 5 ||
  status=1
mkdir -p "$work/replay/runs"
cp "$work/run/runs/S3-seed1.csv" "$work/replay/runs/"
wait "$listener_pid" || status=1
listener_pid=
cat "$work/listener.out"
# A file that is not MCAP is refused with exit 2 and a reason.
for _ in $(seq 20); do echo "not an MCAP file"; done >"$work/bad.mcap"
code=0
"$viewplan" replay "$work/bad.mcap" --domain "$domain" 2>"$work/bad.err" || code=$?
if [ "$code" -ne 2 ] || ! grep -q "no MCAP magic" "$work/bad.err"; then
  echo "replay of a file that is not MCAP: exit $code, $(cat "$work/bad.err")"
  status=1
fi
exit "$status"
