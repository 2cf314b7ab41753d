#!/usr/bin/env bash
# Nothing lost silently (issue 41): the estimator of a real-time S3 run at 100 Hz is killed
# and restarted 4 s later, more than its topics' history of 256 instants, so that the
# restarted estimator predicts through the instants it missed without estimating them. The
# run completes, and its .json lists exactly those instants (the ones the estimator's log
# names) as predicted through, none as a lost estimate (but for the first, when the dead
# estimator had sent it); summary.json counts them.
#   restart_predicted_through.sh VIEWPLAN SCENARIO DOMAIN
set -uo pipefail
viewplan=$1 scenario=$2 domain=$3
work=$(mktemp -d)
trap 'pkill -KILL -f -- "--domain $domain( |$)" 2>/dev/null; rm -rf "$work"' EXIT
# 400 steps, 1 199 instants: 12 s at 100 Hz.
sed -E 's/^( *steps:) *[0-9]+/\1 400/' "$scenario" >"$work/scenario.yaml"
grep -qE '^ *steps: 400' "$work/scenario.yaml" || { echo "FAIL: no steps set"; exit 1; }
"$viewplan" run --scenario "$work/scenario.yaml" --strategy S3 --mode realtime --rate 100 \
  --restarts 1 --restart-delay 4 --domain "$domain" --out "$work/out" --no-figures --quiet \
  >"$work/stdout" 2>"$work/stderr" &
run=$!
for _ in $(seq 300); do [ -f "$work/out/logs/S3-seed1/estimator.checkpoint" ] && break; sleep 0.1; done
sleep 3
pid=$(pgrep -f -- "viewplan_estimator .*--domain $domain( |$)" | head -1)
[ -n "$pid" ] || { echo "FAIL: no estimator to kill"; exit 1; }
kill -KILL "$pid"
wait "$run"; code=$?
cat "$work/stderr"
[ "$code" -eq 0 ] || { echo "FAIL: the run exited $code"; exit 1; }
grep -q "estimator was restarted 1 time(s)" "$work/stderr" ||
  { echo "FAIL: the run's message does not count the estimator's restart"; exit 1; }
# Every skip it logs (a restarted one may fall behind again: Fast DDS's backlog comes slower).
said=$(grep -ho "predicted through instants [0-9]*-[0-9]*" "$work/out/logs/S3-seed1/estimator.log" |
  awk '{print $NF}' | paste -sd' ')
echo "estimator: predicted through $said"
[ -n "$said" ] || { echo "FAIL: the restarted estimator predicted through nothing"; exit 1; }
python3 - "$work/out" $said <<'PY'
import json, pathlib, sys
out = pathlib.Path(sys.argv[1])
said = {k for window in sys.argv[2:] for k in range(int(window.split("-")[0]),
                                                    int(window.split("-")[1]) + 1)}
first, last = min(said), max(said)
run = json.loads((out / "runs" / "S3-seed1.json").read_text())
unmeasured = run["instants_not_fully_measured"]
print("instants_not_fully_measured:", json.dumps(unmeasured))
def instants(ranges):
    return {k for a, b in ranges for k in range(a, b + 1)}
predicted = instants(unmeasured["predicted_through"])
behind = instants(unmeasured["recorder_behind"])
problems = []
# The restarted estimator predicted through what it says. A kill between an estimate sent
# and its checkpoint written leaves the first of them estimated by the dead one: recorded
# then, or skipped by the recorder (recorder_behind), not predicted through.
if not predicted <= said or not said - predicted <= {first}:
    problems.append(f"predicted_through is not the instants the log names, {sys.argv[2:]}")
# No instant the estimator predicted through is put down to the recorder. The recorder may
# fall behind on its own under load (the ASan tree of a fresh-clone run: 786-789, just
# before the restarted estimator's second skip at 790), and says so by that cause.
if not (behind & said) <= {first}:
    problems.append(f"instants {sorted(behind & said)} the estimator predicted through are "
                    "counted as recorder_behind")
if behind - said:
    print(f"note: the recorder fell behind on its own at {sorted(behind - said)}")
if unmeasured["estimate_lost"]:
    problems.append("instants the estimator predicted through are counted as lost estimates")
if run["instants_not_recorded"]["without_estimate"] != len(predicted):
    problems.append("instants_not_recorded.without_estimate is not the predicted-through count")
summary = json.loads((out / "summary.json").read_text())
counted = summary["strategies"]["S3"]["instants_not_fully_measured"]["predicted_through"]
if counted != len(predicted):
    problems.append(f"summary.json counts {counted} predicted through, not {len(predicted)}")
for problem in problems:
    print("FAIL:", problem)
sys.exit(1 if problems else 0)
PY
