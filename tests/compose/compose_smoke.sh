#!/usr/bin/env bash
# The compose stack for real (issue 6): builds the image of VENDOR, runs
# deploy/docker-compose.yml (paper_dynamic, S3, seed 1: eight containers), and checks that
# the results reached the host: summary.json present, S3's robot error in the range the
# 50-seed statistics give, and, with REFERENCE (a `viewplan` built on this host), the run's
# CSV equal byte for byte to the same lockstep run as plain processes.
#
#   tests/compose/compose_smoke.sh VENDOR [REFERENCE]
#
# Engine: podman-compose and podman by default; VIEWPLAN_COMPOSE="docker compose" and
# VIEWPLAN_ENGINE=docker for Docker. The image must build from debian:bookworm, which
# scripts/prepare-podman.sh makes where no registry is reachable.
set -euo pipefail
vendor=$1
reference=${2:-}
top=$(cd "$(dirname "$0")/../.." && pwd)
engine=${VIEWPLAN_ENGINE:-podman}
read -r -a compose <<<"${VIEWPLAN_COMPOSE:-podman-compose}"
project="viewplan-smoke-$vendor"
work=$(mktemp -d)
results="$work/results"
mkdir -p "$results"
chmod 0777 "$results"  # the containers run as uid 10001
cleanup() {
  "${compose[@]}" -p "$project" -f "$top/deploy/docker-compose.yml" down >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT

start=$(date +%s)
echo "compose_smoke: building localhost/viewplan:$vendor"
"$engine" build -q -f "$top/docker/Dockerfile" --build-arg VIEWPLAN_DDS="$vendor" \
  -t "localhost/viewplan:$vendor" "$top" >/dev/null
echo "compose_smoke: image built ($(( $(date +%s) - start )) s); running the stack"

export VIEWPLAN_DDS=$vendor VIEWPLAN_RESULTS=$results VIEWPLAN_STRATEGY=S3 VIEWPLAN_SEED=1
export VIEWPLAN_DOMAIN=$([ "$vendor" = cyclonedds ] && echo 5 || echo 6)
timeout 600 "${compose[@]}" -p "$project" -f "$top/deploy/docker-compose.yml" up \
  >"$work/up.log" 2>&1 || { tail -n 40 "$work/up.log"; echo "FAIL: compose up"; exit 1; }
code=$("$engine" inspect --format '{{.State.ExitCode}}' "${project}_supervisor_1" 2>/dev/null ||
       "$engine" inspect --format '{{.State.ExitCode}}' "${project}-supervisor-1")
if [ "$code" != 0 ]; then
  grep -E "supervisor|FAILED|failed" "$work/up.log" | tail -n 20
  echo "FAIL: the supervisor exited $code"
  exit 1
fi
echo "compose_smoke: the run is complete ($(( $(date +%s) - start )) s)"

python3 - "$results" <<'PY'
import json, pathlib, sys
results = pathlib.Path(sys.argv[1])
summary = json.loads((results / "summary.json").read_text())
s3 = summary["strategies"]["S3"]
error = s3["robot_head_error"]["mean"]
print(f"S3 robot head error {error:.4f} m over {s3['runs']} run")
# 50 seeds in process: mean 0.0095 m, single runs between about 0.004 and 0.02 m.
assert 0.002 < error < 0.03, f"S3's robot error {error} m is outside 0.002-0.03 m"
PY

if [ -n "$reference" ]; then
  "$reference" run --scenario "$top/scenarios/paper_dynamic.yaml" --strategy S3 --seed 1 \
    --out "$work/reference" --no-figures --quiet >/dev/null
  cmp "$results/runs/S3-seed1.csv" "$work/reference/runs/S3-seed1.csv"
  echo "compose_smoke: the containers' run equals the same run as plain processes, byte for byte"
fi
