#!/usr/bin/env bash
# Two hosts without multicast (docs/deploy.md "Networks without multicast, and two hosts"):
# two network namespaces, each on its own subnet, with a router namespace between them;
# multicast is off on every link and the router forwards none. Host A runs the supervisor,
# the world, the estimator and the recorder; host B the two cameras and the two planners.
# Discovery uses the deploy files the recipe names: Cyclone DDS with unicast peers
# (deploy/dds/cyclonedds-two-hosts.xml), Fast DDS with a discovery server on host A
# (`fastdds discovery`, deploy/dds/fastdds.xml and ROS_DISCOVERY_SERVER). A lockstep S3
# run gives the same bytes as the in-process run. Needs root (ip netns).
#   two_hosts.sh VIEWPLAN SCENARIO DOMAIN TAG cyclonedds|fastdds
set -uo pipefail
viewplan=$1 scenario=$2 domain=$3 tag=$4 vendor=$5  # tag: keeps parallel runs' names apart
dds=$(cd "$(dirname "$0")/../../deploy/dds" && pwd)
work=$(mktemp -d)
a="vp$tag-host-a" b="vp$tag-host-b" router="vp$tag-router"
address_a="10.$tag.1.10" address_b="10.$tag.2.10"
pids=()
# shellcheck source=stop_processes.sh
. "$(dirname "$0")/stop_processes.sh"
cleanup() {
  stop_processes "${pids[@]}"  # before their namespaces go (stop_processes.sh)
  for ns in "$a" "$b" "$router"; do ip netns del "$ns" 2>/dev/null; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }
[ "$(id -u)" -eq 0 ] || fail "needs root for ip netns"

# host A --- router --- host B, multicast off on every interface.
for ns in "$a" "$b" "$router"; do ip netns add "$ns" && ip -n "$ns" link set lo up || fail "ip netns"; done
link() {  # HOST SUBNET ADDRESS
  local host=$1 subnet=$2 address=$3 here="h$tag$2" there="r$tag$2"
  ip link add "$here" type veth peer name "$there"
  ip link set "$here" netns "$host"
  ip link set "$there" netns "$router"
  ip -n "$host" addr add "$address/24" dev "$here"
  ip -n "$router" addr add "10.$tag.$subnet.1/24" dev "$there"
  ip -n "$host" link set "$here" multicast off up
  ip -n "$router" link set "$there" multicast off up
  ip -n "$host" route add default via "10.$tag.$subnet.1"
}
link "$a" 1 "$address_a"
link "$b" 2 "$address_b"
ip netns exec "$router" sysctl -qw net.ipv4.ip_forward=1
# A datagram from host A reaches host B through the router (no ping on this machine).
ip netns exec "$b" python3 -c "
import socket, sys
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind((sys.argv[1], 9999)); s.settimeout(5)
s.recv(16)" "$address_b" &
listener=$!
sleep 0.3
ip netns exec "$a" python3 -c "
import socket, sys
socket.socket(socket.AF_INET, socket.SOCK_DGRAM).sendto(b'hello', (sys.argv[1], 9999))" "$address_b"
wait "$listener" || fail "a datagram from host A did not reach host B"
if ip -n "$a" link show | grep -q "h$tag.*MULTICAST"; then fail "multicast still on"; fi

unset CYCLONEDDS_URI FASTRTPS_DEFAULT_PROFILES_FILE ROS_DISCOVERY_SERVER
if [ "$vendor" = cyclonedds ]; then
  export CYCLONEDDS_URI="file://$dds/cyclonedds-two-hosts.xml"
  export VIEWPLAN_HOST_A="$address_a" VIEWPLAN_HOST_B="$address_b"
elif [ "$vendor" = fastdds ]; then
  # UDP only: shared memory would join the two "hosts", which share this machine's /dev/shm.
  export FASTRTPS_DEFAULT_PROFILES_FILE="$dds/fastdds.xml"
  export ROS_DISCOVERY_SERVER="$address_a:11811"
  ip netns exec "$a" fastdds discovery -i 0 -l "$address_a" -p 11811 >"$work/discovery.log" 2>&1 &
  pids+=($!)
else
  fail "vendor $vendor: want cyclonedds or fastdds"
fi

"$viewplan" run --scenario "$scenario" --strategy S3 --transport inproc --out "$work/inproc" \
  --no-figures --quiet >/dev/null || fail "the in-process run failed"
common=(--scenario "$scenario" --strategy S3 --domain "$domain" --timeout 60)
start() {  # HOST NAME EXECUTABLE ARGS...
  local host=$1 name=$2; shift 2
  ip netns exec "$host" "$@" "${common[@]}" >"$work/$name.log" 2>&1 &
  pids+=($!)
}
# The run's services: the world, estimator and recorder on host A, the cameras and
# planners on host B.
start_on_its_host() {  # NAME EXECUTABLE ARGS...
  case $1 in world | estimator | recorder) start "$a" "$@" ;; *) start "$b" "$@" ;; esac
}
# shellcheck source=../support/run_services.sh
. "$(dirname "$0")/../support/run_services.sh"
run_services "$viewplan" "$scenario" S3 "$work/out" start_on_its_host ||
  fail "viewplan services listed none"
ip netns exec "$a" "$viewplan" run --external-services "${common[@]}" --out "$work/out" \
  --no-figures >"$work/supervisor.out" 2>&1
code=$?
grep -v "^|" "$work/supervisor.out"
[ "$code" -eq 0 ] || { tail -n 3 "$work"/*.log; fail "the two-host run exited $code"; }
cmp "$work/inproc/runs/S3-seed1.csv" "$work/out/runs/S3-seed1.csv" || fail "the CSV differs"
cmp "$work/inproc/runs/S3-seed1-features.csv" "$work/out/runs/S3-seed1-features.csv" ||
  fail "the features CSV differs"
echo "$vendor across two hosts without multicast: the same bytes as in process"
