#!/usr/bin/env bash
# Fails if a tracked C or C++ file differs from what clang-format (.clang-format) makes of it.
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"
command -v clang-format >/dev/null || { echo "clang-format is not installed"; exit 1; }
mapfile -t files < <(git ls-files '*.c' '*.cc' '*.cpp' '*.h' '*.hpp')
[ "${#files[@]}" -gt 0 ] || { echo "no C/C++ files tracked"; exit 0; }
if ! clang-format --dry-run -Werror "${files[@]}"; then
  echo "run: clang-format -i \$(git ls-files '*.cpp' '*.hpp' '*.h' '*.c')"
  exit 1
fi
echo "format ok: ${#files[@]} files"
