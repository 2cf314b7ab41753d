#!/usr/bin/env bash
# DDS Security (deploy/security/): a secure run gives the same numbers as the open one; a
# participant without a certificate sees no data and cannot command a camera; one with a
# valid identity but no permission for a topic cannot write it (the ot planner's identity
# and the wide camera's command topic); a viewer's identity, allowed to read, does read.
#   security.sh VIEWPLAN PROBE SCENARIO DOMAIN [RUN-ARGUMENTS...]
# RUN-ARGUMENTS go to both secure runs (a mixed-vendor run: --bin-dir-for S=DIR ...).
set -uo pipefail
viewplan=$1 probe=$2 scenario=$3 domain=$4
shift 4
extra=("$@")
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'pkill -KILL -f -- "--domain $domain( |$)" 2>/dev/null; rm -rf "$work"' EXIT
unset CYCLONEDDS_URI FASTRTPS_DEFAULT_PROFILES_FILE
fail=0

bash "$here/../../deploy/security/make-security.sh" "$work/security" >/dev/null || {
  echo "FAIL: make-security.sh failed"; exit 1; }

# 1. The same numbers, open and secure (lockstep).
"$viewplan" run --scenario "$scenario" --strategy S3 --domain "$domain" --out "$work/open" \
  --no-figures --quiet || { echo "FAIL: the open run failed"; exit 1; }
if ! "$viewplan" run --scenario "$scenario" --strategy S3 --domain "$domain" --out "$work/secure" \
  --security "$work/security" --no-figures --quiet "${extra[@]}"; then
  echo "FAIL: the secure run failed; its services' logs:"; tail -n 5 "$work"/secure/logs/*/*.log
  exit 1
fi
for file in S3-seed1.csv S3-seed1-features.csv; do
  cmp "$work/open/runs/$file" "$work/secure/runs/$file" || fail=1
done
[ "$fail" -eq 0 ] && echo "the secure run's CSVs are the open run's, byte for byte"
# (Cyclone 0.10 logs "Remote secure participant ... not allowed" for a few pairs of
# participants that start together, and authenticates them on a later attempt: every pair
# that shares a topic must have matched for a lockstep run to finish. docs/reliability.md)
# (Fast DDS 2.9.1 logs "Cannot find local reader ... encode_reader_submessage" and "Cannot
# encrypt ACKNACK submessage" in about 1 secure run in 4 when a process deletes a reader
# whose acknowledgement is being sent, after the run's results are written: a teardown
# race, not a refused peer; those two lines are not counted.)
teardown="Cannot find local reader .*encode_reader_submessage|Cannot encrypt ACKNACK submessage"
if grep -i -h "error\|denied" "$work"/secure/logs/*/*.log | grep -v -E "$teardown" | grep -q .; then
  grep -l -i "error\|denied" "$work"/secure/logs/*/*.log
  echo "FAIL: a service of the secure run logged an error"; fail=1
fi

# 2. Outsiders during a secure real-time run (10 instants per second: about 7 s).
"$viewplan" run --scenario "$scenario" --strategy S3 --domain "$domain" --out "$work/live" \
  --security "$work/security" --mode realtime --rate 10 --no-figures --quiet "${extra[@]}" \
  >"$work/live.out" 2>"$work/live.err" &
run=$!
identity() {  # the environment of a process with that identity ("" for none)
  [ -z "$1" ] && return
  echo "CYCLONEDDS_URI=file://$work/security/cyclonedds/$1.xml"
  echo "FASTRTPS_DEFAULT_PROFILES_FILE=$work/security/fastdds/$1.xml"
}
probes=()
probe() {  # NAME IDENTITY
  # shellcheck disable=SC2046
  env $(identity "$2") "$probe" --domain "$domain" --seconds 120 >"$work/probe-$1.out" 2>&1 &
  probes+=($!)
}
# The probes listen for the whole run, and stop when it ends: on a loaded machine the
# secure handshakes can take longer than a fixed few seconds (a 5 s probe once matched the
# truth's writer without a sample yet).
sleep 0.5
probe stranger ""
probe ot-planner planner-ot
probe viewer viewer
wait "$run"; code=$?
kill -TERM "${probes[@]}" 2>/dev/null
wait
for name in stranger ot-planner viewer; do echo "$name: $(cat "$work/probe-$name.out")"; done
[ "$code" -eq 0 ] || { echo "FAIL: the secure real-time run with outsiders exited $code"; cat "$work/live.err"; fail=1; }
grep -q "^received 0 truth samples; matched 0 truth writers; command writer: matched 0 readers" \
  "$work/probe-stranger.out" || { echo "FAIL: a participant without a certificate saw or reached the run"; fail=1; }
grep -q "command writer: refused" "$work/probe-ot-planner.out" ||
  { echo "FAIL: the ot planner's identity could write the wide camera's commands"; fail=1; }
grep -q "^received [1-9][0-9]* truth samples" "$work/probe-viewer.out" ||
  { echo "FAIL: the viewer, allowed to read the truth, got none (so the checks above prove nothing)"; fail=1; }
grep -q "rejected" "$work/live.err" && { echo "FAIL: a service rejected samples:"; cat "$work/live.err"; fail=1; }
[ "$fail" -eq 0 ] && echo "outsiders: no certificate, nothing seen or reached; no permission, no writer"
exit "$fail"
