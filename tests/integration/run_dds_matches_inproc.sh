#!/usr/bin/env bash
# A lockstep run over DDS, every service its own process, gives the same bytes as the
# in-process run of the same seed.
#   run_dds_matches_inproc.sh VIEWPLAN SCENARIO STRATEGY SEED DOMAIN [--bin-dir-for S=DIR ...]
# Extra arguments go to the DDS run only (a mixed-vendor run takes some services from the
# other vendor's tree).
set -euo pipefail
viewplan=$1 scenario=$2 strategy=$3 seed=$4 domain=$5
shift 5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run="$strategy-seed$seed"

"$viewplan" run --scenario "$scenario" --strategy "$strategy" --seed "$seed" --transport inproc \
  --out "$work/inproc" --no-figures --quiet >/dev/null
if ! "$viewplan" run --scenario "$scenario" --strategy "$strategy" --seed "$seed" --transport dds \
  --domain "$domain" --out "$work/dds" --no-figures --quiet "$@" >/dev/null; then
  echo "the DDS run failed; its services' logs:"
  tail -n 5 "$work"/dds/logs/*/*.log
  exit 1
fi
processes=$(ls "$work/dds/logs/$run" | wc -l)
[ "$processes" -ge 6 ] || { echo "only $processes service processes"; exit 1; }
cmp "$work/inproc/runs/$run.csv" "$work/dds/runs/$run.csv"
cmp "$work/inproc/runs/$run-features.csv" "$work/dds/runs/$run-features.csv"
echo "$run: the DDS run ($processes processes $*) and the in-process run agree byte for byte"
