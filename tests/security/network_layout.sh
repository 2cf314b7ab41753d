#!/usr/bin/env bash
# A DDS Security profile made for containers or several hosts (make-security.sh --layout
# network) is refused by `viewplan run --security` on a Fast DDS build, with one line that
# says why and what to do instead (Fast DDS 2.9.1 stalls with it: docs/reliability.md);
# on a Cyclone DDS build the same profile runs.
#   network_layout.sh VIEWPLAN SCENARIO DOMAIN cyclonedds|fastdds
set -uo pipefail
viewplan=$1 scenario=$2 domain=$3 vendor=$4
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
unset CYCLONEDDS_URI FASTRTPS_DEFAULT_PROFILES_FILE
bash "$here/../../deploy/security/make-security.sh" "$work/security" --layout network >/dev/null ||
  { echo "FAIL: make-security.sh failed"; exit 1; }
"$viewplan" run --scenario "$scenario" --strategy S3 --domain "$domain" --out "$work/out" \
  --security "$work/security" --no-figures --quiet >"$work/stdout" 2>"$work/stderr"
code=$?
cat "$work/stderr"
if [ "$vendor" = fastdds ]; then
  [ "$code" -eq 2 ] || { echo "FAIL: exit $code, not 2 (a usage error)"; exit 1; }
  [ "$(wc -l <"$work/stderr")" -eq 1 ] || { echo "FAIL: not one line"; exit 1; }
  grep -q "stalls on Fast DDS 2.9.1.*layout one-host.*Cyclone DDS build" "$work/stderr" ||
    { echo "FAIL: the line does not say why and what instead"; exit 1; }
  [ ! -e "$work/out/runs" ] || { echo "FAIL: the refused run left results"; exit 1; }
  echo "Fast DDS: a network-layout security profile is refused, saying why and what instead"
else
  [ "$code" -eq 0 ] || { echo "FAIL: the secure run exited $code"; exit 1; }
  echo "$vendor: the network-layout security profile runs"
fi
