#!/usr/bin/env bash
# DDS Security across the vendors: `viewplan run --security` with services from the other
# vendor's build is refused with one line that says why (Cyclone DDS 0.10 fails Fast DDS
# 2.9.1's handshake reply, "Failed to convert octet sequence to ASN1 integer", and a Fast
# DDS planner aborted in its statistics module: docs/reliability.md), before anything runs.
#   mixed_vendors.sh VIEWPLAN SCENARIO DOMAIN PEER_BIN_DIR
set -uo pipefail
viewplan=$1 scenario=$2 domain=$3 peer=$4
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
unset CYCLONEDDS_URI FASTRTPS_DEFAULT_PROFILES_FILE
own=$("$(dirname "$viewplan")/viewplan_camera" --dds-vendor)
theirs=$("$peer/viewplan_camera" --dds-vendor)
[ -n "$own" ] && [ -n "$theirs" ] && [ "$own" != "$theirs" ] ||
  { echo "FAIL: want builds of two vendors, got '$own' and '$theirs'"; exit 1; }
bash "$here/../../deploy/security/make-security.sh" "$work/security" >/dev/null ||
  { echo "FAIL: make-security.sh failed"; exit 1; }
"$viewplan" run --scenario "$scenario" --strategy S3 --domain "$domain" --out "$work/out" \
  --security "$work/security" --no-figures --quiet --bin-dir-for "camera=$peer" \
  >"$work/stdout" 2>"$work/stderr"
code=$?
cat "$work/stderr"
[ "$code" -eq 2 ] || { echo "FAIL: exit $code, not 2 (a usage error)"; exit 1; }
[ "$(wc -l <"$work/stderr")" -eq 1 ] || { echo "FAIL: not one line"; exit 1; }
grep -q "vendor is $theirs, this one's $own.*fail each other's security handshake" "$work/stderr" ||
  { echo "FAIL: the line does not name the vendors and the reason"; exit 1; }
[ ! -e "$work/out/logs" ] || { echo "FAIL: services were started"; exit 1; }
# The same build as --bin-dir-for is not a mix: that secure run goes ahead.
"$viewplan" run --scenario "$scenario" --strategy S3 --domain "$domain" --out "$work/same" \
  --security "$work/security" --no-figures --quiet \
  --bin-dir-for "camera=$(dirname "$viewplan")" >/dev/null ||
  { echo "FAIL: a secure run with --bin-dir-for this build failed"; exit 1; }
echo "a secure run mixing $own and $theirs is refused, saying why; one of $own alone runs"
