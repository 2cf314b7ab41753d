#!/usr/bin/env bash
# README command 2 (and .ci/run): installs what is missing, builds both DDS vendors with
# warnings as errors and an ASan+UBSan tree, and runs every test:
#   build/ci-fastdds    Fast DDS: every label but lint, statistical and known_failure
#   build/ci-cyclonedds Cyclone DDS: every test but known_failure, with the cross-vendor
#                       tests against the Fast DDS tree
#   build/ci-asan       Cyclone DDS under AddressSanitizer + UndefinedBehaviorSanitizer:
#                       unit, dds and robustness tests but the large maps' (label scale),
#                       only what they need built
# and then the compose smoke test with Podman for both vendors (tests/compose/), on images
# that carry the executables of the first two trees.
# Each tree's tests use their own DDS domain ids. Exits non-zero if anything fails.
#
# For its time (issue 37) the trees share one compiler cache (ccache in build/ccache, empty
# in a fresh clone): the Cyclone tree's vendor-neutral objects (the core, the services, the
# tests: all but the transport and the generated type support) are the Fast DDS tree's,
# compiled once. Debug information is line tables only (-g1), links use mold. Each step's
# time is printed, with a warning where it is over README's recorded time by more than 10 %.
set -uo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
start=$(date +%s)

export CCACHE_DIR="$top/build/ccache" CCACHE_BASEDIR="$top" CCACHE_NOHASHDIR=true \
  CCACHE_MAXSIZE=8G
ci_flags=(-DVIEWPLAN_WERROR=ON
  -DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache
  "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG"
  -DCMAKE_EXE_LINKER_FLAGS=-fuse-ld=mold -DCMAKE_SHARED_LINKER_FLAGS=-fuse-ld=mold
  -DCMAKE_MODULE_LINKER_FLAGS=-fuse-ld=mold)

# ---- steps, timed against README's table "CI time per step" (between its ci-steps marks)
step_name=""
step_start=$start
step_report=()
recorded_seconds() {  # the seconds README records for step $1, or nothing
  awk -F'|' -v step="$1" '/<!-- ci-steps -->/ {on = !on; next}
    on { name = $2; gsub(/^ +| +$/, "", name); if (name == step) { gsub(/[^0-9]/, "", $3); print $3; exit } }' \
    "$top/README.md"
}
end_step() {
  [ -n "$step_name" ] || return 0
  local took=$(( $(date +%s) - step_start )) recorded
  recorded=$(recorded_seconds "$step_name")
  step_report+=("$(printf '| %s | %d | %s |' "$step_name" "$took" "${recorded:-none}")")
  if [ -n "$recorded" ] && [ $((took * 10)) -gt $((recorded * 11)) ]; then
    echo "test-all: WARNING: step '$step_name' took $took s, more than 10 % over README's $recorded s"
  fi
}
step() {  # step NAME: ends the step before it and starts NAME
  end_step
  step_name=$1
  step_start=$(date +%s)
  echo; echo "=== $step_name ($(( step_start - start )) s)"
}

step "install"
bash scripts/install-deps.sh || exit 1
ccache --zero-stats >/dev/null

step "build: Fast DDS"
bash scripts/build.sh fastdds build/ci-fastdds "${ci_flags[@]}" \
  -DVIEWPLAN_TEST_DOMAIN_BASE=10 || exit 1
step "build: Cyclone DDS"
bash scripts/build.sh cyclonedds build/ci-cyclonedds "${ci_flags[@]}" \
  -DVIEWPLAN_TEST_DOMAIN_BASE=20 -DVIEWPLAN_PEER_BUILD="$top/build/ci-fastdds" || exit 1
echo "test-all: compiler cache after the two vendors' trees:"
ccache --show-stats | grep -E "Hits|Misses" | sed 's/^/  /'
step "build: ASan+UBSan"
# -O1, the sanitizers' own advice: it compiles 29 % faster than -O2 under them; the
# programs (services, tools and their tests) at -O0, the science and the transport still
# at -O1: cmake/ViewplanGlueOptimization.cmake (issue 37). The trees' tests run one tree
# after the other, so their domain ids may overlap (Fast DDS and ASan 10-45, Cyclone with
# the cross-vendor tests 20-61); every tree's stay below 70, where the ids that `viewplan
# run` leases begin (tests/CMakeLists.txt fails the configure otherwise).
bash scripts/build.sh cyclonedds build/ci-asan --for-labels "unit|dds|robustness" \
  "${ci_flags[@]}" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DVIEWPLAN_GLUE_O0=ON \
  -DVIEWPLAN_TEST_DOMAIN_BASE=10 -DVIEWPLAN_SANITIZE=address,undefined || exit 1

passed=0
failed=0
run_ctest() {  # run_ctest STEP DIR CTEST_ARGS...
  local dir=$2
  step "$1"
  shift 2
  echo "test-all: ctest in $dir: $*"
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
run_ctest "tests: Fast DDS" build/ci-fastdds -LE "lint|statistical|known_failure"
say_known build/ci-fastdds
run_ctest "tests: Cyclone DDS" build/ci-cyclonedds -LE known_failure
say_known build/ci-cyclonedds
# LeakSanitizer is off for the DDS tests: the vendors' libraries are not instrumented and
# keep process-wide state alive until exit. Memory errors in our code still abort. The
# robustness tests feed bad input to every service: under the sanitizers too.
ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 \
  run_ctest "tests: ASan+UBSan, dds and robustness" build/ci-asan -L "dds|robustness" -LE scale
UBSAN_OPTIONS=print_stacktrace=1 run_ctest "tests: ASan+UBSan, unit" build/ci-asan -L unit

# Coverage-guided fuzzing of the parsers of outside input (issue 41): every input that
# once crashed a target again, then 20 s of fuzzing per target (tests/fuzz; clang's own
# tree, build/fuzz). A crash fails the step; its input is in build/fuzz/crashes/.
step "fuzz: 20 s a target"
if bash scripts/fuzz.sh 20; then
  passed=$((passed + 1))
else
  echo "test-all: fuzzing FAILED (scripts/fuzz.sh)"
  failed=$((failed + 1))
fi

# The compose stack for real, with Podman: each vendor's image made of the executables its
# tree above has built and tested (docker/Dockerfile's "prebuilt" target, checked by
# SHA-256), whole runs in containers, their results checked on the host against the same
# runs as plain processes: the checked-in deploy/docker-compose.yml (S3, eight containers)
# on Cyclone DDS's image, and on both images the file `viewplan compose` writes for S4
# with three cameras (thirteen containers). The self-contained image (the Dockerfile's
# default) is checked by lint_dockerfile (its build stage against install-deps.sh and the
# tree).
step "compose: Podman, both vendors"
compose_runs=("cyclonedds" "cyclonedds --scenario plaza_3_cameras.yaml --strategy S4"
              "fastdds --scenario plaza_3_cameras.yaml --strategy S4")
if bash scripts/prepare-podman.sh; then
  for run in "${compose_runs[@]}"; do
    read -r -a words <<<"$run"
    vendor=${words[0]}
    if bash tests/compose/compose_smoke.sh "$vendor" "$top/build/ci-cyclonedds/bin/viewplan" \
         --prebuilt "$top/build/ci-$vendor/bin" "${words[@]:1}"; then
      passed=$((passed + 1))
    else
      echo "test-all: compose smoke test FAILED: $run"
      failed=$((failed + 1))
    fi
  done
else
  echo "test-all: could not prepare Podman"
  failed=$((failed + ${#compose_runs[@]}))
fi
end_step

echo
echo "test-all: $(( $(date +%s) - start )) s; per step (s; README's recorded time):"
printf '%s\n' "${step_report[@]}"
echo "all trees: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
