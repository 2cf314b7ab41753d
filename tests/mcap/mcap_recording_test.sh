#!/usr/bin/env bash
# run.mcap read by an independent reader (mcap_check.mjs, Node with @mcap/core and
# @foxglove's ROS 2 decoders, installed by scripts/install-deps.sh into tests/mcap):
# for each viewplan given (this build's and the other vendor's), a lockstep S1 and S3
# run, each recording checked against its own CSVs.
#   mcap_recording_test.sh SCENARIO DOMAIN VIEWPLAN [VIEWPLAN ...]
set -euo pipefail
scenario=$1 domain=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
if [ ! -d "$here/node_modules/@mcap/core" ] || ! command -v node >/dev/null; then
  echo "mcap_recording_test: Node.js or tests/mcap/node_modules missing: run scripts/install-deps.sh"
  exit 1
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
runs=0
for viewplan in "$@"; do
  for strategy in S1 S3; do
    runs=$((runs + 1))
    out="$work/run$runs"  # a folder of its own: no other run's recording to find
    echo "== $viewplan, $strategy"
    if ! "$viewplan" run --scenario "$scenario" --strategy "$strategy" --domain "$domain" \
        --out "$out" --no-figures --quiet >"$work/run.log" 2>&1; then
      cat "$work/run.log"
      status=1
      continue
    fi
    node "$here/mcap_check.mjs" "$out/runs/$strategy-seed1" 100 || status=1
  done
done
# --record none writes no recording.
"$1" run --scenario "$scenario" --strategy S3 --domain "$domain" --record none \
  --out "$work/none" --no-figures --quiet >/dev/null 2>&1 || status=1
if ls "$work/none/runs/"*.mcap* >/dev/null 2>&1; then
  echo "--record none left a recording"
  status=1
fi
exit "$status"
