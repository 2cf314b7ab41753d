#!/usr/bin/env bash
# S4's processes die and come back (issue 40): during a real-time S4 run at 100 Hz with
# --restarts, kill -9 one object's planner, then the assigner. The supervisor starts each
# again and the run completes, saying so; while the planner is down its task is assigned
# from its last bid (late bids counted for it), and the restarted assigner takes up the
# assignment where the dead one left it (its checkpoint).
#   s4_restarts.sh VIEWPLAN SCENARIO DOMAIN
set -uo pipefail
viewplan=$1 scenario=$2 domain=$3
work=$(mktemp -d)
trap 'pkill -KILL -f -- "--domain $domain( |$)" 2>/dev/null; rm -rf "$work"' EXIT
# 150 steps, 449 instants: 4.5 s at 100 Hz.
sed -E 's/^( *steps:) *[0-9]+/\1 150/' "$scenario" >"$work/scenario.yaml"
grep -qE '^ *steps: 150' "$work/scenario.yaml" || { echo "FAIL: no steps set"; exit 1; }
"$viewplan" run --scenario "$work/scenario.yaml" --strategy S4 --mode realtime --rate 100 \
  --restarts 1 --restart-delay 0.5 --domain "$domain" --out "$work/out" --no-figures --quiet \
  >"$work/stdout" 2>"$work/stderr" &
run=$!
for _ in $(seq 300); do [ -f "$work/out/logs/S4-seed1/estimator.checkpoint" ] && break; sleep 0.1; done
kill_one() {  # PATTERN NAME
  local pid; pid=$(pgrep -f -- "$1 .*--domain $domain( |$)" | head -1)
  [ -n "$pid" ] || { echo "FAIL: no $2 to kill"; return 1; }
  kill -KILL "$pid" && echo "killed $2 (pid $pid)"
}
sleep 1
kill_one "viewplan_planner --task object_101" planner/object_101
sleep 1.5
kill_one "viewplan_assigner" assigner
wait "$run"; code=$?
cat "$work/stderr"
[ "$code" -eq 0 ] || { echo "FAIL: the run exited $code"; tail -n 3 "$work"/out/logs/*/*.log; exit 1; }
fail=0
for service in planner/object_101 assigner; do
  grep -q "$service was restarted 1 time(s)" "$work/stderr" ||
    { echo "FAIL: the run's message does not count $service's restart"; fail=1; }
done
grep -q "assigner: resumed from .* after instant [0-9]" "$work"/out/logs/*/assigner.log ||
  { echo "FAIL: the restarted assigner did not resume from its checkpoint"; fail=1; }
python3 - "$work/out/runs/S4-seed1.json" <<'PY' || fail=1
import json, sys
run = json.loads(open(sys.argv[1]).read())
late = run["late_bids"]
print("instants", run["instants"], "late bids", late, "deadline misses", run["deadline_misses"])
problems = []
# Every instant recorded, or counted as not recorded: under ASan with a test beside it the
# recorder can fall more than its topics' history behind and skip to the newest estimate,
# by design (SkipWhenBehind; one CI test-all at c927aca: 192 recorded, 257 skipped).
skipped = run["instants_not_recorded"]
if run["instants"] + skipped["without_estimate"] + skipped["recorder_behind"] != 449:
    problems.append(f"{run['instants']} instants recorded and {skipped} not, not 449 in all")
if run["instants"] < 100:
    problems.append(f"only {run['instants']} instants recorded")
# Down for half a second and more: 50 instants at 100 Hz, each a late bid of its task.
if late["object_101"] < 40:
    problems.append("object_101's planner was down, yet its task counts few late bids")
for problem in problems:
    print("FAIL:", problem)
sys.exit(1 if problems else 0)
PY
exit "$fail"
