#!/usr/bin/env bash
# --source video:DIR, the image model's cameras measuring recorded images: a run that reads
# the images another run dumped (--image-dump) gives that run's results byte for byte; with
# one image of the sequence blanked out they differ (so the images read are the ones used);
# a missing sequence fails naming the file; an unknown source or a device exits 2 naming it.
#   video_source_test.sh VIEWPLAN SCENARIO DOMAIN
set -uo pipefail
viewplan=$1 scenario=$2 domain=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
check() {  # check OK WHAT
  if [ "$1" = 0 ]; then echo "ok   $2"; else echo "FAIL $2"; failures=$((failures + 1)); fi
}
run() {  # run OUT ARGS...: a lockstep S3 run of the scenario
  local out=$1; shift
  "$viewplan" run --scenario "$scenario" --strategy S3 --domain "$domain" --record none \
    --no-figures --quiet --out "$out" "$@" >"$out.log" 2>&1
}
same_results() { cmp -s "$1/runs/S3-seed1.csv" "$2/runs/S3-seed1.csv" &&
  cmp -s "$1/runs/S3-seed1-features.csv" "$2/runs/S3-seed1-features.csv"; }

run "$work/rendered" --image-dump "$work/dump"
check $? "a rendered run dumps its images"
run "$work/recorded" --source "video:$work/dump"
check $? "a run reading them completes"
same_results "$work/rendered" "$work/recorded"
check $? "and gives the rendered run's results byte for byte"

# Instant 5's left wide image blanked out: a grey PNG of the same size, written here.
python3 - "$work/dump/wide-5-left.png" <<'PY'
import struct, sys, zlib
path = sys.argv[1]
width, height = struct.unpack(">II", open(path, "rb").read()[16:24])
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
rows = b"".join(b"\0" + bytes([110]) * width for _ in range(height))
open(path, "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0))
                       + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))
PY
run "$work/blanked" --source "video:$work/dump"
check $? "a run reading the sequence with one image blanked completes"
! same_results "$work/rendered" "$work/blanked"
check $? "and its results differ from the rendered run's"

run "$work/missing" --source "video:$work/none"
[ $? -ne 0 ] && grep -rq "cannot read $work/none/wide-0-left.png" "$work/missing"
check $? "a missing sequence fails, naming the file it lacks"
"$viewplan" run --source webcam --out "$work/bad" >"$work/bad.log" 2>&1
[ $? -eq 2 ] && grep -q -- "--source" "$work/bad.log" && grep -q "webcam" "$work/bad.log"
check $? "an unknown source exits 2 naming the option and the value"
"$viewplan" run --source device:/dev/video0 --out "$work/bad" >"$work/bad.log" 2>&1
[ $? -eq 2 ] && grep -q "not supported yet" "$work/bad.log"
check $? "a device source exits 2: not built yet"
echo "video_source: $failures failed"
[ "$failures" -eq 0 ]
