#!/usr/bin/env bash
# README command 1: installs what is missing, builds with Cyclone DDS, runs the main job.
# Until the services exist (issue 4) the main job is the transport demo: two processes
# exchange ticks over DDS and the listener reports what arrived and how fast.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
bash scripts/install-deps.sh
bash scripts/build.sh cyclonedds build/cyclonedds
./build/cyclonedds/services/transport_demo/viewplan_transport_demo "$@"
