#!/usr/bin/env bash
# README command 2 (and .ci/run): installs what is missing, builds both DDS vendors with
# warnings as errors and an ASan+UBSan tree, and runs every test:
#   build/ci-fastdds    Fast DDS: every label but lint, statistical and known_failure
#   build/ci-cyclonedds Cyclone DDS: every test but known_failure, with the cross-vendor
#                       tests against the Fast DDS tree
#   build/ci-asan       Cyclone DDS under AddressSanitizer + UndefinedBehaviorSanitizer:
#                       unit, dds and robustness tests
# and then the compose smoke test with Podman for both vendors (tests/compose/).
# Each tree's tests use their own DDS domain ids. Exits non-zero if anything fails.
set -uo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
start=$(date +%s)

bash scripts/install-deps.sh || exit 1

step() { echo; echo "=== $* ($(( $(date +%s) - start )) s)"; }

step "build: Fast DDS"
bash scripts/build.sh fastdds build/ci-fastdds -DVIEWPLAN_WERROR=ON \
  -DVIEWPLAN_TEST_DOMAIN_BASE=10 || exit 1
step "build: Cyclone DDS (cross-vendor peer: build/ci-fastdds)"
bash scripts/build.sh cyclonedds build/ci-cyclonedds -DVIEWPLAN_WERROR=ON \
  -DVIEWPLAN_TEST_DOMAIN_BASE=30 -DVIEWPLAN_PEER_BUILD="$top/build/ci-fastdds" || exit 1
step "build: Cyclone DDS with ASan+UBSan"
bash scripts/build.sh cyclonedds build/ci-asan -DVIEWPLAN_WERROR=ON \
  -DVIEWPLAN_TEST_DOMAIN_BASE=50 -DVIEWPLAN_SANITIZE=address,undefined || exit 1

passed=0
failed=0
run_ctest() {  # run_ctest DIR CTEST_ARGS...
  local dir=$1
  shift
  step "tests: $dir $*"
  local log smoke="$dir/bench_latency_smoke/report.md"
  rm -f "$smoke"  # a report of an earlier run is not shown as this one's
  log=$(mktemp)
  (cd "$dir" && ctest -j2 --output-on-failure "$@") 2>&1 | tee "$log"
  local summary
  summary=$(grep -E '[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" | tail -1)
  if [ -z "$summary" ]; then
    echo "test-all: no ctest summary from $dir"
    failed=$((failed + 1))
  else
    local bad total
    bad=$(sed -E 's/.* ([0-9]+) tests? failed out of ([0-9]+).*/\1/' <<<"$summary")
    total=$(sed -E 's/.* failed out of ([0-9]+).*/\1/' <<<"$summary")
    passed=$((passed + total - bad))
    failed=$((failed + bad))
  fi
  rm -f "$log"
  # The latency smoke asserts no speed; its deadline-miss line is shown so that a real-time
  # regression is visible in the log (measured while other tests run: docs/benchmarks.md).
  if [ -f "$smoke" ]; then
    echo "test-all: $dir bench_latency_smoke (10 s at 100 Hz, other tests running):"
    grep -E '^Deadline misses:|^\| \*\*end to end' "$smoke" | sed 's/^/  /'
  fi
}

say_known() {  # the tests of DIR labelled known_failure, which are not run
  local known
  known=$(cd "$1" && ctest -N -L known_failure | grep -E "^ +Test +#" | sed 's/.*: //' | tr '\n' ' ')
  [ -z "$known" ] || echo "test-all: known failures in $1, not run (docs/reliability.md, docs/results.md): $known"
}
run_ctest build/ci-fastdds -LE "lint|statistical|known_failure"
say_known build/ci-fastdds
run_ctest build/ci-cyclonedds -LE known_failure
say_known build/ci-cyclonedds
# LeakSanitizer is off for the DDS tests: the vendors' libraries are not instrumented and
# keep process-wide state alive until exit. Memory errors in our code still abort. The
# robustness tests feed bad input to every service: under the sanitizers too.
ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 run_ctest build/ci-asan -L "dds|robustness"
UBSAN_OPTIONS=print_stacktrace=1 run_ctest build/ci-asan -L unit

# The compose stack for real, with Podman: each vendor's image built from docker/Dockerfile,
# a whole S3 run in eight containers, its results checked on the host.
step "compose: Podman, both vendors' images (tests/compose/compose_smoke.sh)"
if bash scripts/prepare-podman.sh; then
  for vendor in cyclonedds fastdds; do
    if bash tests/compose/compose_smoke.sh "$vendor" "$top/build/ci-cyclonedds/bin/viewplan"; then
      passed=$((passed + 1))
    else
      echo "test-all: compose smoke test FAILED for $vendor"
      failed=$((failed + 1))
    fi
  done
else
  echo "test-all: could not prepare Podman"
  failed=$((failed + 2))
fi

echo
echo "test-all: $(( $(date +%s) - start )) s"
echo "all trees: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
