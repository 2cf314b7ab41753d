#!/usr/bin/env bash
# Runs one test command N times in a row and counts how often it fails, for the failure
# counts of docs/reliability.md (a flaky case is judged over many runs, never one).
#
#   tools/reliability/repeat.sh [--env NAME=VALUE]... N OUTDIR -- COMMAND [ARG...]
#
# Each --env is exported for every run (a Fast DDS profile, say). Runs are added to those
# already in OUTDIR, so that variants can be interleaved run by run (the machine's load
# then falls on all of them alike): OUTDIR/summary.txt gets a line per run ("run 7: exit 1
# after 23 s"), the output of a failed run is kept as OUTDIR/fail-<k>.log, and the count
# over all of OUTDIR's runs, "FAILED f OF n", is printed.
set -uo pipefail

usage() { sed -n '5p' "$0" | sed 's/^# *//' >&2; exit 2; }
envs=()
while [ "${1:-}" = "--env" ]; do
  [ $# -ge 2 ] && [[ $2 == *=* ]] || usage
  envs+=("$2"); shift 2
done
[ $# -ge 4 ] && [ "$3" = "--" ] && [[ $1 =~ ^[1-9][0-9]*$ ]] || usage
runs=$1 out=$2; shift 3
mkdir -p "$out" || exit 2
touch "$out/summary.txt"
for _ in $(seq "$runs"); do
  k=$(($(grep -c '^run ' "$out/summary.txt") + 1))
  start=$(date +%s)
  env "${envs[@]+"${envs[@]}"}" "$@" >"$out/run.log" 2>&1; code=$?
  line="run $k: exit $code after $(( $(date +%s) - start )) s"
  echo "$line" >>"$out/summary.txt"
  if [ "$code" -ne 0 ]; then
    mv "$out/run.log" "$out/fail-$k.log"
    echo "$out $line: $(grep -m1 -h 'FAIL\|failed\|error' "$out/fail-$k.log" | cut -c1-160)"
  fi
done
rm -f "$out/run.log"
echo "$out: FAILED $(grep -c '^run .*: exit [1-9]' "$out/summary.txt") OF $(grep -c '^run ' "$out/summary.txt")"
