#!/usr/bin/env bash
# --source video:DIR and video:FILE, the image model's cameras measuring recorded images: a
# run that reads the images another run dumped (--image-dump) gives that run's results byte
# for byte; with one image of the sequence blanked out they differ (so the images read are
# the ones used); a missing sequence, and one with a hostile PNG in it, fails naming the
# file; an unknown source exits 2 naming it. With PACKER (tests/camera/pack_stereo_video.cpp;
# "none" in a build without videoio), the same with a lossless side-by-side video per
# camera, made by the test from a dump; a video too short and a device that is not there
# fail naming them.
#   video_source_test.sh VIEWPLAN SCENARIO DOMAIN PACKER
set -uo pipefail
viewplan=$1 scenario=$2 domain=$3 packer=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
check() {  # check OK WHAT
  if [ "$1" = 0 ]; then echo "ok   $2"; else echo "FAIL $2"; failures=$((failures + 1)); fi
}
run() {  # run OUT ARGS...: a lockstep S3 run of the scenario (or of $run_scenario)
  local out=$1; shift
  "$viewplan" run --scenario "${run_scenario:-$scenario}" --strategy S3 --domain "$domain" \
    --record none --no-figures --quiet --out "$out" "$@" >"$out.log" 2>&1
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
[ $? -ne 0 ] && grep -rq "video:$work/none: no such directory or file" "$work/missing"
check $? "a missing sequence fails, naming it"
# Hostile PNGs (issue 41): a header claiming 900 000 pixels square, a file cut short and
# random bytes each fail the camera at once, naming the file, never a signal.
python3 - "$work/huge.png" <<'PY'
import struct, sys, zlib
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
open(sys.argv[1], "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 900000, 900000, 8, 0, 0, 0, 0))
                              + chunk(b"IDAT", zlib.compress(b"\0" * 100)) + chunk(b"IEND", b""))
PY
head -c 300 "$work/dump/wide-3-left.png" >"$work/cut.png"
head -c 3000 /dev/urandom >"$work/random.png"
for bad in huge cut random; do
  cp -r "$work/dump" "$work/dump-$bad"
  cp "$work/$bad.png" "$work/dump-$bad/wide-3-left.png"
  run "$work/$bad" --source "video:$work/dump-$bad"
  code=$?
  [ "$code" -eq 1 ] && grep -q "failed: cannot [a-z]* $work/dump-$bad/wide-3-left.png" "$work/$bad.log"
  check $? "a sequence with a hostile PNG ($bad) fails with exit 1 (was $code), naming the file"
done
rm "$work/dump/tele-3-right.png"
run "$work/gap" --source "video:$work/dump"
[ $? -ne 0 ] && grep -rq "cannot read $work/dump/tele-3-right.png" "$work/gap"
check $? "a sequence without one image fails, naming the file it lacks"
"$viewplan" run --source webcam --out "$work/bad" >"$work/bad.log" 2>&1
[ $? -eq 2 ] && grep -q -- "--source" "$work/bad.log" && grep -q "webcam" "$work/bad.log"
check $? "an unknown source exits 2 naming the option and the value"

if [ "$packer" != none ]; then
  # FFmpeg's writer drops an odd last row, so images of even size: 384 and 1 786 px.
  run_scenario=$work/even.yaml
  sed -e 's/wide: {model: image,/wide: {model: image, resolution_px: 384,/' \
      -e 's/tele: {model: image}/tele: {model: image, resolution_px: 1786}/' "$scenario" >"$run_scenario"
  grep -q "resolution_px: 384" "$run_scenario" && grep -q "resolution_px: 1786" "$run_scenario"
  check $? "the test's scenario of even images is made"
  run "$work/even-rendered" --image-dump "$work/even-dump"
  check $? "a rendered run of it dumps its images"
  instants=$(($(wc -l <"$work/even-rendered/runs/S3-seed1.csv") - 1))
  for cam in wide tele; do
    "$packer" "$work/even-dump" "$cam" "$instants" "$work/$cam.mkv"
    check $? "the test packs the $cam camera's $instants pairs into a stereo video"
  done
  run "$work/from-video" --source "video:$work/{camera}.mkv"
  check $? "a run reading the videos completes"
  same_results "$work/even-rendered" "$work/from-video"
  check $? "and gives the rendered run's results byte for byte"
  mkdir "$work/short" && "$packer" "$work/even-dump" wide 5 "$work/short/wide.mkv" &&
    cp "$work/tele.mkv" "$work/short/tele.mkv"
  check $? "the test packs a wide video of 5 pairs only"
  run "$work/too-short" --source "video:$work/short/{camera}.mkv"
  [ $? -ne 0 ] && grep -rq "wide.mkv has no frame 5" "$work/too-short"
  check $? "a video that ends too soon fails, naming it and the frame"
  run "$work/no-device" --source "device:$work/no-such-device"
  [ $? -ne 0 ] && grep -rq "cannot open device $work/no-such-device" "$work/no-device"
  check $? "a device that is not there fails, naming it"
  unset run_scenario
fi
echo "video_source: $failures failed"
[ "$failures" -eq 0 ]
