#!/usr/bin/env bash
# Delay, reordering, duplication and loss injected into what every service receives
# (--faults, transport/faults.hpp; docs/reliability.md).
#   lockstep: a run over DDS whose every reader meets delays of 0-15 ms, one sample in five
#             swapped with the next and one in ten delivered twice gives the same bytes as
#             the in-process run without faults; so does the in-process run with them.
#   realtime: a run at 10 instants per second in which a tenth of the measurements are
#             lost (and the rest delayed, reordered, duplicated) completes and counts the
#             instants that went without them.
# Both check, from the services' logs, that the faults were met.
#   injected_faults.sh VIEWPLAN SCENARIO DOMAIN lockstep|realtime
set -uo pipefail
viewplan=$1 scenario=$2 domain=$3 mode=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run=S3-seed2

# "faults met: N samples: D delayed, R reordered, U duplicated, X dropped" of every service
# of a run, summed: "N D R U X".
faults_met() {
  sed -n 's/.*faults met: \([0-9]*\) samples: \([0-9]*\) delayed, \([0-9]*\) reordered, \([0-9]*\) duplicated, \([0-9]*\) dropped.*/\1 \2 \3 \4 \5/p' "$@" |
    awk '{for (i = 1; i <= 5; ++i) s[i] += $i} END {printf "%d %d %d %d %d\n", s[1], s[2], s[3], s[4], s[5]}'
}
fail() { echo "FAIL: $*"; exit 1; }
viewplan_run() {  # OUT [ARG...]
  local out=$1; shift
  "$viewplan" run --scenario "$scenario" --strategy S3 --seed 2 --out "$work/$out" --no-figures \
    --quiet "$@" >"$work/$out.stdout" 2>"$work/$out.stderr" ||
    { cat "$work/$out.stderr"; tail -n 5 "$work/$out"/logs/*/*.log 2>/dev/null; fail "the $out run failed"; }
}

if [ "$mode" = lockstep ]; then
  spec="delay=0..15,reorder=0.2,duplicate=0.1,seed=4"
  viewplan_run inproc --transport inproc
  viewplan_run inproc-faults --transport inproc --faults "$spec"
  viewplan_run dds-faults --transport dds --domain "$domain" --faults "$spec"
  for out in inproc-faults dds-faults; do
    cmp "$work/inproc/runs/$run.csv" "$work/$out/runs/$run.csv" || fail "$out: the CSV differs"
    cmp "$work/inproc/runs/$run-features.csv" "$work/$out/runs/$run-features.csv" ||
      fail "$out: the features CSV differs"
  done
  read -r samples delayed reordered duplicated dropped < <(faults_met "$work"/dds-faults/logs/*/*.log)
  read -r _ _ inproc_reordered inproc_duplicated _ < <(faults_met "$work/inproc-faults.stderr")
  echo "over DDS, the services received $samples samples: $delayed delayed, $reordered reordered," \
    "$duplicated duplicated, $dropped dropped; in process $inproc_reordered reordered," \
    "$inproc_duplicated duplicated"
  [ "$reordered" -gt 0 ] && [ "$duplicated" -gt 0 ] && [ "$delayed" -gt 0 ] ||
    fail "the DDS run met no faults"
  [ "$inproc_reordered" -gt 0 ] && [ "$inproc_duplicated" -gt 0 ] ||
    fail "the in-process run met no faults"
  [ "$dropped" -eq 0 ] || fail "$dropped samples dropped without drop= in the spec"
  echo "$run: with faults, over DDS and in process, byte for byte the run without them"
elif [ "$mode" = realtime ]; then
  spec="delay=0..30,reorder=0.1,duplicate=0.05,drop=0.1,seed=5,topics=/measurement"
  viewplan_run realtime --transport dds --domain "$domain" --mode realtime --rate 10 --faults "$spec"
  read -r samples delayed reordered duplicated dropped < <(faults_met "$work"/realtime/logs/*/*.log)
  read -r instants without_measurement < <(python3 -c "
import json, sys
run = json.load(open(sys.argv[1]))
print(run['instants'], sum(run['instants_without_measurement'].values()))" "$work/realtime/runs/$run.json")
  echo "$instants instants; the measurement readers received $samples samples: $dropped dropped," \
    "$reordered reordered, $duplicated duplicated; $without_measurement camera-instants without" \
    "a measurement counted"
  [ "$instants" -eq 71 ] || fail "$instants instants recorded, not 71"
  [ "$dropped" -gt 0 ] || fail "no measurement was dropped"
  [ "$without_measurement" -gt 0 ] || fail "measurements were dropped, but no instant went without one"
  echo "with a tenth of the measurements lost, the real-time run completed and counted the gaps"
else
  fail "mode $mode: want lockstep or realtime"
fi
