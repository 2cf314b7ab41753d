#!/usr/bin/env bash
# S4 in real time (issue 40): the assigner decides at its deadline with the bids it has. A
# run of SCENARIO at 100 Hz completes; then the same with the bids held up 15-25 ms on
# their way to the assigner (--faults on the bids topic: more than the 10 ms period), so
# that bids are late at the deadline: the run still completes on time, each late task is
# assigned from its last bid, and the run's .json and summary.json count the late bids per
# task (sl and each object's planner).
#   s4_realtime.sh VIEWPLAN SCENARIO DOMAIN
set -uo pipefail
viewplan=$1 scenario=$2 domain=$3
work=$(mktemp -d)
trap 'pkill -KILL -f -- "--domain $domain( |$)" 2>/dev/null; rm -rf "$work"' EXIT
fail=0
for case in plain delayed; do
  faults=none
  [ "$case" = delayed ] && faults="delay=15..25,topics=bids,seed=40"
  start=$SECONDS
  "$viewplan" run --scenario "$scenario" --strategy S4 --mode realtime --rate 100 \
    --faults "$faults" --domain "$domain" --out "$work/$case" --no-figures --quiet \
    >"$work/$case.out" 2>"$work/$case.err"
  code=$?
  echo "== $case (faults: $faults): exit $code in $((SECONDS - start)) s"
  cat "$work/$case.err"
  [ "$code" -eq 0 ] || { echo "FAIL: the $case run exited $code"; fail=1; continue; }
  python3 - "$work/$case" "$case" <<'PY' || fail=1
import json, pathlib, sys
out, case = pathlib.Path(sys.argv[1]), sys.argv[2]
run = json.loads((out / "runs" / "S4-seed1.json").read_text())
late = run["late_bids"]
summary = json.loads((out / "summary.json").read_text())["strategies"]["S4"]
print("late bids:", late, "deadline misses:", run["deadline_misses"], "of", run["instants"])
problems = []
if sorted(late) != sorted(["sl"] + [f"object_{o['id']}" for o in run["objects"]]):
    problems.append(f"late_bids names {sorted(late)}, not sl and every object's planner")
if summary["late_bids"] != late:
    problems.append("summary.json's late_bids are not the run's")
if case == "delayed" and sum(late.values()) < run["instants"] // 2:
    problems.append("bids held up past the deadline, yet fewer than half the instants count one")
for problem in problems:
    print("FAIL:", problem)
sys.exit(1 if problems else 0)
PY
done
exit "$fail"
