#!/usr/bin/env bash
# Configures and builds one build tree.
#   scripts/build.sh VENDOR BUILD_DIR [extra cmake arguments...]
# VENDOR is cyclonedds or fastdds. Builds with -j2 (the project's machines have 2 cores).
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: scripts/build.sh cyclonedds|fastdds BUILD_DIR [cmake args...]" >&2; exit 2; }
vendor=$1
build_dir=$2
shift 2
top=$(cd "$(dirname "$0")/.." && pwd)
cmake -S "$top" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DVIEWPLAN_DDS="$vendor" "$@"
cmake --build "$build_dir" -j "${VIEWPLAN_JOBS:-2}"
