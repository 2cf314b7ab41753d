#!/usr/bin/env bash
# viewplan_calibration_check as a user runs it: on a scenario whose wide lens distorts, the
# lens it estimates from rendered checkerboards agrees with the scenario's (exit 0); checked
# against the paper's ideal lens it does not (exit 1); a bad scenario key, an unknown camera
# or a missing file exit 2 naming what is wrong.
#   calibration_check_test.sh TOOL SCENARIO PAPER_SCENARIO
set -uo pipefail
tool=$1 scenario=$2 paper=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
expect() {  # expect CODE PATTERN WHAT -- ARGS...
  local code=$1 pattern=$2 what=$3; shift 4
  "$tool" "$@" >"$work/out" 2>&1
  local got=$?
  if [ "$got" -eq "$code" ] && grep -q -- "$pattern" "$work/out"; then
    echo "ok   $what"
  else
    echo "FAIL $what: exit $got (want $code), output:"; cat "$work/out"; failures=$((failures + 1))
  fi
}
expect 0 "within 3.0 sigma of the scenario's lens's: yes" "the scenario's distorted lens is recovered" \
  -- --scenario "$scenario"
expect 1 "NO" "the paper's ideal lens is not the one that rendered the views" \
  -- --scenario "$scenario" --against "$paper"
printf 'cameras:\n  wide: {distortion: [1, 2]}\n' >"$work/bad.yaml"
expect 2 "cameras.wide.distortion" "a bad calibration key exits 2 naming it" -- --scenario "$work/bad.yaml"
expect 2 "fish" "an unknown camera exits 2 naming it" -- --scenario "$scenario" --camera fish
expect 2 "cannot read scenario" "a missing file exits 2" -- --scenario "$work/none.yaml"
echo "imaging_calibration_check: $failures failed"
[ "$failures" -eq 0 ]
