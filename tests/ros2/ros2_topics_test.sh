#!/usr/bin/env bash
# A run's ROS 2 topics, as a ROS 2 user receives them: ros2_listener (types from the
# upstream .msg files) listens while `viewplan run --ros-subscribers 1` runs (every
# service waits until the listener has matched its ROS 2 topics), then checks what it got.
# With "images", the run also publishes its cameras' PNG images and dumps them, and the
# listener checks one against the other (DISTORTION: the scenario's, CAM=k1,k2,p1,p2,k3).
#   ros2_topics_test.sh LISTENER VIEWPLAN SCENARIO STRATEGY DOMAIN [images [DISTORTION]]
set -euo pipefail
listener=$1 viewplan=$2 scenario=$3 strategy=$4 domain=$5 images=${6:-} distortion=${7:-}
work=$(mktemp -d)
trap 'kill $listener_pid 2>/dev/null || true; rm -rf "$work"' EXIT
listener_images=() run_images=()
if [ "$images" = images ]; then
  listener_images=(--images "$work/dump")
  [ -n "$distortion" ] && listener_images+=(--distortion "$distortion")
  run_images=(--ros-images compressed --image-dump "$work/dump")
fi
"$listener" --domain "$domain" --csv "$work/runs/$strategy-seed1.csv" --timeout 90 \
  "${listener_images[@]}" >"$work/listener.out" 2>&1 &
listener_pid=$!
for _ in $(seq 100); do grep -q ready "$work/listener.out" && break; sleep 0.1; done
"$viewplan" run --scenario "$scenario" --strategy "$strategy" --domain "$domain" --ros-subscribers 1 \
  "${run_images[@]}" --out "$work" --no-figures --quiet >/dev/null
status=0
wait "$listener_pid" || status=$?
cat "$work/listener.out"
exit "$status"
