#!/usr/bin/env bash
# A lost link (docs/reliability.md): every service in its own network namespace, joined
# by veth pairs to a bridge in a hub namespace (made here, removed at exit). During a
# real-time S3 run the tele camera's link is cut for 2 s and restored: discovery recovers,
# the run goes on and completes, and the outage is counted (instants the estimator and
# the recorder had no tele measurement for). Needs root (ip netns).
#
# With MODE loss instead, a lockstep run whose estimator loses 5 % of its packets both
# ways (iptables statistic; this kernel has no tc netem for delay and reordering): the
# reliable topics resend them, later ones overtake the resent ones, and no sample is
# applied twice or out of its instant's turn, so the run gives the same bytes as the
# in-process run.
#   lost_link.sh VIEWPLAN SCENARIO DOMAIN TAG [cut|loss]
set -uo pipefail
viewplan=$1 scenario=$2 domain=$3 tag=$4  # tag: keeps the namespaces of parallel runs apart
mode=${5:-cut}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
# shellcheck source=../support/run_services.sh
. "$here/../support/run_services.sh"
# A namespace for the supervisor and each of the run's services.
names=(supervisor)
add_name() { names+=("$1"); }
run_services "$viewplan" "$scenario" S3 "$work/out" add_name ||
  { echo "FAIL: viewplan services listed none"; exit 1; }
hub="vp$tag-hub"
pids=()
# shellcheck source=stop_processes.sh
. "$here/stop_processes.sh"
cleanup() {
  stop_processes "${pids[@]}"  # before their namespaces go (stop_processes.sh)
  for name in "${names[@]}"; do ip netns del "vp$tag-$name" 2>/dev/null; done
  ip netns del "$hub" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
[ "$(id -u)" -eq 0 ] || { echo "lost_link: needs root for ip netns"; exit 1; }

ip netns add "$hub"
ip -n "$hub" link add br0 type bridge
ip -n "$hub" link set br0 up
i=10
for name in "${names[@]}"; do
  ns="vp$tag-$name"
  ip netns add "$ns"
  ip link add "v$tag$i" type veth peer name "h$tag$i"
  ip link set "v$tag$i" netns "$ns"
  ip link set "h$tag$i" netns "$hub"
  ip -n "$hub" link set "h$tag$i" master br0 up
  ip -n "$ns" addr add "10.77.$tag.$i/24" dev "v$tag$i"
  ip -n "$ns" link set "v$tag$i" up
  ip -n "$ns" link set lo up
  ip -n "$ns" route add 224.0.0.0/4 dev "v$tag$i"  # multicast discovery over the bridge
  i=$((i + 1))
done
# Fast DDS would take shared memory between the namespaces (one host): UDP only.
export FASTRTPS_DEFAULT_PROFILES_FILE="$here/../../deploy/dds/fastdds.xml"
unset CYCLONEDDS_URI

if [ "$mode" = loss ]; then
  common=(--scenario "$scenario" --strategy S3 --domain "$domain" --timeout 60)
  "$viewplan" run --scenario "$scenario" --strategy S3 --transport inproc --out "$work/inproc" \
    --no-figures --quiet >/dev/null || { echo "FAIL: the in-process run failed"; exit 1; }
  # 5 % of the packets into and out of the estimator's namespace dropped at random: the
  # resent ones come after later ones, so the estimator gets samples out of order too.
  for chain in INPUT OUTPUT; do
    ip netns exec "vp$tag-estimator" iptables -A "$chain" -m statistic --mode random \
      --probability 0.05 -j DROP || { echo "FAIL: iptables cannot drop packets here"; exit 1; }
  done
else
  common=(--scenario "$scenario" --strategy S3 --mode realtime --rate 10 --domain "$domain")
fi
start() {  # NAME EXECUTABLE ARGS...
  local name=$1; shift
  ip netns exec "vp$tag-$name" "$@" "${common[@]}" >"$work/$name.log" 2>&1 &
  pids+=($!)
}
run_services "$viewplan" "$scenario" S3 "$work/out" start
ip netns exec "vp$tag-supervisor" "$viewplan" run --external-services "${common[@]}" \
  --out "$work/out" --no-figures >"$work/supervisor.out" 2>&1 &
supervisor=$!
# The run starts once every service has reported READY: when the recorder has an instant.
for _ in $(seq 300); do
  grep -q "viewplan run: paper" "$work/supervisor.out" 2>/dev/null && break
  sleep 0.1
done
if [ "$mode" = loss ]; then
  wait "$supervisor"; code=$?
  cat "$work/supervisor.out" | grep -v "^|"
  [ "$code" -eq 0 ] || { echo "FAIL: the lossy run exited $code"; tail -n 3 "$work"/*.log; exit 1; }
  dropped=$(ip netns exec "vp$tag-estimator" iptables -L -v -n -x | awk '/DROP/ {n += $1} END {print n + 0}')
  echo "packets dropped to and from the estimator: $dropped"
  [ "$dropped" -gt 0 ] || { echo "FAIL: no packet was dropped: the test tested nothing"; exit 1; }
  cmp "$work/inproc/runs/S3-seed1.csv" "$work/out/runs/S3-seed1.csv" || exit 1
  cmp "$work/inproc/runs/S3-seed1-features.csv" "$work/out/runs/S3-seed1-features.csv" || exit 1
  echo "5 % loss on the estimator's link: the same bytes as in process"
  exit 0
fi
sleep 3  # into the run
tele_link=$(ip -n "$hub" -o link show master br0 | awk -F': ' '{print $2}' | sed 's/@.*//' | sed -n 4p)
echo "cutting the tele camera's link ($tele_link) for 2 s"
ip -n "$hub" link set "$tele_link" down
sleep 2
ip -n "$hub" link set "$tele_link" up
echo "link restored"
wait "$supervisor"; code=$?
cat "$work/supervisor.out"
fail=0
[ "$code" -eq 0 ] || { echo "FAIL: the run exited $code"; tail -n 3 "$work"/*.log; exit 1; }
python3 - "$work/out/runs/S3-seed1.json" <<'PY' || fail=1
import json, sys
run = json.load(open(sys.argv[1]))
gap = run["instants_without_measurement"]
print(f"{run['instants']} instants; without measurement {gap}; deadline misses {run['deadline_misses']}")
# 2 s at 10 instants per second: most of 20 instants without the tele camera.
if run["instants"] != 71: sys.exit("FAIL: not every instant recorded")
if not 10 <= gap["tele"] <= 40: sys.exit(f"FAIL: {gap['tele']} instants without tele, not ~20")
if gap["wide"] > 5: sys.exit(f"FAIL: the wide camera lost {gap['wide']} instants too")
PY
[ "$fail" -eq 0 ] && echo "the link came back, discovery recovered, the run completed and counted the outage"
exit "$fail"
