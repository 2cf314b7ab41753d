#!/usr/bin/env bash
# The type hashes in a run's endpoints, as ROS 2 Iron and later read them: the held-out
# checker (endpoint_type_hashes, Cyclone's C API, its table from the upstream .msg files)
# watches the DDS built-in topics while a real-time run goes at 10 instants a second (long
# enough for any vendor's discovery: a lockstep run can end first), once for each viewplan
# given (this build's and the other vendor's).
#   endpoint_type_hashes_test.sh CHECKER SCENARIO DOMAIN VIEWPLAN [VIEWPLAN ...]
set -euo pipefail
checker=$1 scenario=$2 domain=$3
shift 3
work=$(mktemp -d)
checker_pid=
trap '[ -n "$checker_pid" ] && kill "$checker_pid" 2>/dev/null; rm -rf "$work"' EXIT
status=0
for viewplan in "$@"; do
  echo "== $viewplan"
  "$checker" --domain "$domain" --timeout 60 >"$work/checker.out" 2>&1 &
  checker_pid=$!
  for _ in $(seq 100); do grep -q ready "$work/checker.out" && break; sleep 0.1; done
  "$viewplan" run --scenario "$scenario" --strategy S3 --mode realtime --rate 10 \
    --domain "$domain" --out "$work/run" --no-figures --quiet >/dev/null &
  run_pid=$!
  wait "$checker_pid" || status=1
  checker_pid=
  wait "$run_pid" || { echo "the run failed"; status=1; }
  cat "$work/checker.out"
done
exit "$status"
