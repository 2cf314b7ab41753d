#!/usr/bin/env bash
# The compose stack for real (issues 6 and 40): builds the image of VENDOR and runs one run
# in containers, one per service. By default deploy/docker-compose.yml (paper_dynamic, S3,
# seed 1: eight containers); with --scenario and --strategy the compose file that
# `REFERENCE compose` writes for them (S4 on plaza_3_cameras: thirteen). It checks that the
# results reached the host: summary.json present, for the default run S3's robot error in
# the range the 50-seed statistics give, and, with REFERENCE (a `viewplan` built on this
# host; required with --scenario), the run's CSV equal byte for byte to the same lockstep
# run as plain processes.
#
#   tests/compose/compose_smoke.sh VENDOR [REFERENCE] [--prebuilt BIN_DIR]
#                                  [--scenario FILE_IN_SCENARIOS --strategy S]
#
# With --prebuilt the image is docker/Dockerfile's "prebuilt" target: the executables that
# the build tree's image_executables.txt (beside BIN_DIR) lists, copied from BIN_DIR (a
# host build tree of VENDOR) instead of compiled in the image, and checked by SHA-256 to
# be the same files inside the image.
# Without it the image is the self-contained default, compiled in its build stage.
#
# Engine: podman-compose and podman by default; VIEWPLAN_COMPOSE="docker compose" and
# VIEWPLAN_ENGINE=docker for Docker. The image must build from debian:bookworm, which
# scripts/prepare-podman.sh makes where no registry is reachable.
set -euo pipefail
vendor=$1
shift
reference=""
prebuilt=""
scenario=paper_dynamic.yaml
strategy=S3
generated=""
while [ $# -gt 0 ]; do
  case $1 in
    --prebuilt) prebuilt=${2:?--prebuilt needs a bin folder}; shift 2 ;;
    --scenario) scenario=${2:?--scenario needs a file name}; generated=1; shift 2 ;;
    --strategy) strategy=${2:?--strategy needs S1-S4}; generated=1; shift 2 ;;
    *) reference=$1; shift ;;
  esac
done
[ -z "$generated" ] || [ -n "$reference" ] || { echo "compose_smoke: --scenario needs REFERENCE" >&2; exit 2; }
top=$(cd "$(dirname "$0")/../.." && pwd)
engine=${VIEWPLAN_ENGINE:-podman}
read -r -a compose <<<"${VIEWPLAN_COMPOSE:-podman-compose}"
project="viewplan-smoke-$vendor"
work=$(mktemp -d)
results="$work/results"
mkdir -p "$results"
chmod 0777 "$results"  # the containers run as uid 10001
compose_file="$top/deploy/docker-compose.yml"
if [ -n "$generated" ]; then
  # Its file beside the DDS configurations it mounts (./dds), the scenarios from the tree.
  compose_file="$work/compose.yml"
  cp -r "$top/deploy/dds" "$work/dds"
  (cd "$top/scenarios" && "$reference" compose --scenario "$scenario" --strategy "$strategy" \
     --vendor "$vendor") >"$compose_file"
  export VIEWPLAN_SCENARIOS="$top/scenarios"
  containers=$(sed -n '/^services:/,$p' "$compose_file" | grep -c '^  [a-z]')
  echo "compose_smoke: $containers containers for $strategy on $scenario (viewplan compose)"
fi
cleanup() {
  "${compose[@]}" -p "$project" -f "$compose_file" down >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT

image="localhost/viewplan:$vendor"
start=$(date +%s)
if [ -n "$prebuilt" ]; then
  # The image's executables, as the host tree's CMake lists them (the top CMakeLists.txt).
  mapfile -t executables <"$prebuilt/../image_executables.txt" ||
    { echo "FAIL: no image_executables.txt beside $prebuilt"; exit 1; }
  # The build context: the executables and the scenarios, nothing else.
  context="$work/context"
  mkdir -p "$context/bin"
  for exe in "${executables[@]}"; do
    cp "$prebuilt/$exe" "$context/bin/" || { echo "FAIL: no $exe in $prebuilt"; exit 1; }
  done
  cp -r "$top/scenarios" "$context/scenarios"
  echo "compose_smoke: building $image from the executables in $prebuilt"
  "$engine" build -q -f "$top/docker/Dockerfile" --target prebuilt \
    --build-arg VIEWPLAN_DDS="$vendor" -t "$image" "$context" >/dev/null
  (cd "$prebuilt" && sha256sum "${executables[@]}") >"$work/host.sha256"
  "$engine" run --rm --workdir /opt/viewplan/bin "$image" sha256sum "${executables[@]}" \
    >"$work/image.sha256"
  if ! cmp -s "$work/host.sha256" "$work/image.sha256"; then
    diff "$work/host.sha256" "$work/image.sha256"
    echo "FAIL: the image's executables are not those of $prebuilt"
    exit 1
  fi
  echo "compose_smoke: the image carries the ${#executables[@]} executables of $prebuilt (SHA-256)"
else
  echo "compose_smoke: building $image (self-contained: compiled in the image)"
  "$engine" build -q -f "$top/docker/Dockerfile" --build-arg VIEWPLAN_DDS="$vendor" \
    -t "$image" "$top" >/dev/null
fi
echo "compose_smoke: image built ($(( $(date +%s) - start )) s); running the stack"

export VIEWPLAN_DDS=$vendor VIEWPLAN_RESULTS=$results VIEWPLAN_SEED=1
export VIEWPLAN_DOMAIN=$([ "$vendor" = cyclonedds ] && echo 5 || echo 6)
timeout 600 "${compose[@]}" -p "$project" -f "$compose_file" up \
  >"$work/up.log" 2>&1 || { tail -n 40 "$work/up.log"; echo "FAIL: compose up"; exit 1; }
code=$("$engine" inspect --format '{{.State.ExitCode}}' "${project}_supervisor_1" 2>/dev/null ||
       "$engine" inspect --format '{{.State.ExitCode}}' "${project}-supervisor-1")
if [ "$code" != 0 ]; then
  grep -E "supervisor|FAILED|failed" "$work/up.log" | tail -n 20
  echo "FAIL: the supervisor exited $code"
  exit 1
fi
echo "compose_smoke: the run is complete ($(( $(date +%s) - start )) s)"

python3 - "$results" "$strategy" "$generated" <<'PY'
import json, pathlib, sys
results, strategy, generated = pathlib.Path(sys.argv[1]), sys.argv[2], sys.argv[3]
summary = json.loads((results / "summary.json").read_text())
runs = summary["strategies"][strategy]["runs"]
assert runs == 1, f"{runs} runs of {strategy} in summary.json, not 1"
if generated:
    sys.exit(0)  # the byte-for-byte comparison below is the check
s3 = summary["strategies"]["S3"]
error = s3["robot_head_error"]["mean"]
print(f"S3 robot head error {error:.4f} m over {s3['runs']} run")
# 50 seeds in process: mean 0.0095 m, single runs between about 0.004 and 0.02 m.
assert 0.002 < error < 0.03, f"S3's robot error {error} m is outside 0.002-0.03 m"
PY

if [ -n "$reference" ]; then
  "$reference" run --scenario "$top/scenarios/$scenario" --strategy "$strategy" --seed 1 \
    --out "$work/reference" --no-figures --quiet >/dev/null
  cmp "$results/runs/$strategy-seed1.csv" "$work/reference/runs/$strategy-seed1.csv"
  echo "compose_smoke: the containers' run equals the same run as plain processes, byte for byte"
fi
