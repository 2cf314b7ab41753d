#!/usr/bin/env bash
# Commands from ROS 2: with --external-commands, the tele camera looks where a ROS 2 node
# tells it (sensor_msgs/JointState), rejects and counts invalid commands, and the run
# completes; the run's CSV shows the commanded direction.
#   ros2_teleop_test.sh TELEOP VIEWPLAN SCENARIO DOMAIN
set -euo pipefail
teleop=$1 viewplan=$2 scenario=$3 domain=$4
work=$(mktemp -d)
trap 'kill $teleop_pid 2>/dev/null || true; rm -rf "$work"' EXIT
"$teleop" --domain "$domain" --camera tele --pan 0.5 --tilt -0.1 --duration 15 >"$work/teleop.out" &
teleop_pid=$!
sleep 1
rc=0
# 10 Hz, so the run lasts about 7 s: Fast DDS sometimes matches the teleop's writer with
# the camera's reader only about 2 s after the camera starts (seen in 1 of 3 runs at 20 Hz,
# where the first 42 of 71 instants then came before the command). What is checked is the
# camera's behaviour once a command has come, not how fast discovery is.
"$viewplan" run --scenario "$scenario" --strategy S3 --mode realtime --rate 10 --external-commands \
  --domain "$domain" --out "$work/out" --no-figures --quiet 2>"$work/stderr" >/dev/null || rc=$?
cat "$work/stderr"
if [ "$rc" -ne 0 ]; then
  # The services' own logs say what went wrong; show them, not just the exit code.
  for log in "$work"/out/logs/*/*.log; do
    [ -f "$log" ] && { echo "--- $log"; tail -n 20 "$log"; }
  done
  echo "FAIL: viewplan run exited $rc"
  exit 1
fi
python3 - "$work/out/runs/S3-seed1.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
late = rows[len(rows) // 2:]
commanded = [r for r in late if float(r["tele_pan"]) == 0.5 and float(r["tele_tilt"]) == -0.1]
print(f"{len(commanded)} of the last {len(late)} instants looked where ROS 2 said")
sys.exit(0 if len(commanded) == len(late) else 1)
PY
grep -Eq "camera/tele rejected [1-9][0-9]* sample" "$work/stderr" || { echo "FAIL: no rejection reported"; exit 1; }
echo "invalid commands were rejected and counted"
