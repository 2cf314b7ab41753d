#!/usr/bin/env bash
# Configuring with an unknown VIEWPLAN_DDS must fail at configure time and name the valid values.
set -uo pipefail
cmake_command=${1:-cmake}
cd "$(git rev-parse --show-toplevel)"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
output=$("$cmake_command" -S . -B "$scratch" -DVIEWPLAN_DDS=opendds 2>&1)
code=$?
if [ "$code" -eq 0 ]; then
  echo "configure with VIEWPLAN_DDS=opendds succeeded; it must fail"
  exit 1
fi
for expected in "VIEWPLAN_DDS='opendds'" "cyclonedds" "fastdds"; do
  if ! grep -qF "$expected" <<<"$output"; then
    echo "configure failed, but its message does not mention $expected:"
    echo "$output"
    exit 1
  fi
done
echo "unknown vendor rejected at configure time:"
grep -A2 "CMake Error" <<<"$output" | head -4
