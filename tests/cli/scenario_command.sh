#!/usr/bin/env bash
# `viewplan scenario` (cli/scenario_command.hpp): `keys` prints scenarios/README.md's table;
# `write` sets fields and writes every key, and what it writes, written again, is the same
# text; a key the format lacks or a value that does not fit exits 2 naming it.
#   scenario_command.sh VIEWPLAN SOURCE_DIR
set -uo pipefail
viewplan=$1 source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
"$viewplan" scenario keys >"$work/keys.md" || { echo "FAIL: scenario keys exited $?"; exit 1; }
grep -qF '| `walk.steps` | `24` |' "$work/keys.md" || { echo "FAIL: no walk.steps row"; fail=1; }
awk '/<!-- scenario-keys -->/ {on = !on; next} on' "$source/scenarios/README.md" >"$work/readme.md"
cmp -s "$work/keys.md" "$work/readme.md" || { echo "FAIL: keys is not README's table"; fail=1; }

"$viewplan" scenario write --scenario "$source/scenarios/plaza_3_cameras.yaml" \
  --set walk.steps=7 --set cameras.shoulder.baseline=0.25 >"$work/once.yaml" ||
  { echo "FAIL: scenario write exited $?"; exit 1; }
grep -q "^  steps: 7$" "$work/once.yaml" || { echo "FAIL: walk.steps is not 7"; fail=1; }
"$viewplan" scenario write --scenario "$work/once.yaml" >"$work/twice.yaml"
cmp -s "$work/once.yaml" "$work/twice.yaml" || { echo "FAIL: written twice, not the same"; fail=1; }

for bad in walk.stepz=7 walk.steps=-1 walk.steps.count=1 filter.landmark_sigma=much; do
  "$viewplan" scenario write --set "$bad" >/dev/null 2>"$work/err"
  code=$?
  [ "$code" -eq 2 ] || { echo "FAIL: --set $bad exited $code, not 2"; fail=1; }
  grep -qF "${bad%%=*}" "$work/err" || grep -qF "walk.steps is not a mapping" "$work/err" ||
    { echo "FAIL: --set $bad: the error names no key: $(cat "$work/err")"; fail=1; }
done
[ "$fail" -eq 0 ] && echo "scenario keys is README's table; write sets, writes stably, refuses bad keys"
exit "$fail"
