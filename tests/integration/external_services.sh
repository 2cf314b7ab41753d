#!/usr/bin/env bash
# Services started by someone else (as the compose stack's containers are), supervised by
# `viewplan run --external-services`: the run completes, every service exits by itself at
# STOP, and the results equal the in-process run's byte for byte. Then a run whose
# second planner is left out fails with the missing service named.
#   external_services.sh VIEWPLAN SCENARIO DOMAIN
set -euo pipefail
viewplan=$1 scenario=$2 domain=$3
work=$(mktemp -d)
pids=()
trap 'kill "${pids[@]}" 2>/dev/null || true; rm -rf "$work"' EXIT
common=(--scenario "$scenario" --strategy S3 --seed 5 --domain "$domain")

"$viewplan" run --scenario "$scenario" --strategy S3 --seed 5 --transport inproc \
  --out "$work/inproc" --no-figures --quiet >/dev/null
start() {  # start NAME EXECUTABLE ARGS...
  local name=$1
  shift
  "$@" "${common[@]}" >"$work/$name.log" 2>&1 &
  pids+=($!)
}
# shellcheck source=../support/run_services.sh
. "$(dirname "$0")/../support/run_services.sh"
run_services "$viewplan" "$scenario" S3 "$work/external" start
[ "${#pids[@]}" -eq 7 ] || { echo "FAIL: viewplan services listed ${#pids[@]}"; exit 1; }
"$viewplan" run --external-services "${common[@]}" --out "$work/external" --no-figures --quiet \
  >/dev/null
for pid in "${pids[@]}"; do
  wait "$pid" || { echo "FAIL: a service exited non-zero"; tail -n 3 "$work"/*.log; exit 1; }
done
pids=()
cmp "$work/inproc/runs/S3-seed5.csv" "$work/external/runs/S3-seed5.csv"
[ -s "$work/external/summary.json" ] || { echo "FAIL: no summary.json"; exit 1; }
echo "7 services started from \`viewplan services\`, supervised from outside: the same bytes as in process"

if "$viewplan" run --external-services "${common[@]}" --start-timeout 2 --out "$work/missing" \
  --no-figures --quiet 2>"$work/missing.err" >/dev/null; then
  echo "FAIL: a run without its services succeeded"
  exit 1
fi
grep -q "no READY within 2 s from world, camera/wide" "$work/missing.err" ||
  { cat "$work/missing.err"; echo "FAIL: the missing services are not named"; exit 1; }
echo "a run without its services fails naming them: $(cat "$work/missing.err")"
