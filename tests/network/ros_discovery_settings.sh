#!/usr/bin/env bash
# ROS 2's discovery settings honoured (docs/ros2.md "Discovery settings"), for each
# viewplan given (this build's and the other vendor's), in a network namespace where only
# loopback is up (made here, removed at exit; needs root):
#  1. ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST and ROS_DOMAIN_ID=DOMAIN, no --domain: an S3
#     run in real time goes on domain DOMAIN, its services finding each other (instants
#     recorded), and the held-out graph checker, told that domain and configured for
#     localhost as rmw_cyclonedds configures Cyclone, finds all of its nodes there;
#  2. ROS_AUTOMATIC_DISCOVERY_RANGE=OFF: the services find nobody, so the same checker
#     (which found them in 1) sees none of the run's nodes, and the run never starts.
# Once the checker has its answer, the run is ended as Ctrl-C would (SIGTERM) and says how
# far it had got: the rest of it would prove nothing here (issue 37).
#   ros_discovery_settings.sh CHECKER SCENARIO DOMAIN TAG VIEWPLAN [VIEWPLAN ...]
set -uo pipefail
checker=$1 scenario=$2 domain=$3 tag=$4  # tag: keeps parallel tests' namespaces apart
shift 4
ns="vp$tag-loopback"
work=$(mktemp -d)
pids=()
cleanup() {
  kill "${pids[@]}" 2>/dev/null
  ip netns del "$ns" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
[ "$(id -u)" -eq 0 ] || { echo "ros_discovery_settings: needs root for ip netns"; exit 1; }
ip netns add "$ns" || exit 1
ip -n "$ns" link set lo up
# A command, not a function, so that a program started with it in the background has its
# pid in $! (ip netns exec and env exec it) and a signal to $! reaches it.
in_ns=(ip netns exec "$ns" env -u ROS_DOMAIN_ID -u ROS_STATIC_PEERS -u ROS_LOCALHOST_ONLY
  -u ROS_AUTOMATIC_DISCOVERY_RANGE -u VIEWPLAN_DOMAIN)
nodes=world,camera_wide,camera_tele,estimator,planner_sl,planner_ot,recorder,supervisor
# The checker is plain Cyclone, configured as rmw_cyclonedds configures LOCALHOST.
checker_config="<CycloneDDS><Domain><General><AllowMulticast>false</AllowMulticast></General>"
checker_config+="<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>"
checker_config+="32</MaxAutoParticipantIndex><Peers><Peer address=\"localhost\"/></Peers>"
checker_config+="</Discovery></Domain></CycloneDDS>"
start_checker() {  # start_checker TIMEOUT: in the background, ready when it returns
  "${in_ns[@]}" CYCLONEDDS_URI="$checker_config" "$checker" --domain "$domain" --nodes "$nodes" \
    --timeout "$1" >"$work/checker.out" 2>&1 &
  checker_pid=$!
  pids+=("$checker_pid")
  for _ in $(seq 100); do grep -q ready "$work/checker.out" && break; sleep 0.1; done
}
status=0
for viewplan in "$@"; do
  echo "== $viewplan: LOCALHOST, ROS_DOMAIN_ID=$domain, no --domain"
  start_checker 60
  checker_start=$SECONDS
  "${in_ns[@]}" ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST ROS_DOMAIN_ID="$domain" "$viewplan" run \
    --scenario "$scenario" --strategy S3 --mode realtime --rate 5 --out "$work/run" \
    --no-figures >"$work/run.out" 2>&1 &
  run_pid=$!
  pids+=("$run_pid")
  wait "$checker_pid" || { echo "FAIL: the checker did not find the run's nodes"; status=1; }
  echo "the checker had its answer in $((SECONDS - checker_start)) s"
  kill -TERM "$run_pid" 2>/dev/null
  wait "$run_pid"
  grep -qE "complete$|FAILED: interrupted with [1-9][0-9]* of" "$work/run.out" ||
    { echo "FAIL: the run failed or recorded nothing"; status=1; }
  grep -q "DDS domain $domain" "$work/run.out" ||
    { echo "FAIL: the run did not say it used domain $domain"; status=1; }
  grep "^node" "$work/checker.out"
  grep "^viewplan run:" "$work/run.out" | tail -2

  echo "== $viewplan: OFF"
  # How long nobody must be seen: in 1 the checker has its answer in 2-3 s, 2 of them its
  # own wait for nothing new (ros2_graph_check.cpp); 8 s is more than twice that.
  start_checker 8
  "${in_ns[@]}" ROS_AUTOMATIC_DISCOVERY_RANGE=OFF "$viewplan" run --domain "$domain" \
    --scenario "$scenario" --strategy S3 --mode realtime --rate 5 --out "$work/off" \
    --no-figures >"$work/off.out" 2>&1 &
  run_pid=$!
  pids+=("$run_pid")
  wait "$checker_pid" && { echo "FAIL: with OFF, the checker found every node"; status=1; }
  found=$(grep -c "^node .*: ok" "$work/checker.out")
  echo "with OFF the checker found $found of 8 nodes (expected 0)"
  [ "$found" -eq 0 ] || status=1
  kill -TERM "$run_pid" 2>/dev/null
  wait "$run_pid"
  grep -qE "FAILED: (interrupted while starting|no READY within)" "$work/off.out" ||
    { echo "FAIL: with OFF, the run did not stay unstarted"; status=1; }
  grep "^viewplan run:" "$work/off.out" | tail -1
done
exit "$status"
