#!/usr/bin/env bash
# Coverage-guided fuzzing of the parsers that take outside input (issue 41): builds
# tests/fuzz with clang and libFuzzer (ASan and UBSan on) in build/fuzz, replays every
# regression input, then fuzzes each target for SECONDS (default 20), two at a time, from
# its corpus (build/fuzz/corpus/<target>: the seeds in tests/fuzz/seeds, the repository's
# own files of that kind, and whatever earlier runs added). Prints a line per target:
# executions, coverage (edges), corpus size; a crash's input is written to
# build/fuzz/crashes/ and the script exits 1. docs/reliability.md, "Fuzzing".
#   scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-20}
shift || true
[[ "$seconds" =~ ^[0-9]+$ ]] || { echo "usage: scripts/fuzz.sh [SECONDS] [TARGET...]" >&2; exit 2; }
targets=("$@")
[ "${#targets[@]}" -gt 0 ] || targets=(scenario_yaml calibration_yaml mcap_reader png_reader wire_samples run_settings)
build="$top/build/fuzz"
cmake -S "$top/tests/fuzz" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++-14 >/dev/null
cmake --build "$build" -j "${VIEWPLAN_JOBS:-2}" >/dev/null
mkdir -p "$build/crashes"

seed_corpus() {  # seed_corpus TARGET DIR: the seeds and the repository's files of its kind
  local target=$1 dir=$2
  mkdir -p "$dir"
  cp "$top/tests/fuzz/seeds/$target/"* "$dir/" 2>/dev/null || true
  if [ "$target" = scenario_yaml ]; then
    # The small scenarios (the floors' thousands of lines would only slow every execution).
    for file in "$top"/scenarios/*.yaml "$top"/tests/integration/*.yaml; do
      [ "$(wc -c <"$file")" -lt 8192 ] && cp "$file" "$dir/"
    done
  fi
  return 0
}

# Every input that once crashed a target (tests/fuzz/regressions/<target>/) runs first.
for target in "${targets[@]}"; do
  regressions="$top/tests/fuzz/regressions/$target"
  if compgen -G "$regressions/*" >/dev/null; then
    "$build/fuzz_$target" "$regressions"/* >"$build/$target.regressions.log" 2>&1 ||
      { tail -n 30 "$build/$target.regressions.log"; echo "fuzz.sh: $target: a regression input fails"; exit 1; }
  fi
done

fuzz() {  # fuzz TARGET: SECONDS of fuzzing; its summary line on stdout
  local target=$1 corpus="$build/corpus/$1" log="$build/$1.log"
  seed_corpus "$target" "$corpus"
  if ! "$build/fuzz_$target" "$corpus" -max_total_time="$seconds" -max_len=8192 -timeout=10 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$build/crashes/$target-" \
      >"$log" 2>&1; then
    tail -n 40 "$log"
    echo "fuzz.sh: $target CRASHED (input in $build/crashes/)"
    return 1
  fi
  local execs cov corpus_size
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -1 | grep -oE '[0-9]+')
  corpus_size=$(ls "$corpus" | wc -l)
  printf '| %s | %s | %s | %s | %s | 0 |\n' "$target" "$seconds" "$execs" "$cov" "$corpus_size"
}

echo "| target | seconds | executions | coverage (edges) | corpus | crashes |"
echo "|---|---|---|---|---|---|"
status=0
pids=()
for target in "${targets[@]}"; do
  fuzz "$target" &
  pids+=($!)
  if [ "${#pids[@]}" -eq 2 ]; then
    for pid in "${pids[@]}"; do wait "$pid" || status=1; done
    pids=()
  fi
done
for pid in "${pids[@]}"; do wait "$pid" || status=1; done
exit "$status"
