#!/usr/bin/env bash
# Configures and builds one build tree.
#   scripts/build.sh VENDOR BUILD_DIR [--for-labels REGEX] [extra cmake arguments...]
# VENDOR is cyclonedds or fastdds. Builds with -j2 (the project's machines have 2 cores).
# With --for-labels, builds only what the tests of those labels need (and bin/):
# scripts/test-targets.py says which targets (the ASan tree of scripts/test-all.sh).
set -euo pipefail
usage="usage: scripts/build.sh cyclonedds|fastdds BUILD_DIR [--for-labels REGEX] [cmake args...]"
[ $# -ge 2 ] || { echo "$usage" >&2; exit 2; }
vendor=$1
build_dir=$2
shift 2
labels=""
if [ "${1:-}" = "--for-labels" ]; then
  [ $# -ge 2 ] || { echo "$usage" >&2; exit 2; }
  labels=$2
  shift 2
fi
top=$(cd "$(dirname "$0")/.." && pwd)
cmake -S "$top" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DVIEWPLAN_DDS="$vendor" "$@"
targets=()
if [ -n "$labels" ]; then
  mapfile -t targets < <(python3 "$top/scripts/test-targets.py" "$build_dir" "$labels")
  [ "${#targets[@]}" -gt 0 ] || exit 1
  echo "build.sh: ${#targets[@]} targets for the tests labelled $labels"
  targets=(--target "${targets[@]}")
fi
cmake --build "$build_dir" -j "${VIEWPLAN_JOBS:-2}" "${targets[@]}"
