#!/usr/bin/env bash
# A run as ROS 2's tools see it (docs/ros2.md): for each viewplan given (this build's and
# the other vendor's) and each ROS 2 layout of ros_discovery_info, the held-out checker
# (ros2_graph_check_<distro>: Cyclone's C API, its types and hash table from upstream
# definitions) watches DDS discovery while an S3 run with `--ros-distro <distro>` goes in
# real time at 5 instants a second (long enough for discovery on any vendor; a lockstep
# run can end first), and checks the type hashes and the nodes. Once the checker has its
# answer the run is ended as Ctrl-C would (SIGTERM), and must end as interrupted, not
# otherwise: the rest of it would prove nothing here (issue 37).
#   ros2_graph_test.sh SCENARIO DOMAIN DISTRO=CHECKER [...] -- VIEWPLAN [VIEWPLAN ...]
set -euo pipefail
scenario=$1 domain=$2
shift 2
checkers=()
while [ "$1" != "--" ]; do checkers+=("$1"); shift; done
shift
nodes=world,camera_wide,camera_tele,estimator,planner_sl,planner_ot,recorder,supervisor
work=$(mktemp -d)
checker_pid=
trap '[ -n "$checker_pid" ] && kill "$checker_pid" 2>/dev/null; rm -rf "$work"' EXIT
status=0
for viewplan in "$@"; do
  for entry in "${checkers[@]}"; do
    distro=${entry%%=*} checker=${entry#*=}
    echo "== $viewplan, --ros-distro $distro"
    "$checker" --domain "$domain" --nodes "$nodes" --timeout 60 >"$work/checker.out" 2>&1 &
    checker_pid=$!
    for _ in $(seq 100); do grep -q ready "$work/checker.out" && break; sleep 0.1; done
    "$viewplan" run --scenario "$scenario" --strategy S3 --mode realtime --rate 5 \
      --ros-distro "$distro" --domain "$domain" --out "$work/run" --no-figures --quiet \
      >"$work/run.out" 2>&1 &
    run_pid=$!
    wait "$checker_pid" || status=1
    checker_pid=
    kill -TERM "$run_pid" 2>/dev/null
    if ! wait "$run_pid" && ! grep -q "FAILED: interrupted" "$work/run.out"; then
      echo "the run failed:"; cat "$work/run.out"; status=1
    fi
    cat "$work/checker.out"
  done
done
exit "$status"
