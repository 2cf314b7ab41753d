#!/usr/bin/env bash
# A service dies and comes back (docs/reliability.md): during a real-time S3 run with
# --restarts, kill -9 camera/tele, then planner/sl, then the estimator. The supervisor
# starts each again; the run goes on and ends with complete results that count the gap
# (instants without the tele camera's measurement, listed as estimated without it, and
# without the sl planner's command), the estimator's uncertainty about the object grows
# while the tele camera is down, and the restarted estimator carries on from its checkpoint
# (its head error stays small: had it restarted from the prior, the robot would be metres
# from where it thinks).
# In lockstep the same kill ends the run (integration_kill_one_service).
#   faults.sh VIEWPLAN SCENARIO DOMAIN
# For the failure counts of docs/reliability.md (tools/reliability/repeat.sh): with
# FAULTS_AFTER_KILL set, that command runs after each kill, before the restart (e.g.
# "fastdds shm clean"); with FAULTS_KEEP_LOGS=DIR, a failed run's logs are kept in DIR.
set -uo pipefail
viewplan=$1 scenario=$2 domain=$3
work=$(mktemp -d)
keep_logs() {
  [ -n "${FAULTS_KEEP_LOGS:-}" ] && [ -d "$work/out/logs" ] || return 0
  local dir; dir="$FAULTS_KEEP_LOGS/$(date +%H%M%S)-$$"
  mkdir -p "$dir" && cp -r "$work/out/logs" "$work/stderr" "$dir/" 2>/dev/null
}
trap 'pkill -KILL -f -- "--domain $domain( |$)" 2>/dev/null; rm -rf "$work"' EXIT

# The filters must expect the object to move for its uncertainty to grow unseen: the
# paper's files take it as static (random walk 0), so the run's copy matches the walk to
# the object's true motion at 6 instants per step (0.03 / 6 m per instant).
sed -E 's/^( *random_walk_sigma:) *[0-9.]+.*/\1 0.005/' "$scenario" >"$work/scenario.yaml"
grep -q 'random_walk_sigma: 0.005' "$work/scenario.yaml" || { echo "FAIL: no random walk set"; exit 1; }
scenario="$work/scenario.yaml"

# 143 instants at 10 per second: about 14 s.
"$viewplan" run --scenario "$scenario" --strategy S3 --mode realtime --rate 10 --restarts 3 --restart-delay 1 \
  --domain "$domain" --out "$work/out" --no-figures --quiet >"$work/stdout" 2>"$work/stderr" &
run=$!
pid_of() { pgrep -f -- "$1 .*--domain $domain( |$)" | head -1; }
for _ in $(seq 100); do [ -n "$(pid_of "viewplan_recorder")" ] && break; sleep 0.1; done
# The kills are timed from the run's start: the estimator's first checkpoint. A service
# killed before the start ends the run (nothing to resume), and on a loaded machine Fast
# DDS's discovery can take longer than the 3 s the first kill waits.
for _ in $(seq 300); do [ -f "$work/out/logs/S3-seed1/estimator.checkpoint" ] && break; sleep 0.1; done
kill_at() {  # SECONDS PATTERN NAME
  sleep "$1"
  local pid; pid=$(pid_of "$2")
  [ -n "$pid" ] || { echo "FAIL: no $3 to kill"; return 1; }
  kill -KILL "$pid" && echo "killed $3 (pid $pid) at $(date +%T.%N | cut -c1-12)"
  if [ -n "${FAULTS_AFTER_KILL:-}" ]; then
    sleep 0.2  # the process is gone
    $FAULTS_AFTER_KILL
  fi
}
kill_at 3 "viewplan_camera --name tele" camera/tele
kill_at 3 "viewplan_planner --task sl" planner/sl
kill_at 3 "viewplan_estimator" estimator
wait "$run"; code=$?
cat "$work/stderr"
grep -h "resumed from" "$work"/out/logs/*/estimator.log
fail=0
[ "$code" -eq 0 ] || { echo "FAIL: the run exited $code"; tail -n 5 "$work"/out/logs/*/*.log; keep_logs; exit 1; }
for service in camera/tele planner/sl estimator; do
  grep -q "$service .*killed by signal 9.*restarting it in 1000 ms (1 of 3)" "$work/stderr" ||
    { echo "FAIL: the supervisor did not say it restarted $service"; fail=1; }
  grep -q "$service was restarted 1 time(s)" "$work/stderr" ||
    { echo "FAIL: the run's message does not count $service's restart"; fail=1; }
done
killed_at=$(sed -n 's/.*camera\/tele .*killed by signal 9 (Killed) at instant \([0-9]*\);.*/\1/p' "$work/stderr")
python3 - "$work/out/runs" "${killed_at:-0}" <<'PY' || fail=1
import csv, json, pathlib, sys
runs = pathlib.Path(sys.argv[1])
run = json.loads((runs / "S3-seed1.json").read_text())
rows = list(csv.DictReader((runs / "S3-seed1.csv").open()))
print("instants", run["instants"], "without measurement", run["instants_without_measurement"],
      "without command", run["instants_without_command"], "deadline misses", run["deadline_misses"])
problems = []
if run["instants"] != 143 or len(rows) != 143:
    problems.append(f"{len(rows)} instants recorded, not 143")
if run["instants_without_measurement"]["tele"] < 1:
    problems.append("no instant without the tele camera's measurement: the gap is not counted")
if run["instants_without_command"]["wide"] < 1:
    problems.append("no instant without the sl planner's command: the gap is not counted")
# The estimates made without the tele camera's measurement are listed by instant (issue 41):
# at least half of the restart delay's instants (1 s at 10 Hz; half, for the status's lag)
# among those the recorder got no tele measurement of. Not all of the recorder's gap: the
# estimator and the recorder see the measurements apart, and on a loaded machine the
# recorder's reader can match the restarted camera's writer after the estimator's does, so
# that measurements the estimator used reach the recorder after it wrote their instants
# (one Fast DDS run of test-all at c927aca: 8 estimated without, 28 recorded without).
ranges = run["instants_not_fully_measured"]["estimated_without"]["tele"]
listed = {k for first, last in ranges for k in range(first, last + 1)}
unseen_instants = {int(r["instant"]) for r in rows if int(r["tele_observations"]) == 0}
print("estimated without the tele camera's measurement:", len(listed), "instants,",
      len(listed & unseen_instants), "of them in the recorder's gap")
if len(listed & unseen_instants) < 5:
    problems.append("fewer than 5 instants of the tele camera's gap listed as estimated without it")
# While the tele camera is down the tracker only predicts: v_ot rises over the instants
# without its observations that follow its death (at the instant its last status gave,
# which may lag by the 0.5 s between statuses).
killed_at = int(sys.argv[2])
v_ot = {int(r["instant"]): float(r["v_ot"]) for r in rows}
unseen = {int(r["instant"]) for r in rows if int(r["tele_observations"]) == 0}
start = next((k for k in range(killed_at, killed_at + 9) if k in unseen), None)
if start is None:
    problems.append(f"the tele camera saw something at every instant after {killed_at}")
else:
    end = start
    while end + 1 in unseen: end += 1
    print(f"tele camera down from instant {killed_at}: no tele observations {start}-{end}")
    first = [v_ot[k] for k in range(start, min(end, start + 3) + 1)]
    print("v_ot over its first instants:", " ".join(f"{v:.4f}" for v in first))
    if len(first) < 3 or any(b <= a for a, b in zip(first, first[1:])):
        problems.append("v_ot did not grow while the tele camera was down")
worst = max(float(r["head_error"]) for r in rows)
print(f"largest head error {worst:.4f} m, mean {run['mean_head_error']:.4f} m")
# An estimator restarted from the prior would put the robot at its start, metres behind;
# a camera left pointing where it was (its planner down) costs centimetres.
if worst > 0.5:
    problems.append(f"head error reached {worst:.3f} m: the estimator did not resume its state")
for p in problems: print("FAIL:", p)
sys.exit(1 if problems else 0)
PY
grep -q "estimator: resumed from .* after instant [0-9]" "$work"/out/logs/*/estimator.log ||
  { echo "FAIL: the restarted estimator did not resume from its checkpoint"; fail=1; }
[ "$fail" -eq 0 ] && echo "three services killed and restarted; the run completed and counted the gaps"
[ "$fail" -eq 0 ] || keep_logs
exit "$fail"
