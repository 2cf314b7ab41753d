#!/usr/bin/env bash
# A soak (docs/reliability.md, "Soak"): a long real-time run at 100 instants per second
# with a service killed every 2 minutes (camera/tele, planner/sl, the estimator,
# camera/wide, planner/ot, in turn; each comes back: --restarts), the resident memory of
# every process sampled every 30 s. Not a CTest test: it takes as long as it is asked to.
#
#   tools/reliability/soak.sh VIEWPLAN MINUTES DOMAIN OUT
#
# The scenario is paper_dynamic with as many steps as MINUTES needs at 3 instants a step.
# OUT gets the run's results, rss.csv (seconds, service, pid, rss_kb) and soak.txt: the
# run's last lines, what it counted (instants, deadline misses, gaps, restarts) and each
# process's first and last resident memory (one row per life of a restarted service).
set -uo pipefail
[ $# -eq 4 ] || { sed -n '7p' "$0" | sed 's/^# *//' >&2; exit 2; }
viewplan=$1 minutes=$2 domain=$3 out=$4
# No run.mcap: about 12 kB an instant, 2 GB for 30 minutes at 100 Hz; and the soak's
# memory figures are of the processes as they were measured before recordings existed.
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out" || exit 2
rate=100
steps=$(( (minutes * 60 * rate + 2) / 3 ))
"$viewplan" scenario write --scenario "$here/../../scenarios/paper_dynamic.yaml" \
  --set walk.steps="$steps" >"$out/scenario.yaml" || { echo "soak: could not set walk.steps"; exit 1; }

"$viewplan" run --scenario "$out/scenario.yaml" --strategy S3 --mode realtime --rate "$rate" \
  --restarts 1000 --restart-delay 1 --domain "$domain" --out "$out/run" --no-figures --quiet \
  --record none \
  >"$out/stdout" 2>"$out/stderr" &
run=$!
start=$(date +%s)
pid_of() { pgrep -f -- "$1 .*--domain $domain( |$)" | head -1; }
victims=("viewplan_camera --name tele" "viewplan_planner --task sl" "viewplan_estimator"
  "viewplan_camera --name wide" "viewplan_planner --task ot")
echo "seconds,service,pid,rss_kb" >"$out/rss.csv"
sample() {  # every viewplan process of this domain, and the supervisor
  local now=$(( $(date +%s) - start ))
  for pid in $run $(pgrep -f -- "viewplan_.* --domain $domain( |$)"); do
    local name rss
    name=$(tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null | awk '{n = $1; sub(".*/", "", n);
      for (i = 2; i < NF; ++i) if ($i == "--name" || $i == "--task") n = n "/" $(i + 1); print n}')
    rss=$(awk '/^VmRSS/ {print $2}' "/proc/$pid/status" 2>/dev/null)
    [ -n "$rss" ] && echo "$now,$name,$pid,$rss" >>"$out/rss.csv"
  done
}
next_kill=120 victim=0
while kill -0 "$run" 2>/dev/null; do
  sample
  if [ $(( $(date +%s) - start )) -ge "$next_kill" ]; then
    pid=$(pid_of "${victims[victim]}")
    [ -n "$pid" ] && kill -KILL "$pid" && echo "$(( $(date +%s) - start )) s: killed ${victims[victim]} ($pid)"
    victim=$(( (victim + 1) % ${#victims[@]} )) next_kill=$((next_kill + 120))
  fi
  sleep 30 & wait $!
done | tee "$out/kills.txt"
wait "$run"; code=$?
{
  echo "exit code $code after $(( $(date +%s) - start )) s"
  tail -n 3 "$out/stderr"
  python3 - "$out" <<'PY'
import csv, json, pathlib, sys
out = pathlib.Path(sys.argv[1])
for path in sorted((out / "run" / "runs").glob("*.json")):
    run = json.loads(path.read_text())
    print(f"{path.name}: {run['instants']} instants, {run['deadline_misses']} deadline misses, "
          f"without measurement {run['instants_without_measurement']}, "
          f"without command {run['instants_without_command']}")
lives = {}
for row in csv.DictReader((out / "rss.csv").open()):
    key = (row["service"], row["pid"])
    first, last = lives.get(key, (row, row))
    lives[key] = (first, row)
print("service, pid: resident memory first -> last sample (kB), seconds")
for (service, pid), (first, last) in sorted(lives.items(), key=lambda kv: int(kv[1][0]["seconds"])):
    print(f"{service}, {pid}: {first['rss_kb']} -> {last['rss_kb']} kB, "
          f"{first['seconds']}-{last['seconds']} s")
PY
} | tee "$out/soak.txt"
exit "$code"
