#!/usr/bin/env bash
# The ThreadSanitizer job (STYLE.md: DDS delivers on its own threads): a Cyclone DDS tree
# built with -fsanitize=thread, then its unit, DDS and robustness tests.
#
#   scripts/tsan.sh [BUILD_DIR]        (default build/tsan)
#
# Not part of .ci/run: building this tree takes about 20 minutes on the project's 2-core
# machines, which would take CI from under 60 minutes to about 80. Run it before a change
# to threads, callbacks or shared state lands, and say in the change that it passed.
# The DDS libraries are not instrumented; tests/tsan.supp suppresses what happens inside
# them (docs/reliability.md). Exit 0 if every test passed.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$top/build/tsan}
bash "$top/scripts/build.sh" cyclonedds "$build" -DVIEWPLAN_SANITIZE=thread \
  -DVIEWPLAN_TEST_DOMAIN_BASE=10
cd "$build"
TSAN_OPTIONS="suppressions=$top/tests/tsan.supp second_deadlock_stack=1" \
  ctest -L "unit|dds|robustness" -LE known_failure -E "cross_vendor|mixed" -j2 --output-on-failure
