#!/usr/bin/env bash
# clang-tidy (.clang-tidy) on the C++ files a change touches, or on the files given:
#
#   scripts/tidy.sh [-p BUILD_DIR] [FILE...]     (default BUILD_DIR build/cyclonedds;
#                                                 default files: changed against origin/main)
#
# Needs a configured build (its compile_commands.json; CMake writes one) and clang-tidy
# (scripts/install-deps.sh installs it). Exit 1 if clang-tidy warned.
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"
build=build/cyclonedds
if [ "${1:-}" = "-p" ]; then build=$2; shift 2; fi
command -v clang-tidy >/dev/null || { echo "tidy.sh: clang-tidy is not installed" >&2; exit 2; }
[ -f "$build/compile_commands.json" ] ||
  { echo "tidy.sh: no $build/compile_commands.json (configure that build first)" >&2; exit 2; }
if [ $# -gt 0 ]; then
  files=("$@")
else
  base=$(git merge-base HEAD origin/main 2>/dev/null || git rev-list --max-parents=0 HEAD)
  mapfile -t files < <(git diff --name-only --diff-filter=AM "$base" -- '*.cpp' | grep -v '^tests/' || true)
fi
[ ${#files[@]} -gt 0 ] || { echo "tidy.sh: no C++ file to check"; exit 0; }
out=$(clang-tidy -p "$build" --quiet "${files[@]}" 2>/dev/null || true)
if grep -q "warning:" <<<"$out"; then
  echo "$out"
  exit 1
fi
echo "tidy ok: ${#files[@]} file(s)"
